#include "seastrip/memory/retardation.hpp"

#include "kernel_transforms.hpp"
#include "trig_lanes.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "seastrip/bem2d/exponential_integral.hpp"
#include "seastrip/core/constants.hpp"
#include "seastrip/core/error.hpp"
#include "../core/parallel_for.hpp"

namespace seastrip::memory {
namespace detail {

using complex = std::complex<double>;

// Cosine transform int_0^inf f(omega) cos(omega t) d omega of a function given at ascending
// frequencies, linear between them, linear from (0, f_zero) to the first point, plus a tail.
// `cos_table` / `sin_table` hold cos(omega_i t), sin(omega_i t) for this t.
double cosine_transform(const std::vector<double>& omegas, const std::vector<double>& values, double f_zero,
                        const Tail& tail, double t, const std::vector<double>& cos_table,
                        const std::vector<double>& sin_table) {
  double sum = 0.0;
  double w0 = 0.0;
  double f0 = f_zero;
  double c0 = 1.0;
  double s0 = 0.0;
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    const double w1 = omegas[i];
    const double f1 = values[i];
    const double c1 = cos_table[i];
    const double s1 = sin_table[i];
    const double h = w1 - w0;
    if (h > 0.0) {
      if (t * h < 0.05) {
        // Simpson on the segment: exact for t = 0, error O((t h)^4) otherwise. The midpoint's
        // cosine from the ends' (a cosine per segment was most of the early times' cost):
        // cos a + cos b = 2 cos((a + b) / 2) cos((b - a) / 2), with b - a = t h < 0.05 and
        // cos(x / 2) = 1 - x^2/8 + x^4/384 - x^6/46080 + ..., whose next term is below 4e-18.
        const double x2 = t * h * t * h;
        const double half_cosine = 1.0 - x2 * (1.0 / 8.0 - x2 * (1.0 / 384.0 - x2 / 46080.0));
        sum += h / 6.0 * (f0 * c0 + (f0 + f1) * (c0 + c1) / half_cosine + f1 * c1);
      } else {
        // int (f0 + s (w - w0)) cos(w t) dw = [f sin(w t)/t + s cos(w t)/t^2]
        const double slope = (f1 - f0) / h;
        sum += (f1 * s1 - f0 * s0) / t + slope * (c1 - c0) / (t * t);
      }
    }
    w0 = w1;
    f0 = f1;
    c0 = c1;
    s0 = s1;
  }
  return sum + tail_cosine_integral(tail, t);
}

// Piecewise-linear f(t) on a uniform grid: int_0^T f(t) {cos, sin}(omega t) dt, exactly.
std::pair<double, double> fourier_of_samples(const std::vector<double>& f, double dt, double omega) {
  double c = 0.0;
  double s = 0.0;
  const double wdt = omega * dt;
  if (wdt < 1e-3) {  // trapezoid on cos/sin products is exact enough here
    for (std::size_t n = 0; n + 1 < f.size(); ++n) {
      const double ta = static_cast<double>(n) * dt;
      const double tb = ta + dt;
      c += 0.5 * dt * (f[n] * std::cos(omega * ta) + f[n + 1] * std::cos(omega * tb));
      s += 0.5 * dt * (f[n] * std::sin(omega * ta) + f[n + 1] * std::sin(omega * tb));
    }
    return {c, s};
  }
  // int (fa + m (t - ta)) e^{i w t} dt over [ta, tb] = [f e^{iwt}/(iw) + m e^{iwt}/w^2]
  const complex minus_i_over_omega(0.0, -1.0 / omega);
  complex total = 0.0;
  const complex step = std::exp(complex(0.0, wdt));
  complex e_a = 1.0;
  for (std::size_t n = 0; n + 1 < f.size(); ++n) {
    const complex e_b = e_a * step;
    const double slope = (f[n + 1] - f[n]) / dt;
    // x / (i omega) = -i x / omega, written as a product (a complex quotient is a library call).
    total += (f[n + 1] * e_b - f[n] * e_a) * minus_i_over_omega + slope * (e_b - e_a) / (omega * omega);
    e_a = e_b;
    if ((n & 63u) == 63u) e_a = std::exp(complex(0.0, omega * static_cast<double>(n + 1) * dt));  // limit rounding drift
  }
  return {total.real(), total.imag()};
}

void trig_tables(const std::vector<double>& omegas, double t, std::vector<double>& c, std::vector<double>& s) {
  c.resize(omegas.size());
  s.resize(omegas.size());
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    c[i] = std::cos(omegas[i] * t);
    s[i] = std::sin(omegas[i] * t);
  }
}

