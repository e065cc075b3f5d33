// Fuzz target: a WAMIT database: the input split at NUL bytes into the .1, .3, .3fk, .3sc and
// .hst texts, parsed and checked.
#include "fuzz_support.hpp"
#include "seastrip/io/wamit.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return seastrip::fuzz::expect_clean_outcome([&] {
    std::vector<std::string> parts(1);
    for (std::size_t i = 0; i < size; ++i) {
      if (data[i] == 0 && parts.size() < 5) {
        parts.emplace_back();
      } else {
        parts.back().push_back(static_cast<char>(data[i]));
      }
    }
    seastrip::io::WamitTexts texts;
    std::optional<seastrip::io::WamitText>* slots[] = {&texts.radiation, &texts.excitation, &texts.froude_krylov, &texts.scattering,
                                                       &texts.hydrostatics};
    const char* names[] = {"fuzz.1", "fuzz.3", "fuzz.3fk", "fuzz.3sc", "fuzz.hst"};
    for (std::size_t p = 0; p < parts.size(); ++p) {
      if (!parts[p].empty()) *slots[p] = seastrip::io::WamitText{parts[p], names[p]};
    }
    (void)seastrip::io::parse_wamit_database(texts, 1.0, 1025.0, 9.81);
  });
}
