// Hull geometry and hydrostatics against closed forms: the Wigley hull (Journee 1992 form) and a
// wall-sided box barge (GZ = sin(phi) (GM + BM/2 tan^2 phi), e.g. Biran, Ship Hydrostatics 2003).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "seastrip/core/constants.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/core/quadrature.hpp"
#include "seastrip/geometry/hull.hpp"
#include "seastrip/geometry/hydrostatics.hpp"

namespace {

using namespace seastrip;
using namespace seastrip::geometry;

// Integral over [-1, 1] of a polynomial given by its coefficients c[n] xi^n.
double integrate_polynomial(const std::vector<double>& c) {
  double sum = 0.0;
  for (std::size_t n = 0; n < c.size(); n += 2) sum += c[n] * 2.0 / static_cast<double>(n + 1);
  return sum;
}

std::vector<double> multiply(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> c(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) c[i + j] += a[i] * b[j];
  return c;
}

TEST(LongitudinalWeights, ExactForQuadraticsOnUnevenStations) {
  const std::vector<double> x{-3.25, -1.625, 0.0, 4.375, 8.75, 17.5, 26.25, 35.0};
  const auto w = longitudinal_weights(x);
  double sum = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) sum += w[i] * (1.0 + 2.0 * x[i] - 0.3 * x[i] * x[i]);
  const auto antiderivative = [](double t) { return t + t * t - 0.1 * t * t * t; };
  EXPECT_NEAR(sum, antiderivative(35.0) - antiderivative(-3.25), 1e-9 * std::abs(antiderivative(35.0)));
}

struct WigleyClosedForm {
  double volume, waterplane_area, bm_transverse;
};

// Journee (1992) hull y = (B/2)[(1 - zeta^2)(1 - xi^2)(1 + 0.2 xi^2) + alpha zeta^2 (1 - zeta^8)(1 - xi^2)^4].
WigleyClosedForm wigley_closed_form(double L, double B, double d, double alpha) {
  const std::vector<double> waterline{1.0, 0.0, -0.8, 0.0, -0.2};  // (1 - xi^2)(1 + 0.2 xi^2)
  const std::vector<double> one_minus{1.0, 0.0, -1.0};
  const auto quartic = multiply(multiply(one_minus, one_minus), multiply(one_minus, one_minus));
  const double longitudinal = integrate_polynomial(waterline);  // 104/75
  const double volume = 0.5 * B * L * d * (longitudinal * 2.0 / 3.0 + alpha * integrate_polynomial(quartic) * 8.0 / 33.0);
  const double waterplane_area = 0.5 * B * L * longitudinal;
  const double cube = integrate_polynomial(multiply(multiply(waterline, waterline), waterline));
  const double inertia = (2.0 / 3.0) * std::pow(0.5 * B, 3) * 0.5 * L * cube;
  return {volume, waterplane_area, inertia / volume};
}

TEST(WigleyHull, HydrostaticsMatchTheClosedFormWithinHalfAPercent) {
  // Issue 4 evidence: volume, waterplane area, BM within 0.5 % for the Wigley hull.
  for (const char* model : {"I", "III"}) {
    const Hull hull = Hull::wigley_model(model);
    const double alpha = std::string(model) == "I" ? 1.0 : 0.0;
    const auto exact = wigley_closed_form(3.0, 0.3, 0.1875, alpha);
    const auto h = compute_hydrostatics(hull, {0.1875, 0.0}, 0.17, 1000.0);
    SCOPED_TRACE(model);
    EXPECT_NEAR(h.volume / exact.volume, 1.0, 0.005);
    EXPECT_NEAR(h.waterplane_area / exact.waterplane_area, 1.0, 0.005);
    EXPECT_NEAR(h.bm_transverse / exact.bm_transverse, 1.0, 0.005);
    EXPECT_NEAR(h.lcb, 0.0, 1e-9);  // fore-aft symmetric
    EXPECT_NEAR(h.lcf, 0.0, 1e-9);
  }
  // Journee's reported displacement volume of model III: 0.0780 m^3 (wigley_particulars.csv).
  const auto h3 = compute_hydrostatics(Hull::wigley_model("III"), {0.1875, 0.0}, 0.17, 1000.0);
  EXPECT_NEAR(h3.volume, 0.0780, 0.0005);
  EXPECT_NEAR(h3.midship_coefficient, 0.667, 0.002);
}

TEST(BoxBarge, HydrostaticsAreExact) {
  const Hull hull = Hull::box_barge(100.0, 20.0, 12.0);
  const auto h = compute_hydrostatics(hull, {6.0, 0.0}, 6.0);
  EXPECT_NEAR(h.volume, 100.0 * 20.0 * 6.0, 1e-6);
  EXPECT_NEAR(h.kb, 3.0, 1e-9);
  EXPECT_NEAR(h.bm_transverse, 20.0 * 20.0 / (12.0 * 6.0), 1e-9);
  EXPECT_NEAR(h.bm_longitudinal, 100.0 * 100.0 / (12.0 * 6.0), 1e-6);
  EXPECT_NEAR(h.block_coefficient, 1.0, 1e-12);
  EXPECT_NEAR(h.wetted_surface, 100.0 * (20.0 + 12.0), 1e-6);
}