CosineTransformAtTimes::CosineTransformAtTimes(const std::vector<double>& omegas, const std::vector<double>& values, double f_zero,
                                               const Tail& tail)
    : omegas_(omegas), values_(values), f_zero_(f_zero), tail_(tail), tail_scale_(tail_scale(tail)) {
  const std::size_t count = omegas.size();
  std::vector<double> slope(count);
  double previous_omega = 0.0, previous_value = f_zero, narrowest = std::numeric_limits<double>::infinity();
  bool ascending = count > 0;
  for (std::size_t i = 0; i < count; ++i) {
    const double h = omegas[i] - previous_omega;
    if (!(h > 0.0)) ascending = false;
    narrowest = std::min(narrowest, h);
    slope[i] = h > 0.0 ? (values[i] - previous_value) / h : 0.0;
    previous_omega = omegas[i];
    previous_value = values[i];
  }
  exact_from_ = ascending ? 0.05 / narrowest : std::numeric_limits<double>::infinity();
  if (!ascending) return;
  // Just above the threshold: cosine_transform's exact branch needs t h >= 0.05 on every segment.
  exact_from_ = std::nextafter(exact_from_, std::numeric_limits<double>::infinity());
  first_slope_ = slope[0];
  d_.resize(count);
  for (std::size_t i = 0; i + 1 < count; ++i) d_[i] = slope[i] - slope[i + 1];
  d_[count - 1] = slope[count - 1];
  double weights = std::abs(first_slope_);
  for (double d : d_) weights += std::abs(d);
  const double last = std::abs(values.back());
  if (tail.coefficient != 0.0) {
    // f_N and c omega_N^-n agree to rounding: what is left of f_N sin / t is far below 1e-12 f_N / t.
    decay_over_t_ = 2.0 * 1e-12 * last;
    decay_over_t2_ = 2.0 * (weights + 2.0 * tail.exponent * std::abs(tail.coefficient) * std::pow(tail.start, -tail.exponent - 1.0));
  } else {
    decay_over_t_ = 2.0 * last;
    decay_over_t2_ = 2.0 * weights;
  }
}

double CosineTransformAtTimes::operator()(double t, const std::vector<double>& cos_table, const std::vector<double>& sin_table) const {
  if (!(t >= exact_from_)) return cosine_transform(omegas_, values_, f_zero_, tail_, t, cos_table, sin_table);
  const std::size_t count = d_.size();
  double dot = 0.0;
  for (std::size_t i = 0; i < count; ++i) dot += d_[i] * cos_table[i];
  return telescoped(t, dot, sin_table[count - 1]);
}

double CosineTransformAtTimes::telescoped(double t, double weighted_cosines, double last_sine) const {
  return telescoped(t, weighted_cosines, last_sine, tail_.coefficient == 0.0 ? 0.0 : tail_shape(tail_.exponent, tail_.start * t));
}

double CosineTransformAtTimes::telescoped(double t, double weighted_cosines, double last_sine, double tail_shape_at_t) const {
  const double inverse_t = 1.0 / t;
  const double tail = tail_.coefficient == 0.0 ? 0.0 : tail_scale_ * tail_shape_at_t;
  return (values_.back() * last_sine + (weighted_cosines - first_slope_) * inverse_t) * inverse_t + tail;
}

