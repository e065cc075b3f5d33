#include "seastrip/memory/state_space.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "seastrip/core/constants.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/waves/finite_depth.hpp"

namespace seastrip::memory {
namespace {

using complex = std::complex<double>;

struct Candidate {
  KernelRealisation realisation;
  bool valid = false;
};

// Kung's realisation of order r from the Hankel SVD, converted to continuous time.
Candidate realise(const Eigen::MatrixXd& u, const Eigen::VectorXd& s, const Eigen::MatrixXd& v, int r, double step) {
  Candidate candidate;
  const int rows = static_cast<int>(u.rows());
  const Eigen::VectorXd root = s.head(r).cwiseSqrt();
  const Eigen::MatrixXd observability = u.leftCols(r) * root.asDiagonal();
  const Eigen::MatrixXd controllability = root.asDiagonal() * v.leftCols(r).transpose();
  const Eigen::MatrixXd upper = observability.topRows(rows - 1);
  const Eigen::MatrixXd lower = observability.bottomRows(rows - 1);
  const Eigen::MatrixXd a_discrete = upper.completeOrthogonalDecomposition().solve(lower);
  Eigen::EigenSolver<Eigen::MatrixXd> eigen(a_discrete);
  if (eigen.info() != Eigen::Success) return candidate;
  const Eigen::VectorXcd lambda = eigen.eigenvalues();
  Eigen::VectorXcd log_lambda(r);
  for (int i = 0; i < r; ++i) {
    const complex l = lambda(i);
    // A real negative eigenvalue has no real continuous-time counterpart; |l| >= 1 is unstable.
    if (std::abs(l) >= 1.0 || (std::abs(l.imag()) < 1e-12 && l.real() <= 0.0)) return candidate;
    log_lambda(i) = std::log(l) / step;
  }
  const Eigen::MatrixXcd vectors = eigen.eigenvectors();
  const Eigen::MatrixXcd a_continuous = vectors * log_lambda.asDiagonal() * vectors.inverse();
  if (!a_continuous.allFinite() || a_continuous.imag().cwiseAbs().maxCoeff() > 1e-6 * a_continuous.cwiseAbs().maxCoeff()) {
    return candidate;
  }
  candidate.realisation.a = a_continuous.real();
  candidate.realisation.b = controllability.col(0);
  candidate.realisation.c = observability.row(0);
  candidate.realisation.stable = true;
  for (int i = 0; i < r; ++i) candidate.realisation.stable = candidate.realisation.stable && log_lambda(i).real() < 0.0;
  candidate.valid = candidate.realisation.stable;
  return candidate;
}

}  // namespace

void StateSpaceOptions::validate(const std::string& source) const {
  IssueList issues;
  if (!(target_error > 0.0 && target_error < 1.0)) {
    issues.add({source, 0, "target_error", fmt::format("{}", target_error), "must be in (0, 1)"});
  }
  if (max_order < 1 || max_order > 60) {
    issues.add({source, 0, "max_order", fmt::format("{}", max_order), "must be in [1, 60]"});
  }
  issues.throw_if_any();
}

StateSpaceOptions section_state_space_options(double water_depth) {
  StateSpaceOptions options;
  if (water_depth < waves::deep_water) options.target_error = 0.003;
  return options;
}

double KernelRealisation::impulse_response(double t) const {
  if (order() == 0) return 0.0;
  // e^{At} by scaling and squaring of a small matrix is overkill here: use the eigensystem.
  Eigen::EigenSolver<Eigen::MatrixXd> eigen(a);
  const Eigen::MatrixXcd vectors = eigen.eigenvectors();
  const Eigen::VectorXcd left = c.cast<complex>() * vectors;
  const Eigen::VectorXcd right = vectors.inverse() * b.cast<complex>();
  complex sum = 0.0;
  for (int i = 0; i < order(); ++i) sum += left(i) * std::exp(eigen.eigenvalues()(i) * t) * right(i);
  return sum.real();
}

std::complex<double> KernelRealisation::transfer(double omega) const {
  if (order() == 0) return 0.0;
  const Eigen::MatrixXcd system = complex(0.0, omega) * Eigen::MatrixXcd::Identity(order(), order()) - a.cast<complex>();
  const Eigen::VectorXcd x = system.partialPivLu().solve(b.cast<complex>());
  return (c.cast<complex>() * x)(0);
}

KernelRealisation realise_kernel(const std::vector<double>& values, double dt, const StateSpaceOptions& options,
                                 const std::string& name, const std::vector<double>& check_omegas) {
  options.validate();
  const std::size_t samples = values.size();
  double maximum = 0.0;
  for (double v : values) maximum = std::max(maximum, std::abs(v));
  if (maximum == 0.0) return {};
  // Fit window: where |K| exceeds 1e-3 of its maximum; Hankel step so that 2 L steps span it,
  // with L = 60 rows for short kernels and up to 120 for long ones (the ships' slowly decaying
  // Lambda parts), so that the step still resolves the kernel's first oscillations.
  std::size_t window = 1;
  for (std::size_t n = samples; n-- > 0;) {
    if (std::abs(values[n]) > 1e-3 * maximum) {
      window = n + 1;
      break;
    }
  }
  const int half = static_cast<int>(std::clamp<std::size_t>(window / 20, 60, 120));
  const auto stride = std::max<std::size_t>(1, window / (2 * half));
  const double step = dt * static_cast<double>(stride);
  Eigen::MatrixXd hankel(half, half);
  for (int r = 0; r < half; ++r) {
    for (int c = 0; c < half; ++c) {
      const std::size_t n = static_cast<std::size_t>(r + c) * stride;
      hankel(r, c) = n < samples ? values[n] : 0.0;
    }
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(hankel, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Candidate best;
  double best_error = 1e300;
  for (int order = 1; order <= std::min(options.max_order, half - 1); ++order) {
    Candidate candidate = realise(svd.matrixU(), svd.singularValues(), svd.matrixV(), order, step);
    if (!candidate.valid) continue;
    double error = 0.0;
    // Error on a subsample of the fine grid (every few samples) is enough to rank orders.
    const std::size_t every = std::max<std::size_t>(1, samples / 2000);
    double sampled_norm = 0.0;
    Eigen::EigenSolver<Eigen::MatrixXd> eigen(candidate.realisation.a);
    const Eigen::MatrixXcd vectors = eigen.eigenvectors();
    const Eigen::VectorXcd left = candidate.realisation.c.cast<complex>() * vectors;
    const Eigen::VectorXcd right = vectors.inverse() * candidate.realisation.b.cast<complex>();
    for (std::size_t n = 0; n < samples; n += every) {
      complex fit = 0.0;
      const double t = static_cast<double>(n) * dt;
      for (int i = 0; i < order; ++i) fit += left(i) * std::exp(eigen.eigenvalues()(i) * t) * right(i);
      error += (fit.real() - values[n]) * (fit.real() - values[n]);
      sampled_norm += values[n] * values[n];
    }
    error = std::sqrt(error / sampled_norm);
    candidate.realisation.fit_error = error;
    if (error < best_error) {
      best_error = error;
      best = candidate;
    }
    if (error <= options.target_error) break;
  }
  if (!best.valid || best_error > options.target_error) {
    throw NumericalError(fmt::format(
        "state-space fit of {} failed: best stable order reaches a relative error of {:.3g} (target {:.3g}); "
        "raise state_space.max_order or the target, or use the convolution engine",
        name, best.valid ? best_error : 1.0, options.target_error));
  }
  double damping_scale = 0.0;
  double minimum = 0.0;
  for (double omega : check_omegas) {
    const double rebuilt = best.realisation.transfer(omega).real();
    damping_scale = std::max(damping_scale, std::abs(rebuilt));
    minimum = std::min(minimum, rebuilt);
  }
  best.realisation.minimum_damping = damping_scale > 0.0 ? minimum / damping_scale : 0.0;
  return best.realisation;
}

StateSpaceRadiation::StateSpaceRadiation(const RetardationFunctions& kernels, const StateSpaceOptions& options,
                                         const std::vector<double>& check_omegas) {
  options.validate();
  for (int kj = 0; kj < 9; ++kj) {
    const int k = kj / 3;
    const int j = kj % 3;
    if (!kernels.active(k, j)) continue;
    std::vector<double> values(kernels.samples());
    for (std::size_t n = 0; n < values.size(); ++n) values[n] = kernels.sample(k, j, n);
    entries_[kj] = realise_kernel(values, kernels.time_step(), options, fmt::format("K{}{}", k + 2, j + 2), check_omegas);
  }
}

int StateSpaceRadiation::total_order() const {
  int total = 0;
  for (const auto& e : entries_) total += e.order();
  return total;
}

}  // namespace seastrip::memory