TEST(BoxBarge, RightingArmFollowsTheWallSidedFormula) {
  const Hull hull = Hull::box_barge(100.0, 20.0, 12.0);
  const LoadingCondition loading{6.0, 0.0};
  const double kg = 6.0;
  const auto h = compute_hydrostatics(hull, loading, kg);
  const std::vector<double> heels{0.0, 5.0, 10.0, 20.0, 30.0};
  const auto curve = righting_arm_curve(hull, loading, kg, 0.0, heels);
  ASSERT_EQ(curve.size(), heels.size());
  for (const auto& point : curve) {
    const double phi = point.heel_deg * pi / 180.0;
    const double expected = std::sin(phi) * (h.gm_transverse + 0.5 * h.bm_transverse * std::tan(phi) * std::tan(phi));
    EXPECT_NEAR(point.gz, expected, 1e-6) << point.heel_deg;
    EXPECT_NEAR(point.trim_deg, 0.0, 1e-6);
    EXPECT_FALSE(point.deck_immersed);
  }
  // Beyond deck immersion (tan phi > (D - T)/(B/2) = 0.6) the wall-sided formula over-predicts.
  const auto steep = righting_arm_curve(hull, loading, kg, 0.0, {50.0});
  EXPECT_TRUE(steep[0].deck_immersed);
  const double phi = 50.0 * pi / 180.0;
  EXPECT_LT(steep[0].gz, std::sin(phi) * (h.gm_transverse + 0.5 * h.bm_transverse * std::tan(phi) * std::tan(phi)));
}

TEST(WigleyHull, SmallHeelRightingArmSlopeIsGM) {
  const Hull hull = Hull::wigley_model("IV");
  const LoadingCondition loading{0.1875, 0.0};
  const double kg = 0.12;
  const auto h = compute_hydrostatics(hull, loading, kg, 1000.0);
  const auto curve = righting_arm_curve(hull, loading, kg, 0.0, {0.5});
  EXPECT_NEAR(curve[0].gz / std::sin(0.5 * pi / 180.0), h.gm_transverse, 0.003 * h.km_transverse);
  EXPECT_NEAR(curve[0].trim_deg, 0.0, 1e-6);
}

TEST(Hull, ReportsEveryBadStationAtOnce) {
  HullInput input;
  input.source = "bad.csv";
  input.length_between_perpendiculars = 10.0;
  input.stations = {{0.0, {{0.0, 0.0}, {1.0, 2.0}}, 2, "A"},
                    {5.0, {{0.0, 0.0}, {-1.0, 2.0}}, 4, "B"},
                    {4.0, {{0.0, 1.0}, {1.0, 0.5}}, 6, "C"}};
  try {
    Hull hull(input);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.issues().size(), 3u);  // negative y at B, x out of order at C, z going down at C
  }
}

TEST(Hull, RejectsADraftAboveTheDeck) {
  const Hull hull = Hull::box_barge(50.0, 10.0, 5.0);
  EXPECT_THROW(hull.check_loading({5.5, 0.0}, "case.toml"), InputError);
  EXPECT_THROW(hull.check_loading({4.0, 3.0}, "case.toml"), InputError);  // stern goes under with trim
  EXPECT_NO_THROW(hull.check_loading({4.0, 1.0}, "case.toml"));
}

TEST(Hull, TrimChangesTheLocalDraftLinearly) {
  const Hull hull = Hull::box_barge(50.0, 10.0, 5.0);
  const LoadingCondition loading{2.0, 1.0};  // 2.5 m aft, 1.5 m forward
  const auto aft = hull.immersed_section(0, loading.waterline_height(0.0, 50.0), 1e-6);
  const auto fore = hull.immersed_section(20, loading.waterline_height(50.0, 50.0), 1e-6);
  ASSERT_TRUE(aft && fore);
  EXPECT_NEAR(aft->properties().draft, 2.5, 1e-12);
  EXPECT_NEAR(fore->properties().draft, 1.5, 1e-12);
  const auto h = compute_hydrostatics(hull, loading, 2.0);
  EXPECT_NEAR(h.volume, 50.0 * 10.0 * 2.0, 1e-6);
  // T(x_s) = 2 - x_s / L from midship: LCB = -B/(L V) int x_s^2 dx_s = -B (2 25^3 / 3) / (L V).
  EXPECT_NEAR(h.lcb, -10.0 * (2.0 * 25.0 * 25.0 * 25.0 / 3.0) / (50.0 * 1000.0), 1e-6);
}

}  // namespace

namespace {

TEST(ExtendToDeck, ExtendedLowBoxHasTheGZOfTheDeepBox) {
  // A box of 7 m depth (1 m freeboard) immerses its deck at 6 deg; extended wall-sided to 12 m it
  // is the 12 m box, whose GZ follows the wall-sided formula to 30 deg.
  using namespace seastrip::geometry;
  const Hull low = Hull::box_barge(100.0, 20.0, 7.0);
  HullInput input{low.source(), low.title(), low.length(), low.stations()};
  extend_to_deck(input, 12.0);
  const Hull extended(input);
  const Hull deep = Hull::box_barge(100.0, 20.0, 12.0);
  const LoadingCondition loading{6.0, 0.0};
  const auto low_curve = righting_arm_curve(low, loading, 6.0, 0.0, {30.0});
  const auto extended_curve = righting_arm_curve(extended, loading, 6.0, 0.0, {30.0});
  const auto deep_curve = righting_arm_curve(deep, loading, 6.0, 0.0, {30.0});
  EXPECT_TRUE(low_curve[0].deck_immersed);
  EXPECT_FALSE(extended_curve[0].deck_immersed);
  EXPECT_NEAR(extended_curve[0].gz, deep_curve[0].gz, 1e-6);
  EXPECT_LT(low_curve[0].gz, deep_curve[0].gz - 0.1);
}

}  // namespace