TrigRecurrence::TrigRecurrence(const std::vector<double>& omegas, double dt)
    : omegas_(omegas), dt_(dt), cos_(omegas.size()), sin_(omegas.size()), step_cos_(omegas.size()), step_sin_(omegas.size()) {
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    step_cos_[i] = std::cos(omegas[i] * dt);
    step_sin_[i] = std::sin(omegas[i] * dt);
  }
}

void TrigRecurrence::next() {
  ++n_;
  if (n_ % 512 == 0) {
    trig_tables(omegas_, static_cast<double>(n_) * dt_, cos_, sin_);
    return;
  }
  rotate_phases(cos_.data(), sin_.data(), step_cos_.data(), step_sin_.data(), cos_.size());
}

void fourier_of_samples_batch(const std::vector<const std::vector<double>*>& series, double dt, const std::vector<double>& omegas,
                              Eigen::MatrixXd& cosine, Eigen::MatrixXd& sine) {
  const auto entries = static_cast<Eigen::Index>(series.size());
  const auto count = static_cast<Eigen::Index>(omegas.size());
  cosine.setZero(entries, count);
  sine.setZero(entries, count);
  if (entries == 0 || count == 0) return;
  const std::size_t samples = series.front()->size();
  if (samples < 2) return;
  // sum_n f_n {cos, sin}(omega_i t_n), each sample's terms added as the recurrence gives its
  // cosines and sines: a report's one or few series made the matrix product of blocks of them
  // (the earlier form) spend more on packing and copying than on products (perf).
  Eigen::MatrixXd cos_sum = Eigen::MatrixXd::Zero(count, entries), sin_sum = Eigen::MatrixXd::Zero(count, entries);
  TrigRecurrence trig(omegas, dt);
  std::vector<double> values(static_cast<std::size_t>(entries));
  for (std::size_t n = 0; n < samples; ++n) {
    trig.next();
    for (std::size_t e = 0; e < values.size(); ++e) values[e] = (*series[e])[n];
    add_scaled(values.data(), values.size(), trig.cosines().data(), omegas.size(), cos_sum.data());
    add_scaled(values.data(), values.size(), trig.sines().data(), omegas.size(), sin_sum.data());
  }
  // Filon's weights with the end corrections (derivation in the header), term by term as
  // fourier_of_samples integrates each segment: interior samples weigh (2 - 2 cos(w dt)) / (w^2 dt);
  // the first and last take (1 - e^{+-i w dt}) / (w^2 dt) instead, plus the telescoped
  // [f e^{i w t} / (i w)] between the ends.
  const double end_time = static_cast<double>(samples - 1) * dt;
  for (Eigen::Index i = 0; i < count; ++i) {
    const double omega = omegas[static_cast<std::size_t>(i)];
    if (omega * dt < 1e-3) {
      for (Eigen::Index e = 0; e < entries; ++e) std::tie(cosine(e, i), sine(e, i)) = fourier_of_samples(*series[e], dt, omega);
      continue;
    }
    // 1 - cos(w dt) as 2 sin^2(w dt / 2): the difference would lose (w dt)^-2 of the digits.
    const double half_sine = std::sin(0.5 * omega * dt), s = std::sin(omega * dt);
    const double one_minus_cos = 2.0 * half_sine * half_sine;
    const double inverse = 1.0 / (omega * omega * dt);
    const double interior = 2.0 * one_minus_cos * inverse;
    const complex first_weight = complex(-one_minus_cos, -s) * inverse;  // (1 - e^{i w dt}) / (w^2 dt) - interior
    const complex last_weight = complex(-one_minus_cos, s) * inverse;    // (1 - e^{-i w dt}) / (w^2 dt) - interior
    const complex end_phase = std::polar(1.0, omega * end_time);
    const complex minus_i_over_omega(0.0, -1.0 / omega);
    for (Eigen::Index e = 0; e < entries; ++e) {
      const double f_first = series[e]->front(), f_last = series[e]->back();
      const complex total = interior * complex(cos_sum(i, e), sin_sum(i, e)) + f_first * first_weight +
                            f_last * end_phase * last_weight + (f_last * end_phase - f_first) * minus_i_over_omega;
      cosine(e, i) = total.real();
      sine(e, i) = total.imag();
    }
  }
}

}  // namespace detail

