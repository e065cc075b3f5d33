// The time domain on a hydrodynamic database: the S-175's strip-theory coefficients exported to
// WAMIT files and read back drive `simulate` (K(t) from B(omega), A(inf) from the PER = 0 rows);
// it must reproduce the strips' own linear and non-linear simulations, and on a body without a
// hull the frequency-domain RAOs of the same database (TD = FD in the linear limit).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <complex>
#include <cstdio>

#include <cmath>
#include <unistd.h>

#include <filesystem>

#include "../support/s175_scenario.hpp"
#include "seastrip/io/hull_files.hpp"
#include "seastrip/io/wamit.hpp"
#include "seastrip/memory/database_memory.hpp"
#include "seastrip/scenario/ship.hpp"

namespace {

using namespace seastrip;

scenario::ShipScenario s175() { return seastrip::testing::s175_scenario("S-175"); }

// One regular wave at zero speed for 400 s (ramp 3 periods; the fits take the last 10 periods).
scenario::ShipSimulation regular_wave(double omega, double heading_deg, timedomain::ShipForceModel model) {
  scenario::ShipSimulation sim;
  sim.speed = 0.0;
  sim.force_model = model;
  sim.duration = 400.0;
  sim.wave_amplitude = 1.0;
  sim.wave_omega = omega;
  sim.heading_deg = heading_deg;
  return sim;
}

class S175Database : public ::testing::Test {
 protected:
  // The export: zero speed, 157 frequencies from 0.1 to 4 rad/s, head, bow-quartering and beam
  // seas, on 48 panels per half-section. The memory needs every B(omega) entry past its peak and
  // decaying: with the default 24 panels up to 3 rad/s the strips' B24 still grows at the last
  // frequency (the coarse mesh of the Richardson pair has 3.7 panels per wavelength there), the
  // fitted tail misses what follows, and A24 rebuilt from B24 and A(inf) is 2 % off, beam-sea
  // roll 1.5-2.7 % (the memory warns of it).
  static void SetUpTestSuite() {
    auto s = s175();
    s.numerics.panels = 48;
    s.conditions.headings_deg = {180.0, 135.0, 90.0};
    for (int i = 0; i < 157; ++i) s.conditions.omegas.push_back(0.1 + 0.025 * i);
    const auto run = scenario::raos(s);
    const auto dir = std::filesystem::temp_directory_path() / ("seastrip_s175_database_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    for (const char* ext : {".1", ".3", ".3fk", ".3sc", ".hst"}) (void)io::write_wamit(dir / (std::string("s175") + ext), run, 1.0);
    database_ = std::make_shared<const hydrodb::HydrodynamicDatabase>(io::read_wamit_database(dir / "s175.1", 1.0, run.water_density, run.gravity));
    std::filesystem::remove_all(dir);
  }
  static void TearDownTestSuite() { database_.reset(); }
  static scenario::ShipScenario with_database(scenario::ShipScenario s) {
    s.hydrodynamics.emplace();
    s.hydrodynamics->database = "s175.1";
    s.hydrodynamics->data = database_;
    return s;
  }
  static std::shared_ptr<const hydrodb::HydrodynamicDatabase> database_;
};
std::shared_ptr<const hydrodb::HydrodynamicDatabase> S175Database::database_;

// The first harmonics of heave, roll and pitch over the last 10 periods.
std::array<std::complex<double>, 3> harmonics(const scenario::ShipSimulationResult& r, double omega) {
  return {timedomain::first_harmonic(r.series, 2, omega, 10), timedomain::first_harmonic(r.series, 3, omega, 10),
          timedomain::first_harmonic(r.series, 4, omega, 10)};
}

// The database with A(omega), B(omega) replaced by those of its time-domain memory (K(t) from
// B, A(inf) from the file; sampled at half the default time step of a wave at `omega`): the
// frequency-domain problem the time domain actually solves. Its RAOs differ from the database's
// by the database's own Kramers-Kronig inconsistency.
std::shared_ptr<const hydrodb::HydrodynamicDatabase> as_its_memory_sees_it(const hydrodb::HydrodynamicDatabase& d, double omega) {
  memory::DatabaseMemoryOptions options;
  options.time_step = 0.5 * (2.0 * pi / omega) / 100.0;
  options.length = 175.0;
  const auto memory = memory::database_memory(d, options);
  auto model = std::make_shared<hydrodb::HydrodynamicDatabase>(d);
  for (std::size_t i = 0; i < d.omegas.size(); ++i) {
    model->added_mass[i] = memory.kernels.model_added_mass(d.omegas[i]);
    model->damping[i] = memory.kernels.model_damping(d.omegas[i]);
  }
  return model;
}

void expect_same_motions(const scenario::ShipScenario& native, const scenario::ShipScenario& database, double omega,
                         double tolerance) {
  const auto a = harmonics(scenario::simulate(native), omega), b = harmonics(scenario::simulate(database), omega);
  const char* names[] = {"heave", "roll", "pitch"};
  for (int m = 0; m < 3; ++m) {
    std::printf("%s: strips %.5g, database %.5g (%.3f %%)\n", names[m], std::abs(a[m]), std::abs(b[m]),
                100.0 * std::abs(a[m] - b[m]) / std::abs(a[m]));
    EXPECT_LT(std::abs(a[m] - b[m]), tolerance * std::abs(a[m])) << names[m];
  }
}

TEST_F(S175Database, LinearSimulationEqualsTheStripsLinearSimulation) {
  // Linear, regular bow-quartering waves, a fixed B44 (Ikeda's fit would differ between the
  // domains), the export's 48 panels: the database's run against the strips' own within 0.5 %,
  // both against the strips' RAOs.
  auto native = s175();
  native.numerics.panels = 48;
  native.roll_damping.model = strip::ShipRollDampingModel::Kind::none;
  native.roll_damping.linear = 1.6e8;
  native.simulation = regular_wave(0.5, 135.0, timedomain::ShipForceModel::linear);
  auto fd_case = native;
  fd_case.conditions.headings_deg = {135.0};
  fd_case.conditions.omegas = {0.5};
  const auto fd = scenario::raos(fd_case).results.front().motions;  // of O, as the time domain records
  auto model_case = with_database(fd_case);
  model_case.hydrodynamics->data = as_its_memory_sees_it(*database_, 0.5);
  const auto fd_model = scenario::raos(model_case).results.front().motions;
  const auto strips = harmonics(scenario::simulate(native), 0.5), database = harmonics(scenario::simulate(with_database(native)), 0.5);
  const char* names[] = {"heave", "roll", "pitch"};
  for (int m = 0; m < 3; ++m) {
    const auto x = fd(m + 2);
    // What the data's Kramers-Kronig inconsistency alone changes (0 for consistent data).
    const double inconsistency = std::abs(fd_model(m + 2) - x) / std::abs(x);
    std::printf("%s: FD %.5g, strips' TD %.5g (%.2f %%), database TD %.5g (%.2f %%; the data's inconsistency %.2f %%)\n", names[m],
                std::abs(x), std::abs(strips[m]), 100.0 * std::abs(strips[m] - x) / std::abs(x), std::abs(database[m]),
                100.0 * std::abs(database[m] - x) / std::abs(x), 100.0 * inconsistency);
    EXPECT_LT(std::abs(strips[m] - x), 0.005 * std::abs(x)) << names[m];
    EXPECT_LT(std::abs(database[m] - strips[m]), 0.005 * std::abs(strips[m])) << names[m];
  }
}

TEST_F(S175Database, NonlinearHullWithDatabaseRadiationEqualsTheStripsNonlinearSimulation) {
  // 3D-style radiation and diffraction from the database, exact-surface hydrostatics and
  // Froude-Krylov from the hull: the hybrid must give the strips' own non-linear run.
  auto native = s175();
  native.numerics.panels = 48;
  native.simulation = regular_wave(0.5, 135.0, timedomain::ShipForceModel::nonlinear_hydrostatics_fk);
  expect_same_motions(native, with_database(native), 0.5, 0.01);
}

TEST_F(S175Database, TimeDomainEqualsFrequencyDomainOnTheDatabase) {
  // A body with the ship's mass properties and no hull (linear restoring and potential damping
  // from the database, a user B44 of ~10 % of critical roll damping in both domains), head and
  // beam seas at three frequencies: the time domain within 1 % of the database's RAOs (the
  // issue's evidence), and within 0.2 % of the frequency domain of its own memory (K(t) from B,
  // A(inf) from the file: the identity of the product-integrated convolution, which differs from
  // it by the interpolation of the motions over a step only).
  scenario::ShipScenario s;
  s.source = "body";
  s.hydrodynamics.emplace();
  s.hydrodynamics->data = database_;
  s.body.emplace();
  s.body->mass = 2.46469e7;
  s.body->centre_of_gravity = strip::Vector3(-2.5734, 0.0, 0.0428);
  s.body->radii_of_gyration = strip::Vector3(9.652, 42.0, 42.0);
  s.body->length = 175.0;
  s.roll_damping.model = strip::ShipRollDampingModel::Kind::none;
  s.roll_damping.linear = 1.6e8;
  for (double heading : {180.0, 90.0}) {
    for (double omega : {0.4, 0.6, 0.9}) {
      auto fd_case = s;
      fd_case.conditions.headings_deg = {heading};
      fd_case.conditions.omegas = {omega};
      const auto fd = scenario::raos(fd_case).results.front().motions;
      fd_case.hydrodynamics->data = as_its_memory_sees_it(*database_, omega);
      const auto fd_model = scenario::raos(fd_case).results.front().motions;
      auto td_case = s;
      td_case.simulation = regular_wave(omega, heading, timedomain::ShipForceModel::linear);
      const auto td = scenario::simulate(td_case);
      EXPECT_TRUE(td.warnings.empty()) << td.warnings.front();  // every damping entry decays before 4 rad/s
      // The modes the waves excite (head: surge, heave, pitch; beam: sway, heave, roll).
      for (int m : heading == 180.0 ? std::vector<int>{0, 2, 4} : std::vector<int>{1, 2, 3}) {
        const auto harmonic = timedomain::first_harmonic(td.series, m, omega, 10);
        std::printf("heading %g omega %g mode %d: FD %.5g, TD %.5g (%.2f %%; against its memory's FD %.3f %%)\n", heading, omega, m + 1,
                    std::abs(fd(m)), std::abs(harmonic), 100.0 * std::abs(harmonic - fd(m)) / std::abs(fd(m)),
                    100.0 * std::abs(harmonic - fd_model(m)) / std::abs(fd_model(m)));
        EXPECT_LT(std::abs(harmonic - fd_model(m)), 0.002 * std::abs(fd_model(m))) << "heading " << heading << ", omega " << omega << ", mode " << m + 1;
        EXPECT_LT(std::abs(harmonic - fd(m)), 0.01 * std::abs(fd(m))) << "heading " << heading << ", omega " << omega << ", mode " << m + 1;
      }
    }
  }
}

}  // namespace
