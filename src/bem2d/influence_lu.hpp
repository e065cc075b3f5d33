#pragma once
// The section solver's factorisation of its influence matrix, with a singularity check that costs
// no more than the solve itself. Private to src/bem2d.

#include <Eigen/Dense>
#include <complex>
#include <vector>

namespace seastrip::bem2d::detail {

/// P A = L U of a square real or complex matrix, factorised in place. A complex matrix is
/// factorised by Eigen's partial-pivoting kernel (`Eigen::internal::partial_lu_inplace`) and
/// solved by the permutation and triangular solves `Eigen::PartialPivLU` runs, so its solutions
/// are PartialPivLU's to the bit; a real one is factorised and solved by real_lu_kernel.hpp's,
/// which picks the same pivots and is faster on the solver's sizes (its solutions agree with
/// PartialPivLU's to rounding).
///
/// Why not PartialPivLU itself: it takes the matrix's L1 norm by std::abs, a hypot per entry, and
/// its rcond() runs up to ten further solves with allocations. On the 24-panel sections of the
/// main example the two were a tenth of the whole run (perf). Here the norm uses
/// sqrt(re^2 + im^2) and the inverse's norm is bounded below by a few one-column solves.
template <typename Scalar>
class InPlaceLu {
 public:
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

  /// Factorises `matrix` (n x n) in place: it becomes L (unit lower, below the diagonal) and U.
  void factorise(Eigen::Map<Matrix> matrix);

  /// Solves A X = B for the factorised A; `columns` holds B on entry and X on return. Once per
  /// factorisation it also makes one step of Higham's (1988) estimate of ||A^-1||_1 (three
  /// more solves of one column), for the condition bound. Allocates nothing while n and the
  /// column count stay as in the previous solve.
  void solve_in_place(Eigen::Ref<Matrix> columns);

  /// Solves A^T X = B (the transpose, not the adjoint) for the factorised A, in place. It leaves
  /// the condition bound as the forward solves made it. Allocates nothing.
  void solve_transposed_in_place(Eigen::Ref<Matrix> columns) const;

  /// 1 / (||A||_1 beta), with beta = max ||x||_1 / ||b||_1 over the first column of each solve
  /// since factorise() and the estimate's vectors: a lower bound of ||A^-1||_1, so that the result
  /// bounds the reciprocal condition number from above (as LAPACK's and Eigen's estimates do).
  /// NaN when one of those solutions is.
  [[nodiscard]] double reciprocal_condition_bound() const;

  /// beta above: the estimate of ||A^-1||_1 (a lower bound of it).
  [[nodiscard]] double inverse_l1_norm_estimate() const { return inverse_l1_norm_bound_; }

 private:
  [[nodiscard]] Eigen::Map<const Matrix> lu() const { return {lu_data_, size_, size_}; }
  [[nodiscard]] Eigen::Map<Eigen::Transpositions<Eigen::Dynamic>> row_transpositions() const { return {row_pivots_.data(), size_}; }
  void solve_columns(Eigen::Ref<Matrix> columns) const;
  void probe_inverse();
  /// The probe's start, Higham's alternating vector, into `probe` (n entries); returns its L1 norm.
  double fill_probe(Eigen::Ref<Vector> probe);
  /// The probe from its first solution, in probe_: the bound, then A^-H sign(x) and A^-1 e_j.
  void finish_probe(double probe_norm);
  void raise_inverse_bound(double rhs_norm, double solution_norm);

  const Scalar* lu_data_ = nullptr;
  Eigen::Index size_ = 0;
  /// The row interchanges' indices (LAPACK's ipiv, from 0). Only grown: a Richardson pair's two
  /// meshes take turns on one workspace, and a vector resized to each in turn reallocated.
  std::vector<Eigen::Transpositions<Eigen::Dynamic>::StorageIndex> row_pivots_;
  double matrix_l1_norm_ = 0.0;
  double inverse_l1_norm_bound_ = 0.0;
  bool probed_ = false;
  std::vector<Scalar> probe_;
  std::vector<Scalar> paired_;  ///< a single column and the probe's start, solved as one pair
};

using InPlaceComplexLu = InPlaceLu<std::complex<double>>;
using InPlaceRealLu = InPlaceLu<double>;

/// A = R + i M, R and M real and M of small rank (at most `max_rank`), solved by a real LU of R
/// and the Sherman-Morrison-Woodbury formula (Golub & Van Loan 2013, eq. 2.1.4):
///   M = U V^T,  S = I + i V^T R^-1 U,  A^-1 B = R^-1 B - (R^-1 U) S^-1 (i V^T R^-1 B).
/// Why: in deep water the imaginary part of the 2D wave Green function, -2 pi e^{K(z+zeta)}
/// cos K(y - eta), is separable (cos K(y - eta) = cos Ky cos K eta + sin Ky sin K eta), so the
/// influence matrix's imaginary part has rank 2 on a full contour and rank 1 in each parity block
/// of a symmetric one (in finite depth the propagating mode's term likewise). A real LU costs a
/// quarter of a complex one's operations.
///
/// U and V are found from M itself by cross approximation with full pivoting (Bebendorf 2000),
/// and the split is only taken when the rest, M - U V^T, is below `rank_tolerance` max |M_ij|:
/// the solutions are then those of a matrix that differs from A by rounding.
class RealPlusLowRankLu {
 public:
  static constexpr int max_rank = 4;
  /// The largest |M - U V^T|_ij accepted, relative to max |M_ij|.
  static constexpr double rank_tolerance = 1e-12;
  /// The smallest estimate of A's reciprocal condition (L1) accepted: below it, R alone or the
  /// capacitance S may be ill-conditioned even where A is not (det R is real and changes sign
  /// with the frequency), and the formula would lose digits that a complex LU keeps.
  static constexpr double smallest_reciprocal_condition = 1e-7;

