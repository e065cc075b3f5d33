// Section solver: conventions, symmetry use, reference point, far field. Coarse panels (fast);
// accuracy against published data is in tests/validation.
#include "seastrip/bem2d/section_solver.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <memory>

#include "seastrip/core/error.hpp"

namespace {

using namespace seastrip;
using bem2d::heave;
using bem2d::roll;
using bem2d::SectionSolver;
using bem2d::SolverOptions;
using bem2d::sway;

SolverOptions coarse(int panels) {
  SolverOptions options;
  options.panelling.panel_count = panels;
  options.water_density = 1025.0;
  options.gravity = 9.81;
  return options;
}

geometry::Section asymmetric_chine() {
  geometry::SectionInput input;
  input.points = {{-1.0, 0.0}, {-1.0, -0.4}, {-0.2, -0.8}, {1.2, -0.5}, {1.3, 0.0}};
  input.source = "asymmetric chine";
  return geometry::Section(input);
}

TEST(SectionSolver, SymmetricHalfAgreesWithFullContour) {
  // A V-section: the keel is a corner, so the full contour is panelled exactly as the mirrored
  // half-section and the two solutions (images vs full contour) must agree to round-off.
  geometry::SectionInput half_input;
  half_input.symmetric_half = true;
  half_input.points = {{-1.0, 0.0}, {-0.5, -0.7}, {0.0, -0.9}};
  const geometry::Section half(half_input);
  geometry::SectionInput full_input;
  full_input.points = half.full_contour();
  const geometry::Section full(full_input);
  const SectionSolver half_solver(half, coarse(20));
  SolverOptions full_options = coarse(40);
  full_options.lid_panel_count = 2 * static_cast<int>(half_solver.lid_panels().size());
  const SectionSolver full_solver(full, full_options);
  ASSERT_EQ(full_solver.full_hull_panels().size(), half_solver.full_hull_panels().size());
  const auto a_half = half_solver.infinite_frequency_added_mass();
  const auto a_full = full_solver.infinite_frequency_added_mass();
  EXPECT_NEAR(a_half(heave, heave), a_full(heave, heave), 1e-9 * a_full(heave, heave));
  EXPECT_NEAR(a_half(roll, roll), a_full(roll, roll), 1e-9 * a_full(roll, roll));
  const auto r_half = half_solver.solve({2.5, {90.0, 30.0}, {}, {}});
  const auto r_full = full_solver.solve({2.5, {90.0, 30.0}, {}, {}});
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(r_half.added_mass(k, k), r_full.added_mass(k, k), 1e-8 * std::abs(r_full.added_mass(k, k))) << k;
    EXPECT_NEAR(r_half.damping(k, k), r_full.damping(k, k), 1e-8 * r_full.damping(k, k)) << k;
    for (std::size_t h = 0; h < 2; ++h) {
      const auto expected = r_full.excitation[h].total(k);
      EXPECT_LT(std::abs(r_half.excitation[h].total(k) - expected), 1e-8 * std::abs(expected)) << k << " " << h;
    }
  }
  // Couplings that vanish by symmetry are exactly zero for the half-section.
  EXPECT_EQ(r_half.added_mass(sway, heave), 0.0);
  EXPECT_EQ(r_half.damping(heave, roll), 0.0);
}

TEST(SectionSolver, LowFrequencyExcitationFollowsTheConventions) {
  // Long beam waves: heave force -> rho g B in phase with the crest at the origin; sway
  // Froude-Krylov force -> i rho g k A (leads the elevation by 90 deg, e^{+i omega t}).
  const auto section = geometry::Section::rectangle(2.0, 1.0);
  const SectionSolver solver(section, coarse(24));
  const double omega = 0.05;  // k B = 5e-4: inertia and diffraction are negligible
  const double k = omega * omega / 9.81;
  const auto r = solver.solve({omega, {90.0}, {}, {}});
  const auto& f = r.excitation[0];
  EXPECT_NEAR(std::abs(f.total(heave)), 1025.0 * 9.81 * 2.0, 0.01 * 1025.0 * 9.81 * 2.0);
  EXPECT_NEAR(std::arg(f.total(heave)), 0.0, 0.02);
  const double expected_sway = 1025.0 * 9.81 * k * 2.0;  // area 2 m^2
  EXPECT_NEAR(std::abs(f.froude_krylov(sway)), expected_sway, 0.02 * expected_sway);
  EXPECT_NEAR(std::arg(f.froude_krylov(sway)), pi / 2.0, 0.02);
}

