// A hydrodynamic database written independently of seastrip's writer: WAMIT files built here, by
// hand, from Hulme's (1982) heave added mass and damping of a floating hemisphere
// (tests/data/hulme1982-hemisphere), with the exciting force from the Haskind relation of an
// axisymmetric body in deep water, |X3|^2 = 2 rho g^3 B33 / omega^3 (Newman 1962). seastrip reads
// them as a case's [hydrodynamics] database with a [body] and must find the heave natural
// frequency and RAO peak that follow from the table, within 2 %.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "seastrip/io/ship_case.hpp"
#include "seastrip/scenario/ship.hpp"

namespace {

using namespace seastrip;

constexpr double radius = 5.0, rho = 1025.0, g = 9.81;
const double volume = 2.0 / 3.0 * pi * radius * radius * radius;

struct HulmePoint {
  double ka, mu, nu;  // A33 / (rho V), B33 / (rho V omega)
};

std::vector<HulmePoint> hulme_table() {
  std::ifstream in(std::string(SEASTRIP_DATA_DIR) + "/hulme1982-hemisphere/heave.csv");
  std::vector<HulmePoint> table;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    HulmePoint p{};
    if (fields >> p.ka >> p.mu >> p.nu && p.ka > 0.0) table.push_back(p);
  }
  return table;
}

// mu or nu at ka, linear in the table (the test's own interpolation, not seastrip's).
double table_value(const std::vector<HulmePoint>& t, double ka, double HulmePoint::*field) {
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (ka <= t[i].ka) {
      const double w = (ka - t[i - 1].ka) / (t[i].ka - t[i - 1].ka);
      return (1.0 - w) * t[i - 1].*field + w * t[i].*field;
    }
  }
  return t.back().*field;
}

// The files a user of another panel code would bring: WAMIT .1, .3 and .hst with ulen = the
// radius. Rotations about the centre of the sphere (on the waterline) move no water, so their
// added mass and damping are zero; surge and sway are not needed for heave and are written as
// zero too; G is at the centre of buoyancy (3a/8 below the waterline).
void write_hemisphere_files(const std::filesystem::path& dir, const std::vector<HulmePoint>& table) {
  std::ofstream one(dir / "hemisphere.1"), three(dir / "hemisphere.3"), hst(dir / "hemisphere.hst");
  const double volume_bar = volume / (radius * radius * radius);  // 2 pi / 3
  for (const auto& p : table) {
    const double omega = std::sqrt(g * p.ka / radius);
    const double period = 2.0 * pi / omega;
    for (int k = 1; k <= 6; ++k) {
      const double a = k == 3 ? p.mu * volume_bar : 0.0;
      const double b = k == 3 ? p.nu * volume_bar : 0.0;  // B / (rho omega L^3) = nu V / L^3
      one << fmt::format("{:14.6E} {:5d} {:5d} {:14.6E} {:14.6E}\n", period, k, k, a, b);
    }
    const double b33 = p.nu * rho * volume * omega;
    const double x3 = std::sqrt(2.0 * rho * g * g * g * b33 / (omega * omega * omega)) / (rho * g * radius * radius);
    for (double beta : {0.0, 90.0}) {
      for (int k = 1; k <= 6; ++k) {
        const double x = k == 3 ? x3 : 0.0;
        three << fmt::format("{:14.6E} {:14.6E} {:5d} {:14.6E} {:14.6E} {:14.6E} {:14.6E}\n", period, beta, k, x, 0.0, x, 0.0);
      }
    }
  }
  // C33 = rho g pi a^2; C44 = C55 = rho g (I_wp + V z_B) - m g z_G = rho g pi a^4 / 4 (z_B = z_G).
  hst << fmt::format("3 3 {:14.6E}\n4 4 {:14.6E}\n5 5 {:14.6E}\n", pi, pi / 4.0, pi / 4.0);
}

