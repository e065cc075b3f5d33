// Cost per time step of the 2D Cummins simulation of the thesis triangle (dt = T/60 at
// omega = 6.3 rad/s, K cut-off 13 s = 780 history nodes): (a) linear restoring + direct
// convolution, (b) linear + state space, (c) non-linear restoring and Froude-Krylov over the
// exact wetted section (convolution, radiated elevation included); plus the real-time factor of
// an irregular sea (200 components, state space). Ratios against BM_WettedSectionForces (one
// clipping and pressure integration, the non-linear kernel) in scripts/bench.sh.
#include <benchmark/benchmark.h>

#include <memory>

#include "seastrip/timedomain/simulation.hpp"

namespace {

using namespace seastrip;

struct Triangle {
  geometry::Section section = [] {
    geometry::SectionInput input;
    input.symmetric_half = true;
    input.points = {{0.1465, 0.0}, {0.0, -0.1465}};
    return geometry::Section(input);
  }();
  motions2d::SectionBody body = motions2d::SectionBody::freely_floating(section.properties(), 1000.0, -0.04, 0.157);
  timedomain::SectionHydrodynamics hydro = [this] {
    bem2d::SolverOptions options;
    options.water_density = 1000.0;
    return timedomain::prepare_hydrodynamics(section, body.centre_of_gravity, options, 90.0, true);
  }();
};

const Triangle& triangle() {
  static const auto instance = std::make_unique<Triangle>();
  return *instance;
}

void BM_WettedSectionForces(benchmark::State& state) {
  const auto& t = triangle();
  const timedomain::WettedSection wetted(t.section, t.body.centre_of_gravity, 0.15);
  const std::vector<timedomain::PressureComponent> wave{{0.02, 4.0, 0.3, 1.0, 4.0}};
  double roll = 0.1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(wetted.forces({0.001, 0.002, roll}, {-0.16, 0.01, 0.16, -0.01}, 1000.0, 9.81, wave));
    roll += 1e-9;
  }
}
BENCHMARK(BM_WettedSectionForces);

void run_steps(benchmark::State& state, timedomain::SimulationOptions options) {
  const auto& t = triangle();
  const double omega = 6.3;
  options.time_step = 2.0 * 3.141592653589793 / omega / 60.0;
  options.duration = 600 * *options.time_step;
  long steps = 0;
  for (auto _ : state) {
    timedomain::Simulator simulator(t.section, t.body, t.hydro, {{0.02, omega, 0.0}}, options, 1000.0, 9.81);
    const auto series = simulator.run();
    steps += series.steps;
    benchmark::DoNotOptimize(series.motion.back());
  }
  state.counters["steps"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kAvgIterations);
}

void BM_StepLinearConvolution(benchmark::State& state) { run_steps(state, {}); }
BENCHMARK(BM_StepLinearConvolution)->Unit(benchmark::kMillisecond);

void BM_StepLinearStateSpace(benchmark::State& state) {
  timedomain::SimulationOptions options;
  options.engine = timedomain::RadiationEngine::state_space;
  run_steps(state, options);
}
BENCHMARK(BM_StepLinearStateSpace)->Unit(benchmark::kMillisecond);

void BM_StepNonlinear(benchmark::State& state) {
  timedomain::SimulationOptions options;
  options.restoring = timedomain::RestoringModel::nonlinear;
  options.nonlinear_froude_krylov = true;
  options.sway_stiffness = 40.0;
  run_steps(state, options);
}
BENCHMARK(BM_StepNonlinear)->Unit(benchmark::kMillisecond);

void BM_IrregularRealTimeFactor(benchmark::State& state) {
  // 60 s of a JONSWAP sea (Hs 3 cm, Tp 1.25 s, 200 components), state space, dt 0.01 s.
  const auto& t = triangle();
  const auto waves = waves::discretise([](double w) { return waves::jonswap(w, 0.03, 1.25); }, 2.5, 14.0, 200, 7);
  timedomain::SimulationOptions options;
  options.engine = timedomain::RadiationEngine::state_space;
  options.time_step = 0.01;
  options.duration = 60.0;
  double simulated = 0.0;
  for (auto _ : state) {
    timedomain::Simulator simulator(t.section, t.body, t.hydro, waves, options, 1000.0, 9.81);
    benchmark::DoNotOptimize(simulator.run().motion.back());
    simulated += *options.duration;
  }
  state.counters["simulated_s_per_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_IrregularRealTimeFactor)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