TEST(SectionSolver, ShiftedSectionAboutShiftedReferenceGivesTheSameCoefficients) {
  // The roll reference point must move with the body: results about (dy, 0) for the section
  // shifted by dy equal results about (0, 0) for the original; only the excitation phase
  // changes by the incident-wave phase e^{-i k dy sin(beta)}.
  const auto base = asymmetric_chine();
  geometry::SectionInput shifted_input;
  const double dy = 0.37;
  for (auto p : base.offsets()) shifted_input.points.push_back({p.y + dy, p.z});
  const geometry::Section shifted(shifted_input);
  SolverOptions options = coarse(36);
  const SectionSolver base_solver(base, options);
  options.reference_point = {dy, 0.0};
  const SectionSolver shifted_solver(shifted, options);
  const double omega = 3.0;
  const double k = omega * omega / 9.81;
  const auto r0 = base_solver.solve({omega, {90.0}, {}, {}});
  const auto r1 = shifted_solver.solve({omega, {90.0}, {}, {}});
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double scale = std::sqrt(std::abs(r0.added_mass(i, i) * r0.added_mass(j, j)));
      EXPECT_NEAR(r0.added_mass(i, j), r1.added_mass(i, j), 1e-6 * scale) << i << j;
      const double damping_scale = std::sqrt(std::abs(r0.damping(i, i) * r0.damping(j, j)));
      EXPECT_NEAR(r0.damping(i, j), r1.damping(i, j), 1e-6 * damping_scale) << i << j;
    }
    const auto expected = r0.excitation[0].total(i) * std::polar(1.0, -k * dy);
    EXPECT_LT(std::abs(r1.excitation[0].total(i) - expected), 1e-6 * std::abs(expected)) << i;
  }
}

TEST(SectionSolver, DampingMatrixIsPositiveSemiDefinite) {
  // Radiated power is never negative. In 2D the exact matrix is also singular (rank <= 2: waves
  // leave on two sides only), so its smallest eigenvalue is zero up to discretisation error.
  const SectionSolver solver(asymmetric_chine(), coarse(48));
  for (double omega : {1.0, 3.0, 6.0}) {
    const auto r = solver.solve({omega, {90.0}, {}, {}});
    const Eigen::Matrix3d symmetric_part = 0.5 * (r.damping + r.damping.transpose());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(symmetric_part);
    EXPECT_GE(eigen.eigenvalues().minCoeff(), -1e-4 * eigen.eigenvalues().maxCoeff()) << omega;
    EXPECT_LT(std::abs(eigen.eigenvalues().minCoeff()), 1e-4 * eigen.eigenvalues().maxCoeff()) << omega;
  }
}

TEST(SectionSolver, RadiatedElevationTendsToTheFarFieldWave) {
  const auto section = geometry::Section::lewis(2.0, 1.0, 0.8, 181);
  const SectionSolver solver(section, coarse(24));
  const double omega = 3.0;
  const double k = omega * omega / 9.81;
  const double y = 40.0;
  const auto r = solver.solve({omega, {90.0}, {y, -y}, {}});
  for (int mode : {sway, heave}) {
    // e^{+i omega t}: elevation ~ A e^{-i k |y|}
    const auto port = r.radiated_elevation(0, mode) * std::polar(1.0, k * y);
    EXPECT_LT(std::abs(port - r.far_field_port(mode)), 1e-3 * std::abs(r.far_field_port(mode))) << mode;
    const auto starboard = r.radiated_elevation(1, mode) * std::polar(1.0, k * y);
    EXPECT_LT(std::abs(starboard - r.far_field_starboard(mode)), 1e-3 * std::abs(r.far_field_starboard(mode)));
  }
  // Symmetric section: heave waves equal on both sides, sway waves opposite.
  EXPECT_LT(std::abs(r.far_field_port(heave) - r.far_field_starboard(heave)), 1e-9 * std::abs(r.far_field_port(heave)));
  EXPECT_LT(std::abs(r.far_field_port(sway) + r.far_field_starboard(sway)), 1e-9 * std::abs(r.far_field_port(sway)));
}

