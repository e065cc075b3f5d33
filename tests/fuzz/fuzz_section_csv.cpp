// Fuzz target: a section's offsets (CSV y,z), read and checked as a section.
#include "fuzz_support.hpp"
#include "seastrip/geometry/section.hpp"
#include "seastrip/io/section_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return seastrip::fuzz::expect_clean_outcome([&] {
    const bool symmetric = size > 0 && (data[0] & 1u) != 0u;
    (void)seastrip::geometry::Section(seastrip::io::parse_section_csv(seastrip::fuzz::text_of(data, size), "fuzz.csv", symmetric));
  });
}