using detail::cosine_transform;
using detail::fourier_of_samples;
using detail::trig_tables;
using complex = std::complex<double>;

std::vector<double> automatic_frequency_grid(const bem2d::SectionSolver& solver, int count) {
  const auto& p = solver.section_properties();
  const double g = solver.options().gravity;
  double longest_panel = 0.0;
  for (const auto& panel : solver.full_hull_panels()) longest_panel = std::max(longest_panel, panel.length);
  const double k_resolved = 2.0 * pi / (6.0 * longest_panel);  // wavelength = 6 panels
  const double k_max = std::min(40.0 / p.waterline_beam, k_resolved);
  const double omega_min = std::sqrt(g * 0.005 / p.waterline_beam);
  const double omega_max = std::sqrt(g * k_max);
  std::vector<double> omegas(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) omegas[i] = omega_min + (omega_max - omega_min) * i / (count - 1.0);
  return omegas;
}

namespace {

// The data's frequencies and the section's own figures, before any solve.
RadiationData radiation_data_frame(const bem2d::SectionSolver& solver, const std::vector<double>& omegas) {
  RadiationData data;
  data.omegas = omegas;
  const auto& p = solver.section_properties();
  const double offset = 0.02 * p.waterline_beam;
  data.side_y = {p.starboard_waterline_y - offset, p.port_waterline_y + offset};
  data.length_scale = 0.5 * p.waterline_beam;
  data.added_mass_infinite = solver.infinite_frequency_added_mass();
  data.water_depth = solver.options().water_depth;
  return data;
}

}  // namespace

RadiationData compute_radiation_data(const bem2d::SectionSolver& solver, const std::vector<double>& omegas,
                                     double heading_deg, const std::function<void(std::size_t, std::size_t)>& progress) {
  RadiationData data = radiation_data_frame(solver, omegas);
  data.heading_deg = heading_deg;
  const std::vector<double> points{data.side_y[0], data.side_y[1]};
  const auto results = solver.solve_all(omegas, {heading_deg}, points, progress);
  for (const auto& r : results) {
    data.added_mass.push_back(r.added_mass);
    data.damping.push_back(r.damping);
    data.side_elevation.push_back({r.radiated_elevation.row(0).transpose(), r.radiated_elevation.row(1).transpose()});
    const auto& e = r.excitation.front();
    data.excitation.push_back(e.total);
    data.froude_krylov.push_back(e.froude_krylov);
    data.side_diffracted_elevation.push_back({e.diffracted_elevation[0], e.diffracted_elevation[1]});
  }
  return data;
}

RadiationData radiation_coefficients_frame(const bem2d::SectionSolver& solver, const std::vector<double>& omegas) {
  RadiationData data = radiation_data_frame(solver, omegas);
  data.added_mass.resize(omegas.size());
  data.damping.resize(omegas.size());
  return data;
}

void solve_radiation_coefficients(const bem2d::SectionSolver& solver, std::size_t f, RadiationData& data) {
  bem2d::FrequencyRequest request{data.omegas[f], {}, {}, {}, false};  // no heading, no points
  request.far_fields = false;  // K(t) needs a and b alone
  const auto solved = solver.solve(request);
  data.added_mass[f] = solved.added_mass;
  data.damping[f] = solved.damping;
}

RadiationData compute_radiation_coefficients(const bem2d::SectionSolver& solver, const std::vector<double>& omegas,
                                             const std::function<void(std::size_t, std::size_t)>& progress) {
  RadiationData data = radiation_coefficients_frame(solver, omegas);
  std::size_t done = 0;
  core::parallel_for(omegas.size(), [&](std::size_t f) {
    solve_radiation_coefficients(solver, f, data);
#pragma omp critical(seastrip_progress)
    {
      ++done;
      if (progress) progress(done, omegas.size());
    }
  });
  return data;
}

