#pragma once
// The built-in main example of `seastrip simulate` (generated from examples/s175 at configure time).
namespace seastrip::apps {

/// Text of examples/s175/simulate_irregular.toml.
[[nodiscard]] const char* main_example_case();
/// Text of examples/s175/s175.seaway (the offsets the case names as hull.file).
[[nodiscard]] const char* main_example_hull();

}  // namespace seastrip::apps
