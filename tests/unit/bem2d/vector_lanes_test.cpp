// The section solver's kernels in their two builds (src/core/vector_lanes.hpp): the four-lane
// AVX2 build and the two-lane build for any x86-64 processor give every output to the bit, so
// that a result does not depend on the machine that computed it.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "core/vector_lanes.hpp"
#include "seastrip/bem2d/section_solver.hpp"
#include "seastrip/geometry/section.hpp"
#include "seastrip/waves/deep_water.hpp"

namespace {

using namespace seastrip;

template <typename Derived>
bool same_bits(const Eigen::DenseBase<Derived>& a, const Eigen::DenseBase<Derived>& b) {
  using Scalar = typename Derived::Scalar;
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  for (Eigen::Index j = 0; j < a.cols(); ++j) {
    for (Eigen::Index i = 0; i < a.rows(); ++i) {
      const Scalar x = a(i, j), y = b(i, j);
      if (std::memcmp(&x, &y, sizeof x) != 0) return false;
    }
  }
  return true;
}

bool same_bits(const std::vector<std::complex<double>>& a, const std::vector<std::complex<double>>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof a[0]) == 0);
}

// Every number a solve returns, compared bit by bit; the first that differs is named.
void expect_same_bits(const bem2d::FrequencyResult& a, const bem2d::FrequencyResult& b, const std::string& label) {
  EXPECT_TRUE(same_bits(a.added_mass, b.added_mass)) << label << ": added mass";
  EXPECT_TRUE(same_bits(a.damping, b.damping)) << label << ": damping";
  EXPECT_TRUE(same_bits(a.far_field_port, b.far_field_port) && same_bits(a.far_field_starboard, b.far_field_starboard))
      << label << ": radiated far fields";
  EXPECT_TRUE(same_bits(a.radiated_elevation, b.radiated_elevation)) << label << ": radiated elevations";
  ASSERT_EQ(a.excitation.size(), b.excitation.size()) << label;
  for (std::size_t h = 0; h < a.excitation.size(); ++h) {
    const auto& x = a.excitation[h];
    const auto& y = b.excitation[h];
    EXPECT_TRUE(same_bits(x.froude_krylov, y.froude_krylov) && same_bits(x.diffraction, y.diffraction) &&
                same_bits(x.diffraction_haskind, y.diffraction_haskind) && same_bits(x.total, y.total) &&
                same_bits(x.total_haskind, y.total_haskind))
        << label << ": exciting forces, heading " << x.heading_deg;
    EXPECT_TRUE(same_bits(x.diffracted_elevation, y.diffracted_elevation)) << label << ": diffracted elevations";
    EXPECT_TRUE(same_bits(std::vector{x.scattered_far_field_port, x.scattered_far_field_starboard},
                          std::vector{y.scattered_far_field_port, y.scattered_far_field_starboard}))
        << label << ": scattered far fields";
    EXPECT_TRUE(same_bits(x.mean_drift_fixed, y.mean_drift_fixed)) << label << ": mean drift";
  }
  EXPECT_TRUE(same_bits(a.hull_pressures.radiation, b.hull_pressures.radiation)) << label << ": radiation pressures";
  ASSERT_EQ(a.hull_pressures.diffraction.size(), b.hull_pressures.diffraction.size()) << label;
  for (std::size_t h = 0; h < a.hull_pressures.diffraction.size(); ++h) {
    EXPECT_TRUE(same_bits(a.hull_pressures.diffraction[h], b.hull_pressures.diffraction[h])) << label << ": diffraction pressures";
  }
}

// Symmetric half-sections (parity blocks) and a full contour, in deep and finite depth, from low
// frequencies (most nodes near w = 0, the series of e^w - 1) to short waves (nodes off the
// table), with headings, free-surface points, the near-field drift and hull pressures.
TEST(VectorLanes, FourLaneBuildGivesEveryOutputToTheBit) {
  if (!core::detail::four_lane_kernels()) GTEST_SKIP() << "this processor runs the two-lane build only";
  geometry::SectionInput full;
  full.points = geometry::Section::lewis(20.0, 8.0, 0.95).full_contour();
  full.source = "Lewis form, full contour";
  const std::vector<geometry::Section> sections{geometry::Section::lewis(20.0, 8.0, 0.95), geometry::Section::lewis(12.0, 9.0, 0.7),
                                                geometry::Section(full)};
  int compared = 0;
  for (std::size_t s = 0; s < sections.size(); ++s) {
    const auto& section = sections[s];
    for (double depth : {waves::deep_water, 30.0}) {
      bem2d::SolverOptions options;
      options.water_depth = depth;
      const bem2d::SectionSolver solver(section, options);
      // 0.15 rad/s: most nodes near w = 0; 4 rad/s: |w| >= 40 for the farther nodes, off the table.
      for (double omega : {0.15, 0.6, 1.4, 2.6, 4.0}) {
        bem2d::FrequencyRequest request{omega, {90.0, 150.0, 30.0}, {-30.0, 25.0}, {}};
        request.near_field_drift = true;
        request.hull_pressures = true;
        core::detail::allow_four_lane_kernels(false);
        const auto two_lanes = solver.solve(request);
        core::detail::allow_four_lane_kernels(true);
        const auto four_lanes = solver.solve(request);
        expect_same_bits(two_lanes, four_lanes,
                         "section " + std::to_string(s) + ", depth " + std::to_string(depth) + " m, omega " + std::to_string(omega) + " rad/s");
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 30);
}

}  // namespace