  /// Splits and factorises A (n x n; not modified). False when M is not of small rank or the
  /// split is ill-conditioned: then nothing here is usable and A is to be factorised as complex.
  [[nodiscard]] bool factorise(Eigen::Map<const Eigen::MatrixXcd> matrix);

  /// Solves A X = B in place (`columns` holds B on entry, X on return) after a successful
  /// factorise(). Allocates nothing while n and the column count stay as before.
  void solve_in_place(Eigen::Ref<Eigen::MatrixXcd> columns);

  /// Solves A^T X = B in place after a successful factorise(): A^T = R^T + i V U^T, whose
  /// capacitance I + i U^T R^-T V is S^T, so A^-T B = R^-T B - (R^-T V) S^-T (i U^T R^-T B).
  /// R^-T V is formed at the first transposed solve after factorise(). Allocates nothing while n
  /// and the column count stay as before.
  void solve_transposed_in_place(Eigen::Ref<Eigen::MatrixXcd> columns);

  /// 1 / (||A||_1 ||R^-1||_1 (1 + ||R^-1 U||_1 ||S^-1||_1 ||V^T||_1)), with ||R^-1||_1 by the
  /// real LU's estimate; the bracket bounds ||A^-1|| / ||R^-1|| since
  /// A^-1 = (I - i R^-1 U S^-1 V^T) R^-1. At least smallest_reciprocal_condition after a
  /// successful factorise().
  [[nodiscard]] double reciprocal_condition_estimate() const { return reciprocal_condition_; }

  /// The rank of M found by the last successful factorise().
  [[nodiscard]] int rank() const { return rank_; }

 private:
  [[nodiscard]] bool split(Eigen::Map<const Eigen::MatrixXcd> matrix);
  [[nodiscard]] bool factorise_real_part();
  /// B's real and imaginary parts side by side in columns_ (n x 2 count).
  Eigen::Map<Eigen::MatrixXd> split_columns(Eigen::Ref<const Eigen::MatrixXcd> columns);
  template <typename Capacitance>
  void apply_correction(Eigen::Ref<Eigen::MatrixXcd> columns, Eigen::Map<const Eigen::MatrixXd> projection_basis,
                        Eigen::Map<const Eigen::MatrixXd> correction_basis, const Capacitance& capacitance) const;

  Eigen::Index size_ = 0;
  int rank_ = 0;
  double matrix_l1_norm_ = 0.0;
  double reciprocal_condition_ = 0.0;
  std::vector<double> real_, rest_, left_, right_, inverse_left_, inverse_transposed_right_, columns_;
  bool transposed_ready_ = false;  ///< inverse_transposed_right_ = R^-T V holds for this factorise()
  InPlaceRealLu real_lu_;
  Eigen::Matrix<std::complex<double>, Eigen::Dynamic, Eigen::Dynamic, 0, max_rank, max_rank> capacitance_inverse_;
};

/// The influence matrix's LU as the section solver uses it: the real-plus-low-rank split when it
/// applies and is well conditioned, else the complex LU in place.
class InfluenceLu {
 public:
  /// Factorises `matrix`; it is overwritten only when the complex LU is taken.
  void factorise(Eigen::Map<Eigen::MatrixXcd> matrix);
  void solve_in_place(Eigen::Ref<Eigen::MatrixXcd> columns);
  /// A^T X = B in place (the transpose, not the adjoint): the diffraction problems' outputs are
  /// linear functionals of their solutions, c^T A^-1 b = (A^-T c)^T b (section_solver.cpp).
  void solve_transposed_in_place(Eigen::Ref<Eigen::MatrixXcd> columns);
  /// The complex LU's reciprocal_condition_bound(), or the split's estimate (at least
  /// RealPlusLowRankLu::smallest_reciprocal_condition).
  [[nodiscard]] double reciprocal_condition() const;
  /// Whether the last factorise() took the split.
  [[nodiscard]] bool split() const { return split_; }

 private:
  RealPlusLowRankLu split_lu_;
  InPlaceComplexLu complex_lu_;
  bool split_ = false;
};

}  // namespace seastrip::bem2d::detail
