#pragma once
/// \file
/// State-space approximation of the radiation memory: each retardation function K_kj(t) is
/// replaced by a linear system x' = A x + B u, y = C x whose impulse response C e^{At} B fits K,
/// so the convolution int K(t - tau) x_j'(tau) d tau becomes y with u = x_j' (Kristiansen &
/// Egeland 2003; Taghipour, Perez & Moan 2008). The realisation is found from the Hankel matrix
/// of K samples by SVD (Kung 1978), and the order is the smallest that meets the accuracy
/// target while every pole is stable.

#include <Eigen/Core>
#include <array>
#include <complex>
#include <string>
#include <vector>

#include "seastrip/memory/retardation.hpp"

namespace seastrip::memory {

struct StateSpaceOptions {
  double target_error = 0.001;  ///< relative L2 error of C e^{At} B against K over the cut-off window
  int max_order = 24;          ///< largest order tried
  void validate(const std::string& source = "state-space options") const;
};

/// The section simulation's fit target in water of depth `water_depth` [m]: 0.1 % in deep water,
/// 0.3 % in finite depth, where the damping does not vanish as omega -> 0 and the kernels' slow
/// tail keeps every stable realisation of the thesis triangle's K33 above 0.17 % (orders up to
/// 40); at 0.3 % the 2D time domain still equals the frequency domain within 0.45 %
/// (TimeDomain.StateSpaceEqualsFrequencyDomainInFiniteDepth).
[[nodiscard]] StateSpaceOptions section_state_space_options(double water_depth);

/// One kernel's realisation (order 0 for an inactive entry).
struct KernelRealisation {
  Eigen::MatrixXd a;  ///< r x r, continuous time
  Eigen::VectorXd b;  ///< r
  Eigen::RowVectorXd c;
  double fit_error = 0.0;   ///< relative L2 error against the K samples
  bool stable = true;       ///< every eigenvalue of a has a negative real part
  double minimum_damping = 0.0;  ///< min over the check grid of Re[c (i omega - a)^-1 b] / max |b_kj|
  [[nodiscard]] int order() const { return static_cast<int>(a.rows()); }
  /// Impulse response C e^{At} B.
  [[nodiscard]] double impulse_response(double t) const;
  /// Transfer function C (i omega - A)^-1 B: its real part rebuilds b(omega).
  [[nodiscard]] std::complex<double> transfer(double omega) const;
};

/// Realisation of one sampled kernel (values at n dt): the lowest order meeting the target with
/// every pole stable; an all-zero kernel gives order 0. Throws NumericalError naming `name` and
/// the best error reached. `check_omegas` fill `minimum_damping`.
[[nodiscard]] KernelRealisation realise_kernel(const std::vector<double>& values, double dt, const StateSpaceOptions& options,
                                               const std::string& name, const std::vector<double>& check_omegas = {});

/// Realisations of all nine K_kj; throws NumericalError if an active entry cannot be fitted
/// to the target with a stable system (names the entry and the best error reached).
class StateSpaceRadiation {
 public:
  StateSpaceRadiation() = default;
  explicit StateSpaceRadiation(const RetardationFunctions& kernels, const StateSpaceOptions& options = {},
                               const std::vector<double>& check_omegas = {});
  [[nodiscard]] const KernelRealisation& entry(int k, int j) const { return entries_[k * 3 + j]; }
  [[nodiscard]] int total_order() const;

 private:
  std::array<KernelRealisation, 9> entries_;
};

}  // namespace seastrip::memory
