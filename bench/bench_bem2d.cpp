// Cost of the 2D section solver: one section-frequency (radiation of all modes + diffraction),
// symmetric section, panels 20..80 (default 60, Richardson pair N and N/2) + lid, in deep water
// and in finite depth; the same section as a full contour (120 panels); a ship station's solve
// with 25 headings; and the kernels it is made of. Report ratios against
// BM_ScaledE1 run in the same process (scripts/bench.sh).
#include <benchmark/benchmark.h>

#include <complex>
#include <vector>

#include "seastrip/bem2d/exponential_integral.hpp"
#include "seastrip/bem2d/section_solver.hpp"
#include "seastrip/geometry/section.hpp"

namespace {

using namespace seastrip;

void BM_ScaledE1(benchmark::State& state) {
  std::complex<double> z(-3.0, 2.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(bem2d::scaled_exponential_integral(z));
    z += std::complex<double>(1e-9, 1e-9);
  }
}
BENCHMARK(BM_ScaledE1);

// The panel kernel (e^w E1(w) and its antiderivative) over the arguments a section's influence
// matrix meets, -30 < Re w < 0, |Im w| < 30: tabulated entire part (the solver's path) against
// the direct series / continued fraction it replaced.
std::vector<std::complex<double>> kernel_arguments() {
  std::vector<std::complex<double>> w;
  for (int i = 0; i < 32; ++i) {
    for (int j = 0; j < 32; ++j) w.emplace_back(-30.0 * (i + 0.5) / 32.0, -30.0 + 60.0 * (j + 0.5) / 32.0);
  }
  return w;
}

void BM_PanelKernelTabulated(benchmark::State& state) {
  const auto arguments = kernel_arguments();
  std::vector<std::complex<double>> exp_w;
  for (const auto& w : arguments) exp_w.push_back(std::exp(w));
  for (auto _ : state) {
    for (std::size_t i = 0; i < arguments.size(); ++i) {
      benchmark::DoNotOptimize(bem2d::scaled_exponential_integral_and_antiderivative(arguments[i], exp_w[i], true));
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(arguments.size()));
}
BENCHMARK(BM_PanelKernelTabulated);

void BM_PanelKernelDirect(benchmark::State& state) {
  const auto arguments = kernel_arguments();
  for (auto _ : state) {
    for (const auto& w : arguments) {
      const auto scaled = bem2d::scaled_exponential_integral_direct(w);
      benchmark::DoNotOptimize(scaled + std::log(w));
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(arguments.size()));
}
BENCHMARK(BM_PanelKernelDirect);

void BM_SectionFrequency(benchmark::State& state) {
  bem2d::SolverOptions options;
  options.panelling.panel_count = static_cast<int>(state.range(0));
  const bem2d::SectionSolver solver(geometry::Section::lewis(20.0, 8.0, 0.95), options);
  double omega = 0.6;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solver.solve({omega, {90.0}, {}, {}}));
    omega += 1e-6;
  }
  state.counters["hull_panels"] = static_cast<double>(solver.hull_panels().size());
  state.counters["lid_panels"] = static_cast<double>(solver.lid_panels().size());
}
BENCHMARK(BM_SectionFrequency)->Arg(20)->Arg(40)->Arg(60)->Arg(80)->Unit(benchmark::kMillisecond);

// The same Lewis section given as a full contour (no symmetry used: one system of twice the
// size instead of two parity blocks), at the full contour's default of 120 panels (Richardson
// pair 120 and 60).
void BM_SectionFrequencyFullContour(benchmark::State& state) {
  geometry::SectionInput input;
  input.points = geometry::Section::lewis(20.0, 8.0, 0.95).full_contour();
  input.source = "Lewis form, full contour";
  const geometry::Section section(input);
  bem2d::SolverOptions options;
  options.panelling.panel_count = static_cast<int>(state.range(0));
  const bem2d::SectionSolver solver(section, options);
  double omega = 0.6;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solver.solve({omega, {90.0}, {}, {}}));
    omega += 1e-6;
  }
  state.counters["hull_panels"] = static_cast<double>(solver.hull_panels().size());
  state.counters["symmetric"] = solver.symmetric() ? 1.0 : 0.0;
}
BENCHMARK(BM_SectionFrequencyFullContour)->Arg(120)->Unit(benchmark::kMillisecond);

// A strip-theory station's solve: one encounter frequency with the incident waves of 25
// conditions (headings and wave numbers), 24 panels, as the ship's frequency nodes ask for.
void BM_SectionFrequencyManyHeadings(benchmark::State& state) {
  bem2d::SolverOptions options;
  options.panelling.panel_count = 24;
  const bem2d::SectionSolver solver(geometry::Section::lewis(20.0, 8.0, 0.95), options);
  bem2d::FrequencyRequest request;
  request.omega = 0.6;
  request.headings_deg.clear();
  for (int c = 0; c < 25; ++c) {
    request.headings_deg.push_back(7.5 * c);
    request.incident_wave_numbers.push_back(0.02 + 0.004 * c);
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(solver.solve(request));
    request.omega += 1e-6;
  }
}
BENCHMARK(BM_SectionFrequencyManyHeadings)->Unit(benchmark::kMillisecond);

// The same section-frequency in finite depth, h/T = 1.5 (first argument: panels; second:
// depth in tenths of the draught). Compare with BM_SectionFrequency at the same panel count.
void BM_SectionFrequencyFiniteDepth(benchmark::State& state) {
  bem2d::SolverOptions options;
  options.panelling.panel_count = static_cast<int>(state.range(0));
  options.water_depth = 8.0 * static_cast<double>(state.range(1)) / 10.0;
  const bem2d::SectionSolver solver(geometry::Section::lewis(20.0, 8.0, 0.95), options);
  double omega = 0.6;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solver.solve({omega, {90.0}, {}, {}}));
    omega += 1e-6;
  }
}
BENCHMARK(BM_SectionFrequencyFiniteDepth)->Args({20, 15})->Args({60, 15})->Args({60, 30})->Args({60, 200})->Unit(benchmark::kMillisecond);

void BM_SolverSetup(benchmark::State& state) {
  const auto section = geometry::Section::lewis(20.0, 8.0, 0.95);
  for (auto _ : state) benchmark::DoNotOptimize(bem2d::SectionSolver(section));
}
BENCHMARK(BM_SolverSetup)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