Tail fit_tail(const std::vector<double>& omegas, const std::vector<double>& values) {
  Tail tail;
  if (omegas.size() < 8) return tail;
  tail.start = omegas.back();
  double scale = 0.0;
  for (double v : values) scale = std::max(scale, std::abs(v));
  const std::size_t first = omegas.size() - std::max<std::size_t>(4, omegas.size() * 15 / 100);
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  int count = 0;
  for (std::size_t i = first; i < omegas.size(); ++i) {
    if (!(std::abs(values[i]) > 1e-12 * scale)) return tail;  // ~0 or a sign change: no tail
    if (values[i] * values.back() <= 0.0) return tail;
    const double x = std::log(omegas[i]);
    const double y = std::log(std::abs(values[i]));
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    ++count;
  }
  const double slope = (count * sxy - sx * sy) / (count * sxx - sx * sx);
  if (!std::isfinite(slope) || slope >= 0.0) return tail;  // not decaying: the grid stops too early to guess
  // A slower decay than omega^-2 (deep narrow sections whose flare keeps b up, when the panels
  // limit the grid) still gets the omega^-2 tail through the last value: leaving it out loses
  // its whole share of K(t) (an S-175 stern section's a33 then misses 20 %).
  tail.exponent = std::clamp(static_cast<int>(std::lround(-slope)), 2, 12);
  tail.coefficient = values.back() * std::pow(omegas.back(), tail.exponent);
  return tail;
}

double tail_cosine_integral(const Tail& tail, double t) { return detail::tail_cosine_integral(tail, detail::tail_scale(tail), t); }

double detail::tail_scale(const Tail& tail) { return tail.coefficient * std::pow(tail.start, 1.0 - tail.exponent); }

double detail::tail_cosine_integral(const Tail& tail, double scale, double t) {
  if (tail.coefficient == 0.0) return 0.0;
  if (t <= 0.0) return scale / (tail.exponent - 1.0);
  return scale * tail_shape(tail.exponent, tail.start * t);
}

double detail::tail_shape(int n, double x) { return tail_shape(n, x, std::exp(complex(0.0, x))); }

namespace {
// Where tail_shape takes the asymptotic series instead of the continued fraction.
constexpr double asymptotic_tail_from = 100.0;
}  // namespace

double detail::tail_shape(int n, double x, complex exp_ix) {
  const complex z(0.0, -x);  // E_n(-i x): int_1^inf e^{i x s} s^-n ds
  const complex e_minus_z = exp_ix;
  complex e_n;
  if (x >= asymptotic_tail_from) {
    // The asymptotic series (DLMF 8.20.2): E_n(z) ~ (e^{-z} / z) sum_k (-1)^k (n)_k z^-k, here
    // with 1/z = i/x, so its terms u_{k+1} = -u_k (n + k) i / x are real and imaginary in turn:
    // no complex division (the continued fraction took two per step). With x >= 100 and
    // n <= 12 (fit_tail's range) the terms fall below 1e-17 of the sum long before they would
    // grow again; Re E_n = (-B cos x - A sin x) / x for the sum A + iB.
    const double inverse_x = 1.0 / x;
    double term_re = 1.0, term_im = 0.0, sum_re = 1.0, sum_im = 0.0;
    for (int k = 0; k < 80; ++k) {
      const double factor = -static_cast<double>(n + k) * inverse_x;
      const double next_re = -term_im * factor;
      term_im = term_re * factor;
      term_re = next_re;
      sum_re += term_re;
      sum_im += term_im;
      if (std::abs(term_re) + std::abs(term_im) < 1e-17 * (std::abs(sum_re) + std::abs(sum_im))) {
        return (-sum_im * exp_ix.real() - sum_re * exp_ix.imag()) * inverse_x;
      }
    }
    // Not converged (an exponent far beyond fit_tail's): the continued fraction below.
  }
  if (x <= 2.0 * n + 2.0) {
    // Upward from E1 (stable while |z| is below about n): E_{m+1} = (e^{-z} - z E_m) / m.
    e_n = bem2d::exponential_integral(z);
    for (int m = 1; m < n; ++m) e_n = (e_minus_z - z * e_n) / static_cast<double>(m);
  } else {
    // Continued fraction (DLMF 8.19.17; modified Lentz), converging fast for |z| > 2n + 2:
    // E_n(z) = e^{-z} / (z + n - 1 n / (z + n + 2 - 2 (n + 1) / (z + n + 4 - ...))).
    // 1/w by the conjugate, |delta - 1| by its square: std::complex's division and abs are
    // library calls guarding against overflow (|b| >= x > 2n + 2 here, |c| >= about 1, and d
    // stays near 1/b), and they took most of the time of a ship's memory tails.
    const auto inverse = [](complex w) {
      const double m = w.real() * w.real() + w.imag() * w.imag();
      return complex(w.real() / m, -w.imag() / m);
    };
    complex b = z + static_cast<double>(n);
    complex c = 1e300;
    complex d = inverse(b);
    complex h = d;
    for (int i = 1; i < 500; ++i) {
      const double a = -static_cast<double>(i) * (n - 1 + i);
      b += 2.0;
      d = inverse(a * d + b);
      c = b + a * inverse(c);
      const complex delta = c * d;
      h *= delta;
      const complex change = delta - 1.0;
      if (change.real() * change.real() + change.imag() * change.imag() < 1e-30) break;
    }
    e_n = h * e_minus_z;
  }
  return e_n.real();
}

