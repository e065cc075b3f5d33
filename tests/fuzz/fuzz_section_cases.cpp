// Fuzz target: the TOML cases of hydro2d, motions2d and simulate2d (the first byte chooses), read
// and checked against the scenario's rules (nothing is computed).
#include "fuzz_support.hpp"
#include "seastrip/io/section_case.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return seastrip::fuzz::expect_clean_outcome([&] {
    if (size == 0) return;
    const std::string text = seastrip::fuzz::text_of(data + 1, size - 1);
    const std::filesystem::path base = SEASTRIP_FUZZ_BASE;
    switch (data[0] % 3) {
      case 0: (void)seastrip::io::parse_hydro2d_case(text, "fuzz.toml", base); break;
      case 1: (void)seastrip::io::parse_motions2d_case(text, "fuzz.toml", base); break;
      default: (void)seastrip::io::parse_simulate2d_case(text, "fuzz.toml", base); break;
    }
  });
}
