// Cost of the frequency-domain motions of a section with Ikeda's equivalent-linear roll damping,
// against the BEM solution of the same frequency (the baseline, run in the same process): the
// linearisation should cost a small fraction of one BEM frequency. scripts/bench.sh prints ratios.
#include <benchmark/benchmark.h>

#include "seastrip/motions2d/beam_sea_motions.hpp"

namespace {

using namespace seastrip;

struct BoxCase {
  geometry::Section section = geometry::Section::rectangle(0.28, 0.112);
  bem2d::SolverOptions options = [] {
    bem2d::SolverOptions o;
    o.water_density = 1000.0;
    return o;
  }();
  bem2d::SectionSolver solver{section, options};
  motions2d::SectionMotionModel model = motions2d::SectionMotionModel::build(
      section, motions2d::SectionBody::freely_floating(solver.section_properties(), 1000.0, -0.03, 0.1), 1000.0, 9.81,
      {0.0, 0.0});
  double roll_resonance = motions2d::natural_frequencies(solver, model).roll;
};

const BoxCase& box() {
  static const BoxCase instance;
  return instance;
}

void BM_SectionFrequencyBaseline(benchmark::State& state) {
  const auto& c = box();
  for (auto _ : state) benchmark::DoNotOptimize(c.solver.solve({c.roll_resonance, {90.0}, {}, {}}));
}
BENCHMARK(BM_SectionFrequencyBaseline)->Unit(benchmark::kMillisecond);

void BM_MotionsAtRollResonance(benchmark::State& state) {
  const auto& c = box();
  const auto hydro = c.solver.solve({c.roll_resonance, {90.0}, {}, {}});
  motions2d::MotionOptions options;
  if (state.range(0) == 0) options.roll_damping.kind = roll::RollDampingModel::Kind::none;
  int iterations = 0;
  for (auto _ : state) {
    const auto r = motions2d::solve_motions(hydro, 0, c.model, options);
    iterations = r.iterations;
    benchmark::DoNotOptimize(r);
  }
  state.counters["solutions"] = iterations;
}
BENCHMARK(BM_MotionsAtRollResonance)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_NaturalFrequencies(benchmark::State& state) {
  const auto& c = box();
  for (auto _ : state) benchmark::DoNotOptimize(motions2d::natural_frequencies(c.solver, c.model));
}
BENCHMARK(BM_NaturalFrequencies)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