void RetardationOptions::validate(const std::string& source) const {
  IssueList issues;
  if (!(time_step >= 0.0) || !std::isfinite(time_step)) {
    issues.add({source, 0, "time_step", fmt::format("{}", time_step), "must be >= 0 (0 = automatic)"});
  }
  if (!(relative_cutoff > 0.0 && relative_cutoff < 0.5)) {
    issues.add({source, 0, "relative_cutoff", fmt::format("{}", relative_cutoff), "must be in (0, 0.5)"});
  }
  if (!(maximum_time >= 0.0) || !std::isfinite(maximum_time)) {
    issues.add({source, 0, "maximum_time", fmt::format("{}", maximum_time), "must be >= 0 (0 = automatic)"});
  }
  issues.throw_if_any();
}

RetardationFunctions::RetardationFunctions(const RadiationData& data, const RetardationOptions& options) {
  options.validate();
  if (data.omegas.size() < 8) {
    throw InputError({{"retardation functions", 0, "frequencies", fmt::format("{}", data.omegas.size()),
                       "need at least 8 frequencies"}});
  }
  added_mass_infinite_ = data.added_mass_infinite;
  const double omega_max = data.omegas.back();
  dt_ = options.time_step > 0.0 ? options.time_step : pi / (32.0 * omega_max);
  // Damping peak, for the default window.
  std::array<std::vector<double>, 9> b;
  double peak_omega = data.omegas.front();
  double peak = 0.0;
  // An entry is zero (by symmetry or geometry) when it is below 1e-5 of the largest entry, all
  // made dimensionally alike with the length scale L (roll entries / L per roll index).
  const Eigen::Vector3d unit{1.0, 1.0, data.length_scale};
  double overall = 0.0;
  for (const auto& m : data.damping) {
    for (int kj = 0; kj < 9; ++kj) overall = std::max(overall, std::abs(m(kj / 3, kj % 3)) / (unit(kj / 3) * unit(kj % 3)));
  }
  for (int kj = 0; kj < 9; ++kj) {
    b[kj].resize(data.omegas.size());
    double scale = 0.0;
    for (std::size_t i = 0; i < data.omegas.size(); ++i) {
      b[kj][i] = data.damping[i](kj / 3, kj % 3);
      scale = std::max(scale, std::abs(b[kj][i]) / (unit(kj / 3) * unit(kj % 3)));
    }
    active_[kj] = scale > 1e-5 * overall;
    if (!active_[kj]) std::fill(b[kj].begin(), b[kj].end(), 0.0);
    tails_[kj] = active_[kj] ? fit_tail(data.omegas, b[kj]) : Tail{};
    if (kj % 4 == 0) {  // diagonal
      for (std::size_t i = 0; i < data.omegas.size(); ++i) {
        if (std::abs(b[kj][i]) > peak) {
          peak = std::abs(b[kj][i]);
          peak_omega = data.omegas[i];
        }
      }
    }
  }
  const double window = options.maximum_time > 0.0 ? options.maximum_time : 60.0 * 2.0 * pi / peak_omega;
  const auto total = static_cast<std::size_t>(std::ceil(window / dt_)) + 1;
  // Deep water: b -> 0 as omega -> 0 (linearly from the first frequency). Finite depth: heave's b
  // tends to a finite value (the long waves carry the flux away) while sway's vanishes like K
  // (docs/theory/bem2d.md, "The limits"), so b(0) is the straight line through the two lowest
  // frequencies at omega = 0, cut to zero where it would change sign.
  std::vector<double> at_zero(9, 0.0);
  if (data.water_depth < waves::deep_water && data.omegas.size() >= 2) {
    const double w1 = data.omegas[0], w2 = data.omegas[1];
    for (int kj = 0; kj < 9; ++kj) {
      const double b1 = b[kj][0], b2 = b[kj][1];
      const double extrapolated = b1 - w1 * (b2 - b1) / (w2 - w1);
      at_zero[kj] = extrapolated * b1 > 0.0 ? extrapolated : 0.0;
    }
  }
  detail::tabulate_kernels(data.omegas, b, tails_, active_, dt_, total, kernels_, at_zero, options.relative_cutoff);
  // Cut-off: the last time any active |K_kj| exceeds relative_cutoff of its own maximum.
  samples_ = detail::cutoff_samples(kernels_, active_, options.relative_cutoff);
  for (int kj = 0; kj < 9; ++kj) {
    if (active_[kj]) kernels_[kj].resize(samples_);  // the others are zero and stay empty
  }
}

