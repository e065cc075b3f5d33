// `seastrip rao` as a C++ program: the S-175 of examples/s175/s175.toml at Fn 0.2 in five
// headings, RAOs with Ikeda roll damping iterated in 1 m waves, motions at two points, pressures
// at three points of the hull.
// Usage: rao EXAMPLES_DIR OUTPUT_DIR
#include <seastrip/io/dataset.hpp>
#include <seastrip/io/strip_output.hpp>

#include <cmath>
#include <cstdio>

#include "s175_loading.hpp"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  const fs::path examples = argc > 1 ? argv[1] : "examples", out = argc > 2 ? argv[2] : ".";
  try {
    using namespace seastrip;
    scenario::ShipScenario s = s175(examples);
    s.conditions.froude_numbers = {0.2};
    s.conditions.headings_deg = {180.0, 135.0, 90.0, 45.0, 0.0};
    for (int i = 0; i < 45; ++i) s.conditions.omegas.push_back(0.20 + (1.30 - 0.20) * i / 44.0);  // [rad/s]
    s.roll_damping.wave_amplitude = 1.0;  // iterate the roll amplitude in waves of 1 m
    s.points = {{"bow", {87.5, 0.0, 1.5}}, {"bridge", {-60.0, 0.0, 20.0}}};  // ship frame [m]
    // Hull pressures: by girth from the keel [m] (> 0 to port), or by a point (y, z) on the hull.
    s.pressure_points = {{"keel_midship", 0.0, 0.0, {}, {}}, {"bilge_port", 0.0, 11.0, {}, {}},
                         {"bow_starboard", 70.0, {}, -2.65, -1.78}};
    const auto result = scenario::raos(s);

    const auto& beam = result.results[result.index(0, 2, 30)];  // Fn 0.2, 90 deg, omega 0.95 rad/s
    std::printf("beam seas, omega %.3g rad/s: roll %.3g deg per m of wave\n", beam.condition.omega,
                std::abs(beam.motions_at_g(3)) * 180.0 / 3.141592653589793);
    for (const auto& w : result.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    io::write_rao_csv(out / "s175_rao.csv", result);
    io::write_netcdf(out / "s175_rao.nc", io::rao_dataset(result));
  } catch (const std::exception& error) {
    std::fprintf(stderr, "%s\n", error.what());
    return 1;
  }
  return 0;
}
