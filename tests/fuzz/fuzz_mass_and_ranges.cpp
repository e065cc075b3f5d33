// Fuzz target: a mass distribution CSV (x, mass per length) and a START:STOP:COUNT range (the
// first byte chooses).
#include "fuzz_support.hpp"
#include "seastrip/io/ranges.hpp"
#include "seastrip/io/ship_case.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return seastrip::fuzz::expect_clean_outcome([&] {
    if (size == 0) return;
    const std::string text = seastrip::fuzz::text_of(data + 1, size - 1);
    if ((data[0] & 1u) != 0u) {
      (void)seastrip::io::parse_mass_distribution_csv(text, "fuzz.csv");
    } else {
      (void)seastrip::io::parse_range(text, "--omega", (data[0] & 2u) != 0u);
    }
  });
}
