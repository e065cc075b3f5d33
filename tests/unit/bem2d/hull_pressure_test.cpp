// The first-order hull pressures of a 2D section (FrequencyRequest::hull_pressures): integrated
// over the hull they give back the section's radiation force (omega^2 a - i omega b) and its
// Froude-Krylov and diffraction forces; in long waves they tend to the incident wave's
// hydrostatic pressure rho g; and the Richardson-extrapolated pressure converges pointwise as
// 1/N^2 where the single mesh's converges as 1/N.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "seastrip/bem2d/section_solver.hpp"
#include "../../support/bem2d_options.hpp"

namespace {

using namespace seastrip;
using complex = std::complex<double>;
constexpr double rho = seastrip::testing::sea_water_density;
constexpr double g = seastrip::testing::test_gravity;

// The four test sections at their default panels; the box rolls about (0, -0.4) and the chine
// about (0.1, -0.2), to check the modes' reference point.
Point2 reference_point_of(std::size_t index) {
  if (index == 2) return {0.0, -0.4};
  if (index == 3) return {0.1, -0.2};
  return {0.0, 0.0};
}

// -int p n_k ds over the hull panels (midpoint rule), n the generalised normal about `reference`.
Eigen::Vector3cd pressure_force(const std::vector<geometry::Panel>& panels, const Eigen::VectorXcd& p, Point2 reference) {
  Eigen::Vector3cd force = Eigen::Vector3cd::Zero();
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const auto& panel = panels[k];
    const Point2 r = panel.midpoint - reference;
    const Eigen::Vector3d n(panel.normal.y, panel.normal.z, r.y * panel.normal.z - r.z * panel.normal.y);
    force -= p(static_cast<Eigen::Index>(k)) * panel.length * n.cast<complex>();
  }
  return force;
}

// Measured worst errors, relative to the largest entry of the force they check (default panels):
// radiation 0.17 %, Froude-Krylov 0.06 %, diffraction 0.35 % (sway in beam seas at K T = 2.5,
// where the diffracted pressure varies fastest along the hull). Limit: the 1 %.
TEST(HullPressures, IntegrateToTheSectionsRadiationAndExcitingForces) {
  double worst_radiation = 0.0, worst_froude_krylov = 0.0, worst_diffraction = 0.0;
  const auto sections = seastrip::testing::four_test_sections();
  for (std::size_t index = 0; index < sections.size(); ++index) {
    const auto& shape = sections[index];
    const Point2 reference = reference_point_of(index);
    auto options = seastrip::testing::sea_water_solver_options();
    options.reference_point = reference;
    const bem2d::SectionSolver solver(shape.section, options);
    const auto& panels = solver.full_hull_panels();
    for (double kt : {0.2, 1.0, 2.5}) {
      const double omega = std::sqrt(g * kt / shape.draft);
      bem2d::FrequencyRequest request;
      request.omega = omega;
      request.headings_deg = {90.0, 150.0};
      request.hull_pressures = true;
      const auto result = solver.solve(request);
      const auto& pressures = result.hull_pressures;
      ASSERT_EQ(pressures.radiation.rows(), static_cast<Eigen::Index>(panels.size()));
      const Eigen::Matrix3cd expected = omega * omega * result.added_mass.cast<complex>() - complex(0.0, omega) * result.damping.cast<complex>();
      const double scale = expected.cwiseAbs().maxCoeff();
      for (int j = 0; j < 3; ++j) {
        const Eigen::Vector3cd force = pressure_force(panels, pressures.radiation.col(j), reference);
        for (int k = 0; k < 3; ++k) {
          const double error = std::abs(force(k) - expected(k, j)) / scale;
          worst_radiation = std::max(worst_radiation, error);
          EXPECT_LT(error, 1e-2) << shape.name << " KT " << kt << " mode " << j << " force " << k;
        }
      }
      for (std::size_t h = 0; h < 2; ++h) {
        const auto& e = result.excitation[h];
        const double force_scale = e.total.cwiseAbs().maxCoeff();
        const Eigen::Vector3cd fk = pressure_force(panels, pressures.incident[h], reference);
        const Eigen::Vector3cd diffraction = pressure_force(panels, pressures.diffraction[h], reference);
        for (int k = 0; k < 3; ++k) {
          const double fk_error = std::abs(fk(k) - e.froude_krylov(k)) / force_scale;
          const double diffraction_error = std::abs(diffraction(k) - e.diffraction(k)) / force_scale;
          worst_froude_krylov = std::max(worst_froude_krylov, fk_error);
          worst_diffraction = std::max(worst_diffraction, diffraction_error);
          EXPECT_LT(fk_error, 1e-2) << shape.name << " KT " << kt << " FK " << k;
          EXPECT_LT(diffraction_error, 1e-2) << shape.name << " KT " << kt << " diffraction " << k;
        }
      }
    }
  }
  RecordProperty("worst_radiation", std::to_string(worst_radiation));
  RecordProperty("worst_froude_krylov", std::to_string(worst_froude_krylov));
  RecordProperty("worst_diffraction", std::to_string(worst_diffraction));
}

