#include "seastrip/io/section_csv.hpp"

#include <gtest/gtest.h>

#include "seastrip/core/error.hpp"

namespace {

using seastrip::InputError;
using seastrip::io::parse_section_csv;

TEST(SectionCsv, ReadsHeaderCommentsAndSeparators) {
  const auto input = parse_section_csv("# comment\ny,z\n1.0,0\n1.0;-0.5\n0.0\t-0.5\n\n", "s.csv", true);
  ASSERT_EQ(input.points.size(), 3u);
  EXPECT_EQ(input.source_lines, (std::vector<int>{3, 4, 5}));
  EXPECT_DOUBLE_EQ(input.points[1].z, -0.5);
}

TEST(SectionCsv, ReportsEveryMalformedLine) {
  try {
    (void)parse_section_csv("y,z\n1.0,0\nabc,-0.5\n0.5,-0.5,7\n0.0,-x\n", "s.csv", true);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    ASSERT_EQ(error.issues().size(), 3u);
    EXPECT_EQ(error.issues()[0].to_string(), "s.csv:3: field 'y' = 'abc': not a number");
    EXPECT_EQ(error.issues()[1].line, 4);
    EXPECT_EQ(error.issues()[2].field, "z");
  }
}

TEST(SectionCsv, MissingFileIsAClearError) {
  try {
    (void)seastrip::io::read_section_csv("/nonexistent/section.csv", false);
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/section.csv"), std::string::npos);
  }
}

}  // namespace
