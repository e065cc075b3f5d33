// Ship time domain in the linear limit (issue 6 evidence, first part): the Cummins equations with
// the sectional radiation memory give the strip-theory (STF) RAOs of heave and pitch in head seas
// at Fn 0 and Fn 0.2, five wave lengths, within 2 % and 3 deg (Wigley III, Journee 1992 hull).
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "../support/wigley.hpp"
#include "seastrip/timedomain/ship_simulation.hpp"

namespace {

using namespace seastrip;

TEST(ShipTimeDomain, EqualsStripTheoryInTheLinearLimitInHeadSeas) {
  const auto ship = seastrip::testing::wigley_ship("III", 21, 16, 25);
  const double g = 9.81, length = 3.0;
  const double dt = 0.01;
  double worst_amplitude = 0.0, worst_phase = 0.0;
  strip::ShipRollDampingModel none;
  none.kind = strip::ShipRollDampingModel::Kind::none;
  for (double froude : {0.0, 0.2}) {
    const double speed = froude * std::sqrt(g * length);
    memory::StripMemoryOptions memory_options;
    memory_options.time_step = 0.5 * dt;
    memory_options.frequencies = 120;
    memory_options.window = 15.0;
    const memory::StripMemory memory(ship, speed, memory_options);
    for (double ratio : {0.8, 1.0, 1.25, 1.5, 2.0}) {
      const double omega = std::sqrt(g * 2.0 * pi / (ratio * length));
      const auto fd = strip::solve_conditions(ship, {{speed, 180.0, omega}}, none, {})[0];
      const double period = 2.0 * pi / fd.encounter_frequency;
      timedomain::ShipSimulationOptions options;
      options.time_step = dt;
      options.ramp_time = 5.0 * period;
      options.duration = 40.0 * period;
      const timedomain::ShipSimulator simulator(ship, memory, {{0.01, omega, 180.0, 0.0}}, options);
      const auto series = simulator.run();
      for (int mode : {2, 4}) {
        const auto td = timedomain::first_harmonic(series, mode, fd.encounter_frequency, 10) / 0.01;
        const auto reference = fd.motions(mode);
        SCOPED_TRACE(::testing::Message() << "Fn " << froude << " lambda/L " << ratio << " mode " << mode + 1 << " TD "
                                          << std::abs(td) << " FD " << std::abs(reference));
        const double phase_error = std::remainder(std::arg(td) - std::arg(reference), 2.0 * pi) * 180.0 / pi;
        EXPECT_NEAR(std::abs(td) / std::abs(reference), 1.0, 0.02);
        EXPECT_NEAR(phase_error, 0.0, 3.0);
        worst_amplitude = std::max(worst_amplitude, std::abs(std::abs(td) / std::abs(reference) - 1.0));
        worst_phase = std::max(worst_phase, std::abs(phase_error));
      }
    }
  }
  RecordProperty("worst_amplitude_error", std::to_string(worst_amplitude));
  RecordProperty("worst_phase_error_deg", std::to_string(worst_phase));
}

}  // namespace

