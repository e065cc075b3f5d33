#pragma once
// The section solver's LU factorisation of its influence matrix, in place, with a singularity
// check that costs no more than the solve itself. Private to src/bem2d.

#include <Eigen/Dense>
#include <complex>
#include <vector>

namespace seastrip::bem2d::detail {

/// P A = L U of a square complex matrix, factorised in place by Eigen's partial-pivoting kernel
/// (`Eigen::internal::partial_lu_inplace`, the one `Eigen::PartialPivLU` runs), and solved by the
/// same permutation and triangular solves: the solutions are those of PartialPivLU to the bit.
///
/// Why not PartialPivLU itself: it takes the matrix's L1 norm by std::abs, a hypot per entry, and
/// its rcond() runs up to ten further solves with allocations. On the 24-panel sections of the
/// main example the two were a tenth of the whole run (perf). Here the norm uses
/// sqrt(re^2 + im^2) and the inverse's norm is bounded below by a few one-column solves.
class InPlaceComplexLu {
 public:
  /// Factorises `matrix` (n x n) in place: it becomes L (unit lower, below the diagonal) and U.
  void factorise(Eigen::Map<Eigen::MatrixXcd> matrix);

  /// Solves A X = B for the factorised A; `columns` holds B on entry and X on return. Once per
  /// factorisation it also makes one step of Higham's (1988) estimate of ||A^-1||_1 (three
  /// more solves of one column), for the condition bound. Allocates nothing while n and the
  /// column count stay as in the previous solve.
  void solve_in_place(Eigen::Ref<Eigen::MatrixXcd> columns);

  /// 1 / (||A||_1 beta), with beta = max ||x||_1 / ||b||_1 over the first column of each solve
  /// since factorise() and the estimate's vectors: a lower bound of ||A^-1||_1, so that the result
  /// bounds the reciprocal condition number from above (as LAPACK's and Eigen's estimates do).
  /// NaN when one of those solutions is.
  [[nodiscard]] double reciprocal_condition_bound() const;

 private:
  [[nodiscard]] Eigen::Map<const Eigen::MatrixXcd> lu() const { return {lu_data_, size_, size_}; }
  void solve_columns(Eigen::Ref<Eigen::MatrixXcd> columns) const;
  void probe_inverse();
  void raise_inverse_bound(double rhs_norm, double solution_norm);

  const std::complex<double>* lu_data_ = nullptr;
  Eigen::Index size_ = 0;
  Eigen::Transpositions<Eigen::Dynamic> row_transpositions_;
  double matrix_l1_norm_ = 0.0;
  double inverse_l1_norm_bound_ = 0.0;
  bool probed_ = false;
  std::vector<std::complex<double>> probe_;
};

}  // namespace seastrip::bem2d::detail