TEST(SectionSolver, RejectsBadRequestsClearly) {
  const SectionSolver solver(geometry::Section::rectangle(2.0, 1.0), coarse(12));
  EXPECT_THROW((void)solver.solve({0.0, {90.0}, {}, {}}), InputError);
  EXPECT_THROW((void)solver.solve({-1.0, {90.0}, {}, {}}), InputError);
  EXPECT_THROW((void)solver.solve({1.0, {90.0}, {0.5}, {}}), InputError);  // inside the body
  SolverOptions bad;
  bad.water_density = -1.0;
  bad.gravity = 0.0;
  try {
    bad.validate();
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(error.issues().size(), 2u);  // both reported at once
  }
}

// The solver keeps its scratch matrices per thread and reuses them for any section: a solve
// after another section's (larger, asymmetric, in finite depth) and the solves of solve_all on
// the OpenMP threads must give what a first solve gives, bit for bit. A stale entry left by
// the previous section would show here.
TEST(SectionSolver, ReusedWorkspacesChangeNoResult) {
  const SectionSolver lewis(geometry::Section::lewis(2.0, 0.8, 0.9), coarse(24));
  SolverOptions shallow_options = coarse(40);
  shallow_options.water_depth = 1.5;
  const SectionSolver chine(asymmetric_chine(), shallow_options);
  const bem2d::FrequencyRequest request{2.1, {90.0, 40.0}, {-3.0, 3.0}, {}};
  const auto first = lewis.solve(request);
  const auto other = chine.solve(request);
  ASSERT_GT(chine.hull_panels().size(), lewis.hull_panels().size());
  const auto again = lewis.solve(request);
  const auto same = [](const bem2d::FrequencyResult& a, const bem2d::FrequencyResult& b) {
    bool equal = a.added_mass == b.added_mass && a.damping == b.damping && a.radiated_elevation == b.radiated_elevation &&
                 a.excitation.size() == b.excitation.size();
    for (std::size_t h = 0; equal && h < a.excitation.size(); ++h) {
      equal = a.excitation[h].total == b.excitation[h].total && a.excitation[h].total_haskind == b.excitation[h].total_haskind &&
              a.excitation[h].diffracted_elevation == b.excitation[h].diffracted_elevation;
    }
    return equal;
  };
  EXPECT_TRUE(same(first, again));
  EXPECT_FALSE(same(first, other));  // the comparison can tell two sections apart
  const std::vector<double> omegas{0.7, 1.3, 2.1, 2.9, 3.6, 4.4};
  const auto parallel = lewis.solve_all(omegas, request.headings_deg, request.elevation_points_y);
  for (std::size_t f = 0; f < omegas.size(); ++f) {
    bem2d::FrequencyRequest serial = request;
    serial.omega = omegas[f];
    EXPECT_TRUE(same(parallel[f], lewis.solve(serial))) << "omega " << omegas[f];
  }
}

// Every output of two results, compared exactly (the bits).
bool identical(const bem2d::FrequencyResult& a, const bem2d::FrequencyResult& b) {
  bool equal = a.omega == b.omega && a.added_mass == b.added_mass && a.damping == b.damping && a.far_field_port == b.far_field_port &&
               a.far_field_starboard == b.far_field_starboard && a.radiated_elevation == b.radiated_elevation &&
               a.excitation.size() == b.excitation.size() && a.warnings == b.warnings &&
               a.hull_pressures.radiation == b.hull_pressures.radiation && a.hull_pressures.incident == b.hull_pressures.incident &&
               a.hull_pressures.diffraction == b.hull_pressures.diffraction;
  for (std::size_t h = 0; equal && h < a.excitation.size(); ++h) {
    const auto &x = a.excitation[h], &y = b.excitation[h];
    equal = x.heading_deg == y.heading_deg && x.froude_krylov == y.froude_krylov && x.diffraction == y.diffraction &&
            x.diffraction_haskind == y.diffraction_haskind && x.total == y.total && x.total_haskind == y.total_haskind &&
            x.diffracted_elevation == y.diffracted_elevation && x.scattered_far_field_port == y.scattered_far_field_port &&
            x.scattered_far_field_starboard == y.scattered_far_field_starboard && x.mean_drift_fixed == y.mean_drift_fixed;
  }
  return equal;
}

