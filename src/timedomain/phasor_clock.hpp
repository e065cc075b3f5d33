#pragma once
// Private to the timedomain module: e^{i (omega_c t + phase_c)} of every wave component at the
// times the integrators evaluate, which are multiples of h/2. From the previous time by the
// rotation e^{i omega_c h/2} (or its square), and exactly by the library every 32 half-steps, so
// the rounding of the products (~1e-16 each) stays below 1e-14.
#include <cmath>
#include <complex>
#include <limits>
#include <vector>

namespace seastrip::timedomain::detail {

class PhasorClock {
 public:
  PhasorClock(std::vector<double> omegas, std::vector<double> phases, double time_step)
      : omegas_(std::move(omegas)), phases_(std::move(phases)), h_(time_step), phasor_(omegas_.size()), rotation_(omegas_.size()) {
    for (std::size_t c = 0; c < omegas_.size(); ++c) rotation_[c] = std::polar(1.0, omegas_[c] * 0.5 * h_);
  }

  /// The unit phasors at t (a multiple of h/2 for the recurrences; any t works).
  const std::vector<std::complex<double>>& at(double t) {
    if (t == time_) return phasor_;
    const double half_steps_real = 2.0 * t / h_;
    const long half_steps = std::lround(half_steps_real);
    const bool on_grid = std::abs(half_steps_real - static_cast<double>(half_steps)) < 1e-9;
    if (on_grid && half_steps == half_steps_ + 1 && half_steps % 32 != 0) {
      for (std::size_t c = 0; c < phasor_.size(); ++c) phasor_[c] = multiply(phasor_[c], rotation_[c]);
    } else if (on_grid && half_steps == half_steps_ + 2 && half_steps % 32 > 1) {
      for (std::size_t c = 0; c < phasor_.size(); ++c) phasor_[c] = multiply(phasor_[c], multiply(rotation_[c], rotation_[c]));
    } else {
      for (std::size_t c = 0; c < phasor_.size(); ++c) phasor_[c] = std::polar(1.0, omegas_[c] * t + phases_[c]);
    }
    time_ = t;
    half_steps_ = on_grid ? half_steps : -10;
    return phasor_;
  }

 private:
  // The plain product (no C99 Annex G inf/NaN recovery; the phasors are unit numbers).
  static std::complex<double> multiply(std::complex<double> a, std::complex<double> b) {
    return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
  }
  std::vector<double> omegas_, phases_;
  double h_;
  std::vector<std::complex<double>> phasor_, rotation_;
  double time_ = std::numeric_limits<double>::quiet_NaN();
  long half_steps_ = -10;
};

}  // namespace seastrip::timedomain::detail
