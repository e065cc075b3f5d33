// `seastrip sea` as a C++ program: the S-175 of examples/s175/s175.toml in two sea states
// (long-crested JONSWAP head seas; short-crested Pierson-Moskowitz beam seas given by Tz).
// Usage: sea EXAMPLES_DIR OUTPUT_DIR
#include <seastrip/io/strip_output.hpp>

#include <cstdio>

#include "s175_loading.hpp"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  const fs::path examples = argc > 1 ? argv[1] : "examples", out = argc > 2 ? argv[2] : ".";
  try {
    using namespace seastrip;
    using Spectrum = waves::SeaSpectrum::Kind;
    scenario::ShipScenario s = s175(examples);
    s.conditions.froude_numbers = {0.2};
    s.points = {{"bow", {87.5, 0.0, 1.5}}, {"bridge", {-60.0, 0.0, 20.0}}};
    scenario::ShipSeaState head;
    head.name = "head_sea_Hs4";
    head.spectrum = Spectrum::jonswap;
    head.hs = 4.0;   // [m]
    head.tp = 10.0;  // [s]
    head.gamma = 3.3;
    head.froude_number = 0.2;
    scenario::ShipSeaState beam;
    beam.name = "beam_sea_Hs3_spread";
    beam.spectrum = Spectrum::pierson_moskowitz;
    beam.hs = 3.0;
    beam.tz = 9.0;   // zero-crossing period [s]
    beam.heading_deg = 90.0;
    beam.spreading = 1.0;  // cos^2 (ITTC)
    beam.directions = 9;
    beam.froude_number = 0.2;
    s.sea_states = {head, beam};
    const auto result = scenario::sea_statistics(s);

    for (const auto& sea : result.results) {
      for (const auto& q : sea.responses) {
        if (q.quantity == "roll") std::printf("%s: significant roll %.3g deg\n", sea.sea.name.c_str(), q.significant_amplitude() * 57.29578);
      }
    }
    io::write_sea_csv(out / "sea_s175.csv", result.results);
    io::write_sea_spectra_csv(io::sea_spectra_csv_path(out / "sea_s175.csv"), result.results);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "%s\n", error.what());
    return 1;
  }
  return 0;
}
