// Ikeda's roll-damping components for 2D sections. Reference values are hand-computed from the
// published formulas (Kato 1958; Ikeda, Himeno & Tanaka 1978; ITTC 7.5-02-07-04.5) with a
// calculator, not from this code; they pin the known mistakes of public ports (numerics brief
// 3.1: f instead of f^2 in the bilge-keel terms, m7^3, (1 - m1^2), a misplaced psi2 parenthesis).
#include "seastrip/roll/ikeda.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "seastrip/core/constants.hpp"
#include "seastrip/core/error.hpp"

namespace {

using namespace seastrip;
using roll::SectionParticulars;

SectionParticulars box(double beam, double draft, double sigma, double bilge_radius, double og) {
  SectionParticulars s;
  s.beam = beam;
  s.draft = draft;
  s.area_coefficient = sigma;
  s.bilge_radius = bilge_radius;
  s.roll_axis_below_waterline = og;
  s.wetted_girth = beam + 2.0 * draft;
  s.mean_roll_radius = 0.5 * (beam + draft);
  return s;
}

TEST(Friction, KatoFormulaHandValue) {
  SectionParticulars s = box(0.3, 0.1, 1.0, 0.0, 0.0);
  s.wetted_girth = 0.5;
  s.mean_roll_radius = 0.2;
  // 0.787 rho S r^2 sqrt(omega nu) [1 + 0.00814 (r^2 phi^2 omega / nu)^0.386], by hand:
  // rho 1000, S 0.5, r 0.2, phi 0.2, omega 5, nu 1.14e-6 -> 0.0469154482
  EXPECT_NEAR(roll::friction_damping(s, 0.2, 5.0, 1000.0, 1.14e-6), 0.0469154482, 1e-9);
}

TEST(Friction, SmallAmplitudeIsTheLaminarFlatPlateLaw) {
  // Thesis appendix A: B_F = (4/3pi) rho S r^3 omega phi C_f, C_f = 1.328 (3.22 r^2 phi^2/(T nu))^-1/2.
  SectionParticulars s = box(0.3, 0.1, 1.0, 0.0, 0.0);
  const double phi = 1e-7;
  const double omega = 4.0;
  const double nu = 1e-6;
  const double r = s.mean_roll_radius;
  const double period = 2.0 * pi / omega;
  const double cf = 1.328 / std::sqrt(3.22 * r * r * phi * phi / (period * nu));
  const double laminar = 4.0 / (3.0 * pi) * 1000.0 * s.wetted_girth * r * r * r * omega * phi * cf;
  EXPECT_NEAR(roll::friction_damping(s, phi, omega, 1000.0, nu) / laminar, 1.0, 2e-3);
}

TEST(Friction, SemicircleGirthAndRadiusFromTheContour) {
  const auto s = SectionParticulars::from_section(geometry::Section::semicircle(0.5), {0.0, 0.0});
  EXPECT_NEAR(s.wetted_girth, pi * 0.5, 1e-4);
  EXPECT_NEAR(s.mean_roll_radius, 0.5, 1e-6);
  EXPECT_NEAR(s.beam, 1.0, 1e-9);
  EXPECT_NEAR(s.area_coefficient, pi / 4.0, 1e-4);
}

TEST(Eddy, PressureCoefficientCurve) {
  // Ikeda's fitted C_P(gamma): about zero at gamma = 1 (the mean velocity of a circle rotating
  // about its centre, where no eddies form) and 1.5 for very sharp velocity peaks.
  EXPECT_NEAR(roll::pressure_coefficient(1.0), 0.5 * (0.87 / std::exp(1.0) - 4.0 * std::exp(-0.187) + 3.0), 1e-15);
  EXPECT_LT(std::abs(roll::pressure_coefficient(1.0)), 2e-3);
  EXPECT_NEAR(roll::pressure_coefficient(200.0), 1.5, 1e-12);
  EXPECT_GT(roll::pressure_coefficient(3.0), roll::pressure_coefficient(2.0));
}

TEST(Eddy, CircleAboutItsCentreMakesNoEddies) {
  const auto s = SectionParticulars::from_section(geometry::Section::semicircle(0.5, 2001), {0.0, 0.0});
  const auto c = roll::eddy_coefficient(s);
  EXPECT_NEAR(c.lewis_a1, 0.0, 1e-3);
  EXPECT_NEAR(c.lewis_a3, 0.0, 1e-3);
  EXPECT_NEAR(c.velocity_ratio, 1.0, 2e-2);
  EXPECT_LT(c.coefficient, 1e-3);
  // ... while a sharp-cornered box of the same beam and draught has C_R of order 1.
  const auto sharp = roll::eddy_coefficient(box(1.0, 0.5, 1.0, 0.0, 0.0));
  EXPECT_GT(sharp.coefficient, 0.5);
}

TEST(Eddy, RoundingTheBilgeReducesTheEddyDamping) {
  // Ikeda's models A-D: the same box with bilge radius 0, 10, 20, 30 mm.
  double previous = 1e300;
  for (double radius : {0.0, 0.01, 0.02, 0.03}) {
    const double c = roll::eddy_coefficient(box(0.28, 0.112, 1.0 - (4.0 - pi) * radius * radius / (2 * 0.28 * 0.112),
                                                radius, 0.0))
                         .coefficient;
    EXPECT_LT(c, previous) << "R = " << radius;
    previous = c;
  }
}

TEST(Eddy, DampingIsQuadraticInForm) {
  // B_E = (4/3pi) rho d^4 omega phi_a C_R: proportional to omega phi_a (equivalent-linear
  // form of a quadratic damping).
  const auto s = box(0.28, 0.112, 1.0, 0.0, 0.0);
  const double b1 = roll::eddy_damping(s, 0.1, 5.0, 1000.0);
  EXPECT_NEAR(roll::eddy_damping(s, 0.2, 5.0, 1000.0), 2.0 * b1, 1e-12 * b1);
  EXPECT_NEAR(roll::eddy_damping(s, 0.1, 7.5, 1000.0), 1.5 * b1, 1e-12 * b1);
  EXPECT_NEAR(b1, 4.0 / (3.0 * pi) * 1000.0 * std::pow(0.112, 4) * 5.0 * 0.1 * roll::eddy_coefficient(s).coefficient,
              1e-12 * b1);
}

TEST(Eddy, EstimatedBilgeRadius) {
  // sigma = 1 - (4 - pi) R^2 / (2 B d) inverted, clipped to d (H0 >= 1) or B/2 (H0 < 1).
  const double radius = 0.03;
  const double sigma = 1.0 - (4.0 - pi) * radius * radius / (2.0 * 0.28 * 0.112);
  EXPECT_NEAR(roll::estimated_bilge_radius(0.28, 0.112, sigma), radius, 1e-12);
  EXPECT_NEAR(roll::estimated_bilge_radius(0.28, 0.112, 0.6), 0.112, 1e-15);  // clipped to d
  EXPECT_NEAR(roll::estimated_bilge_radius(0.1, 0.2, 0.6), 0.05, 1e-15);      // clipped to B/2
  EXPECT_EQ(roll::estimated_bilge_radius(0.28, 0.112, 1.0), 0.0);
}

TEST(BilgeKeels, HandValuesBothBranchesOfTheHullPressureTerm) {
  // Sundsdal's section (B 0.4, d 0.2, sigma 0.986, R 0.0512, OG 0.094) with keels, rho 1000,
  // omega 5.5, phi_a 0.1. Hand-computed from the ITTC (2011) formulas:
  // b_BK 0.01, l_BK 1 (S0 < pi R / 4): B_N 0.2512180412, B_S 0.3264142104;
  // b_BK 0.03, l_BK 0.5 (S0 > pi R / 4): B_N 0.8168041686, B_S 0.6980939865.
  const auto s = box(0.4, 0.2, 0.986, 0.0512, 0.094);
  const auto narrow = roll::bilge_keel_damping(s, {0.01, 1.0}, 0.1, 5.5, 1000.0);
  EXPECT_NEAR(narrow.normal_force, 0.2512180412, 1e-9);
  EXPECT_NEAR(narrow.hull_pressure, 0.3264142104, 1e-9);
  const auto wide = roll::bilge_keel_damping(s, {0.03, 0.5}, 0.1, 5.5, 1000.0);
  EXPECT_NEAR(wide.normal_force, 0.8168041686, 1e-9);
  EXPECT_NEAR(wide.hull_pressure, 0.6980939865, 1e-9);
  EXPECT_EQ(roll::bilge_keel_damping(s, {0.0, 1.0}, 0.1, 5.5, 1000.0).total(), 0.0);
}

TEST(EquivalentLinearisation, EqualDissipationPerCycle) {
  // Energy lost per cycle by B1 phidot + B2 |phidot| phidot for phi = phi_a sin(omega t),
  // integrated numerically, equals that of the equivalent linear damping: pi B_eq omega phi_a^2.
  const double b1 = 3.0;
  const double b2 = 40.0;
  const double omega = 2.0;
  const double amplitude = 0.3;
  const int steps = 200000;
  const double period = 2.0 * pi / omega;
  double dissipated = 0.0;
  for (int i = 0; i < steps; ++i) {
    const double t = (i + 0.5) * period / steps;
    const double rate = amplitude * omega * std::cos(omega * t);
    dissipated += (b1 * rate + b2 * std::abs(rate) * rate) * rate * period / steps;
  }
  const double equivalent = roll::equivalent_linear_damping(b1, b2, omega, amplitude);
  EXPECT_NEAR(pi * equivalent * omega * amplitude * amplitude, dissipated, 1e-8 * dissipated);
}

TEST(RollDampingModel, ReportsEveryInvalidValue) {
  roll::RollDampingModel model;
  model.kinematic_viscosity = -1.0;
  model.linear = -2.0;
  model.bilge_keels.length_fraction = 2.0;
  try {
    model.validate("case.toml [roll_damping]");
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.issues().size(), 3u);
  }
  SectionParticulars s = box(0.3, 0.1, 0.9, 0.0, 0.2);  // roll axis below the keel
  EXPECT_THROW(s.validate(), InputError);
}

}  // namespace

namespace {

TEST(IkedaEddy, BulbousSectionsAreOutsideTheFormula) {
  // The S-175's bulb at the FP: B 0.21 m at the waterline, draft 9.37 m, sigma 7 gave C_R ~ 6e7.
  seastrip::roll::SectionParticulars bulb;
  bulb.beam = 0.21;
  bulb.draft = 9.37;
  bulb.area_coefficient = 7.05;
  EXPECT_THROW((void)seastrip::roll::eddy_coefficient(bulb), seastrip::InputError);
  bulb.area_coefficient = 1.0;  // a sharp rectangle is inside
  bulb.beam = 20.0;
  EXPECT_NO_THROW((void)seastrip::roll::eddy_coefficient(bulb));
}

}  // namespace
