// Cost of the radiation memory's transforms for one S-175-like midship section (a 25.4 m x 9.5 m
// box, 24 panels, 200 BEM frequencies, the sampling and window of RetardationFunctions), against
// the segment-by-segment formulas they replaced, run in the same process (the baselines):
// K(t) = (2/pi) int b cos(omega t) d omega at every sample (one dot product per sample once every
// segment takes the exact branch, cosines by recurrence), and the Kramers-Kronig report's
// transforms of K at every BEM frequency (one matrix product of the kernels with blocks of
// cos / sin(omega t_n) instead of a complex recurrence per entry and frequency, computed once for
// a and b). scripts/bench.sh prints the ratios.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>

#include "../src/memory/kernel_transforms.hpp"
#include "seastrip/memory/retardation.hpp"

namespace {

using namespace seastrip;

struct MidshipCase {
  memory::RadiationData data;
  std::array<std::vector<double>, 9> b;
  std::array<memory::Tail, 9> tails;
  std::array<bool, 9> active{};
  double dt = 0.0;
  std::size_t samples = 0;
  memory::RetardationFunctions kernels;
  MidshipCase() {
    bem2d::SolverOptions options;
    options.reference_point = {0.0, -2.0};
    const bem2d::SectionSolver solver(geometry::Section::rectangle(25.4, 9.5), options);
    data = memory::compute_radiation_data(solver, memory::automatic_frequency_grid(solver, 200));
    kernels = memory::RetardationFunctions(data);
    dt = kernels.time_step();
    samples = kernels.samples();
    for (int kj = 0; kj < 9; ++kj) {
      active[kj] = kernels.active(kj / 3, kj % 3);
      for (const auto& m : data.damping) b[kj].push_back(active[kj] ? m(kj / 3, kj % 3) : 0.0);
      tails[kj] = active[kj] ? memory::fit_tail(data.omegas, b[kj]) : memory::Tail{};
    }
  }
};

const MidshipCase& midship() {
  static const MidshipCase instance;
  return instance;
}

void BM_KernelsSegmentBySegment(benchmark::State& state) {
  const auto& c = midship();
  std::vector<double> cos_table, sin_table;
  std::array<std::vector<double>, 9> out;
  for (auto& o : out) o.assign(c.samples, 0.0);
  for (auto _ : state) {
    for (std::size_t n = 0; n < c.samples; ++n) {
      const double t = static_cast<double>(n) * c.dt;
      memory::detail::trig_tables(c.data.omegas, t, cos_table, sin_table);
      for (int kj = 0; kj < 9; ++kj) {
        if (c.active[kj]) out[kj][n] = memory::detail::cosine_transform(c.data.omegas, c.b[kj], 0.0, c.tails[kj], t, cos_table, sin_table);
      }
    }
    benchmark::DoNotOptimize(out);
  }
  state.counters["samples"] = static_cast<double>(c.samples);
}
BENCHMARK(BM_KernelsSegmentBySegment)->Unit(benchmark::kMillisecond);

void BM_KernelsTabulated(benchmark::State& state) {
  const auto& c = midship();
  std::array<std::vector<double>, 9> out;
  for (auto _ : state) {
    memory::detail::tabulate_kernels(c.data.omegas, c.b, c.tails, c.active, c.dt, c.samples, out);
    benchmark::DoNotOptimize(out);
  }
  state.counters["samples"] = static_cast<double>(c.samples);
}
BENCHMARK(BM_KernelsTabulated)->Unit(benchmark::kMillisecond);

// The report as it was: rebuilt_added_mass and rebuilt_damping at every frequency, each one
// fourier_of_samples per active entry.
void BM_KramersKronigPerFrequency(benchmark::State& state) {
  const auto& c = midship();
  for (auto _ : state) {
    double sum = 0.0;
    for (double omega : c.data.omegas) sum += c.kernels.rebuilt_added_mass(omega).sum() + c.kernels.rebuilt_damping(omega).sum();
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_KramersKronigPerFrequency)->Unit(benchmark::kMillisecond);

void BM_KramersKronigBatched(benchmark::State& state) {
  const auto& c = midship();
  for (auto _ : state) benchmark::DoNotOptimize(c.kernels.kramers_kronig(c.data, 0.0));
}
BENCHMARK(BM_KramersKronigBatched)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
