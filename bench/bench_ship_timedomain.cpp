// Cost of the ship time domain (issue 6): the README's main example exactly as `seastrip
// simulate` runs it (BM_MainExample, the real-time target); steps of the S-175 as given
// in the offsets (11 m deck, 25 stations, 24 immersed) at Fn 0.2, dt = T_e / 100 (default ABM4
// integrator), linear and with the non-linear hydrostatics + Froude-Krylov over the exact wetted
// hull, in a regular head wave (BM_S175Steps) and in the main example's sea (JONSWAP Hs 4 m,
// Tp 10 s, 100 components; BM_S175Irregular, with and without the tabulated depth profiles); and
// how the wetted-hull forces grow with the number of stations (Wigley III, 11 / 21 / 41
// stations). Each with the convolution and the state-space radiation engine. Baseline:
// BM_WettedHullForces/21 (one evaluation of the non-linear forces of the 21-station Wigley).
// Run on one core (OMP_NUM_THREADS=1).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "../tests/support/wigley.hpp"
#include "seastrip/io/hull_files.hpp"
#include "seastrip/io/ship_case.hpp"
#include "seastrip/timedomain/ship_simulation.hpp"
#include "seastrip/waves/spectrum.hpp"

namespace {

using namespace seastrip;

void BM_WettedHullForces(benchmark::State& state) {
  const auto ship = seastrip::testing::wigley_ship("III", static_cast<int>(state.range(0)), 16, 25);
  const timedomain::ShipWettedHull hull(ship);
  strip::Vector6 eta = strip::Vector6::Zero();
  eta(2) = 0.01;
  eta(4) = 0.01;
  const std::vector<timedomain::IncidentComponent> waves{{0.02, 2.0 * pi / 3.0, -1.0, 0.0, 0.3}};
  for (auto _ : state) {
    benchmark::DoNotOptimize(hull.forces(eta, waves, true));
    eta(2) += 1e-9;
  }
}
BENCHMARK(BM_WettedHullForces)->Arg(11)->Arg(21)->Arg(41);

struct S175 {
  std::unique_ptr<strip::ShipModel> ship;
  std::unique_ptr<memory::StripMemory> memory;
  double omega = 0.0, period = 0.0;
};

const S175& s175() {
  static const S175 data = [] {
    S175 d;
    const geometry::Hull hull(io::read_seaway_hull(SEASTRIP_SOURCE_DIR "/examples/s175/s175.seaway"));
    const geometry::LoadingCondition loading{9.5, 0.0};
    auto mass = strip::ShipModel::default_mass_properties(hull, loading, 9.54, 1025.0);
    mass.roll_gyradius = 9.652;
    mass.pitch_gyradius = mass.yaw_gyradius = 42.0;
    d.ship = std::make_unique<strip::ShipModel>(hull, loading, mass, strip::StripOptions{});
    const double speed = 0.2 * std::sqrt(9.81 * 175.0);
    d.omega = std::sqrt(9.81 * 2.0 * pi / 175.0);  // lambda = L
    d.period = 2.0 * pi / strip::encounter_frequency(d.omega, speed, 180.0);
    memory::StripMemoryOptions options;
    options.time_step = 0.5 * d.period / 100.0;  // dt = T_e / 100
    options.frequencies = 100;
    options.window = 60.0;
    d.memory = std::make_unique<memory::StripMemory>(*d.ship, speed, options);
    return d;
  }();
  return data;
}

void BM_S175Steps(benchmark::State& state) {
  const auto& d = s175();
  timedomain::ShipSimulationOptions options;
  options.force_model = state.range(0) == 0 ? timedomain::ShipForceModel::linear
                                            : timedomain::ShipForceModel::nonlinear_hydrostatics_fk;
  options.time_step = d.period / 100.0;
  options.engine = state.range(1) == 0 ? timedomain::RadiationEngine::convolution : timedomain::RadiationEngine::state_space;
  const int steps = 1200;  // 12 encounter periods, past the memory window
  options.duration = steps * options.time_step;
  const timedomain::ShipSimulator simulator(*d.ship, *d.memory, {{1.0, d.omega, 180.0, 0.0}}, options);
  for (auto _ : state) benchmark::DoNotOptimize(simulator.run());
  state.counters["steps"] = steps;
  state.counters["simulated_s_per_s"] = benchmark::Counter(options.duration, benchmark::Counter::kIsIterationInvariantRate);
}
// Args: force model (0 linear, 1 non-linear), radiation engine (0 convolution, 1 state space).
BENCHMARK(BM_S175Steps)->Args({0, 0})->Args({0, 1})->Args({1, 0})->Args({1, 1})->Unit(benchmark::kMillisecond);

// The main example's sea (examples/s175/simulate_irregular.toml): 100 equal-area components;
// arg 0 linear, 1 non-linear tabulated (as the simulator runs it), 2 non-linear with 7 components
// (below the tabulation threshold: every vertex exact), for the per-component cost.
void BM_S175Irregular(benchmark::State& state) {
  const auto& d = s175();
  waves::SeaSpectrum sea;
  sea.significant_height = 4.0;
  sea.peak_period = 10.0;
  const double wp = 2.0 * pi / sea.peak_period;
  const int count = state.range(0) == 2 ? 7 : 100;
  std::vector<timedomain::ShipWave> waves;
  for (const auto& c : waves::equal_area_components(sea, 0.3 * wp, 4.0 * wp, count, 2026)) {
    waves.push_back({c.amplitude, c.omega, c.heading_deg, c.phase});
  }
  timedomain::ShipSimulationOptions options;
  options.force_model = state.range(0) == 0 ? timedomain::ShipForceModel::linear
                                            : timedomain::ShipForceModel::nonlinear_hydrostatics_fk;
  options.time_step = d.period / 100.0;  // the memory's sampling (T_e of lambda = L)
  const int steps = 1200;
  options.duration = steps * options.time_step;
  options.ramp_time = 20.0;
  options.engine = state.range(1) == 0 ? timedomain::RadiationEngine::convolution : timedomain::RadiationEngine::state_space;
  const timedomain::ShipSimulator simulator(*d.ship, *d.memory, waves, options);
  for (auto _ : state) benchmark::DoNotOptimize(simulator.run());
  state.counters["components"] = count;
  state.counters["steps"] = steps;
  state.counters["simulated_s_per_s"] = benchmark::Counter(options.duration, benchmark::Counter::kIsIterationInvariantRate);
}
// Args: 0 linear / 1 non-linear tabulated / 2 non-linear 7 components; engine as above.
BENCHMARK(BM_S175Irregular)->Args({0, 1})->Args({1, 0})->Args({1, 1})->Args({2, 1})->Unit(benchmark::kMillisecond);

// The README's main example exactly as `seastrip simulate` runs it (examples/s175/
// simulate_irregular.toml through scenario::prepare_simulation: S-175 with the 15.4 m deck,
// Fn 0.2, JONSWAP Hs 4 m Tp 10 s, 100 components, dt = T_p,e / 100, the default 25 sqrt(L/g)
// memory window, Ikeda roll damping, course keeping, loads at three cuts), 300 s per iteration;
// the setup (sections' memory) outside the timing. Args: integrator (0 ABM4, the default;
// 1 RK4), radiation engine (0 convolution, the default; 1 state space).
const scenario::PreparedShipSimulation& main_example() {
  static const scenario::PreparedShipSimulation prepared =
      scenario::prepare_simulation(io::read_ship_case(SEASTRIP_SOURCE_DIR "/examples/s175/simulate_irregular.toml").scenario);
  return prepared;
}

void BM_MainExample(benchmark::State& state) {
  const auto& d = main_example();
  auto options = d.options;
  options.integrator = state.range(0) == 0 ? timedomain::Integrator::abm4 : timedomain::Integrator::rk4;
  options.engine = state.range(1) == 0 ? timedomain::RadiationEngine::convolution : timedomain::RadiationEngine::state_space;
  const timedomain::ShipSimulator simulator(*d.ship.model, *d.memory, d.waves, options, d.loads ? &*d.loads : nullptr);
  for (auto _ : state) benchmark::DoNotOptimize(simulator.run());
  const double steps = std::ceil(options.duration / options.time_step);
  state.counters["steps"] = steps;
  state.counters["time_step_s"] = options.time_step;
  state.counters["simulated_s_per_s"] = benchmark::Counter(options.duration, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["us_per_step"] = benchmark::Counter(steps * 1e-6, benchmark::Counter::kIsIterationInvariantRate |
                                                                       benchmark::Counter::kInvert);
}
BENCHMARK(BM_MainExample)->Args({0, 0})->Args({1, 0})->Args({0, 1})->Unit(benchmark::kMillisecond);

// What the main example costs before its first step (issue 15: set-up should cost less than the
// steps): the case's whole preparation (hull, hydrostatics, the 24 sections' radiation memory of
// 200 frequencies each, waves, loads), and the simulator's own set-up (the 100 components'
// exciting forces). Run on one core and on all (the memory's stations run in parallel).
void BM_MainExamplePreparation(benchmark::State& state) {
  const auto input = io::read_ship_case(SEASTRIP_SOURCE_DIR "/examples/s175/simulate_irregular.toml").scenario;
  for (auto _ : state) benchmark::DoNotOptimize(scenario::prepare_simulation(input));
}
BENCHMARK(BM_MainExamplePreparation)->Unit(benchmark::kMillisecond)->UseRealTime();

// The S-175's radiation memory alone (issue 15: <= 0.5 s), as the main example builds it: its 24
// sections' 200 frequencies each, their K(t) and Kramers-Kronig reports, the ship's kernels.
void BM_S175RadiationMemory(benchmark::State& state) {
  const auto& d = main_example();
  memory::StripMemoryOptions options;
  options.time_step = d.memory->time_step();
  // The main example's kernel length: StripMemory takes ceil(window / dt) + 1 samples, so half a
  // step less than (samples - 1) steps gives its count without rounding in the way.
  options.window = d.memory->time_step() * (static_cast<double>(d.memory->samples()) - 1.5);
  if (memory::StripMemory(*d.ship.model, d.speed, options).samples() != d.memory->samples()) {
    state.SkipWithError("the rebuilt memory's sample count differs from the main example's");
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(memory::StripMemory(*d.ship.model, d.speed, options));
  state.counters["sections"] = static_cast<double>(d.ship.model->stations().size());
}
BENCHMARK(BM_S175RadiationMemory)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_MainExampleSimulatorSetUp(benchmark::State& state) {
  const auto& d = main_example();
  for (auto _ : state) {
    const timedomain::ShipSimulator simulator(*d.ship.model, *d.memory, d.waves, d.options, d.loads ? &*d.loads : nullptr);
    benchmark::DoNotOptimize(&simulator);
  }
}
BENCHMARK(BM_MainExampleSimulatorSetUp)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
