// Rigid-body model of a floating section: restoring, mass matrix and the linear equations of
// motion. Physics checks: GM of a rectangle, long-wave limits (the body follows the wave),
// independence of the reference point, undamped heave resonance at sqrt(c33 / (m + a33)).
#include "seastrip/motions2d/section_body.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "seastrip/core/error.hpp"

namespace {

using namespace seastrip;
using motions2d::SectionBody;

constexpr double rho = 1025.0;
constexpr double g = 9.81;

TEST(SectionBody, RectangleMetacentricHeightAndRestoring) {
  const auto props = geometry::Section::rectangle(2.0, 0.8).properties();
  const double z_g = -0.1;
  // KB = T/2, BM = B^2/(12 T): GM = -T/2 + B^2/(12 T) - z_G
  EXPECT_NEAR(motions2d::metacentric_height(props, z_g), -0.4 + 4.0 / 9.6 + 0.1, 1e-12);
  const auto body = SectionBody::freely_floating(props, rho, z_g, 0.5);
  const Eigen::Matrix3d c = motions2d::hydrostatic_restoring(props, body, rho, g, {0.0, 0.0});
  EXPECT_NEAR(c(1, 1), rho * g * 2.0, 1e-9);
  EXPECT_NEAR(c(2, 2), rho * g * props.area * motions2d::metacentric_height(props, z_g), 1e-6);
  EXPECT_EQ(c(1, 2), 0.0);
  // About another point the roll stiffness of a free-floating body does not change.
  const Eigen::Matrix3d c_low = motions2d::hydrostatic_restoring(props, body, rho, g, {0.0, -0.5});
  EXPECT_NEAR(c_low(2, 2), c(2, 2), 1e-9 * c(2, 2));
}

struct Triangle {
  geometry::Section section = [] {
    geometry::SectionInput input;  // the thesis' V-section (beam 0.293 m, draught 0.1465 m)
    input.symmetric_half = true;
    input.points = {{0.1465, 0.0}, {0.0, -0.1465}};
    return geometry::Section(input);
  }();
};

motions2d::Response respond(const geometry::Section& section, Point2 reference, double omega, double z_g) {
  bem2d::SolverOptions options;
  options.water_density = rho;
  options.gravity = g;
  options.reference_point = reference;
  const bem2d::SectionSolver solver(section, options);
  const auto props = solver.section_properties();
  const auto body = SectionBody::freely_floating(props, rho, z_g, 0.1);
  const auto hydro = solver.solve({omega, {90.0}, {}, {}});
  return motions2d::solve_response(hydro, 0, motions2d::mass_matrix(body, reference),
                                   motions2d::hydrostatic_restoring(props, body, rho, g, reference));
}

TEST(SectionBody, LongWavesMoveTheBodyWithTheWave) {
  const Triangle t;
  const double omega = 1.0;  // lambda = 62 m >> beam 0.293 m
  const double k = omega * omega / g;
  const auto r = respond(t.section, {0.0, 0.0}, omega, -0.04);
  EXPECT_NEAR(std::abs(r.motion(1)), 1.0, 0.01);      // heave / zeta -> 1
  EXPECT_NEAR(std::abs(r.motion(2)) / k, 1.0, 0.02);  // roll / (k zeta) -> 1 (follows the slope)
  EXPECT_NEAR(std::abs(r.motion(0)), 1.0, 0.05);      // sway / zeta -> 1 (orbital motion)
}

TEST(SectionBody, ResponseDoesNotDependOnTheReferencePoint) {
  const Triangle t;
  for (double omega : {5.0, 8.0}) {
    const auto about_waterline = respond(t.section, {0.0, 0.0}, omega, -0.04);
    const Point2 other{0.0, -0.08};
    const auto about_other = respond(t.section, other, omega, -0.04);
    EXPECT_LT(std::abs(about_waterline.motion(2) - about_other.motion(2)), 1e-6 * std::abs(about_waterline.motion(2)));
    // Motion of the material point at the origin, from the second solution.
    const std::complex<double> sway_origin = about_other.motion(0) - (0.0 - other.z) * about_other.motion(2);
    const std::complex<double> heave_origin = about_other.motion(1) + (0.0 - other.y) * about_other.motion(2);
    EXPECT_LT(std::abs(sway_origin - about_waterline.motion(0)), 1e-6 * std::abs(about_waterline.motion(0)));
    EXPECT_LT(std::abs(heave_origin - about_waterline.motion(1)), 1e-6 * std::abs(about_waterline.motion(1)));
  }
}

TEST(SectionBody, UndampedHeaveResonanceIsAtSqrtOfStiffnessOverMass) {
  const Triangle t;
  bem2d::SolverOptions options;
  const bem2d::SectionSolver solver(t.section, options);
  const auto props = solver.section_properties();
  const auto body = SectionBody::freely_floating(props, options.water_density, -0.04, 0.1);
  const auto mass = motions2d::mass_matrix(body, {0.0, 0.0});
  const auto restoring = motions2d::hydrostatic_restoring(props, body, options.water_density, options.gravity, {0.0, 0.0});
  // Self-consistent omega_n = sqrt(c33 / (m + a33(omega_n))) by fixed-point iteration.
  double omega = std::sqrt(restoring(1, 1) / body.mass);
  for (int k = 0; k < 50; ++k) {
    const auto hydro = solver.solve({omega, {90.0}, {}, {}});
    omega = std::sqrt(restoring(1, 1) / (body.mass + hydro.added_mass(1, 1)));
  }
  // Without damping the heave response is unbounded there and finite 3 % away. Where the
  // iteration has met omega_n to the last bit, -omega^2 (m + a33) + c33 rounds to zero and the
  // equations are reported singular: the response is then taken as infinite.
  const auto undamped = [&](double w) {
    const auto hydro = solver.solve({w, {90.0}, {}, {}});
    try {
      return std::abs(motions2d::solve_response(hydro, 0, mass, restoring, -hydro.damping).motion(1));
    } catch (const NumericalError&) {
      return std::numeric_limits<double>::infinity();
    }
  };
  EXPECT_TRUE(std::isfinite(undamped(1.03 * omega)) && std::isfinite(undamped(0.97 * omega)));
  EXPECT_GT(undamped(omega), 100.0 * undamped(1.03 * omega));
  EXPECT_GT(undamped(omega), 100.0 * undamped(0.97 * omega));
}

}  // namespace