TEST(HemisphereDatabase, HeaveNaturalFrequencyAndRaoPeakFollowHulme1982) {
  const auto table = hulme_table();
  ASSERT_EQ(table.size(), 25u);
  const auto dir = std::filesystem::temp_directory_path() / ("seastrip_hemisphere_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  write_hemisphere_files(dir, table);

  // Undamped natural frequency: omega^2 (m + A33) = C33, i.e. ka = (3/2) / (1 + mu(ka)).
  double ka_n = 1.0;
  for (int i = 0; i < 100; ++i) ka_n = 1.5 / (1.0 + table_value(table, ka_n, &HulmePoint::mu));
  const double omega_n = std::sqrt(g * ka_n / radius);
  // The heave RAO of the table, |X3| / |C33 - omega^2 (m + A33) + i omega B33| (linear in ka).
  const auto expected_rao = [&](double omega) {
    const double ka = omega * omega * radius / g;
    const double a33 = table_value(table, ka, &HulmePoint::mu) * rho * volume;
    const double b33 = table_value(table, ka, &HulmePoint::nu) * rho * volume * omega;
    const double x3 = std::sqrt(2.0 * rho * g * g * g * b33 / (omega * omega * omega));
    return x3 / std::abs(std::complex<double>(rho * g * pi * radius * radius - omega * omega * (rho * volume + a33), omega * b33));
  };
  // The case a user writes: the database, a [body] (the hemisphere's mass, G at the centre of
  // buoyancy), no viscous roll damping, head waves on `omega`.
  const auto run_case = [&](const std::string& omega) {
    const std::string text = fmt::format(R"(
[hydrodynamics]
database = "{}"
ulen = {}
[body]
mass = {}
centre_of_gravity = [0.0, 0.0, {}]
radii_of_gyration = [2.0, 2.0, 2.0]
length = {}
[roll_damping]
model = "none"
[environment]
rho = {}
g = {}
[conditions]
headings_deg = [0.0]
omega = {}
)",
                                         (dir / "hemisphere.1").string(), radius, rho * volume, -3.0 * radius / 8.0, 2.0 * radius,
                                         rho, g, omega);
    return scenario::raos(io::parse_ship_case(text, "hemisphere.toml", dir).scenario);
  };
  const auto run = run_case(fmt::format("\"{}:{}:401\"", 0.8 * omega_n, 1.2 * omega_n));
  EXPECT_TRUE(run.warnings.empty()) << run.warnings.front();
  // seastrip's natural frequency: where the heave lags the (real) exciting force by 90 deg.
  double omega_natural = 0.0, peak = 0.0, peak_expected = 0.0;
  for (std::size_t i = 1; i < run.results.size(); ++i) {
    const auto& a = run.results[i - 1];
    const auto& b = run.results[i];
    const double phase_a = std::arg(a.motions_at_g(2)), phase_b = std::arg(b.motions_at_g(2));
    if ((phase_a + pi / 2.0) * (phase_b + pi / 2.0) <= 0.0) {
      const double w = (-pi / 2.0 - phase_a) / (phase_b - phase_a);
      omega_natural = (1.0 - w) * a.condition.omega + w * b.condition.omega;
    }
    peak = std::max(peak, std::abs(b.motions_at_g(2)));
    peak_expected = std::max(peak_expected, expected_rao(b.condition.omega));
  }
  std::printf("hemisphere a = %g m: Hulme ka_n = %.4f, omega_n = %.4f rad/s (T_n = %.3f s), RAO peak %.4f m/m; seastrip: "
              "omega_n %.4f rad/s, RAO peak %.4f m/m\n",
              radius, ka_n, omega_n, 2.0 * pi / omega_n, peak_expected, omega_natural, peak);
  EXPECT_NEAR(omega_natural / omega_n, 1.0, 0.02);
  EXPECT_NEAR(peak / peak_expected, 1.0, 0.02);
  // Long waves (ka = 0.05, the table's first point): the hemisphere follows the wave.
  const auto long_waves = run_case(fmt::format("[{}]", std::sqrt(g * 0.05 / radius)));
  EXPECT_NEAR(std::abs(long_waves.results.front().motions_at_g(2)), 1.0, 0.02);
  std::filesystem::remove_all(dir);
}

}  // namespace
