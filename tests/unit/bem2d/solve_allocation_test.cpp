// Warm section solves allocate nothing (issue 15: "no allocation in the loop"). A sweep solves
// thousands of section-frequencies per thread; once a thread has solved a request of one shape,
// the next frequency, and the next station of the same panel counts, must reuse the thread's
// scratch and the caller's result. Counted by replacing malloc in this test executable
// (tests/support/allocation_counter.cpp: Eigen allocates by malloc, operator new by malloc too).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <vector>

#include "../../support/allocation_counter.hpp"
#include "../../support/bem2d_options.hpp"
#include "seastrip/bem2d/section_solver.hpp"
#include "seastrip/memory/retardation.hpp"

namespace seastrip {
namespace {

using testing::AllocationCounter;

// The allocations of one solve into `result` (the calling thread's).
std::size_t solve_allocations(const bem2d::SectionSolver& solver, const bem2d::FrequencyRequest& request, bem2d::FrequencyResult& result) {
  const AllocationCounter counter;
  solver.solve(request, result);
  return counter.count();
}

// A strip station's request at one frequency node: 25 headings, each with its own incident wave
// number, as the S-175 RAO set asks (the adjoint path: more headings than output functionals).
bem2d::FrequencyRequest station_request(double omega) {
  bem2d::FrequencyRequest request;
  request.omega = omega;
  request.headings_deg.clear();
  for (int h = 0; h < 25; ++h) {
    request.headings_deg.push_back(90.0 + 3.75 * h);
    request.incident_wave_numbers.push_back(0.01 + 0.004 * h);
  }
  return request;
}

TEST(AllocationCounter, CountsTheAllocationsOfEigenAndOfNew) {
  if (!AllocationCounter::available()) GTEST_SKIP() << "AddressSanitizer replaces malloc itself";
  const AllocationCounter counter;
  const Eigen::VectorXcd eigen_vector = Eigen::VectorXcd::Zero(100);
  const std::vector<double> standard_vector(100, 1.0);
  EXPECT_EQ(counter.count(), 2U);  // so that a test below could fail
  EXPECT_EQ(eigen_vector.size() + static_cast<Eigen::Index>(standard_vector.size()), 200);
}

TEST(SolveAllocation, WarmRadiationSolveAllocatesNothing) {
  if (!AllocationCounter::available()) GTEST_SKIP() << "AddressSanitizer replaces malloc itself";
  // The radiation memory's request (no heading, no point) on a half-section with Richardson
  // extrapolation: its two meshes take turns on the thread's scratch.
  const bem2d::SectionSolver solver(geometry::Section::lewis(20.0, 8.0, 0.95), testing::sea_water_solver_options(24));
  bem2d::FrequencyRequest request;
  request.headings_deg.clear();
  bem2d::FrequencyResult result;
  request.omega = 0.5;
  solver.solve(request, result);
  for (const double omega : {0.7, 1.3, 0.2}) {
    request.omega = omega;
    EXPECT_EQ(solve_allocations(solver, request, result), 0U) << "omega " << omega;
  }
  // The memory's own step, as its batch over stations x frequencies calls it.
  memory::RadiationData data = memory::radiation_coefficients_frame(solver, {0.4, 0.8, 1.6});
  memory::solve_radiation_coefficients(solver, 0, data);
  const AllocationCounter counter;
  memory::solve_radiation_coefficients(solver, 1, data);
  memory::solve_radiation_coefficients(solver, 2, data);
  EXPECT_EQ(counter.count(), 0U);
  EXPECT_GT(data.damping[2](1, 1), 0.0);  // heave damping: the solves did run
}

TEST(SolveAllocation, WarmStripStationSolveAllocatesNothingAtTheNextNodeAndTheNextStation) {
  if (!AllocationCounter::available()) GTEST_SKIP() << "AddressSanitizer replaces malloc itself";
  const auto options = testing::sea_water_solver_options(24);
  const bem2d::SectionSolver station(geometry::Section::lewis(25.0, 9.5, 0.97), options);
  const bem2d::SectionSolver next_station(geometry::Section::lewis(22.0, 9.0, 0.85), options);
  bem2d::FrequencyResult result;
  // The first node sees its conditions' waves; the next node meets the same waves (a
  // condition interpolates between the two) at another encounter frequency.
  station.solve(station_request(0.6), result);
  EXPECT_EQ(solve_allocations(station, station_request(0.65), result), 0U);
  // The next station (same panel counts) takes over the thread's kept waves and scratch.
  EXPECT_EQ(solve_allocations(next_station, station_request(0.6), result), 0U);
  EXPECT_EQ(solve_allocations(next_station, station_request(0.65), result), 0U);
  EXPECT_EQ(result.excitation.size(), 25U);
}

TEST(SolveAllocation, WarmFullContourSolveWithPointsAndPressuresAllocatesNothing) {
  if (!AllocationCounter::available()) GTEST_SKIP() << "AddressSanitizer replaces malloc itself";
  // The direct diffraction path (3 headings), free-surface points and hull pressures (their
  // Richardson interpolation included) on an asymmetric full contour.
  geometry::SectionInput input;  // a hard chine to port, a round bilge to starboard
  input.points = {{-9.0, 0.0}, {-9.0, -4.0}, {-6.0, -6.0}, {0.0, -6.5}, {8.0, -4.0}, {9.5, 0.0}};
  input.source = "asymmetric test section";
  const bem2d::SectionSolver solver{geometry::Section(input), testing::sea_water_solver_options(40)};
  ASSERT_FALSE(solver.symmetric());
  bem2d::FrequencyRequest request;
  request.headings_deg = {90.0, 135.0, 180.0};
  request.elevation_points_y = {-20.0, 25.0};
  request.hull_pressures = true;
  bem2d::FrequencyResult result;
  request.omega = 0.8;
  solver.solve(request, result);
  request.omega = 1.1;
  EXPECT_EQ(solve_allocations(solver, request, result), 0U);
  EXPECT_EQ(result.hull_pressures.diffraction.size(), 3U);
  EXPECT_EQ(result.excitation[1].diffracted_elevation.size(), 2U);
}

// Finite depth adds the bottom's terms at every frequency (finite_depth_influence's quadrature
// nodes, feature matrices and products): a strip station's request and a full contour's with
// free-surface points, in water 1.5 drafts deep, must reuse the thread's scratch as in deep water.
TEST(SolveAllocation, WarmFiniteDepthSolvesAllocateNothing) {
  if (!AllocationCounter::available()) GTEST_SKIP() << "AddressSanitizer replaces malloc itself";
  auto options = testing::sea_water_solver_options(24);
  options.water_depth = 1.5 * 9.5;
  const bem2d::SectionSolver station(geometry::Section::lewis(25.0, 9.5, 0.97), options);
  bem2d::FrequencyResult result;
  station.solve(station_request(0.6), result);
  EXPECT_EQ(solve_allocations(station, station_request(0.65), result), 0U);
  geometry::SectionInput input;
  input.points = {{-9.0, 0.0}, {-9.0, -4.0}, {-6.0, -6.0}, {0.0, -6.5}, {8.0, -4.0}, {9.5, 0.0}};
  input.source = "asymmetric test section";
  options.water_depth = 10.0;
  const bem2d::SectionSolver solver{geometry::Section(input), options};
  bem2d::FrequencyRequest request;
  request.headings_deg = {90.0, 135.0, 180.0};
  request.elevation_points_y = {-20.0, 25.0};
  request.omega = 0.8;
  solver.solve(request, result);
  request.omega = 1.1;
  EXPECT_EQ(solve_allocations(solver, request, result), 0U);
  EXPECT_EQ(result.excitation[1].diffracted_elevation.size(), 2U);
}

// The near-field drift integrates the hull pressures' squares (the tangential velocity, the
// corners' expansions): warm, in deep water and in finite depth, it allocates nothing either.
TEST(SolveAllocation, WarmNearFieldDriftAllocatesNothing) {
  if (!AllocationCounter::available()) GTEST_SKIP() << "AddressSanitizer replaces malloc itself";
  for (double depth : {bem2d::SolverOptions{}.water_depth, 12.0}) {
    auto options = testing::sea_water_solver_options(40);
    options.water_depth = depth;
    const bem2d::SectionSolver solver{geometry::Section::lewis(20.0, 8.0, 0.9), options};
    bem2d::FrequencyRequest request;
    request.headings_deg = {90.0, 270.0};
    request.near_field_drift = true;
    bem2d::FrequencyResult result;
    request.omega = 0.9;
    solver.solve(request, result);
    request.omega = 1.2;
    EXPECT_EQ(solve_allocations(solver, request, result), 0U) << "depth " << depth;
    EXPECT_GT(result.excitation[0].mean_drift_fixed(0), 0.0) << "depth " << depth;  // pushed the way the waves travel
  }
}

}  // namespace
}  // namespace seastrip
