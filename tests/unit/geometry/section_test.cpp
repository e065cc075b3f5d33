// Section validation, properties and panelling.
#include "seastrip/geometry/section.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "seastrip/core/constants.hpp"
#include "seastrip/core/error.hpp"

namespace {

using namespace seastrip;
using geometry::Section;
using geometry::SectionInput;

SectionInput half(std::vector<Point2> points) {
  SectionInput input;
  input.points = std::move(points);
  input.symmetric_half = true;
  input.source = "test.csv";
  for (std::size_t i = 0; i < input.points.size(); ++i) input.source_lines.push_back(static_cast<int>(i) + 2);
  return input;
}

SectionInput full(std::vector<Point2> points) {
  SectionInput input = half(std::move(points));
  input.symmetric_half = false;
  return input;
}

std::vector<seastrip::InputIssue> issues_of(const SectionInput& input) {
  try {
    Section section(input);
  } catch (const InputError& error) {
    return error.issues();
  }
  return {};
}

bool mentions(const std::vector<seastrip::InputIssue>& issues, const std::string& text) {
  for (const auto& issue : issues) {
    if (issue.to_string().find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(Section, SemicircleProperties) {
  const auto props = Section::semicircle(2.0).properties();
  EXPECT_NEAR(props.area, pi * 4.0 / 2.0, 2e-4 * props.area);  // inscribed polygon of 720 sides
  EXPECT_NEAR(props.waterline_beam, 4.0, 1e-12);
  EXPECT_NEAR(props.draft, 2.0, 1e-12);
  EXPECT_NEAR(props.centroid_z, -4.0 * 2.0 / (3.0 * pi), 1e-4);  // 4R/(3 pi)
  EXPECT_NEAR(props.area_coefficient, pi / 4.0, 1e-4);
}

TEST(Section, LewisFormHasRequestedRatios) {
  for (const auto& [beam, draft, sigma] : {std::tuple{20.0, 8.0, 0.9}, std::tuple{10.0, 5.0, 0.7}, std::tuple{4.0, 4.0, 0.6}}) {
    const auto props = Section::lewis(beam, draft, sigma).properties();
    EXPECT_NEAR(props.waterline_beam, beam, 1e-9 * beam);
    EXPECT_NEAR(props.draft, draft, 1e-6 * draft);
    EXPECT_NEAR(props.area_coefficient, sigma, 1e-4);
  }
}

TEST(Section, PortHalfBreadthsAreMirroredAndFullContourMatches) {
  const Section port(half({{1.0, 0.0}, {1.0, -0.5}, {0.0, -0.5}}));
  EXPECT_LT(port.offsets().front().y, 0.0);
  const auto contour = port.full_contour();
  ASSERT_EQ(contour.size(), 5u);
  EXPECT_DOUBLE_EQ(contour.back().y, 1.0);
  EXPECT_NEAR(port.properties().area, 1.0, 1e-14);
}

TEST(Section, ReportsEveryProblemWithItsLine) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto issues = issues_of(half({{1.0, 0.0}, {1.0, 0.2}, {nan, -0.5}, {0.0, -0.5}}));
  EXPECT_TRUE(mentions(issues, "test.csv:4")) << "NaN on line 4";
  issues = issues_of(half({{1.0, 0.0}, {1.0, 0.2}, {0.5, -0.5}, {0.0, -0.5}}));
  EXPECT_TRUE(mentions(issues, "test.csv:3")) << "point above the waterline on line 3";
  EXPECT_TRUE(mentions(issues, "below the waterline"));
}

TEST(Section, RejectsInvalidShapes) {
  EXPECT_TRUE(mentions(issues_of(half({{0.0, -0.5}, {1.0, -0.5}, {1.0, 0.0}})), "wrong ordering"));
  EXPECT_TRUE(mentions(issues_of(half({{1.0, -0.1}, {1.0, -0.5}, {0.0, -0.5}})), "start on the waterline"));
  EXPECT_TRUE(mentions(issues_of(half({{1.0, 0.0}, {1.0, -0.5}, {0.2, -0.5}})), "end on the centreline"));
  EXPECT_TRUE(mentions(issues_of(half({{1.0, 0.0}, {1.0, -0.5}, {1.0, -0.5}, {0.0, -0.5}})), "duplicate"));
  EXPECT_TRUE(mentions(issues_of(full({{1.0, 0.0}, {0.0, -1.0}, {-1.0, 0.0}})), "wrong ordering"));
  EXPECT_TRUE(mentions(issues_of(full({{-1.0, 0.0}, {0.0, -1.0}, {1.0, -0.2}})), "end on the waterline"));
  // A figure-of-eight: segment 1-2 crosses segment 3-4.
  EXPECT_TRUE(mentions(issues_of(full({{-1.0, 0.0}, {0.5, -1.0}, {0.5, -0.3}, {-0.5, -1.2}, {1.0, 0.0}})),
                       "intersects itself"));
  EXPECT_TRUE(mentions(issues_of(half({{1.0, 0.0}, {-0.5, -0.5}, {0.0, -1.0}})), "one side of the centreline"));
}

TEST(Section, AcceptsBulbsChinesAndAsymmetricContours) {
  // Bulbous (non-convex) half-section: narrow neck then a wider bulb.
  EXPECT_NO_THROW(Section(half({{1.0, 0.0}, {0.4, -0.6}, {0.7, -0.9}, {0.5, -1.2}, {0.0, -1.2}})));
  // Hard-chine asymmetric full contour.
  EXPECT_NO_THROW(Section(full({{-1.0, 0.0}, {-1.0, -0.4}, {0.0, -0.8}, {1.3, -0.3}, {1.3, 0.0}})));
}

TEST(Section, PanellingKeepsCornersAndRefinesTowardsThem) {
  const Section box = Section::rectangle(2.0, 1.0);
  geometry::PanellingOptions options;
  options.panel_count = 30;
  const auto panels = box.panels(options);
  ASSERT_EQ(panels.size(), 30u);
  bool corner_is_node = false;
  for (const auto& p : panels) corner_is_node |= (p.end == Point2{-1.0, -1.0});
  EXPECT_TRUE(corner_is_node);
  // Normals point out of the body: side panels to starboard (-y), bottom panels down.
  EXPECT_NEAR(panels.front().normal.y, -1.0, 1e-12);
  EXPECT_NEAR(panels.back().normal.z, -1.0, 1e-12);
  // Refinement: the panel at the waterline is shorter than the mean side panel.
  double side = 0.0;
  int count = 0;
  for (const auto& p : panels) {
    if (p.midpoint.y == -1.0) {
      side += p.length;
      ++count;
    }
  }
  EXPECT_LT(panels.front().length, 0.9 * side / count);
  // Total length is preserved.
  double perimeter = 0.0;
  for (const auto& p : panels) perimeter += p.length;
  EXPECT_NEAR(perimeter, 2.0, 1e-12);
}

}  // namespace

TEST(SectionGenerators, RoundedRectangleAreaAndBilge) {
  // Two quarter-circle bilges remove (4 - pi) R^2 / 2 from the B T rectangle.
  const double beam = 0.4, draft = 0.2, radius = 0.0512;
  const auto props = seastrip::geometry::Section::rounded_rectangle(beam, draft, radius, 48).properties();
  EXPECT_NEAR(props.area, beam * draft - (4.0 - seastrip::pi) * radius * radius / 2.0, 2e-3 * radius * radius);
  EXPECT_NEAR(props.draft, draft, 1e-15);
  EXPECT_NEAR(props.waterline_beam, beam, 1e-15);
  EXPECT_THROW((void)seastrip::geometry::Section::rounded_rectangle(beam, draft, 0.3), seastrip::InputError);
  EXPECT_NEAR(seastrip::geometry::Section::rounded_rectangle(beam, draft, 0.0).properties().area, beam * draft, 1e-15);
}
