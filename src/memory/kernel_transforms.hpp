#pragma once
// Private to the memory module: the exact transforms behind every retardation function.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <complex>
#include <utility>
#include <vector>

#include "seastrip/core/constants.hpp"
#include "seastrip/memory/retardation.hpp"
#include "trig_lanes.hpp"

namespace seastrip::memory::detail {

/// c omega_N^{1-n}, the tail's factor in tail_cosine_integral.
[[nodiscard]] double tail_scale(const Tail& tail);
/// tail_cosine_integral with its factor `scale` = tail_scale(tail) given (a pow per call was a
/// tenth of the tail's cost in a ship's memory).
[[nodiscard]] double tail_cosine_integral(const Tail& tail, double scale, double t);
/// Re E_n(-i x) for x > 0, the tail's shape: tail_cosine_integral = scale * tail_shape(n, omega_N t).
[[nodiscard]] double tail_shape(int n, double x);
/// The same with e^{i x} given: tabulate_kernels has it from its recurrence (a complex
/// exponential per sample was about a third of the tails' cost, perf).
[[nodiscard]] double tail_shape(int n, double x, std::complex<double> exp_ix);

/// int_0^inf f(omega) cos(omega t) d omega for f linear between ascending frequencies, linear from
/// (0, f_zero) to the first one, plus the analytic tail; cos_table/sin_table hold cos, sin(omega_i t).
double cosine_transform(const std::vector<double>& omegas, const std::vector<double>& values, double f_zero,
                        const Tail& tail, double t, const std::vector<double>& cos_table,
                        const std::vector<double>& sin_table);

/// int_0^T f(t) {cos, sin}(omega t) dt of a piecewise-linear f sampled every dt, exactly.
std::pair<double, double> fourier_of_samples(const std::vector<double>& f, double dt, double omega);

/// cos(omega_i t), sin(omega_i t) for all omegas.
void trig_tables(const std::vector<double>& omegas, double t, std::vector<double>& c, std::vector<double>& s);

/// One function's cosine_transform at many t, written for speed. Once t h >= 0.05 on every
/// segment (h the segment's width) cosine_transform takes the exact branch on all of them, and
/// its sum telescopes: int = f_N sin(omega_N t) / t + (sum_i d_i cos(omega_i t) - slope_0) / t^2
/// with slope_i the slope of the segment ending at omega_i (the first from (0, f_zero)) and
/// d_i = slope_i - slope_{i+1} (d_N = slope_N): one dot product with the cosines per t instead of
/// a division per segment. Below that t, and for grids with repeated frequencies, it calls
/// cosine_transform itself.
class CosineTransformAtTimes {
 public:
  CosineTransformAtTimes(const std::vector<double>& omegas, const std::vector<double>& values, double f_zero, const Tail& tail);
  /// The transform at t, from this t's cos and sin tables (trig_tables).
  [[nodiscard]] double operator()(double t, const std::vector<double>& cos_table, const std::vector<double>& sin_table) const;
  /// Whether t takes the telescoped sum (operator() then equals telescoped(t, d . cos, sin_N)).
  [[nodiscard]] bool telescopes_at(double t) const noexcept { return t >= exact_from_; }
  /// The weights d_i of the telescoped sum (empty for a grid with repeated frequencies).
  [[nodiscard]] const std::vector<double>& telescope_weights() const noexcept { return d_; }
  /// The telescoped sum from its dot product sum_i d_i cos(omega_i t) and sin(omega_N t), for a
  /// t that telescopes_at: what lets many t share one matrix product (tabulate_kernels).
  [[nodiscard]] double telescoped(double t, double weighted_cosines, double last_sine) const;
  /// The same with the tail's tail_shape(n, omega_N t) given (ignored without a tail): entries
  /// whose tails have one exponent and start share it.
  [[nodiscard]] double telescoped(double t, double weighted_cosines, double last_sine, double tail_shape_at_t) const;
  [[nodiscard]] const Tail& tail() const noexcept { return tail_; }
  /// A bound on |operator()(t')| for every t' >= t, for a t that telescopes_at: B1 / t + B2 / t^2.
  /// The telescoped sum's terms by their moduli give B2 >= sum |d_i| + |slope_0|; with a tail,
  /// f_N sin(omega_N t) / t cancels the tail's leading term (f_N = c omega_N^-n), and the tail
  /// integrated by parts twice leaves at most 2 n c omega_N^{-n-1} / t^2. Without a tail,
  /// B1 = |f_N|. Both are doubled against rounding.
  [[nodiscard]] double bound_beyond(double t) const noexcept { return (decay_over_t_ + decay_over_t2_ / t) / t; }

