// `seastrip motions2d` as a C++ program: the seed thesis' triangular cylinder of
// examples/triangle-cylinder/triangle.toml in code, its RAOs through the scenario API.
// Usage: motions2d OUTPUT_DIR
#include <seastrip/io/dataset.hpp>
#include <seastrip/io/motions2d_output.hpp>
#include <seastrip/scenario/section.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  const fs::path out = argc > 1 ? argv[1] : ".";
  try {
    seastrip::scenario::SectionScenario s;
    s.section.points = {{0.1465, 0.0}, {0.0, -0.1465}};  // half-section: waterline -> keel (45-degree V)
    s.section.symmetric_half = true;
    s.section.source = "triangle";
    s.body = seastrip::scenario::SectionBody{};
    s.body->length = 1.5;        // model length [m]; body values are for the whole model
    s.body->z_g = -0.040;        // G 40 mm below the waterline
    s.body->roll_inertia = 0.79; // I_xx about G [kg m^2]
    s.waves.amplitudes = {0.01, 0.02, 0.03};
    for (int i = 0; i < 71; ++i) s.omegas.push_back(3.0 + (10.0 - 3.0) * i / 70.0);
    s.roll_damping.model = seastrip::scenario::SectionRollDampingModel::ikeda;
    s.environment.water_density = 1000.0;  // fresh water
    const auto result = seastrip::scenario::motions(s);

    std::printf("GM %.4g m, roll natural frequency %.4g rad/s\n", result.metacentric_height, result.natural.roll);
    for (const auto& w : result.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    seastrip::io::write_motions2d_csv(out / "triangle_rao.csv", result);
    seastrip::io::write_netcdf(out / "triangle_rao.nc", seastrip::io::section_motions_dataset(result));
  } catch (const std::exception& error) {
    std::fprintf(stderr, "%s\n", error.what());
    return 1;
  }
  return 0;
}