// solve(request, result) reuses the result's storage: whatever the result held before (more
// headings, points, hull pressures, the drift), it must end up holding exactly what a fresh
// result gets, on the direct and the adjoint diffraction paths and radiation alone.
TEST(SectionSolver, AReusedResultHoldsWhatAFreshOneGets) {
  const SectionSolver solver(geometry::Section::lewis(2.0, 0.8, 0.9), coarse(24));
  bem2d::FrequencyRequest everything{1.9, {90.0, 120.0, 170.0}, {-3.0, 3.0}, {}, true};
  everything.hull_pressures = true;
  bem2d::FrequencyRequest one_heading{1.2, {150.0}, {}, {}};
  bem2d::FrequencyRequest station{0.9, {}, {}, {}};  // 25 headings at their own wave numbers: the adjoint path
  for (int h = 0; h < 25; ++h) {
    station.headings_deg.push_back(90.0 + 3.75 * h);
    station.incident_wave_numbers.push_back(0.05 + 0.02 * h);
  }
  station.far_fields = false;
  bem2d::FrequencyRequest radiation{2.4, {}, {}, {}};
  radiation.headings_deg.clear();
  bem2d::FrequencyResult reused;
  for (const auto* request : {&everything, &one_heading, &station, &everything, &radiation, &station, &one_heading}) {
    solver.solve(*request, reused);
    EXPECT_TRUE(identical(reused, solver.solve(*request))) << "omega " << request->omega << ", " << request->headings_deg.size() << " headings";
  }
  const auto fresh = solver.solve(everything);
  auto other = fresh;
  other.excitation[2].mean_drift_fixed.x() += 1e-9;
  EXPECT_FALSE(identical(fresh, other));  // the comparison sees the drift too
}

// Without far fields (the strip's and the memory's requests) the coefficients are the same to
// the bit, the forces to rounding (the adjoint path then solves two functionals fewer), and
// the far fields are zero.
TEST(SectionSolver, FarFieldsOffChangeNoOtherOutput) {
  const SectionSolver solver(asymmetric_chine(), coarse(40));
  for (const std::size_t n_headings : {std::size_t{2}, std::size_t{12}}) {  // direct, adjoint
    bem2d::FrequencyRequest with{1.4, {}, {-3.0}, {}};
    for (std::size_t h = 0; h < n_headings; ++h) with.headings_deg.push_back(90.0 + 7.5 * static_cast<double>(h));
    bem2d::FrequencyRequest without = with;
    without.far_fields = false;
    const auto a = solver.solve(with);
    const auto b = solver.solve(without);
    EXPECT_EQ(a.added_mass, b.added_mass);
    EXPECT_EQ(a.damping, b.damping);
    EXPECT_GT(a.far_field_port.norm(), 0.0);
    EXPECT_EQ(b.far_field_port.norm() + b.far_field_starboard.norm(), 0.0);
    double scale = 0.0;
    for (const auto& e : a.excitation) scale = std::max(scale, e.total.norm());
    for (std::size_t h = 0; h < n_headings; ++h) {
      EXPECT_LE((a.excitation[h].total - b.excitation[h].total).norm(), 1e-14 * scale) << n_headings << " headings, heading " << h;
      EXPECT_LE(std::abs(a.excitation[h].diffracted_elevation[0] - b.excitation[h].diffracted_elevation[0]), 1e-14);
      EXPECT_EQ(b.excitation[h].scattered_far_field_port, 0.0);
      EXPECT_GT(std::abs(a.excitation[h].scattered_far_field_port), 0.0);
    }
  }
}

// Each thread keeps the frequency-free part of the free-surface points' influence for the
// solvers and point lists it saw. An entry must serve only its own solver and points: the
// same point asked in another list, or by another solver built where a destroyed one stood,
// gets its own values.
TEST(SectionSolver, KeptPointGeometryServesOnlyItsSolverAndPoints) {
  const bem2d::FrequencyRequest ordered{1.7, {90.0}, {-3.0, 3.0}, {}};
  bem2d::FrequencyRequest swapped = ordered;
  swapped.elevation_points_y = {3.0, -3.0};
  const SectionSolver lewis(geometry::Section::lewis(2.0, 0.8, 0.9), coarse(24));
  const auto first = lewis.solve(ordered);
  const auto reversed = lewis.solve(swapped);
  for (int mode = 0; mode < 3; ++mode) {
    EXPECT_EQ(reversed.radiated_elevation(0, mode), first.radiated_elevation(1, mode));
    EXPECT_EQ(reversed.radiated_elevation(1, mode), first.radiated_elevation(0, mode));
  }
  EXPECT_EQ(reversed.excitation[0].diffracted_elevation[0], first.excitation[0].diffracted_elevation[1]);
  EXPECT_NE(first.radiated_elevation(0, 2), first.radiated_elevation(1, 2));  // roll: antisymmetric

  const auto solve_in_scope = [&](const geometry::Section& section) {
    const SectionSolver solver(section, coarse(24));
    return solver.solve(ordered);
  };
  const auto box = geometry::Section::lewis(2.6, 1.0, 1.0);
  static_cast<void>(solve_in_scope(geometry::Section::lewis(2.0, 0.8, 0.9)));
  const auto after_another = solve_in_scope(box);  // likely at the destroyed solver's address
  const auto alone = std::make_unique<SectionSolver>(box, coarse(24))->solve(ordered);
  EXPECT_TRUE(after_another.radiated_elevation == alone.radiated_elevation);
  EXPECT_FALSE(after_another.radiated_elevation == first.radiated_elevation);
}

