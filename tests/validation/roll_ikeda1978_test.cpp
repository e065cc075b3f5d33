// Ikeda's (1978) eddy-making roll damping of 2D cylinders against his measurements.
//
// Data: tests/data/ikeda1978/ikeda_sections.csv, digitised by Alexandersson
// (Mendeley Data doi:10.17632/p3r9nmtvyj.1) from Ikeda, "On eddy making component of roll
// damping force on naked hull", Univ. Osaka Prefecture Rep. 00403 (1978). 16 forced-roll cases
// of 10 models (A-D: one box with bilge radius 0-30 mm; G-L: ship-like sections whose bilge
// radius is not given). The measured eddy part is the total minus the wave + friction part at
// phi_a -> 0, expressed in the dataset as B_E0_HAT = 8/(3 pi) * B_E*_hat, non-dimensional with
// rho Disp B^2 sqrt(B / 2 g). With this convention Ikeda's formula reproduces the square-bilge
// model A to 1 %, which is how Ikeda fitted C_P(gamma).
//
// Tolerance: 25 % per case where the eddy part is at least
// half of the measured total (so the measured eddy part is not a small difference of two large
// numbers), the scatter Ikeda's own C_P-gamma fit shows; all cases are printed. The bilge radius
// is estimated (numerics brief 3.1) where the data give none.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "seastrip/core/constants.hpp"
#include "seastrip/roll/ikeda.hpp"

namespace {

using namespace seastrip;

struct Case {
  int row = 0;
  std::string model;
  double roll_amplitude = 0.0, omega_hat = 0.0, total_hat = 0.0, wave_friction_hat = 0.0, eddy_star_hat = 0.0;
  double length = 0.0, beam = 0.0, draft = 0.0, volume = 0.0, sigma = 0.0, og_over_d = 0.0;
  double bilge_radius = -1.0;  // < 0: not given
  double eddy_hat = 0.0;       // B_E0_HAT
};

std::vector<Case> read_cases() {
  std::ifstream file(std::string(SEASTRIP_DATA_DIR) + "/ikeda1978/ikeda_sections.csv");
  std::vector<Case> cases;
  std::string line;
  bool header = true;
  while (std::getline(file, line)) {
    if (line.empty() || line[0] == '#') continue;  // citation lines
    if (std::exchange(header, false)) continue;    // column names
    std::vector<std::string> f;
    std::stringstream fields(line);
    std::string cell;
    while (std::getline(fields, cell, ',')) f.push_back(cell);
    if (f.size() < 16) continue;
    Case c;
    c.row = std::stoi(f[0]);
    c.roll_amplitude = std::stod(f[1]);
    c.total_hat = std::stod(f[2]);
    c.omega_hat = std::stod(f[3]);
    c.model = f[4];
    c.wave_friction_hat = std::stod(f[5]);
    c.eddy_star_hat = std::stod(f[6]);
    c.length = std::stod(f[7]);
    c.beam = std::stod(f[8]);
    c.draft = std::stod(f[9]);
    c.volume = std::stod(f[10]);
    c.sigma = std::stod(f[12]);
    c.og_over_d = std::stod(f[13]);
    if (!f[14].empty()) c.bilge_radius = std::stod(f[14]);
    c.eddy_hat = std::stod(f[15]);
    cases.push_back(c);
  }
  return cases;
}

TEST(Ikeda1978, EddyDampingOfTwoDimensionalCylinders) {
  const auto cases = read_cases();
  ASSERT_EQ(cases.size(), 16u) << "the dataset has 16 measured cases";
  constexpr double g = 9.81;
  constexpr double rho = 1000.0;  // cancels in the comparison
  std::ofstream table;
  if (const char* dir = std::getenv("SEASTRIP_VALIDATION_OUTPUT")) {
    std::filesystem::create_directories(dir);
    table.open(std::filesystem::path(dir) / "ikeda1978_eddy.csv");
    table << "row,model,phi_a,omega_hat,gamma,measured_C_P,formula_C_P,measured_B_E_hat,predicted_B_E_hat,"
             "relative_error,eddy_fraction\n";
  }
  std::vector<double> errors;
  for (const auto& c : cases) {
    roll::SectionParticulars s;
    s.beam = c.beam;
    s.draft = c.draft;
    s.area_coefficient = c.sigma;
    if (c.bilge_radius >= 0.0) s.bilge_radius = c.bilge_radius;
    s.roll_axis_below_waterline = c.og_over_d * c.draft;
    const double time_scale = std::sqrt(c.beam / (2.0 * g));
    const double omega = c.omega_hat / time_scale;
    const double to_hat = time_scale / (rho * c.volume * c.beam * c.beam) * c.length;  // per-length -> hat
    const auto coefficient = roll::eddy_coefficient(s);
    const double predicted_hat = roll::eddy_damping(s, c.roll_amplitude, omega, rho) * to_hat;
    const double error = predicted_hat / c.eddy_hat - 1.0;
    const double eddy_fraction = c.eddy_star_hat / c.total_hat;
    // The C_P the measurement implies, for the C_P-gamma plot.
    const double measured_cp = coefficient.pressure_coefficient * c.eddy_hat / predicted_hat;
    std::printf("  row %2d model %s phi_a %.2f omega_hat %.3f gamma %.2f R %.4f: B_E measured %.5f predicted %.5f "
                "(%+.0f %%), eddy part of total %.0f %%\n",
                c.row, c.model.c_str(), c.roll_amplitude, c.omega_hat, coefficient.velocity_ratio,
                coefficient.bilge_radius, c.eddy_hat, predicted_hat, 100.0 * error, 100.0 * eddy_fraction);
    if (table.is_open()) {
      table << c.row << ',' << c.model << ',' << c.roll_amplitude << ',' << c.omega_hat << ','
            << coefficient.velocity_ratio << ',' << measured_cp << ',' << coefficient.pressure_coefficient << ','
            << c.eddy_hat << ',' << predicted_hat << ',' << error << ',' << eddy_fraction << '\n';
    }
    if (eddy_fraction >= 0.5) {
      EXPECT_LT(std::abs(error), 0.25) << "row " << c.row << " model " << c.model;
      errors.push_back(error);
    }
  }
  // The well-determined cases as a whole: mean absolute error.
  double mean_abs = 0.0;
  for (double e : errors) mean_abs += std::abs(e) / static_cast<double>(errors.size());
  std::printf("  mean |error| over the %zu cases with eddy part >= 50 %%: %.1f %%\n", errors.size(), 100.0 * mean_abs);
  EXPECT_LT(mean_abs, 0.12);
}

}  // namespace
