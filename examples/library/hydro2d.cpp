// `seastrip hydro2d` as a C++ program: the midship section of examples/hydro2d/midship.toml
// described in code, its coefficients through the scenario API, the same files as the command.
// Usage: hydro2d EXAMPLES_DIR OUTPUT_DIR
#include <seastrip/io/dataset.hpp>
#include <seastrip/io/hydro2d_output.hpp>
#include <seastrip/io/section_csv.hpp>
#include <seastrip/scenario/section.hpp>

#include <cstdio>
#include <filesystem>

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  const fs::path examples = argc > 1 ? argv[1] : "examples", out = argc > 2 ? argv[2] : ".";
  try {
    seastrip::scenario::SectionScenario s;
    s.section = seastrip::io::read_section_csv(examples / "sections/midship.csv", /*symmetric_half=*/true);
    for (int i = 0; i < 46; ++i) s.omegas.push_back(0.2 + (2.0 - 0.2) * i / 45.0);  // [rad/s]
    s.waves.heading_deg = 90.0;     // beam waves travelling towards +y
    s.numerics.panels = 60;         // half-section panels (Richardson pair 60 / 30)
    s.elevation_points_y = {10.0, -10.0, 20.0};
    const auto result = seastrip::scenario::hydrodynamics(s);

    std::printf("a33(inf) = %.6g kg/m; at omega %.3g rad/s: a33 = %.6g kg/m, b33 = %.6g kg/(m s)\n",
                result.infinite_frequency_added_mass(1, 1), result.results[10].omega, result.results[10].added_mass(1, 1),
                result.results[10].damping(1, 1));
    seastrip::io::write_hydro2d_csv(out / "midship.csv", result);
    seastrip::io::write_hydro2d_infinite_csv(out / "midship_inf.csv", result);
    seastrip::io::write_hydro2d_elevation_csv(out / "midship_elevation.csv", result);
    seastrip::io::write_netcdf(out / "midship.nc", seastrip::io::hydrodynamics_dataset(result));
  } catch (const std::exception& error) {  // InputError lists every problem, one per line
    std::fprintf(stderr, "%s\n", error.what());
    return 1;
  }
  return 0;
}
