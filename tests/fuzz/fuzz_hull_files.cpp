// Fuzz target: hull offsets in the native CSV or SEAWAY format (the first byte chooses), read
// and checked as a hull with a loading.
#include "fuzz_support.hpp"
#include "seastrip/geometry/hull.hpp"
#include "seastrip/io/hull_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return seastrip::fuzz::expect_clean_outcome([&] {
    if (size == 0) return;
    const std::string text = seastrip::fuzz::text_of(data + 1, size - 1);
    const auto input = (data[0] & 1u) != 0u ? seastrip::io::parse_seaway_hull(text, "fuzz.seaway")
                                            : seastrip::io::parse_hull_csv(text, "fuzz.csv", 100.0);
    const seastrip::geometry::Hull hull(input);
    hull.check_loading({0.5 * hull.deck_height(0), 0.0}, "fuzz");
  });
}
