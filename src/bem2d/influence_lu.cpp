#include "influence_lu.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace seastrip::bem2d::detail {
namespace {

// sum |z_i| with |z| = sqrt(re^2 + im^2): the arguments are moderate, so std::abs's
// overflow-safe hypot buys nothing here.
template <typename Column>
double l1_norm(const Column& column) {
  return column.cwiseAbs2().cwiseSqrt().sum();
}

}  // namespace

void InPlaceComplexLu::factorise(Eigen::Map<Eigen::MatrixXcd> matrix) {
  lu_data_ = matrix.data();
  size_ = matrix.rows();
  matrix_l1_norm_ = 0.0;
  for (Eigen::Index j = 0; j < matrix.cols(); ++j) matrix_l1_norm_ = std::max(matrix_l1_norm_, l1_norm(matrix.col(j)));
  row_transpositions_.resize(matrix.rows());
  Eigen::Transpositions<Eigen::Dynamic>::StorageIndex transposition_count = 0;
  Eigen::internal::partial_lu_inplace(matrix, row_transpositions_, transposition_count);
  inverse_l1_norm_bound_ = 0.0;
  probed_ = false;
}

void InPlaceComplexLu::solve_columns(Eigen::Ref<Eigen::MatrixXcd> columns) const {
  columns = row_transpositions_ * columns;  // as PartialPivLU: P b, then L, then U
  lu().triangularView<Eigen::UnitLower>().solveInPlace(columns);
  lu().triangularView<Eigen::Upper>().solveInPlace(columns);
}

void InPlaceComplexLu::solve_in_place(Eigen::Ref<Eigen::MatrixXcd> columns) {
  // The first column's solution bounds ||A^-1||_1 too, for the price of two norms; the others
  // would cost a square root per entry each (a strip station solves 25 headings at once).
  const double first_norm = columns.cols() > 0 ? l1_norm(columns.col(0)) : 0.0;
  solve_columns(columns);
  if (columns.cols() > 0) raise_inverse_bound(first_norm, l1_norm(columns.col(0)));
  if (!probed_ && size_ >= 2) probe_inverse();
}

// One step of Hager's method in Higham's (1988, Algorithm 4.1) complex form, started from the
// alternating vector b_i = (-1)^i (1 + i / (n - 1)) that LAPACK's xLACON and Eigen's rcond also
// try: x = A^-1 b, z = A^-H sign(x), then x = A^-1 e_j at the largest |z_j|. It catches a
// near-singular matrix whose inverse the right-hand sides happen not to excite.
void InPlaceComplexLu::probe_inverse() {
  const Eigen::Index n = size_;
  probe_.resize(static_cast<std::size_t>(n));
  Eigen::Map<Eigen::VectorXcd> probe(probe_.data(), n);
  for (Eigen::Index i = 0; i < n; ++i) {
    probe(i) = (i % 2 == 0 ? 1.0 : -1.0) * (1.0 + static_cast<double>(i) / static_cast<double>(n - 1));
  }
  const double probe_norm = l1_norm(probe);
  solve_columns(probe);
  raise_inverse_bound(probe_norm, l1_norm(probe));
  for (Eigen::Index i = 0; i < n; ++i) {
    const double magnitude = std::sqrt(std::norm(probe(i)));
    probe(i) = magnitude > 0.0 ? probe(i) / magnitude : std::complex<double>(1.0);
  }
  // A^H = U^H L^H P: solve U^H w = s, then L^H y = w, then z = P^T y.
  lu().triangularView<Eigen::Upper>().adjoint().solveInPlace(probe);
  lu().triangularView<Eigen::UnitLower>().adjoint().solveInPlace(probe);
  probe = row_transpositions_.transpose() * probe;
  Eigen::Index largest = 0;
  probe.cwiseAbs2().maxCoeff(&largest);
  probe.setZero();
  probe(largest) = 1.0;
  solve_columns(probe);
  raise_inverse_bound(1.0, l1_norm(probe));
  probed_ = true;
}

void InPlaceComplexLu::raise_inverse_bound(double rhs_norm, double solution_norm) {
  // NaN propagates (std::max would drop it): a NaN solution must fail the check.
  const double ratio = solution_norm / rhs_norm;
  if (rhs_norm > 0.0 && !(ratio <= inverse_l1_norm_bound_)) inverse_l1_norm_bound_ = ratio;
}

double InPlaceComplexLu::reciprocal_condition_bound() const {
  if (!(inverse_l1_norm_bound_ > 0.0) || !(matrix_l1_norm_ > 0.0)) {
    return inverse_l1_norm_bound_ == inverse_l1_norm_bound_ ? 0.0 : std::numeric_limits<double>::quiet_NaN();
  }
  return 1.0 / (matrix_l1_norm_ * inverse_l1_norm_bound_);
}

}  // namespace seastrip::bem2d::detail
