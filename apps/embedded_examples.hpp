#pragma once
// The built-in examples the commands run without input (generated from the example files at
// configure time, apps/CMakeLists.txt, so that they cannot drift apart from them).
namespace seastrip::apps {

/// Text of examples/s175/simulate_irregular.toml (`seastrip simulate`, the main example).
[[nodiscard]] const char* main_example_case();
/// Text of examples/s175/s175.seaway (the offsets the main example names as hull.file).
[[nodiscard]] const char* main_example_hull();
/// Text of examples/triangle-cylinder/triangle.toml (`seastrip motions2d`).
[[nodiscard]] const char* triangle_example_case();
/// Text of examples/sections/midship.csv (`seastrip hydro2d`).
[[nodiscard]] const char* midship_example_section();

}  // namespace seastrip::apps
