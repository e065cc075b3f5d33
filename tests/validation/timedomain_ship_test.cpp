// Ship time domain in the linear limit (issue 6 evidence, first part): the Cummins equations with
// the sectional radiation memory give the strip-theory (STF) RAOs of heave and pitch in head seas
// at Fn 0 and Fn 0.2, five wave lengths, within 2 % and 3 deg (Wigley III, Journee 1992 hull).
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "../support/wigley.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/geometry/hydrostatics.hpp"
#include "seastrip/io/hull_files.hpp"
#include "seastrip/strip/irregular.hpp"
#include "seastrip/timedomain/ship_simulation.hpp"
#include "seastrip/waves/spectrum.hpp"

namespace {

using namespace seastrip;

// Amplitude ratio within `amplitude_tolerance` of 1 and phase within `phase_tolerance_deg` of
// `reference`; returns |ratio - 1| for the worst-case report.
double expect_matches(std::complex<double> td, std::complex<double> reference, double amplitude_tolerance,
                      double phase_tolerance_deg) {
  EXPECT_NEAR(std::abs(td) / std::abs(reference), 1.0, amplitude_tolerance);
  EXPECT_NEAR(std::remainder(std::arg(td) - std::arg(reference), 2.0 * pi) * 180.0 / pi, 0.0, phase_tolerance_deg);
  return std::abs(std::abs(td) / std::abs(reference) - 1.0);
}

// Options of a regular-wave run: time step dt, a ramp over 5 periods, `periods` periods in all.
timedomain::ShipSimulationOptions regular_wave_options(double dt, double period, double periods) {
  timedomain::ShipSimulationOptions options;
  options.time_step = dt;
  options.ramp_time = 5.0 * period;
  options.duration = periods * period;
  return options;
}

// The sectional memory used by the Wigley tests: kernels at half the time step, 120 BEM
// frequencies per section, a 15 s window (25 sqrt(L/g)).
memory::StripMemory wigley_memory(const strip::ShipModel& ship, double speed, double dt) {
  memory::StripMemoryOptions options;
  options.time_step = 0.5 * dt;
  options.frequencies = 120;
  options.window = 15.0;
  return memory::StripMemory(ship, speed, options);
}

TEST(ShipTimeDomain, EqualsStripTheoryInTheLinearLimitInHeadSeas) {
  const auto ship = seastrip::testing::wigley_ship("III", 21, 16, 25);
  const double g = 9.81, length = 3.0;
  const double dt = 0.01;
  double worst_amplitude = 0.0, worst_phase = 0.0;
  strip::ShipRollDampingModel none;
  none.kind = strip::ShipRollDampingModel::Kind::none;
  for (double froude : {0.0, 0.2}) {
    const double speed = froude * std::sqrt(g * length);
    const auto memory = wigley_memory(ship, speed, dt);
    for (double ratio : {0.8, 1.0, 1.25, 1.5, 2.0}) {
      const double omega = std::sqrt(g * 2.0 * pi / (ratio * length));
      const auto fd = strip::solve_conditions(ship, {{speed, 180.0, omega}}, none, {})[0];
      const double period = 2.0 * pi / fd.encounter_frequency;
      auto options = regular_wave_options(dt, period, 40.0);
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
  const auto memory = wigley_memory(ship, 0.0, dt);
  double worst = 0.0;
  for (double ratio : {1.0, 1.5, 2.0}) {
    const double omega = std::sqrt(g * 2.0 * pi / (ratio * length));
    const auto fd = strip::solve_conditions(ship, {{0.0, 135.0, omega}}, none, {})[0];
    const double period = 2.0 * pi / omega;
    auto options = regular_wave_options(dt, period, 40.0);
    const auto series = timedomain::ShipSimulator(ship, memory, {{0.01, omega, 135.0, 0.0}}, options).run();
    for (int mode : {1, 2, 3, 4, 5}) {
      const auto td = timedomain::first_harmonic(series, mode, omega, 10) / 0.01;
      const auto reference = fd.motions(mode);
      SCOPED_TRACE(::testing::Message() << "lambda/L " << ratio << " mode " << mode + 1 << " TD " << std::abs(td) << " FD "
                                        << std::abs(reference));
      worst = std::max(worst, expect_matches(td, reference, 0.03, 3.0));
    }
  }
  RecordProperty("worst_amplitude_error", std::to_string(worst));
}

}  // namespace

namespace {

TEST(ShipTimeDomain, NonlinearForcesTendToTheLinearModelAsTheWaveAmplitudeVanishes) {
  // Issue 6: the non-linear hydrostatics + Froude-Krylov model tends to the linear one as the wave
  // amplitude -> 0 (three amplitudes; Wigley III, Fn 0.2, lambda/L 1.25 near the heave peak), for
  // heave, pitch and the midship vertical bending moment; also with the diffracted elevation in
  // the clipping.
  const auto ship = seastrip::testing::wigley_ship("III", 21, 16, 25);
  const double g = 9.81, length = 3.0, dt = 0.01;
  const double speed = 0.2 * std::sqrt(g * length);
  const auto memory = wigley_memory(ship, speed, dt);
  const strip::VerticalLoadModel loads(ship, strip::MassDistribution::matching(ship), {{"midship", 0.0}});
  const double omega = std::sqrt(g * 2.0 * pi / (1.25 * length));
  const double omega_e = strip::encounter_frequency(omega, speed, 180.0, g);
  const double period = 2.0 * pi / omega_e;
  const auto transfer = [&](timedomain::ShipForceModel model, double amplitude, bool diffraction_elevation = false) {
    timedomain::ShipSimulationOptions options;
    options.force_model = model;
    options.diffraction_elevation = diffraction_elevation;
    options.time_step = dt;
    options.ramp_time = 5.0 * period;
    options.duration = 35.0 * period;
    const auto series = timedomain::ShipSimulator(ship, memory, {{amplitude, omega, 180.0, 0.0}}, options, &loads).run();
    std::vector<double> moment;
    for (const auto& m : series.moment) moment.push_back(m[0]);
    return std::array<std::complex<double>, 3>{timedomain::first_harmonic(series, 2, omega_e, 10) / amplitude,
                                               timedomain::first_harmonic(series, 4, omega_e, 10) / amplitude,
                                               timedomain::first_harmonic(series.time, moment, omega_e, 10) / amplitude};
  };
  const auto linear = transfer(timedomain::ShipForceModel::linear, 0.01);
  std::vector<double> differences;
  for (double amplitude : {0.03, 0.01, 0.002}) {
    const auto nonlinear = transfer(timedomain::ShipForceModel::nonlinear_hydrostatics_fk, amplitude);
    double worst = 0.0;
    for (int m = 0; m < 3; ++m) worst = std::max(worst, std::abs(nonlinear[m] - linear[m]) / std::abs(linear[m]));
    differences.push_back(worst);
    RecordProperty("difference_at_" + std::to_string(amplitude), std::to_string(worst));
  }
  EXPECT_LT(differences[2], differences[0]);
  EXPECT_LT(differences[2], 0.01);
  // Clipping by the incident + diffracted elevation changes the forces at second order only.
  const auto with_diffraction = transfer(timedomain::ShipForceModel::nonlinear_hydrostatics_fk, 0.002, true);
  double worst = 0.0;
  for (int m = 0; m < 3; ++m) worst = std::max(worst, std::abs(with_diffraction[m] - linear[m]) / std::abs(linear[m]));
  RecordProperty("difference_with_diffraction_elevation_at_0.002", std::to_string(worst));
  EXPECT_LT(worst, 0.01);
}

}  // namespace

namespace {

// Waves higher than the freeboard (Wigley III: depth 1.5 d, freeboard 0.094 m; amplitude 0.12 m
// at the pitch resonance in head seas) put the deck edge under water: the run warns with the
// first time. The recorded wave is the wave the forces saw: ramped like them.
TEST(ShipTimeDomain, DeckImmersionWarnsAndTheRecordedWaveIsTheRampedOne) {
  const auto ship = seastrip::testing::wigley_ship("III", 21, 16, 25);
  const double g = 9.81, length = 3.0, dt = 0.01;
  const auto memory = wigley_memory(ship, 0.0, dt);
  const double omega = std::sqrt(g * 2.0 * pi / (1.25 * length));
  const double period = 2.0 * pi / omega;
  auto options = regular_wave_options(dt, period, 8.0);
  options.force_model = timedomain::ShipForceModel::nonlinear_hydrostatics_fk;
  const timedomain::ShipSimulator steep(ship, memory, {{0.12, omega, 180.0, 0.0}}, options);
  const auto series = steep.run();
  ASSERT_EQ(series.diagnostics.warnings.size(), 1u);
  const auto& deck = series.diagnostics.warnings.front();
  EXPECT_NE(deck.what.find("deck edge went under water"), std::string::npos) << deck.line();
  EXPECT_GT(deck.time, 0.0);  // when it first happened
  EXPECT_GE(deck.count, 1);
  options.force_model = timedomain::ShipForceModel::linear;
  const timedomain::ShipSimulator gentle(ship, memory, {{0.01, omega, 180.0, 0.3}}, options);
  const auto linear = gentle.run();
  EXPECT_TRUE(linear.diagnostics.empty());
  for (std::size_t i = 0; i < linear.time.size(); ++i) {
    const double t = linear.time[i];
    const double ramp = t < options.ramp_time ? 0.5 * (1.0 - std::cos(pi * t / options.ramp_time)) : 1.0;
    ASSERT_NEAR(linear.wave[i], ramp * 0.01 * std::cos(omega * t + 0.3), 1e-12) << "t = " << t;
  }
}

TEST(ShipTimeDomain, ParametricRollOfTheS175InHeadSeas) {
  // Issue 6: parametric roll. S-175 (examples/s175/s175.seaway), GM 1.0 m, at Fn 0 in regular head
  // waves of steepness H/lambda = 1/40 with omega_e = 2 omega_roll (lambda ~ L): from a 2 deg heel
  // the roll grows with the non-linear hydrostatics + Froude-Krylov (the GM varies as crests and
  // troughs pass), decays with linear restoring, and decays when the encounter ratio is 1.3.
  const geometry::Hull hull(io::read_seaway_hull(SEASTRIP_SOURCE_DIR "/examples/s175/s175.seaway"));
  const geometry::LoadingCondition loading{9.5, 0.0};
  const auto h = geometry::compute_hydrostatics(hull, loading, 9.5, 1025.0);
  auto mass = strip::ShipModel::default_mass_properties(hull, loading, h.km_transverse - 1.0, 1025.0);
  mass.roll_gyradius = 0.38 * 25.4;
  mass.pitch_gyradius = mass.yaw_gyradius = 0.24 * 175.0;
  const strip::ShipModel ship(hull, loading, mass, strip::StripOptions{});
  // Roll natural frequency about G with A44(omega) (sway coupling neglected), by iteration.
  double omega_roll = 0.3;
  const double zg = mass.centre_of_gravity.z();
  double b44_g = 0.0;
  for (int i = 0; i < 4; ++i) {
    const auto c = strip::radiation_coefficients(ship, {omega_roll}, 0.0)[0];
    const double a44_g = c.added_mass(3, 3) + 2.0 * zg * c.added_mass(1, 3) + zg * zg * c.added_mass(1, 1);
    b44_g = c.damping(3, 3) + 2.0 * zg * c.damping(1, 3) + zg * zg * c.damping(1, 1);
    omega_roll = std::sqrt(1025.0 * 9.81 * h.volume * 1.0 / (mass.mass * mass.roll_gyradius * mass.roll_gyradius + a44_g));
  }
  const auto viscous = timedomain::ship_quadratic_roll_damping(ship, strip::ShipRollDampingModel{}, omega_roll, 0.0, b44_g);
  const double dt = 0.5 * pi / omega_roll / 50.0;  // 100 steps per encounter period at omega_e = 2 omega_roll
  memory::StripMemoryOptions memory_options;
  memory_options.time_step = 0.5 * dt;
  memory_options.frequencies = 100;
  memory_options.window = 120.0;
  const memory::StripMemory memory(ship, 0.0, memory_options);
  // The model's own roll period, from a free decay (linear, still water, 2 deg heel): the estimate
  // above neglects the sway coupling.
  {
    timedomain::ShipSimulationOptions decay;
    decay.time_step = dt;
    decay.duration = 8.0 * 2.0 * pi / omega_roll;
    decay.roll_linear_damping = viscous.linear;
    decay.roll_quadratic_damping = viscous.quadratic;
    decay.initial_motions(3) = 2.0 * pi / 180.0;
    const auto series = timedomain::ShipSimulator(ship, memory, {{0.0, 0.5, 180.0, 0.0}}, decay).run();
    std::vector<double> up_crossings;
    for (std::size_t i = 1; i < series.time.size(); ++i) {
      const double a = series.motions[i - 1](3), b = series.motions[i](3);
      if (a < 0.0 && b >= 0.0) up_crossings.push_back(series.time[i - 1] + dt * a / (a - b));
    }
    ASSERT_GE(up_crossings.size(), 3u);
    const double period = (up_crossings.back() - up_crossings.front()) / static_cast<double>(up_crossings.size() - 1);
    RecordProperty("roll_period_estimate_s", std::to_string(2.0 * pi / omega_roll));
    RecordProperty("roll_period_decay_s", std::to_string(period));
    omega_roll = 2.0 * pi / period;
  }
  const auto run = [&](double ratio, timedomain::ShipForceModel model) {
    const double omega = ratio * omega_roll;
    const double wave_length = 2.0 * pi * 9.81 / (omega * omega);
    timedomain::ShipSimulationOptions options;
    options.force_model = model;
    options.time_step = dt;
    options.ramp_time = 3.0 * 2.0 * pi / omega;
    options.duration = 45.0 * 2.0 * pi / omega_roll;
    options.roll_linear_damping = viscous.linear;
    options.roll_quadratic_damping = viscous.quadratic;
    options.initial_motions(3) = 2.0 * pi / 180.0;
    timedomain::ShipTimeSeries series;
    try {
      series = timedomain::ShipSimulator(ship, memory, {{wave_length / 80.0, omega, 180.0, 0.0}}, options).run();
    } catch (const NumericalError&) {
      return 90.0;  // capsized: the roll grew without bound
    }
    double largest_late = 0.0;
    for (std::size_t i = 0; i < series.time.size(); ++i) {
      if (series.time[i] > 0.6 * options.duration) largest_late = std::max(largest_late, std::abs(series.motions[i](3)));
    }
    return largest_late * 180.0 / pi;
  };
  // The principal region lies near omega_e = 2 omega_roll; in these steep waves the deck (11 m,
  // the top of the offsets) goes under in the crests and the mean GM in waves drops, which moves
  // the region below 2: scan three ratios.
  double nonlinear = 0.0;
  for (double ratio : {1.75, 1.9, 2.0}) {
    const double roll = run(ratio, timedomain::ShipForceModel::nonlinear_hydrostatics_fk);
    RecordProperty("roll_deg_nonlinear_" + std::to_string(ratio), std::to_string(roll));
    nonlinear = std::max(nonlinear, roll);
  }
  const double linear = run(1.9, timedomain::ShipForceModel::linear);
  const double detuned = run(1.3, timedomain::ShipForceModel::nonlinear_hydrostatics_fk);
  RecordProperty("roll_deg_linear_1.9", std::to_string(linear));
  RecordProperty("roll_deg_detuned_1.3", std::to_string(detuned));
  EXPECT_GT(nonlinear, 6.0);  // grew from 2 deg
  EXPECT_LT(linear, 2.0);
  EXPECT_LT(detuned, 2.0);
}

}  // namespace

namespace {

TEST(ShipTimeDomain, IrregularHeadSeaStatisticsMatchTheResponseSpectrum) {
  // Issue 6: irregular waves (equal-area JONSWAP discretisation, seeded) in the linear limit: the
  // significant amplitudes of heave and pitch of a 1500 s record at Fn 0.2 agree with the
  // frequency-domain response spectra (strip::evaluate_sea_states) within 5 %.
  const auto ship = seastrip::testing::wigley_ship("III", 21, 16, 25);
  const double g = 9.81, length = 3.0, dt = 0.02;
  const double speed = 0.2 * std::sqrt(g * length);
  const auto memory = wigley_memory(ship, speed, dt);
  strip::SeaState sea;
  sea.name = "head";
  sea.speed = speed;
  sea.spectrum.significant_height = 0.05;
  sea.spectrum.peak_period = 1.4;
  sea.spectrum.mean_direction_deg = 180.0;
  const double wp = 2.0 * pi / sea.spectrum.peak_period;
  std::vector<double> omegas;
  for (int i = 0; i < 100; ++i) omegas.push_back(0.4 * wp + 2.6 * wp * i / 99.0);
  strip::ShipRollDampingModel none;
  none.kind = strip::ShipRollDampingModel::Kind::none;
  const auto fd = strip::evaluate_sea_states(ship, {sea}, omegas, none)[0];
  std::vector<timedomain::ShipWave> waves;
  for (const auto& c : waves::equal_area_components(sea.spectrum, 0.4 * wp, 3.0 * wp, 120, 2026)) {
    waves.push_back({c.amplitude, c.omega, c.heading_deg, c.phase});
  }
  timedomain::ShipSimulationOptions options;
  options.time_step = dt;
  options.ramp_time = 20.0;
  options.duration = 1550.0;
  // Course keeping (yaw spring and damper, an autopilot): without it the Munk moment makes yaw
  // drift away over a long run at speed. Heave and pitch do not couple to yaw on this hull.
  options.external.stiffness(5, 5) = std::abs(memory.infinite().stiffness(5, 5)) + 50.0;  // net +50 N m/rad
  options.external.damping(5, 5) = 20.0;
  const auto series = timedomain::ShipSimulator(ship, memory, waves, options).run();
  for (int mode : {2, 4}) {
    double mean = 0.0, variance = 0.0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < series.time.size(); ++i) {
      if (series.time[i] < 50.0) continue;
      mean += series.motions[i](mode);
      ++count;
    }
    mean /= static_cast<double>(count);
    for (std::size_t i = 0; i < series.time.size(); ++i) {
      if (series.time[i] >= 50.0) variance += std::pow(series.motions[i](mode) - mean, 2);
    }
    variance /= static_cast<double>(count);
    const double td = 2.0 * std::sqrt(variance);
    const double reference = fd.responses[static_cast<std::size_t>(mode)].significant_amplitude();
    RecordProperty(mode == 2 ? "heave_td_over_fd" : "pitch_td_over_fd", std::to_string(td / reference));
    EXPECT_NEAR(td / reference, 1.0, 0.05) << "mode " << mode + 1;
  }
}

}  // namespace

namespace {

std::vector<double> column(const std::vector<std::vector<double>>& records, std::size_t cut) {
  std::vector<double> out;
  for (const auto& r : records) out.push_back(r[cut]);
  return out;
}

TEST(ShipTimeDomain, VerticalLoadsEqualStripTheoryInTheLinearLimit) {
  // Issue 6 deliverable 5: the vertical shear force and bending moment at midship and at L/4
  // forward from the time domain (sections' memory with the momentum flux through the cut, linear
  // diffraction with its speed terms) equal the frequency-domain loads (strip::vertical_load_raos)
  // in head seas at Fn 0 and 0.2, within 3 % and 3 deg of each load's amplitude.
  const auto ship = seastrip::testing::wigley_ship("III", 21, 16, 25);
  const double g = 9.81, length = 3.0, dt = 0.01;
  const strip::VerticalLoadModel loads(ship, strip::MassDistribution::matching(ship), {{"midship", 0.0}, {"L/4", 0.25 * length}});
  double worst = 0.0;
  for (double froude : {0.0, 0.2}) {
    const double speed = froude * std::sqrt(g * length);
    const auto memory = wigley_memory(ship, speed, dt);
    for (double ratio : {1.0, 1.5}) {
      const double omega = std::sqrt(g * 2.0 * pi / (ratio * length));
      const auto fd_results = strip::solve_conditions(ship, {{speed, 180.0, omega}}, {}, {});
      const auto fd = strip::vertical_load_raos(ship, loads, fd_results)[0];
      const double omega_e = fd_results[0].encounter_frequency;
      const double period = 2.0 * pi / omega_e;
      auto options = regular_wave_options(dt, period, 35.0);
      const auto series = timedomain::ShipSimulator(ship, memory, {{0.01, omega, 180.0, 0.0}}, options, &loads).run();
      ASSERT_EQ(series.shear.size(), series.time.size());
      for (std::size_t c = 0; c < 2; ++c) {
        for (int which = 0; which < 2; ++which) {
          const auto record = column(which == 0 ? series.shear : series.moment, c);
          const auto td = timedomain::first_harmonic(series.time, record, omega_e, 10) / 0.01;
          const auto reference = which == 0 ? fd.shear[c] : fd.moment[c];
          SCOPED_TRACE(::testing::Message() << "Fn " << froude << " lambda/L " << ratio << (which == 0 ? " shear " : " moment ")
                                            << c << " TD " << std::abs(td) << " FD " << std::abs(reference));
          worst = std::max(worst, expect_matches(td, reference, 0.03, 3.0));
        }
      }
    }
  }
  RecordProperty("worst_load_amplitude_error", std::to_string(worst));
}

}  // namespace

namespace {

TEST(ShipTimeDomain, StateSpaceEngineEqualsStripTheoryAtSpeed) {
  // Issue 6 deliverable 1 (both radiation engines): with K_v, K_d realised as state-space
  // systems the time domain still gives the strip-theory heave and pitch at Fn 0.2 (2 %, 3 deg),
  // and agrees with the convolution engine.
  const auto ship = seastrip::testing::wigley_ship("III", 21, 16, 25);
  const double g = 9.81, length = 3.0, dt = 0.01;
  const double speed = 0.2 * std::sqrt(g * length);
  const auto memory = wigley_memory(ship, speed, dt);
  strip::ShipRollDampingModel none;
  none.kind = strip::ShipRollDampingModel::Kind::none;
  double worst = 0.0;
  for (double ratio : {1.0, 1.25, 1.5}) {
    const double omega = std::sqrt(g * 2.0 * pi / (ratio * length));
    const auto fd = strip::solve_conditions(ship, {{speed, 180.0, omega}}, none, {})[0];
    const double period = 2.0 * pi / fd.encounter_frequency;
    auto options = regular_wave_options(dt, period, 40.0);
    options.engine = timedomain::RadiationEngine::state_space;
    const auto series = timedomain::ShipSimulator(ship, memory, {{0.01, omega, 180.0, 0.0}}, options).run();
    options.engine = timedomain::RadiationEngine::convolution;
    const auto reference_series = timedomain::ShipSimulator(ship, memory, {{0.01, omega, 180.0, 0.0}}, options).run();
    for (int mode : {2, 4}) {
      const auto td = timedomain::first_harmonic(series, mode, fd.encounter_frequency, 10) / 0.01;
      const auto convolution = timedomain::first_harmonic(reference_series, mode, fd.encounter_frequency, 10) / 0.01;
      SCOPED_TRACE(::testing::Message() << "lambda/L " << ratio << " mode " << mode + 1 << " state space " << std::abs(td)
                                        << " convolution " << std::abs(convolution) << " FD " << std::abs(fd.motions(mode)));
      worst = std::max(worst, expect_matches(td, fd.motions(mode), 0.02, 3.0));
      EXPECT_NEAR(std::abs(td - convolution) / std::abs(convolution), 0.0, 0.01);
    }
  }
  RecordProperty("worst_amplitude_error", std::to_string(worst));
}

}  // namespace

namespace {

// The integrators' common case: Wigley III, Fn 0.2, lambda/L 1.25, H/lambda 1/40, exact wetted
// hull, dt = T_e/100.
struct NonlinearWigleyCase {
  strip::ShipModel ship = seastrip::testing::wigley_ship("III", 21, 16, 25);
  double g = 9.81, length = 3.0, dt = 0.01;
  double speed = 0.2 * std::sqrt(g * length);
  memory::StripMemory memory = wigley_memory(ship, speed, dt);
  double omega = std::sqrt(g * 2.0 * pi / (1.25 * length));
  double omega_e = strip::encounter_frequency(omega, speed, 180.0);
  double amplitude = 1.25 * length / 80.0;
  [[nodiscard]] timedomain::ShipSimulationOptions options() const {
    auto o = regular_wave_options(dt, 2.0 * pi / omega_e, 30.0);
    o.force_model = timedomain::ShipForceModel::nonlinear_hydrostatics_fk;
    return o;
  }
  [[nodiscard]] timedomain::ShipTimeSeries run(const timedomain::ShipSimulationOptions& o) const {
    return timedomain::ShipSimulator(ship, memory, {{amplitude, omega, 180.0, 0.0}}, o).run();
  }
  /// The worst relative difference of the heave and pitch first harmonics of two runs.
  [[nodiscard]] double difference(const timedomain::ShipTimeSeries& a, const timedomain::ShipTimeSeries& b) const {
    double worst = 0.0;
    for (int mode : {2, 4}) {
      const auto x = timedomain::first_harmonic(a, mode, omega_e, 10);
      const auto y = timedomain::first_harmonic(b, mode, omega_e, 10);
      worst = std::max(worst, std::abs(x - y) / std::abs(x));
    }
    return worst;
  }
};

TEST(ShipTimeDomain, Abm4AndRk4GiveTheSameNonlinearResponseAndAbm4RefusesAnUnstableStep) {
  // Integrator: the ABM4 predictor-corrector (default, two force evaluations per step) and
  // RK4 (four) are both fourth order, so at dt = T_e/100 their steady non-linear responses agree
  // far below the model's own errors. A step beyond ABM4's stability region (|lambda| dt > 0.8
  // for the heave and pitch natural frequencies) is refused with the remedy instead of diverging.
  const NonlinearWigleyCase c;
  auto options = c.options();
  const auto abm4 = c.run(options);
  options.integrator = timedomain::Integrator::rk4;
  const double worst = c.difference(c.run(options), abm4);
  EXPECT_LT(worst, 1e-3);
  RecordProperty("abm4_minus_rk4_relative", std::to_string(worst));

  const double long_step = 0.5;  // heave period of the model ~1 s: |lambda| dt ~ 3
  const auto coarse_memory = wigley_memory(c.ship, c.speed, long_step);
  auto coarse = regular_wave_options(long_step, 2.0 * pi / c.omega_e, 30.0);
  try {
    (void)timedomain::ShipSimulator(c.ship, coarse_memory, {{c.amplitude, c.omega, 180.0, 0.0}}, coarse);
    ADD_FAILURE() << "a time step beyond ABM4's stability region was accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("ABM4"), std::string::npos) << message;
    EXPECT_NE(message.find("rk4"), std::string::npos) << message;
  }
  coarse.integrator = timedomain::Integrator::rk4;  // RK4 makes no such check
  EXPECT_NO_THROW((void)timedomain::ShipSimulator(c.ship, coarse_memory, {{c.amplitude, c.omega, 180.0, 0.0}}, coarse));
}

TEST(ShipTimeDomain, TheAdaptiveIntegratorAgreesWithAbm4WithTheStateSpaceMemory) {
  // The ship runs on the same core as the section, so it has the adaptive Dormand-Prince
  // integrator too (with the state-space memory: the convolution's history lives on the step
  // grid, and is refused). Same non-linear Wigley III case as above: the first harmonics agree
  // with ABM4's far below the model's own errors.
  const NonlinearWigleyCase c;
  auto options = c.options();
  options.engine = timedomain::RadiationEngine::state_space;
  const auto abm4 = c.run(options);
  options.integrator = timedomain::Integrator::adaptive;
  const auto adaptive = c.run(options);
  ASSERT_EQ(adaptive.time.size(), abm4.time.size());
  const double worst = c.difference(abm4, adaptive);
  EXPECT_LT(worst, 1e-3);
  std::printf("  adaptive vs ABM4 (state space), worst first harmonic: %.2e\n", worst);
  RecordProperty("adaptive_minus_abm4_relative", std::to_string(worst));
  options.engine = timedomain::RadiationEngine::convolution;
  EXPECT_THROW((void)c.run(options), InputError);
}

}  // namespace

namespace {

// Water 1.5 draughts deep (h = 0.28 m), zero speed: the memory from the finite-depth sections and
// the finite-depth excitation, the linear model with the convolution engine, heave and pitch within
// the deep-water test's 2 % and 3 deg. At Fn 0.2 the same run gave pitch 4.5-5.3 % and 4.7 deg off
// and an unstable roll at lambda/L = 2, so the time domain refuses speed in finite depth (as it
// refuses the exact-surface Froude-Krylov pressure and the state-space fit there).
TEST(ShipTimeDomain, EqualsStripTheoryInFiniteDepthAtZeroSpeed) {
  const double g = 9.81, length = 3.0, depth = 1.5 * 0.1875, dt = 0.01;
  const auto ship = seastrip::testing::wigley_ship("III", 21, 16, 25, depth);
  strip::ShipRollDampingModel none;
  none.kind = strip::ShipRollDampingModel::Kind::none;
  double worst_amplitude = 0.0;
  double worst_state_space = 0.0;
  const auto memory = wigley_memory(ship, 0.0, dt);
  for (double ratio : {1.0, 1.5, 2.0}) {
    const double omega = waves::wave_frequency(2.0 * pi / (ratio * length), depth, g);
    const auto fd = strip::solve_conditions(ship, {{0.0, 180.0, omega}}, none, {})[0];
    const double period = 2.0 * pi / fd.encounter_frequency;
    for (auto engine : {timedomain::RadiationEngine::convolution, timedomain::RadiationEngine::state_space}) {
      auto options = regular_wave_options(dt, period, 40.0);
      options.force_model = timedomain::ShipForceModel::linear;
      options.engine = engine;
      const timedomain::ShipSimulator simulator(ship, memory, {{0.01, omega, 180.0, 0.0}}, options);
      const auto series = simulator.run();
      for (int mode : {2, 4}) {
        const auto td = timedomain::first_harmonic(series, mode, fd.encounter_frequency, 10) / 0.01;
        SCOPED_TRACE(::testing::Message() << "h/T 1.5 lambda/L " << ratio << " mode " << mode + 1 << " engine "
                                          << seastrip::to_string(engine));
        const double error = expect_matches(td, fd.motions(mode), 0.02, 3.0);
        double& worst = engine == timedomain::RadiationEngine::convolution ? worst_amplitude : worst_state_space;
        worst = std::max(worst, error);
      }
    }
  }
  std::printf("Wigley III at h/T = 1.5, Fn 0: TD against strip theory within %.2f %% (convolution), %.2f %% (state space)\n",
              100.0 * worst_amplitude, 100.0 * worst_state_space);
  auto options = regular_wave_options(dt, 1.0, 10.0);
  options.force_model = timedomain::ShipForceModel::linear;
  EXPECT_THROW(timedomain::ShipSimulator(ship, wigley_memory(ship, 0.5, dt), {{0.01, 4.0, 180.0, 0.0}}, options), InputError);
}

// The exact-surface Froude-Krylov pressure in finite depth, cosh k(z + h) / cosh k h over the
// wetted hull: as the wave amplitude vanishes the non-linear hydrostatics + Froude-Krylov model
// tends to the linear model's heave and pitch (h/T 1.5, where kh is 0.5-0.8 and e^{k z} would be
// 20 % low at the keel). The difference is of first order in the amplitude (0.27-0.43 % at 1 mm,
// four times that at 4 mm: the shallow water's non-linearity, about twice deep water's).
TEST(ShipTimeDomain, NonlinearForcesTendToTheLinearModelInFiniteDepth) {
  const double g = 9.81, length = 3.0, depth = 1.5 * 0.1875, dt = 0.01;
  const auto ship = seastrip::testing::wigley_ship("III", 21, 16, 25, depth);
  const auto memory = wigley_memory(ship, 0.0, dt);
  double worst = 0.0;
  for (double ratio : {1.25, 2.0}) {
    const double omega = waves::wave_frequency(2.0 * pi / (ratio * length), depth, g);
    const double period = 2.0 * pi / omega;
    const auto transfer = [&](timedomain::ShipForceModel model, double amplitude) {
      auto options = regular_wave_options(dt, period, 35.0);
      options.force_model = model;
      const auto series = timedomain::ShipSimulator(ship, memory, {{amplitude, omega, 180.0, 0.0}}, options).run();
      return std::array<std::complex<double>, 2>{timedomain::first_harmonic(series, 2, omega, 10) / amplitude,
                                                 timedomain::first_harmonic(series, 4, omega, 10) / amplitude};
    };
    const auto linear = transfer(timedomain::ShipForceModel::linear, 0.01);
    const auto large = transfer(timedomain::ShipForceModel::nonlinear_hydrostatics_fk, 0.004);
    const auto small = transfer(timedomain::ShipForceModel::nonlinear_hydrostatics_fk, 0.001);
    for (int m = 0; m < 2; ++m) {
      const double at_large = std::abs(large[m] - linear[m]) / std::abs(linear[m]);
      const double at_small = std::abs(small[m] - linear[m]) / std::abs(linear[m]);
      SCOPED_TRACE(::testing::Message() << "lambda/L " << ratio << " mode " << 2 * m + 3);
      EXPECT_LT(at_small, 0.005);
      EXPECT_LT(at_small, 0.35 * at_large);  // first order in the amplitude: 1/4
      worst = std::max(worst, at_small);
    }
  }
  std::printf("Wigley III at h/T = 1.5: non-linear (zeta 1 mm) against linear within %.2f %%\n", 100.0 * worst);
}

}  // namespace
