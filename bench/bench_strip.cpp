// Cost of the strip-theory RAO set of issue 4: the S-175 (25 stations from the SEAWAY offsets),
// 60 wave frequencies, 7 headings, 3 speeds (1260 conditions), end to end from the offsets file,
// and split into the section hydrodynamics and the rest (assembly, excitation, 6x6 motions with
// the Ikeda iteration). Baseline: one 2D section frequency of the midship section with the same
// panels (BM_MidshipSectionFrequency). The end-to-end runs use every OpenMP thread (the target is
// on 2 cores); the baseline is single-threaded.
#include <benchmark/benchmark.h>

#include <cmath>

#include "seastrip/io/hull_files.hpp"
#include "seastrip/strip/seakeeping.hpp"

namespace {

using namespace seastrip;

const char* const s175_path = SEASTRIP_SOURCE_DIR "/examples/s175/s175.seaway";

strip::ShipModel build_s175() {
  const geometry::Hull hull(io::read_seaway_hull(s175_path));
  const geometry::LoadingCondition loading{9.5, 0.0};
  auto mass = strip::ShipModel::default_mass_properties(hull, loading, 9.54, 1025.0);
  mass.roll_gyradius = 9.652;
  mass.pitch_gyradius = mass.yaw_gyradius = 42.0;
  return strip::ShipModel(hull, loading, mass, strip::StripOptions{});
}

std::vector<strip::WaveCondition> conditions() {
  std::vector<strip::WaveCondition> c;
  for (double fn : {0.0, 0.15, 0.25}) {
    for (double heading : {180.0, 150.0, 120.0, 90.0, 60.0, 30.0, 0.0}) {
      for (int i = 0; i < 60; ++i) c.push_back({fn * std::sqrt(9.81 * 175.0), heading, 0.2 + 1.1 * i / 59.0});
    }
  }
  return c;
}

strip::RollLinearisation linearisation() {
  strip::RollLinearisation lin;
  lin.wave_amplitude = 1.0;  // iterate the Ikeda roll damping in 1 m waves
  return lin;
}

void BM_MidshipSectionFrequency(benchmark::State& state) {
  const auto ship = build_s175();
  const auto& mid = ship.stations()[ship.stations().size() / 2];
  double omega = 0.6;
  for (auto _ : state) {
    benchmark::DoNotOptimize(mid.solver->solve({omega, {180.0}, {}, {}}));
    omega += 1e-6;
  }
}
BENCHMARK(BM_MidshipSectionFrequency)->Unit(benchmark::kMillisecond);

void BM_S175FullRaoSet(benchmark::State& state) {
  const auto c = conditions();
  for (auto _ : state) {
    const auto ship = build_s175();
    benchmark::DoNotOptimize(strip::solve_conditions(ship, c, {}, linearisation()));
  }
  state.counters["conditions"] = static_cast<double>(c.size());
}
BENCHMARK(BM_S175FullRaoSet)->Unit(benchmark::kMillisecond)->UseRealTime();

// Issue 15's set: 4 Froude numbers x 7 headings x 51 frequencies (1428 conditions), the same
// ship and roll iteration, end to end (target 0.3 s on one core: OMP_NUM_THREADS=1).
void BM_S175Issue15RaoSet(benchmark::State& state) {
  std::vector<strip::WaveCondition> c;
  for (double fn : {0.0, 0.1, 0.2, 0.3}) {
    for (double heading : {180.0, 150.0, 120.0, 90.0, 60.0, 30.0, 0.0}) {
      for (int i = 0; i < 51; ++i) c.push_back({fn * std::sqrt(9.81 * 175.0), heading, 0.2 + 1.1 * i / 50.0});
    }
  }
  for (auto _ : state) {
    const auto ship = build_s175();
    benchmark::DoNotOptimize(strip::solve_conditions(ship, c, {}, linearisation()));
  }
  state.counters["conditions"] = static_cast<double>(c.size());
}
BENCHMARK(BM_S175Issue15RaoSet)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_S175SectionHydrodynamics(benchmark::State& state) {
  const auto ship = build_s175();
  const auto c = conditions();
  for (auto _ : state) benchmark::DoNotOptimize(strip::compute_hydrodynamics(ship, c));
}
BENCHMARK(BM_S175SectionHydrodynamics)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_S175MotionsAndRollIteration(benchmark::State& state) {
  const auto ship = build_s175();
  const auto hydrodynamics = strip::compute_hydrodynamics(ship, conditions());
  for (auto _ : state) {
    auto results = hydrodynamics;
    strip::solve_motions(ship, results, {}, linearisation());
    benchmark::DoNotOptimize(results);
  }
}
BENCHMARK(BM_S175MotionsAndRollIteration)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_S175ShipModelFromOffsets(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(build_s175());
}
BENCHMARK(BM_S175ShipModelFromOffsets)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