// On one mesh (no Richardson pair) the direct diffraction force, -i omega rho int phi_D n ds,
// is the midpoint-rule integral of that mesh's diffraction pressures: the solver takes it from
// the parity blocks' force weights (their mirrored panels and parities) without forming the
// potentials, and forms them only for the pressures or the near-field drift. The two must agree
// to rounding on symmetric and asymmetric sections.
//
// Without pressures or drift, and with more headings than functionals (3 force components, 2
// far fields, the points), the solver forms no diffraction source strengths at all: each output
// (the force, the scattered far fields, the diffracted elevations) is a functional c^T sigma_D,
// taken as (A^-T c)^T b. Those must equal the direct solves' to rounding too: a fold of
// the full-contour functionals onto a parity block with the wrong parity, or an adjoint solve
// with A^H for A^T, fails them (checked).
TEST(HullPressures, TheDirectDiffractionForceIsTheIntegralOfTheSingleMeshPressures) {
  const auto close = [](complex a, complex b, double scale) { return std::abs(a - b) <= 1e-12 * scale; };
  for (const auto& shape : seastrip::testing::four_test_sections()) {
    auto options = seastrip::testing::sea_water_solver_options(shape.panels);
    options.richardson_extrapolation = false;
    const bem2d::SectionSolver solver(shape.section, options);
    for (double kt : {0.2, 1.0, 2.5}) {
      bem2d::FrequencyRequest request;
      request.omega = std::sqrt(g * kt / shape.draft);
      request.headings_deg = {90.0, 150.0, 270.0, 0.0, 30.0, 60.0, 120.0, 210.0, 330.0};  // 9 > 3 + 2 + 2
      request.elevation_points_y = {-3.0 * shape.draft, 6.0 * shape.draft};
      const auto plain = solver.solve(request);
      request.hull_pressures = true;
      const auto with_pressures = solver.solve(request);
      request.hull_pressures = false;
      request.near_field_drift = true;
      const auto with_drift = solver.solve(request);
      for (std::size_t h = 0; h < request.headings_deg.size(); ++h) {
        const auto& e = with_pressures.excitation[h];
        const auto& adjoint = plain.excitation[h];
        const Eigen::Vector3cd integral = pressure_force(solver.full_hull_panels(), with_pressures.hull_pressures.diffraction[h], {0.0, 0.0});
        const double scale = e.diffraction.cwiseAbs().maxCoeff();
        EXPECT_LT((integral - e.diffraction).cwiseAbs().maxCoeff(), 1e-12 * scale) << shape.name << " KT " << kt << " heading " << h;
        EXPECT_LT((adjoint.diffraction - e.diffraction).cwiseAbs().maxCoeff(), 1e-12 * scale) << shape.name << " KT " << kt << " heading " << h;
        EXPECT_EQ(with_drift.excitation[h].diffraction, e.diffraction) << shape.name;
        const double far_scale = std::max(std::abs(e.scattered_far_field_port), std::abs(e.scattered_far_field_starboard));
        EXPECT_TRUE(close(adjoint.scattered_far_field_port, e.scattered_far_field_port, far_scale)) << shape.name << " KT " << kt;
        EXPECT_TRUE(close(adjoint.scattered_far_field_starboard, e.scattered_far_field_starboard, far_scale)) << shape.name << " KT " << kt;
        ASSERT_EQ(adjoint.diffracted_elevation.size(), 2u);
        ASSERT_EQ(e.diffracted_elevation.size(), 2u);
        for (std::size_t q = 0; q < 2; ++q) {
          EXPECT_TRUE(close(adjoint.diffracted_elevation[q], e.diffracted_elevation[q], std::abs(e.diffracted_elevation[q])))
              << shape.name << " KT " << kt << " point " << q;
        }
      }
      // After nine headings, one: the thread's workspace keeps nine headings' samples, and the
      // result must hold only the one asked for, with the same values (the diffraction to
      // rounding: a solve of one right-hand side sums in another order than one of several).
      request.headings_deg = {90.0};
      request.near_field_drift = false;
      request.hull_pressures = true;
      const auto one = solver.solve(request);
      ASSERT_EQ(one.hull_pressures.incident.size(), 1u);
      ASSERT_EQ(one.hull_pressures.diffraction.size(), 1u);
      EXPECT_TRUE(one.hull_pressures.incident[0] == with_pressures.hull_pressures.incident[0]) << shape.name;
      const auto& nine = with_pressures.hull_pressures.diffraction[0];
      EXPECT_LT((one.hull_pressures.diffraction[0] - nine).cwiseAbs().maxCoeff(), 1e-12 * nine.cwiseAbs().maxCoeff()) << shape.name;
    }
  }
}

