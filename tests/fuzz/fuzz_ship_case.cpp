// Fuzz target: a ship case (TOML), read and checked against the scenario's rules for every
// analysis (nothing is computed); "s175.seaway" is the bundled hull, from memory.
#include <fstream>
#include <map>
#include <sstream>

#include "fuzz_support.hpp"
#include "seastrip/io/ship_case.hpp"

namespace {
const std::map<std::string, std::string>& embedded() {
  static const std::map<std::string, std::string> files = [] {
    std::ifstream in(std::string(SEASTRIP_FUZZ_BASE) + "/s175/s175.seaway");
    std::ostringstream text;
    text << in.rdbuf();
    return std::map<std::string, std::string>{{"s175.seaway", text.str()}};
  }();
  return files;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return seastrip::fuzz::expect_clean_outcome([&] {
    const auto input = seastrip::io::parse_ship_case(seastrip::fuzz::text_of(data, size), "fuzz.toml", SEASTRIP_FUZZ_BASE, embedded());
    for (auto analysis : {seastrip::scenario::ShipAnalysis::hydrostatics, seastrip::scenario::ShipAnalysis::raos,
                          seastrip::scenario::ShipAnalysis::sea_statistics, seastrip::scenario::ShipAnalysis::simulation}) {
      seastrip::IssueList issues;
      issues.collect([&] { input.scenario.validate(analysis); });
    }
  });
}