 private:
  const std::vector<double>& omegas_;
  const std::vector<double>& values_;
  double f_zero_ = 0.0;
  Tail tail_;
  double tail_scale_ = 0.0;  ///< tail_scale(tail_), once
  std::vector<double> d_;
  double first_slope_ = 0.0;
  double exact_from_ = 0.0;  ///< smallest t with t h >= 0.05 on every segment (inf: never)
  double decay_over_t_ = 0.0, decay_over_t2_ = 0.0;  ///< bound_beyond's B1 and B2
};

/// cos(omega_i n dt), sin(omega_i n dt) for n = 0, 1, ...: one complex product per frequency and
/// step (e^{i omega (n + 1) dt} = e^{i omega n dt} e^{i omega dt}), recomputed exactly every 512
/// steps so that rounding cannot accumulate. Its drift over 512 steps stays below the rounding
/// of the argument omega n dt itself: KernelTransforms.TrigRecurrenceStaysOnTheExactValues finds
/// at most 5.6e-13 from std::cos at 41 rad/s over 5,000 steps, and 6.9e-13 when recomputed
/// every 128 steps.
class TrigRecurrence {
 public:
  TrigRecurrence(const std::vector<double>& omegas, double dt);
  /// Advances to the next n (the first call gives n = 0).
  void next();
  [[nodiscard]] const std::vector<double>& cosines() const noexcept { return cos_; }
  [[nodiscard]] const std::vector<double>& sines() const noexcept { return sin_; }