Eigen::Matrix3d RetardationFunctions::operator()(double t) const {
  Eigen::Matrix3d k = Eigen::Matrix3d::Zero();
  if (t < 0.0 || samples_ < 2) return k;
  const double position = t / dt_;
  const auto n = static_cast<std::size_t>(position);
  if (n + 1 >= samples_) return k;
  const double fraction = position - static_cast<double>(n);
  for (int kj = 0; kj < 9; ++kj) {
    if (active_[kj]) k(kj / 3, kj % 3) = (1.0 - fraction) * kernels_[kj][n] + fraction * kernels_[kj][n + 1];
  }
  return k;
}

Eigen::Matrix3d RetardationFunctions::rebuilt_added_mass(double omega) const {
  Eigen::Matrix3d a = added_mass_infinite_;
  for (int kj = 0; kj < 9; ++kj) {
    if (active_[kj]) a(kj / 3, kj % 3) -= fourier_of_samples(kernels_[kj], dt_, omega).second / omega;
  }
  return a;
}

Eigen::Matrix3d RetardationFunctions::rebuilt_damping(double omega) const {
  Eigen::Matrix3d b = Eigen::Matrix3d::Zero();
  for (int kj = 0; kj < 9; ++kj) {
    if (active_[kj]) b(kj / 3, kj % 3) = fourier_of_samples(kernels_[kj], dt_, omega).first;
  }
  return b;
}

std::vector<KramersKronigError> RetardationFunctions::kramers_kronig(const RadiationData& data,
                                                                     double minimum_omega) const {
  return kramers_kronig_of(data, minimum_omega, active_);
}

