// Semicircle (half-immersed circular cylinder) against Vugts (1968) theory curves.
// Data: tests/data/vugts1968 (J.H. Vugts, "The hydrodynamic coefficients for swaying,
// heaving and rolling cylinders in a free surface", Int. Shipbuilding Progress 15(167), 1968;
// digitised by R. Castro, see the folder's README). Non-dimensionalisation as in that README.
// Tolerance: 3 % of each curve's full scale, the stated accuracy of the digitised figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "seastrip/bem2d/section_solver.hpp"
#include "validation_data.hpp"

namespace {

using namespace seastrip;
using bem2d::heave;
using bem2d::sway;

constexpr double radius = 1.0;
constexpr double rho = 1025.0;
constexpr double g = 9.81;
const double mass = rho * pi * radius * radius / 2.0;

struct Quantity {
  const char* file;
  double (*value)(const bem2d::FrequencyResult&);
};

double omega_star(double omega) { return omega * std::sqrt(radius / g); }
double time_scale() { return std::sqrt(radius / g); }

const Quantity quantities[] = {
    {"axx", [](const bem2d::FrequencyResult& r) { return r.added_mass(sway, sway) / mass; }},
    {"bxx", [](const bem2d::FrequencyResult& r) { return r.damping(sway, sway) * time_scale() / mass; }},
    {"azz", [](const bem2d::FrequencyResult& r) { return r.added_mass(heave, heave) / mass; }},
    {"bzz", [](const bem2d::FrequencyResult& r) { return r.damping(heave, heave) * time_scale() / mass; }},
    {"fx", [](const bem2d::FrequencyResult& r) { return std::abs(r.excitation[0].total(sway)) / (mass * g * r.wave_number); }},
    {"fz", [](const bem2d::FrequencyResult& r) { return std::abs(r.excitation[0].total(heave)) / (rho * g * 2.0 * radius); }},
    {"wx", [](const bem2d::FrequencyResult& r) { return std::abs(r.far_field_port(sway)); }},
    {"wz", [](const bem2d::FrequencyResult& r) { return std::abs(r.far_field_port(heave)); }},
};

TEST(Vugts1968Semicircle, AllCoefficientsWithinThreePercentOfFullScale) {
  bem2d::SolverOptions options;  // default panels and lid: what a user gets
  options.water_density = rho;
  options.gravity = g;
  const bem2d::SectionSolver solver(geometry::Section::semicircle(radius), options);
  std::map<std::string, std::vector<std::pair<double, double>>> curves;
  std::vector<double> omegas;
  for (const auto& q : quantities) {
    auto curve = validation::read_curve(std::string("vugts1968/") + q.file + "_analytical.csv");
    ASSERT_GT(curve.size(), 10u) << q.file << ": data not found in " << SEASTRIP_DATA_DIR;
    for (const auto& [ws, value] : curve) {
      if (ws >= 0.1 && ws <= 2.0) omegas.push_back(ws / time_scale());
    }
    curves[q.file] = std::move(curve);
  }
  const auto results = solver.solve_all(omegas, {90.0});
  std::size_t next = 0;
  for (const auto& q : quantities) {
    const auto& curve = curves[q.file];
    double full_scale = 0.0;
    for (const auto& point : curve) full_scale = std::max(full_scale, std::abs(point.second));
    double worst = 0.0;
    for (const auto& [ws, value] : curve) {
      if (ws < 0.1 || ws > 2.0) continue;
      const auto& result = results[next++];
      ASSERT_NEAR(omega_star(result.omega), ws, 1e-12);
      const double error = std::abs(q.value(result) - value) / full_scale;
      worst = std::max(worst, error);
      EXPECT_LT(error, 0.03) << q.file << " at omega* = " << ws << ": seastrip " << q.value(result)
                             << ", Vugts " << value;
    }
    RecordProperty(std::string("worst_full_scale_error_") + q.file, std::to_string(worst));
    std::printf("Vugts %s: worst error %.2f %% of full scale\n", q.file, 100.0 * worst);
  }
}

}  // namespace