 private:
  const std::vector<double>& omegas_;
  double dt_;
  long n_ = -1;
  std::vector<double> cos_, sin_, step_cos_, step_sin_;
};

/// int_0^T f_e(t) cos(omega_i t) dt and the same with sin, for several piecewise-linear series f_e
/// (same length, sampled every dt) at every omega_i, into cosine(e, i) and sine(e, i): fourier_of_samples
/// for all of them at once. For piecewise-linear f the sum over the samples is
/// (2 - 2 cos(omega dt)) / (omega^2 dt) sum_n f_n e^{i omega t_n} plus end terms, so the work is
/// one sum of f_n cos / sin(omega_i t_n) per series and frequency, the trigonometric values from
/// TrigRecurrence; omega dt < 1e-3 takes fourier_of_samples itself.
void fourier_of_samples_batch(const std::vector<const std::vector<double>*>& series, double dt, const std::vector<double>& omegas,
                              Eigen::MatrixXd& cosine, Eigen::MatrixXd& sine);

/// Tabulates K_kj(n dt) = (2/pi) int_0^inf b_kj cos(omega n dt) d omega for n < total, for every
/// active entry (b linear from `at_zero[kj]` at omega = 0 to the first frequency, 0 when
/// `at_zero` is empty; analytic tails), into `kernels`: the active entries resized to total, the
/// others emptied (they are zero; a section's four couplings zero by symmetry had been stored as
/// zeros, and zeroing and faulting in their pages was a fiftieth of a ship's memory).
///
/// With `relative_cutoff` > 0 the caller keeps only cutoff_samples(kernels, active,
/// relative_cutoff), and the tabulation may stop early, after the block past which no active
/// |K_kj| can exceed relative_cutoff of its largest value so far (CosineTransformAtTimes::
/// bound_beyond): those samples would not be kept, and the largest value cannot change. The
/// kernels are then shorter than `total`, and cutoff_samples gives the same count. A 60-period
/// window is mostly far beyond the cutoff.
template <class Kernels, class Values, class Tails, class Active>
void tabulate_kernels(const std::vector<double>& omegas, const Values& b, const Tails& tails, const Active& active,
                      double dt, std::size_t total, Kernels& kernels, const std::vector<double>& at_zero = {},
                      double relative_cutoff = 0.0) {
  for (std::size_t kj = 0; kj < kernels.size(); ++kj) kernels[kj].assign(active[kj] ? total : 0, 0.0);
  std::vector<CosineTransformAtTimes> transforms;
  std::vector<std::size_t> entries;
  for (std::size_t kj = 0; kj < kernels.size(); ++kj) {
    if (!active[kj]) continue;
    transforms.emplace_back(omegas, b[kj], at_zero.empty() ? 0.0 : at_zero[kj], tails[kj]);
    entries.push_back(kj);
  }
  if (entries.empty() || omegas.empty()) return;
  // Where the sums telescope, every entry's dot product with each time's cosines as the
  // recurrence gives them (weighted_sums, in four fixed partial sums); the other times (t below
  // the threshold, or a grid with repeated frequencies) take operator() at once. Blocks of times
  // for the early stop's test.
  const std::size_t count = omegas.size();
  const std::size_t rows = entries.size();
  const bool telescoping = !transforms.front().telescope_weights().empty();
  std::vector<double> weights(telescoping ? rows * count : 0);  // entry by entry
  for (std::size_t e = 0; e < rows && telescoping; ++e) {
    std::copy(transforms[e].telescope_weights().begin(), transforms[e].telescope_weights().end(), weights.begin() + static_cast<std::ptrdiff_t>(e * count));
  }
  constexpr std::size_t block = 128;
  std::vector<double> dots(rows * block);  // sample by sample
  std::vector<double> last_cosine(block), last_sine(block);
  std::vector<double> largest(entries.size(), 0.0);
  // Entries whose tails have one exponent and start share tail_shape at each t (a ship's
  // sections often have n = 2 in every entry): one tail shape per group and sample.
  std::vector<std::pair<int, double>> tail_groups;    // (n, omega_N)
  std::vector<int> tail_group(entries.size(), -1);  // -1: no tail
  for (std::size_t e = 0; e < entries.size(); ++e) {
    const Tail& tail = transforms[e].tail();
    if (tail.coefficient == 0.0) continue;
    const std::pair<int, double> key{tail.exponent, tail.start};
    const auto found = std::find(tail_groups.begin(), tail_groups.end(), key);
    tail_group[e] = static_cast<int>(found - tail_groups.begin());
    if (found == tail_groups.end()) tail_groups.push_back(key);
  }
  std::vector<double> group_shape(tail_groups.size());
  TrigRecurrence trig(omegas, dt);
  // Whether no entry can exceed the cutoff at or after sample `end - 1`: then the last kept
  // sample (one past the last exceedance) lies before `end`.
  const auto nothing_kept_after = [&](std::size_t end) {
    const double t = static_cast<double>(end - 1) * dt;
    bool none = true;
    for (std::size_t e = 0; e < entries.size(); ++e) {
      const auto& kernel = kernels[entries[e]];
      for (std::size_t n = end > block ? end - block : 0; n < end; ++n) largest[e] = std::max(largest[e], std::abs(kernel[n]));
      none = none && transforms[e].telescopes_at(t) && 2.0 / pi * transforms[e].bound_beyond(t) < relative_cutoff * largest[e];
    }
    return none;
  };
  for (std::size_t start = 0; start < total; start += block) {
    const std::size_t size = std::min(block, total - start);
    for (std::size_t m = 0; m < size; ++m) {
      trig.next();
      const double t = static_cast<double>(start + m) * dt;
      last_cosine[m] = trig.cosines().back();
      last_sine[m] = trig.sines().back();
      if (telescoping) weighted_sums(weights.data(), rows, trig.cosines().data(), count, dots.data() + m * rows);
      for (std::size_t e = 0; e < entries.size(); ++e) {
        if (!transforms[e].telescopes_at(t)) kernels[entries[e]][start + m] = 2.0 / pi * transforms[e](t, trig.cosines(), trig.sines());
      }
    }
    if (!telescoping) continue;
    for (std::size_t m = 0; m < size; ++m) {
      const double t = static_cast<double>(start + m) * dt;
      bool shapes_formed = false;  // only at times that telescope (the others took operator() above)
      for (std::size_t e = 0; e < entries.size(); ++e) {
        if (!transforms[e].telescopes_at(t)) continue;
        if (!shapes_formed) {
          // e^{i omega_N t} from the recurrence where the tail starts at the last frequency (as
          // fit_tail's do): the tail's leading term, -f_N sin(omega_N t) / t, then cancels the
          // telescoped sum's f_N sin(omega_N t) / t with the very same sine.
          const std::complex<double> exp_last(last_cosine[m], last_sine[m]);
          for (std::size_t g = 0; g < tail_groups.size(); ++g) {
            const auto [exponent, tail_start] = tail_groups[g];
            group_shape[g] = tail_start == omegas.back() ? tail_shape(exponent, tail_start * t, exp_last) : tail_shape(exponent, tail_start * t);
          }
          shapes_formed = true;
        }
        const double shape = tail_group[e] < 0 ? 0.0 : group_shape[static_cast<std::size_t>(tail_group[e])];
        kernels[entries[e]][start + m] =
            2.0 / pi * transforms[e].telescoped(t, dots[m * rows + e], last_sine[m], shape);
      }
    }
    if (relative_cutoff > 0.0 && start + size < total && nothing_kept_after(start + size)) {
      for (auto& kernel : kernels) kernel.resize(std::min(kernel.size(), start + size));
      return;
    }
  }
}

/// Samples of the kernels to keep: up to one past the last time any active kernel exceeds
/// `relative_cutoff` of its own maximum (at least 2, at most all the active ones have; 2 when none
/// is active).
template <class Kernels, class Active>
std::size_t cutoff_samples(const Kernels& kernels, const Active& active, double relative_cutoff) {
  std::size_t last = 1;
  std::size_t total = 0;
  bool any_active = false;
  for (std::size_t kj = 0; kj < kernels.size(); ++kj) {
    if (!active[kj]) continue;
    any_active = true;
    total = std::max(total, kernels[kj].size());
    double maximum = 0.0;
    for (double v : kernels[kj]) maximum = std::max(maximum, std::abs(v));
    for (std::size_t n = kernels[kj].size(); n-- > 0;) {
      if (std::abs(kernels[kj][n]) > relative_cutoff * maximum) {
        last = std::max(last, n + 1);
        break;
      }
    }
  }
  return any_active ? std::min(total, last + 1) : 2;
}

/// max |model(i) - reference(i)| / max |reference(i)| over the frequencies >= minimum_omega
/// (0 when the reference is 0 there).
template <class Reference, class Model>
double relative_error(const std::vector<double>& omegas, double minimum_omega, Reference&& reference, Model&& model) {
  double scale = 0.0, error = 0.0;
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    if (omegas[i] < minimum_omega) continue;
    scale = std::max(scale, std::abs(reference(i)));
    error = std::max(error, std::abs(model(i) - reference(i)));
  }
  return scale > 0.0 ? error / scale : 0.0;
}

}  // namespace seastrip::memory::detail