// A solver keeps the incident waves' samples it saw on the thread and copies them where the
// wave (k, heading) is asked again, at another frequency: a strip station's conditions each
// interpolate between two frequency nodes, and its speeds meet the same waves at other nodes.
// Every output must be the one a solver that kept nothing gives, to the bit: for waves asked
// again in another order, for a wave asked twice, for new waves beside kept ones, and for waves
// of the solve before the last; on a Richardson pair (two meshes alternating) and in finite
// depth. The same solves with the waves' wave numbers shifted by 1e-9 must differ (the
// comparison sees a wrong sample; copying another kept wave's samples fails it, checked).
TEST(SectionSolver, KeptIncidentWavesChangeNoResult) {
  SolverOptions shallow_options = coarse(40);
  shallow_options.water_depth = 1.5;
  for (const auto& options : {coarse(24), shallow_options}) {
    const auto section = geometry::Section::lewis(2.0, 0.8, 0.9);
    const SectionSolver warm(section, options);
    const SectionSolver cold(section, options);  // the same mesh; another identity keeps nothing of warm's
    bem2d::FrequencyRequest first{2.1, {90.0, 40.0, 150.0, 10.0, 120.0}, {-3.0, 3.0}, {}};
    first.incident_wave_numbers = {0.30, 0.41, 0.52, 0.63, 0.74};
    bem2d::FrequencyRequest second{2.3, {150.0, 40.0, 40.0, 75.0, 120.0, 10.0}, {-3.0, 3.0}, {}};
    second.incident_wave_numbers = {0.52, 0.41, 0.41, 0.55, 0.74, 0.63};
    bem2d::FrequencyRequest third{1.9, {10.0, 90.0}, {-3.0, 3.0}, {}};
    third.incident_wave_numbers = {0.63, 0.30};  // the first solve's, not the second's
    static_cast<void>(warm.solve(first));
    const auto kept = warm.solve(second);
    const auto fresh = cold.solve(second);
    const auto kept_third = warm.solve(third);
    const SectionSolver alone(section, options);
    const auto fresh_third = alone.solve(third);
    for (std::size_t h = 0; h < 2; ++h) {
      EXPECT_TRUE(kept_third.excitation[h].froude_krylov == fresh_third.excitation[h].froude_krylov &&
                  kept_third.excitation[h].diffraction == fresh_third.excitation[h].diffraction)
          << "third solve, heading " << h;
    }
    bem2d::FrequencyRequest shifted = second;
    for (double& k : shifted.incident_wave_numbers) k += 1e-9;
    const auto moved = cold.solve(shifted);
    ASSERT_EQ(kept.excitation.size(), fresh.excitation.size());
    for (std::size_t h = 0; h < kept.excitation.size(); ++h) {
      const auto& a = kept.excitation[h];
      const auto& b = fresh.excitation[h];
      EXPECT_TRUE(a.froude_krylov == b.froude_krylov && a.diffraction == b.diffraction && a.diffraction_haskind == b.diffraction_haskind &&
                  a.diffracted_elevation == b.diffracted_elevation && a.scattered_far_field_port == b.scattered_far_field_port)
          << "heading " << h << ", depth " << options.water_depth;
      EXPECT_FALSE(a.froude_krylov == moved.excitation[h].froude_krylov) << "heading " << h;
    }
  }
}

TEST(SectionSolver, IrregularFrequencyEstimateOfARectangle) {
  // B/T = 2: omega_1 sqrt(B/2g) = 1.3087 (numerics brief 2.1)
  const SectionSolver solver(geometry::Section::rectangle(2.0, 1.0), coarse(12));
  const double omega1 = solver.estimated_irregular_frequencies(1).front();
  EXPECT_NEAR(omega1 * std::sqrt(1.0 / 9.81), 1.3087, 1e-4);
}

}  // namespace