TEST(HullPressures, LongWavesGiveTheIncidentWavesHydrostaticPressure) {
  // K T = 1e-3: the wave is 6,000 draughts long; the hull sees rho g e^{K z} of a wave whose
  // crest is at the section, and the section scatters O(K T) of it.
  const bem2d::SectionSolver solver(geometry::Section::lewis(2.5, 1.0, 0.9), seastrip::testing::sea_water_solver_options());
  bem2d::FrequencyRequest request;
  request.omega = std::sqrt(g * 1e-3);
  request.hull_pressures = true;
  const auto result = solver.solve(request);
  const auto& pressures = result.hull_pressures;
  for (Eigen::Index k = 0; k < pressures.incident.front().size(); ++k) {
    EXPECT_LT(std::abs(pressures.incident.front()(k) / (rho * g) - 1.0), 2e-3) << "panel " << k;
    EXPECT_LT(std::abs(pressures.diffraction.front()(k)) / (rho * g), 1e-2) << "panel " << k;
    // Radiation pressures vanish as omega^2 (per unit motion): here omega^2 / g = 1e-3 per m.
    EXPECT_LT(pressures.radiation.row(k).cwiseAbs().maxCoeff() / (rho * g), 1e-2) << "panel " << k;
  }
}

// Heave pressure of the semicircle at K R = 1 at the panel midpoints of 24-, 48- and 96-panel
// half meshes, against a 384-panel half mesh (extrapolated) interpolated linearly in the polar
// angle: the single mesh's worst error halves with each doubling (1/N: 1.44 %, 0.73 %, 0.36 %),
// the extrapolated one quarters (1/N^2: 0.83 %, 0.21 %, 0.05 %).
TEST(HullPressures, RichardsonExtrapolatedPressuresConvergeAsTheSquareOfThePanelSize) {
  const auto section = geometry::Section::semicircle(1.0);
  const auto heave_pressure = [&](int panels, bool richardson) {
    auto options = seastrip::testing::sea_water_solver_options(panels);
    options.richardson_extrapolation = richardson;
    const bem2d::SectionSolver solver(section, options);
    bem2d::FrequencyRequest request;
    request.omega = std::sqrt(g * 1.0);
    request.hull_pressures = true;
    return std::pair{solver.full_hull_panels(), Eigen::VectorXcd(solver.solve(request).hull_pressures.radiation.col(1))};
  };
  const auto reference_run = heave_pressure(384, true);  // (clang 14 cannot capture structured bindings)
  const auto& reference_panels = reference_run.first;
  const auto& reference = reference_run.second;
  const auto angle = [](const geometry::Panel& p) { return std::atan2(p.midpoint.z, p.midpoint.y); };
  const auto reference_at = [&](double theta) {
    for (std::size_t k = 0; k + 1 < reference_panels.size(); ++k) {
      const double a = angle(reference_panels[k]), b = angle(reference_panels[k + 1]);
      if ((theta - a) * (theta - b) <= 0.0) {
        const double w = (theta - a) / (b - a);
        return (1.0 - w) * reference(static_cast<Eigen::Index>(k)) + w * reference(static_cast<Eigen::Index>(k + 1));
      }
    }
    return complex(std::nan(""), 0.0);
  };
  const auto worst_error = [&](int panels, bool richardson) {
    const auto [mesh, p] = heave_pressure(panels, richardson);
    double worst = 0.0;
    for (std::size_t k = 1; k + 1 < mesh.size(); ++k) {  // the waterline panels have no bracketing reference
      const complex exact = reference_at(angle(mesh[k]));
      worst = std::max(worst, std::abs(p(static_cast<Eigen::Index>(k)) - exact) / std::abs(exact));
    }
    return worst;
  };
  const std::array<int, 3> meshes{24, 48, 96};
  std::array<double, 3> extrapolated{}, single{};
  for (std::size_t i = 0; i < 3; ++i) {
    extrapolated[i] = worst_error(meshes[i], true);
    single[i] = worst_error(meshes[i], false);
  }
  for (std::size_t i = 0; i + 1 < 3; ++i) {
    EXPECT_GT(extrapolated[i] / extrapolated[i + 1], 3.5) << meshes[i] << " -> " << meshes[i + 1] << " panels";
    EXPECT_GT(single[i] / single[i + 1], 1.7) << meshes[i] << " -> " << meshes[i + 1] << " panels";
    EXPECT_LT(single[i] / single[i + 1], 2.3) << meshes[i] << " -> " << meshes[i + 1] << " panels";
  }
  EXPECT_LT(extrapolated[0], 1e-2);
}

}  // namespace
