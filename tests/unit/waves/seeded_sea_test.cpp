// Seeded seas are the same on every platform: the engine's sequence is the one the C++ standard
// fixes, and the conversion to [0, 1) is seastrip's own, (x >> 11) 2^-53 (waves::unit_interval),
// not the implementation-defined std::uniform_real_distribution.
#include <gtest/gtest.h>

#include <random>

#include "seastrip/waves/spectrum.hpp"

namespace {

using namespace seastrip;

TEST(SeededSea, TheEngineIsTheStandardsMt19937_64) {
  // [rand.predef]: the 10000th consecutive output of a default-constructed mt19937_64.
  std::mt19937_64 engine;
  engine.discard(9999);
  EXPECT_EQ(engine(), 9981545732273789042ULL);
}

TEST(SeededSea, PhasesAndFrequenciesComeFromTheRawOutputByTheDocumentedConversion) {
  // The first components of a seeded sea, rebuilt here from the engine's raw output.
  const auto flat = [](double) { return 1.0; };
  const auto components = waves::discretise(flat, 0.5, 1.5, 4, 2026);
  std::mt19937_64 engine(2026);
  const double band = 1.0 / 4.0;
  for (int i = 0; i < 4; ++i) {
    const double u_omega = static_cast<double>(engine() >> 11) / 9007199254740992.0;  // 2^53
    const double u_phase = static_cast<double>(engine() >> 11) / 9007199254740992.0;
    EXPECT_EQ(components[static_cast<std::size_t>(i)].omega, 0.5 + (i + u_omega) * band);
    EXPECT_EQ(components[static_cast<std::size_t>(i)].phase, 2.0 * pi * u_phase);
  }
  waves::SeaSpectrum sea;
  sea.significant_height = 2.0;
  sea.peak_period = 8.0;
  const auto directional = waves::equal_area_components(sea, 0.3, 3.0, 10, 7);
  std::mt19937_64 again(7);
  for (std::size_t n = 0; n < 3; ++n) {
    EXPECT_EQ(directional[n].phase, 2.0 * pi * (static_cast<double>(again() >> 11) / 9007199254740992.0));
  }
}

}  // namespace
