// Pressure transfer functions on a strip-theory ship's hull (strip/hull_pressure.hpp): integrated
// over the hull they give back the strip solution's first-order forces (issue: within 1 %), in
// long waves they tend to the hydrostatic pressure of the heaving, pitching hull in the wave, in
// head seas port and starboard agree, and points that are not on the immersed hull are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "seastrip/core/error.hpp"
#include "seastrip/strip/hull_pressure.hpp"
#include "../../support/wigley.hpp"

namespace {

using namespace seastrip;
using namespace seastrip::strip;
using complex = std::complex<double>;
constexpr double g = 9.81;
constexpr double rho = 1000.0;

// Journee's Wigley III at model scale (L 3 m, T 0.1875 m), 21 stations, 24 panels per
// half-section (the strip default) or 48.
const ShipModel& wigley(int panels = 24) {
  static const ShipModel default_panels = seastrip::testing::wigley_ship("III", 21, 24, 25);
  static const ShipModel fine = seastrip::testing::wigley_ship("III", 21, 48, 25);
  return panels == 48 ? fine : default_panels;
}

std::vector<ConditionResult> solved(const std::vector<WaveCondition>& conditions, const ShipModel& ship = wigley()) {
  return solve_conditions(ship, conditions, ShipRollDampingModel{}, RollLinearisation{}, {}, {}, {}, {.hull_pressures = true});
}

double omega_of(double wave_length) { return std::sqrt(g * 2.0 * pi / wave_length); }

// -sum_stations w P^T int p n ds of one part of the pressure (STF's sectional forces integrated
// along the ship), n the generalised normal into the fluid about O; surge left zero.
struct IntegratedParts {
  Vector6c incident = Vector6c::Zero(), diffraction = Vector6c::Zero(), radiation = Vector6c::Zero(), hydrostatic = Vector6c::Zero();
};
IntegratedParts integrate(const ShipModel& ship, const ConditionPressures& pressures) {
  IntegratedParts out;
  for (std::size_t s = 0; s < ship.stations().size(); ++s) {
    const auto& station = ship.stations()[s];
    const Eigen::Matrix<complex, 6, 3> map = section_motion_map(station.x).transpose().cast<complex>();
    Eigen::Vector3cd fi = Eigen::Vector3cd::Zero(), fd = fi, fr = fi, fh = fi;
    const auto& panels = station.solver->full_hull_panels();
    for (std::size_t k = 0; k < panels.size(); ++k) {
      const auto& panel = panels[k];
      const Point2 r = panel.midpoint - Point2{0.0, -station.waterline_z};
      const Eigen::Vector3cd n = Eigen::Vector3d(panel.normal.y, panel.normal.z, r.y * panel.normal.z - r.z * panel.normal.y).cast<complex>() * panel.length;
      const auto& p = pressures.panels[s][k];
      fi -= p.incident * n;
      fd -= p.diffraction * n;
      fr -= p.radiation * n;
      fh -= p.hydrostatic * n;
    }
    out.incident += station.weight * map * fi;
    out.diffraction += station.weight * map * fd;
    out.radiation += station.weight * map * fr;
    out.hydrostatic += station.weight * map * fh;
  }
  return out;
}

// STF's speed terms of the pitch and yaw moments (STF 1970 eq. 37 and Table 1 in the operator
// form of strip_coefficients): from Bernoulli's rho U d(phi)/dx, which the pointwise pressure
// leaves out (strip/hull_pressure.hpp).
Vector6c with_speed_terms(Vector6c force, double speed, double omega_e) {
  const complex factor = speed / (complex(0.0, 1.0) * omega_e);
  force(4) -= factor * force(2);
  force(5) += factor * force(1);
  return force;
}

// The worst relative error of each part (Froude-Krylov, diffraction, radiation, hydrostatic) and
// mode (sway..yaw) over sway, heave and roll conditions at two speeds, three headings and three
// wavelengths, and one overtaken by following waves; relative to the larger of the entry and a
// tenth of the largest of its mode over the conditions. Only the hydrostatic heave force is
// compared: rows 4 and 5 of the restoring matrix hold gravity and buoyancy terms besides the
// pressure's.
using PartErrors = std::array<std::array<double, 6>, 4>;
PartErrors worst_integration_errors(const ShipModel& ship) {
  std::vector<WaveCondition> conditions;
  for (double speed : {0.0, 1.0}) {
    for (double heading : {180.0, 150.0, 90.0}) {
      for (double ratio : {0.6, 1.2, 2.0}) conditions.push_back({speed, heading, omega_of(ratio * 3.0)});
    }
  }
  conditions.push_back({1.0, 0.0, omega_of(0.45)});  // overtaken by following waves: omega_e < 0
  const auto results = solved(conditions, ship);
  EXPECT_LT(results.back().encounter_frequency, 0.0);
  const auto pressures = hull_pressure_transfer(ship, results, {}, true);
  std::vector<std::array<Vector6c, 4>> integrated, expected;
  for (std::size_t c = 0; c < results.size(); ++c) {
    const auto& r = results[c];
    EXPECT_TRUE(r.valid);
    const auto parts = integrate(ship, pressures[c]);
    const double omega_e = r.encounter_frequency;
    const Vector6c radiation = (omega_e * omega_e * r.added_mass.cast<complex>() - complex(0.0, omega_e) * r.damping.cast<complex>()) * r.motions;
    Vector6c hydrostatic = Vector6c::Zero();
    hydrostatic(2) = -(ship.restoring().row(2).cast<complex>() * r.motions)(0);
    integrated.push_back({parts.incident, with_speed_terms(parts.diffraction, r.condition.speed, omega_e),
                          with_speed_terms(parts.radiation, r.condition.speed, omega_e), parts.hydrostatic});
    expected.push_back({r.froude_krylov, r.diffraction, radiation, hydrostatic});
  }
  PartErrors worst{};
  for (int part = 0; part < 4; ++part) {
    for (int mode = 1; mode < 6; ++mode) {
      if (part == 3 && mode != 2) continue;
      double largest = 0.0;
      for (const auto& e : expected) largest = std::max(largest, std::abs(e[part](mode)));
      for (std::size_t c = 0; c < results.size(); ++c) {
        const double scale = std::max(std::abs(expected[c][part](mode)), 0.1 * largest);
        worst[part][mode] = std::max(worst[part][mode], std::abs(integrated[c][part](mode) - expected[c][part](mode)) / scale);
      }
    }
  }
  return worst;
}

// The pressures are the sections' Richardson-extrapolated ones, the forces the extrapolated
// forces: the two agree to the discretisation error, which falls as 1/N^2. Measured worst errors
// at 24 / 48 panels per half-section: Froude-Krylov 0.60 / 0.12 %, diffraction 1.06 / 0.30 %,
// radiation 1.79 / 0.55 % (all in roll, whose moment is a small difference of the pressures'; the
// other modes 0.72 / 0.18 % at most), hydrostatic heave 0.000 %. Limits: the 1 % at 48
// panels, and second-order convergence (the error at 24 panels at least 3 times that at 48).
TEST(ShipHullPressures, IntegratedOverTheHullTheyGiveTheStripForces) {
  const auto coarse = worst_integration_errors(wigley(24));
  const auto fine = worst_integration_errors(wigley(48));
  const char* names[4] = {"Froude-Krylov", "diffraction", "radiation", "hydrostatic"};
  for (int part = 0; part < 4; ++part) {
    for (int mode = 1; mode < 6; ++mode) {
      if (part == 3 && mode != 2) continue;
      std::printf("%-13s mode %d: worst %.3f %% (24 panels), %.3f %% (48 panels)\n", names[part], mode + 1, 100.0 * coarse[part][mode],
                  100.0 * fine[part][mode]);
      EXPECT_LT(fine[part][mode], 1e-2) << names[part] << " mode " << mode + 1;
      if (coarse[part][mode] > 1e-3) {
        EXPECT_GT(coarse[part][mode] / fine[part][mode], 3.0) << names[part] << " mode " << mode + 1;
      }
    }
  }
}

// In waves much longer than the ship it heaves and pitches with the water, the diffracted and
// radiated waves vanish and the pressure at a point of the hull is the hydrostatic pressure of its
// depth under the incident wave surface: rho g (zeta(x, y) - w), w the point's vertical
// displacement. The dynamic remainder is of order k T and omega^2: it halves as the wavelength
// doubles. Measured worst over three points, relative to rho g: 3.7, 1.9, 0.96 % at
// lambda / L = 10, 20, 40. Limits: below 2 % at 40, and a ratio above 1.6 per doubling.
TEST(ShipHullPressures, LongWavesGiveTheHydrostaticPressureOfTheHeavingPitchingHull) {
  const auto& ship = wigley();
  const std::vector<PressurePoint> points{{"keel midship", 0.0, 0.0, {}, {}},
                                          {"bilge forward", 0.9, 0.12, {}, {}},
                                          {"side aft", -0.9, -0.2, {}, {}}};
  const auto located = locate_pressure_points(ship, points);
  std::vector<double> deviations;
  for (double ratio : {10.0, 20.0, 40.0}) {
    const auto results = solved({{0.0, 180.0, omega_of(ratio * 3.0)}});
    const auto& r = results.front();
    const auto pressures = hull_pressure_transfer(ship, results, located);
    double worst = 0.0;
    for (std::size_t i = 0; i < located.size(); ++i) {
      const auto& at = located[i];
      const complex zeta = std::polar(1.0, r.wave_number * at.station_x);  // head seas: e^{-i k x cos(pi)}
      const complex w = r.motions(2) + at.y * r.motions(3) - at.station_x * r.motions(4);
      worst = std::max(worst, std::abs(pressures.front().points[i].total() - rho * g * (zeta - w)) / (rho * g));
    }
    deviations.push_back(worst);
  }
  std::printf("long-wave deviation / (rho g): %.4f, %.4f, %.4f\n", deviations[0], deviations[1], deviations[2]);
  EXPECT_LT(deviations[2], 0.02);
  EXPECT_GT(deviations[0] / deviations[1], 1.6);
  EXPECT_GT(deviations[1] / deviations[2], 1.6);
}

// Head seas at speed: the hull and the wave are symmetric about the centreline, so a point and its
// mirror image (one given by girth, the other by y, z) have the same pressure.
TEST(ShipHullPressures, PortAndStarboardAgreeInHeadSeas) {
  const auto& ship = wigley();
  const auto port = locate_pressure_points(ship, {{"port", 0.6, 0.15, {}, {}}});
  const auto starboard = locate_pressure_points(ship, {{"starboard", 0.6, {}, -port.front().y, port.front().z}});
  EXPECT_LT(starboard.front().distance, 1e-9);
  double girth = 0.0;  // the symmetric station's keel is halfway along its contour
  for (const auto& panel : ship.stations()[port.front().station].solver->full_hull_panels()) girth += panel.length;
  EXPECT_NEAR(starboard.front().arc, girth - port.front().arc, 1e-9);
  const auto results = solved({{1.0, 180.0, omega_of(3.0)}});
  const auto p = hull_pressure_transfer(ship, results, {port.front(), starboard.front()});
  EXPECT_LT(std::abs(p.front().points[0].total() - p.front().points[1].total()), 1e-6 * std::abs(p.front().points[0].total()));
}

TEST(ShipHullPressures, PointsOffTheImmersedHullAreRefusedTogether) {
  const auto& ship = wigley();
  try {
    (void)locate_pressure_points(ship, {{"past the waterline", 0.0, 0.5, {}, {}},
                                        {"in the water", 0.0, {}, 0.6, -0.05},
                                        {"neither", 0.0, {}, {}, {}},
                                        {"both", 0.0, 0.1, -0.1, {}}},
                                 "case.toml");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("pressure_points[1].girth"), std::string::npos) << message;
    EXPECT_NE(message.find("waterline"), std::string::npos) << message;
    EXPECT_NE(message.find("pressure_points[2].y, z"), std::string::npos) << message;
    EXPECT_NE(message.find("pressure_points[3]"), std::string::npos) << message;
    EXPECT_NE(message.find("pressure_points[4]"), std::string::npos) << message;
    EXPECT_NE(message.find("give either girth, or y and z"), std::string::npos) << message;
  }
}

// The pressures are the ones of the solve that gave the forces: results solved without them are
// refused, not solved again behind the caller's back.
TEST(ShipHullPressures, ResultsSolvedWithoutThePressuresAreRefused) {
  const auto& ship = wigley();
  const auto plain = solve_conditions(ship, {{0.0, 180.0, omega_of(3.0)}}, ShipRollDampingModel{}, RollLinearisation{});
  EXPECT_TRUE(plain.front().section_hull_pressures.empty());
  EXPECT_THROW((void)hull_pressure_transfer(ship, plain, {}), std::invalid_argument);
}

}  // namespace