namespace {

TEST(ShipTimeDomain, EqualsStripTheoryInObliqueSeasAtZeroSpeed) {
  // Issue 6: sway, roll, yaw in oblique seas at Fn 0 within 3 % (heave and pitch too); wave
  // lengths away from the roll resonance (lambda/L 0.57), no viscous damping in either model.
  const auto ship = seastrip::testing::wigley_ship("III", 21, 16, 25);
  const double g = 9.81, length = 3.0, dt = 0.01;
  strip::ShipRollDampingModel none;
  none.kind = strip::ShipRollDampingModel::Kind::none;
  memory::StripMemoryOptions memory_options;
  memory_options.time_step = 0.5 * dt;
  memory_options.frequencies = 120;
  memory_options.window = 15.0;
  const memory::StripMemory memory(ship, 0.0, memory_options);
  double worst = 0.0;
  for (double ratio : {1.0, 1.5, 2.0}) {
    const double omega = std::sqrt(g * 2.0 * pi / (ratio * length));
    const auto fd = strip::solve_conditions(ship, {{0.0, 135.0, omega}}, none, {})[0];
    const double period = 2.0 * pi / omega;
    timedomain::ShipSimulationOptions options;
    options.time_step = dt;
    options.ramp_time = 5.0 * period;
    options.duration = 40.0 * period;
    const auto series = timedomain::ShipSimulator(ship, memory, {{0.01, omega, 135.0, 0.0}}, options).run();
    for (int mode : {1, 2, 3, 4, 5}) {
      const auto td = timedomain::first_harmonic(series, mode, omega, 10) / 0.01;
      const auto reference = fd.motions(mode);
      SCOPED_TRACE(::testing::Message() << "lambda/L " << ratio << " mode " << mode + 1 << " TD " << std::abs(td) << " FD "
                                        << std::abs(reference));
      EXPECT_NEAR(std::abs(td) / std::abs(reference), 1.0, 0.03);
      EXPECT_NEAR(std::remainder(std::arg(td) - std::arg(reference), 2.0 * pi) * 180.0 / pi, 0.0, 3.0);
      worst = std::max(worst, std::abs(std::abs(td) / std::abs(reference) - 1.0));
    }
  }
  RecordProperty("worst_amplitude_error", std::to_string(worst));
}

}  // namespace

namespace {

TEST(ShipTimeDomain, NonlinearForcesTendToTheLinearModelAsTheWaveAmplitudeVanishes) {
  // Issue 6: the non-linear hydrostatics + Froude-Krylov model tends to the linear one as the wave
  // amplitude -> 0 (three amplitudes; Wigley III, Fn 0.2, lambda/L 1.25 near the heave peak).
  const auto ship = seastrip::testing::wigley_ship("III", 21, 16, 25);
  const double g = 9.81, length = 3.0, dt = 0.01;
  const double speed = 0.2 * std::sqrt(g * length);
  memory::StripMemoryOptions memory_options;
  memory_options.time_step = 0.5 * dt;
  memory_options.frequencies = 120;
  memory_options.window = 15.0;
  const memory::StripMemory memory(ship, speed, memory_options);
  const double omega = std::sqrt(g * 2.0 * pi / (1.25 * length));
  const double omega_e = strip::encounter_frequency(omega, speed, 180.0, g);
  const double period = 2.0 * pi / omega_e;
  const auto transfer = [&](timedomain::ShipForceModel model, double amplitude) {
    timedomain::ShipSimulationOptions options;
    options.force_model = model;
    options.time_step = dt;
    options.ramp_time = 5.0 * period;
    options.duration = 35.0 * period;
    const auto series = timedomain::ShipSimulator(ship, memory, {{amplitude, omega, 180.0, 0.0}}, options).run();
    return std::array<std::complex<double>, 2>{timedomain::first_harmonic(series, 2, omega_e, 10) / amplitude,
                                               timedomain::first_harmonic(series, 4, omega_e, 10) / amplitude};
  };
  const auto linear = transfer(timedomain::ShipForceModel::linear, 0.01);
  std::vector<double> differences;
  for (double amplitude : {0.03, 0.01, 0.002}) {
    const auto nonlinear = transfer(timedomain::ShipForceModel::nonlinear_hydrostatics_fk, amplitude);
    double worst = 0.0;
    for (int m = 0; m < 2; ++m) worst = std::max(worst, std::abs(nonlinear[m] - linear[m]) / std::abs(linear[m]));
    differences.push_back(worst);
    RecordProperty("difference_at_" + std::to_string(amplitude), std::to_string(worst));
  }
  EXPECT_LT(differences[2], differences[0]);
  EXPECT_LT(differences[2], 0.01);
}

}  // namespace
