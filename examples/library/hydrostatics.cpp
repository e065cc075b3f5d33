// `seastrip hydrostatics` as a C++ program: Journee's Wigley III (examples/wigley-iii/wigley3.toml)
// from the hull generator, its hydrostatics and GZ curve through the scenario API.
// Usage: hydrostatics OUTPUT_DIR
#include <seastrip/io/reports.hpp>
#include <seastrip/io/strip_output.hpp>
#include <seastrip/scenario/ship.hpp>

#include <cstdio>
#include <filesystem>

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  const fs::path out = argc > 1 ? argv[1] : ".";
  try {
    using namespace seastrip;
    scenario::ShipScenario s;
    s.hull.offsets = geometry::Hull::wigley_model("III", 41).input();
    s.loading.draft = 0.1875;  // [m]
    s.loading.kg = 0.12;       // [m above base]
    s.loading.pitch_gyradius = 0.75;
    s.loading.roll_gyradius = 0.105;
    s.environment.water_density = 1000.0;
    std::vector<double> heels;
    for (int i = 0; i < 9; ++i) heels.push_back(5.0 * i);  // 0 to 40 deg
    const auto result = scenario::hydrostatics(s, heels);

    std::printf("%s", io::righting_arm_report(result.righting_arms).c_str());
    io::write_righting_arm_csv(out / "gz_wigley3.csv", result.righting_arms);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "%s\n", error.what());
    return 1;
  }
  return 0;
}
