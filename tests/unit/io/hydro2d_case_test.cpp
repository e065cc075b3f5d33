#include "seastrip/io/section_case.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "seastrip/core/error.hpp"

namespace {

namespace fs = std::filesystem;

fs::path write_case(const std::string& name, const std::string& text) {
  const auto dir = fs::temp_directory_path() / ("seastrip_case_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

TEST(Hydro2dCase, ReadsInlinePointsAndSettings) {
  const auto path = write_case("ok.toml", R"(
[section]
points = [[1.0, 0.0], [1.0, -0.5], [0.0, -0.5]]
symmetric = true
[frequencies]
values = [0.5, 1.0]
[numerics]
panels = 24
lid = false
[environment]
rho = 1000.0
reference_point = [0.0, -0.2]
[output]
files = ["a.csv"]
)");
  const auto c = seastrip::io::read_hydro2d_case(path);
  const auto& s = c.scenario;
  EXPECT_EQ(s.section.points.size(), 3u);
  EXPECT_TRUE(s.section.symmetric_half);
  EXPECT_EQ(s.section.source_lines.front(), 3);
  EXPECT_EQ(s.omegas, (std::vector<double>{0.5, 1.0}));
  EXPECT_EQ(s.numerics.panels, 24);
  EXPECT_FALSE(s.numerics.lid);
  EXPECT_DOUBLE_EQ(s.environment.water_density, 1000.0);
  EXPECT_DOUBLE_EQ(s.reference_point.z, -0.2);
  EXPECT_EQ(c.output_files, (std::vector<std::string>{"a.csv"}));
}

TEST(Hydro2dCase, ReportsEveryProblemWithLineAndKey) {
  const auto path = write_case("bad.toml", R"(
[section]
points = [[1.0, 0.0], [1.0], [0.0, -0.5]]
[numerics]
panles = 24
lid = "yes"
[environment]
rho = -3.0
)");
  try {
    (void)seastrip::io::read_hydro2d_case(path);
    FAIL() << "expected InputError";
  } catch (const seastrip::InputError& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find(":3: field 'section.points'"), std::string::npos) << text;
    EXPECT_NE(text.find(":5: field 'numerics.panles'"), std::string::npos) << text;  // the typo
    EXPECT_NE(text.find("unknown key"), std::string::npos);
    EXPECT_NE(text.find(":6: field 'numerics.lid'"), std::string::npos) << text;
    EXPECT_NE(text.find("water density must be > 0"), std::string::npos) << text;
    EXPECT_EQ(error.issues().size(), 4u) << text;
  }
}

// environment.water_depth: metres, or inf for deep water; the keel rule names the line.
TEST(Hydro2dCase, WaterDepthIsReadWithInfAsDeepWater) {
  const std::string section = "[section]\npoints = [[1.0, 0.0], [1.0, -0.5], [0.0, -0.5]]\nsymmetric = true\n";
  EXPECT_EQ(seastrip::io::read_hydro2d_case(write_case("h.toml", section + "[environment]\nwater_depth = 0.8\n")).scenario.environment.water_depth, 0.8);
  EXPECT_TRUE(std::isinf(seastrip::io::read_hydro2d_case(write_case("inf.toml", section + "[environment]\nwater_depth = inf\n"))
                             .scenario.environment.water_depth));
  for (const auto& [value, rule] : {std::pair{"0.4", "must exceed the section's draught T = 0.5 m"},
                                    std::pair{"\"deep\"", "must be a depth in metres, or inf for deep water"},
                                    std::pair{"nan", "must be a depth in metres, or inf for deep water"}}) {
    try {
      (void)seastrip::io::read_hydro2d_case(write_case("bad_depth.toml", section + "[environment]\nwater_depth = " + value + "\n"));
      FAIL() << value;
    } catch (const seastrip::InputError& error) {
      const std::string text = error.what();
      EXPECT_NE(text.find(":5: field 'environment.water_depth'"), std::string::npos) << text;
      EXPECT_NE(text.find(rule), std::string::npos) << text;
    }
  }
}

TEST(Hydro2dCase, SyntaxErrorsAndMissingFilesAreClear) {
  const auto path = write_case("syntax.toml", "[section\nfile = 1\n");
  try {
    (void)seastrip::io::read_hydro2d_case(path);
    FAIL();
  } catch (const seastrip::InputError& error) {
    EXPECT_NE(std::string(error.what()).find("TOML syntax error"), std::string::npos);
    EXPECT_EQ(error.issues().front().line, 1);
  }
  EXPECT_THROW((void)seastrip::io::read_hydro2d_case("/no/such/case.toml"), seastrip::InputError);
}

}  // namespace