std::optional<KramersKronigError> RetardationFunctions::kramers_kronig(const RadiationData& data, double minimum_omega, int k,
                                                                       int j) const {
  if (k < 0 || k > 2 || j < 0 || j > 2) {
    throw InputError({{"Kramers-Kronig report", 0, "k, j", fmt::format("{}, {}", k, j), "must be modes 0 (sway), 1 (heave) or 2 (roll)"}});
  }
  std::array<bool, 9> entries{};
  entries[k * 3 + j] = active_[k * 3 + j];
  const auto errors = kramers_kronig_of(data, minimum_omega, entries);
  if (errors.empty()) return std::nullopt;
  return errors.front();
}

std::vector<KramersKronigError> RetardationFunctions::kramers_kronig_of(const RadiationData& data, double minimum_omega,
                                                                        const std::array<bool, 9>& entries) const {
  std::vector<KramersKronigError> errors;
  // rebuilt_added_mass and rebuilt_damping at every frequency, from one batch of transforms.
  std::vector<const std::vector<double>*> series;
  std::vector<int> entry;
  for (int kj = 0; kj < 9; ++kj) {
    if (!entries[kj]) continue;
    series.push_back(&kernels_[kj]);
    entry.push_back(kj);
  }
  Eigen::MatrixXd cosine, sine;
  detail::fourier_of_samples_batch(series, dt_, data.omegas, cosine, sine);
  std::vector<Eigen::Matrix3d> a(data.omegas.size(), added_mass_infinite_), b(data.omegas.size(), Eigen::Matrix3d::Zero());
  for (std::size_t i = 0; i < data.omegas.size(); ++i) {
    for (std::size_t e = 0; e < entry.size(); ++e) {
      const auto index = static_cast<Eigen::Index>(i);
      a[i](entry[e] / 3, entry[e] % 3) -= sine(static_cast<Eigen::Index>(e), index) / data.omegas[i];
      b[i](entry[e] / 3, entry[e] % 3) = cosine(static_cast<Eigen::Index>(e), index);
    }
  }
  for (int kj = 0; kj < 9; ++kj) {
    if (!entries[kj]) continue;
    const int k = kj / 3;
    const int j = kj % 3;
    errors.push_back({k, j,
                      detail::relative_error(data.omegas, minimum_omega, [&](std::size_t i) { return data.added_mass[i](k, j); },
                                             [&](std::size_t i) { return a[i](k, j); }),
                      detail::relative_error(data.omegas, minimum_omega, [&](std::size_t i) { return data.damping[i](k, j); },
                                             [&](std::size_t i) { return b[i](k, j); })});
  }
  return errors;
}

ElevationResponses::ElevationResponses(const RadiationData& data, double time_step, double cutoff_time) {
  dt_ = time_step;
  samples_ = static_cast<std::size_t>(std::ceil(cutoff_time / dt_)) + 1;
  std::array<std::vector<double>, 6> real_part;
  std::array<Tail, 6> tails;
  for (int sm = 0; sm < 6; ++sm) {
    real_part[sm].resize(data.omegas.size());
    for (std::size_t i = 0; i < data.omegas.size(); ++i) {
      // Re[H / (i omega)] = Im H / omega: the elevation per unit velocity.
      real_part[sm][i] = data.side_elevation[i][sm / 3](sm % 3).imag() / data.omegas[i];
    }
    tails[sm] = fit_tail(data.omegas, real_part[sm]);
  }
  // Each series starts from its first value at omega = 0 (the elevation per unit velocity stays
  // finite as omega -> 0).
  std::vector<double> at_zero(6);
  for (int sm = 0; sm < 6; ++sm) at_zero[sm] = real_part[sm].empty() ? 0.0 : real_part[sm].front();
  const std::array<bool, 6> every{true, true, true, true, true, true};
  detail::tabulate_kernels(data.omegas, real_part, tails, every, dt_, samples_, kernels_, at_zero);
}

std::complex<double> ElevationResponses::rebuilt(int side, int mode, double omega) const {
  // G(omega) = int_0^T h(t) e^{-i omega t} dt
  const auto [c, s] = fourier_of_samples(kernels_[side * 3 + mode], dt_, omega);
  return {c, -s};
}

}  // namespace seastrip::memory
