// Hull readers: the S-175 SEAWAY offsets of examples/s175/s175.seaway (examples/s175/README.md: Cb about 0.57 and about
// 24,000 m^3 at T = 9.5 m) and the native CSV, with their error reports.
#include <gtest/gtest.h>

#include "seastrip/core/error.hpp"
#include "seastrip/geometry/hydrostatics.hpp"
#include "seastrip/io/hull_files.hpp"

namespace {

using namespace seastrip;

TEST(SeawayHull, S175HasItsPublishedBlockCoefficient) {
  const geometry::Hull hull(io::read_seaway_hull(SEASTRIP_SOURCE_DIR "/examples/s175/s175.seaway"));
  ASSERT_EQ(hull.stations().size(), 25u);
  EXPECT_DOUBLE_EQ(hull.length(), 175.0);
  EXPECT_NEAR(hull.stations().front().x, -3.25, 0.01);  // station -0.38
  EXPECT_NEAR(hull.stations().back().x, 175.0, 0.01);   // station 20 (FP)
  const auto h = geometry::compute_hydrostatics(hull, {9.5, 0.0}, 9.52, 1025.0);
  EXPECT_NEAR(h.block_coefficient, 0.57, 0.01);  // issue 4: 0.57 +/- 0.01
  EXPECT_NEAR(h.volume, 24000.0, 500.0);
  EXPECT_NEAR(h.beam, 25.4, 0.01);
  // GZ slope at small heel equals GM_T computed by the waterplane integrals (independent paths).
  const auto gz = geometry::righting_arm_curve(hull, {9.5, 0.0}, 9.52, h.lcb, {1.0});
  EXPECT_NEAR(gz[0].gz / std::sin(1.0 * 3.14159265358979 / 180.0), h.gm_transverse, 0.01 * h.km_transverse);
}

TEST(HullCsv, RoundTripsAndReportsErrors) {
  const geometry::Hull box = geometry::Hull::box_barge(30.0, 8.0, 4.0);
  const geometry::Hull again(io::parse_hull_csv(io::format_hull_csv(box), "box.csv", 30.0));
  ASSERT_EQ(again.stations().size(), box.stations().size());
  EXPECT_EQ(again.stations()[3].offsets.size(), box.stations()[3].offsets.size());
  const std::string bad = "station,x,y,z\nA,0,0,0\nA,1,2,3\nB,5,zero,1\nA,6,1,1\n";
  try {
    (void)io::parse_hull_csv(bad, "bad.csv", 10.0);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    ASSERT_EQ(error.issues().size(), 3u);
    EXPECT_EQ(error.issues()[0].line, 3);  // x differs within station A
    EXPECT_EQ(error.issues()[1].line, 4);  // 'zero' is not a number
    EXPECT_EQ(error.issues()[2].line, 5);  // station A again, not consecutive
  }
}

TEST(SeawayHull, TruncatedFileIsAClearError) {
  EXPECT_THROW((void)io::parse_seaway_hull("4.19\ntitle\n11 0 175 3.25\n24\n1.6 1.6\n", "cut.seaway"), InputError);
}

}  // namespace
