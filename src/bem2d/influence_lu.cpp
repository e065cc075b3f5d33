#include "influence_lu.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "real_lu_kernel.hpp"

namespace seastrip::bem2d::detail {
namespace {

// sum |z_i| with |z| = sqrt(re^2 + im^2): the arguments are moderate, so std::abs's
// overflow-safe hypot buys nothing here. Real columns without the square root.
template <typename Column>
double l1_norm(const Column& column) {
  if constexpr (Eigen::NumTraits<typename Column::Scalar>::IsComplex) {
    return column.cwiseAbs2().cwiseSqrt().sum();
  } else {
    return column.cwiseAbs().sum();
  }
}

}  // namespace

template <typename Scalar>
void InPlaceLu<Scalar>::factorise(Eigen::Map<Matrix> matrix) {
  lu_data_ = matrix.data();
  size_ = matrix.rows();
  matrix_l1_norm_ = 0.0;
  for (Eigen::Index j = 0; j < matrix.cols(); ++j) matrix_l1_norm_ = std::max(matrix_l1_norm_, l1_norm(matrix.col(j)));
  // At least one entry, so that the map's pointer is never null (UBSan: no offset from null).
  if (row_pivots_.size() < static_cast<std::size_t>(size_) + 1) row_pivots_.resize(static_cast<std::size_t>(size_) + 1);
  if constexpr (std::is_same_v<Scalar, double>) {
    factorise_real_lu(matrix.data(), static_cast<int>(size_), row_pivots_.data());
  } else {
    // partial_lu_inplace's kernel, called directly: that function takes an owning Transpositions.
    using StorageIndex = Eigen::Transpositions<Eigen::Dynamic>::StorageIndex;
    StorageIndex transposition_count = 0;
    if (size_ > 0) {
      Eigen::internal::partial_lu_impl<Scalar, Eigen::ColMajor, StorageIndex>::blocked_lu(size_, size_, matrix.data(), matrix.outerStride(),
                                                                                        row_pivots_.data(), transposition_count);
    }
  }
  inverse_l1_norm_bound_ = 0.0;
  probed_ = false;
}

template <typename Scalar>
void InPlaceLu<Scalar>::solve_columns(Eigen::Ref<Matrix> columns) const {
  if constexpr (std::is_same_v<Scalar, double>) {
    // The solver's few right-hand sides of a few dozen unknowns: Eigen's blocked triangular
    // solves spent more on packing than on products there (real_lu_kernel.hpp).
    solve_real_lu(lu_data_, static_cast<int>(size_), row_pivots_.data(), columns.data(), static_cast<int>(columns.cols()), columns.outerStride());
  } else {
    columns = row_transpositions() * columns;  // as PartialPivLU: P b, then L, then U
    lu().template triangularView<Eigen::UnitLower>().solveInPlace(columns);
    lu().template triangularView<Eigen::Upper>().solveInPlace(columns);
  }
}

template <typename Scalar>
void InPlaceLu<Scalar>::solve_in_place(Eigen::Ref<Matrix> columns) {
  const bool probe = !probed_ && size_ >= 2;
  // A single column and the probe's first solve as one pair: the real kernel solves two
  // right-hand sides in one pass, and on the solver's few dozen unknowns a pass costs about as
  // much for two as for one (the Woodbury split solves its rank-one basis alone, then probes).
  // Each column's operations are the same as alone, so are its bits (not so for Eigen's complex
  // triangular solves, whose several-column kernel sums in another order: real only).
  if (std::is_same_v<Scalar, double> && probe && columns.cols() == 1) {
    const Eigen::Index n = size_;
    paired_.resize(static_cast<std::size_t>(2 * n));
    probe_.resize(static_cast<std::size_t>(n));
    Eigen::Map<Matrix> pair(paired_.data(), n, 2);
    pair.col(0) = columns.col(0);
    const double probe_norm = fill_probe(pair.col(1));
    const double first_norm = l1_norm(pair.col(0));
    solve_columns(pair);
    columns.col(0) = pair.col(0);
    raise_inverse_bound(first_norm, l1_norm(pair.col(0)));
    Eigen::Map<Vector>(probe_.data(), n) = pair.col(1);
    finish_probe(probe_norm);
    return;
  }
  // The first column's solution bounds ||A^-1||_1 too, for the price of two norms; the others
  // would cost a square root per entry each (a strip station solves 25 headings at once).
  if (columns.cols() > 0) {  // none: only the probe (an empty map's row swaps would touch null)
    const double first_norm = l1_norm(columns.col(0));
    solve_columns(columns);
    raise_inverse_bound(first_norm, l1_norm(columns.col(0)));
  }
  if (probe) probe_inverse();
}

template <typename Scalar>
void InPlaceLu<Scalar>::solve_transposed_in_place(Eigen::Ref<Matrix> columns) const {
  if (columns.cols() == 0) return;
  // A^T = U^T L^T P: solve U^T w = b, then L^T y = w, then x = P^T y.
  if constexpr (std::is_same_v<Scalar, double>) {
    solve_transposed_real_lu(lu_data_, static_cast<int>(size_), row_pivots_.data(), columns.data(), static_cast<int>(columns.cols()),
                             columns.outerStride());
  } else {
    lu().transpose().template triangularView<Eigen::Lower>().solveInPlace(columns);
    lu().transpose().template triangularView<Eigen::UnitUpper>().solveInPlace(columns);
    columns = row_transpositions().transpose() * columns;
  }
}

// One step of Hager's method in Higham's (1988, Algorithm 4.1) complex form, started from the
// alternating vector b_i = (-1)^i (1 + i / (n - 1)) that LAPACK's xLACON and Eigen's rcond also
// try: x = A^-1 b, z = A^-H sign(x), then x = A^-1 e_j at the largest |z_j|. It catches a
// near-singular matrix whose inverse the right-hand sides happen not to excite.
template <typename Scalar>
void InPlaceLu<Scalar>::probe_inverse() {
  const Eigen::Index n = size_;
  probe_.resize(static_cast<std::size_t>(n));
  Eigen::Map<Vector> probe(probe_.data(), n);
  const double probe_norm = fill_probe(probe);
  solve_columns(probe);
  finish_probe(probe_norm);
}

template <typename Scalar>
double InPlaceLu<Scalar>::fill_probe(Eigen::Ref<Vector> probe) {
  const Eigen::Index n = size_;
  for (Eigen::Index i = 0; i < n; ++i) {
    probe(i) = (i % 2 == 0 ? 1.0 : -1.0) * (1.0 + static_cast<double>(i) / static_cast<double>(n - 1));
  }
  return l1_norm(probe);
}

template <typename Scalar>
void InPlaceLu<Scalar>::finish_probe(double probe_norm) {
  const Eigen::Index n = size_;
  Eigen::Map<Vector> probe(probe_.data(), n);
  raise_inverse_bound(probe_norm, l1_norm(probe));
  for (Eigen::Index i = 0; i < n; ++i) {
    if constexpr (std::is_same_v<Scalar, double>) {
      // sign(x): x / sqrt(x^2) is that exactly, without the square root; 0 and NaN give 1.
      probe(i) = probe(i) > 0.0 ? 1.0 : (probe(i) < 0.0 ? -1.0 : 1.0);
    } else {
      const double magnitude = std::sqrt(std::norm(probe(i)));
      probe(i) = magnitude > 0.0 ? Scalar(probe(i) / magnitude) : Scalar(1.0);
    }
  }
  // A^H = U^H L^H P: solve U^H w = s, then L^H y = w, then z = P^T y (for a real A, A^T).
  if constexpr (std::is_same_v<Scalar, double>) {
    solve_transposed_in_place(probe);
  } else {
    lu().template triangularView<Eigen::Upper>().adjoint().solveInPlace(probe);
    lu().template triangularView<Eigen::UnitLower>().adjoint().solveInPlace(probe);
    probe = row_transpositions().transpose() * probe;
  }
  Eigen::Index largest = 0;
  probe.cwiseAbs2().maxCoeff(&largest);
  probe.setZero();
  probe(largest) = 1.0;
  solve_columns(probe);
  raise_inverse_bound(1.0, l1_norm(probe));
  probed_ = true;
}

template <typename Scalar>
void InPlaceLu<Scalar>::raise_inverse_bound(double rhs_norm, double solution_norm) {
  // NaN propagates (std::max would drop it): a NaN solution must fail the check.
  const double ratio = solution_norm / rhs_norm;
  if (rhs_norm > 0.0 && !(ratio <= inverse_l1_norm_bound_)) inverse_l1_norm_bound_ = ratio;
}

template <typename Scalar>
double InPlaceLu<Scalar>::reciprocal_condition_bound() const {
  if (!(inverse_l1_norm_bound_ > 0.0) || !(matrix_l1_norm_ > 0.0)) {
    return inverse_l1_norm_bound_ == inverse_l1_norm_bound_ ? 0.0 : std::numeric_limits<double>::quiet_NaN();
  }
  return 1.0 / (matrix_l1_norm_ * inverse_l1_norm_bound_);
}

template class InPlaceLu<double>;
template class InPlaceLu<std::complex<double>>;

// R = Re A into real_, M = Im A into rest_, and M = U V^T by cross approximation with full
// pivoting: take the largest remaining entry M_pq, add the rank-one term M_:q M_p: / M_pq, and
// subtract it from the rest, until the rest is below the tolerance (or the rank above max_rank).
// Column by column, so that the copies, the update and the largest |entry| vectorise; the row of
// the largest entry is then looked up in its column alone.
bool RealPlusLowRankLu::split(Eigen::Map<const Eigen::MatrixXcd> matrix) {
  const Eigen::Index n = matrix.rows();
  size_ = n;
  const auto entries = static_cast<std::size_t>(n * n);
  real_.resize(entries);
  rest_.resize(entries);
  left_.resize(static_cast<std::size_t>(n * max_rank));
  right_.resize(static_cast<std::size_t>(n * max_rank));
  // Room for the largest rank, so that a frequency whose rank is higher than the earlier ones'
  // (finite depth's propagating mode adds one) allocates nothing either.
  inverse_left_.reserve(static_cast<std::size_t>(n * max_rank));
  inverse_transposed_right_.reserve(static_cast<std::size_t>(n * max_rank));
  Eigen::Map<Eigen::MatrixXd> real(real_.data(), n, n), rest(rest_.data(), n, n);
  matrix_l1_norm_ = 0.0;
  double largest = 0.0;
  Eigen::Index pivot_column = 0;
  for (Eigen::Index j = 0; j < n; ++j) {
    real.col(j) = matrix.col(j).real();
    rest.col(j) = matrix.col(j).imag();
    // sum |A_ij| from the split parts, which vectorises (the complex column's does not).
    const double column_norm = (real.col(j).array().square() + rest.col(j).array().square()).sqrt().sum();
    if (!std::isfinite(column_norm)) return false;  // the complex LU and the solver's checks report it
    matrix_l1_norm_ = std::max(matrix_l1_norm_, column_norm);
    const double column_largest = rest.col(j).cwiseAbs().maxCoeff();
    if (column_largest > largest) largest = column_largest, pivot_column = j;
  }
  const double tolerance = rank_tolerance * largest;
  rank_ = 0;
  for (double remaining = largest; remaining > tolerance; ++rank_) {
    if (rank_ == max_rank) return false;
    Eigen::Index pivot_row = 0;
    rest.col(pivot_column).cwiseAbs().maxCoeff(&pivot_row);
    Eigen::Map<Eigen::VectorXd> u(left_.data() + rank_ * n, n), v(right_.data() + rank_ * n, n);
    u = rest.col(pivot_column);
    v = rest.row(pivot_row).transpose() / rest(pivot_row, pivot_column);
    remaining = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) {
      rest.col(j) -= v(j) * u;
      const double column_largest = rest.col(j).cwiseAbs().maxCoeff();
      if (column_largest > remaining) remaining = column_largest, pivot_column = j;
    }
  }
  return true;
}

bool RealPlusLowRankLu::factorise_real_part() {
  const Eigen::Index n = size_;
  real_lu_.factorise(Eigen::Map<Eigen::MatrixXd>(real_.data(), n, n));
  inverse_left_.assign(left_.begin(), left_.begin() + rank_ * n);
  Eigen::Map<Eigen::MatrixXd> inverse_left(inverse_left_.data(), n, rank_);  // Z = R^-1 U
  real_lu_.solve_in_place(inverse_left);  // and R's condition estimate
  const Eigen::Map<const Eigen::MatrixXd> right(right_.data(), n, rank_);
  Eigen::Matrix<std::complex<double>, Eigen::Dynamic, Eigen::Dynamic, 0, max_rank, max_rank> capacitance(rank_, rank_);
  for (int a = 0; a < rank_; ++a) {
    for (int b = 0; b < rank_; ++b) capacitance(a, b) = {a == b ? 1.0 : 0.0, right.col(a).dot(inverse_left.col(b))};
  }
  capacitance_inverse_.resize(rank_, rank_);
  if (rank_ > 0) capacitance_inverse_ = capacitance.inverse();
  const auto l1 = [](const auto& m) { return m.size() == 0 ? 0.0 : m.cwiseAbs().colwise().sum().maxCoeff(); };
  const double amplification = 1.0 + l1(inverse_left) * l1(capacitance_inverse_) * l1(right.transpose());
  reciprocal_condition_ = 1.0 / (matrix_l1_norm_ * real_lu_.inverse_l1_norm_estimate() * amplification);
  return reciprocal_condition_ >= smallest_reciprocal_condition;  // NaN: false
}

bool RealPlusLowRankLu::factorise(Eigen::Map<const Eigen::MatrixXcd> matrix) {
  reciprocal_condition_ = 0.0;
  transposed_ready_ = false;
  return split(matrix) && factorise_real_part();
}

// Woodbury's correction in either direction, column by column: with `real_solutions` holding
// R^-1 Re B then R^-1 Im B (R^-T for the transpose), x = R^-1 b - Z C (i W^T R^-1 b), where W
// (`projection_basis`) is V and Z (`correction_basis`) R^-1 U, C = S^-1; for the transpose W is U,
// Z is R^-T V and C = S^-T.
template <typename Capacitance>
void RealPlusLowRankLu::apply_correction(Eigen::Ref<Eigen::MatrixXcd> columns, Eigen::Map<const Eigen::MatrixXd> projection_basis,
                                         Eigen::Map<const Eigen::MatrixXd> correction_basis, const Capacitance& capacitance) const {
  const Eigen::Index count = columns.cols();
  const Eigen::Map<const Eigen::MatrixXd> real_solutions(columns_.data(), size_, 2 * count);
  for (Eigen::Index k = 0; k < count; ++k) {
    const auto solution_real = real_solutions.col(k), solution_imag = real_solutions.col(count + k);
    Eigen::Matrix<std::complex<double>, Eigen::Dynamic, 1, 0, max_rank, 1> projection(rank_);
    for (int r = 0; r < rank_; ++r) projection(r) = {-projection_basis.col(r).dot(solution_imag), projection_basis.col(r).dot(solution_real)};
    Eigen::Matrix<std::complex<double>, Eigen::Dynamic, 1, 0, max_rank, 1> correction(rank_);
    correction.noalias() = capacitance * projection;
    auto x_real = columns.col(k).real();
    auto x_imag = columns.col(k).imag();
    x_real = solution_real;
    x_imag = solution_imag;
    for (int r = 0; r < rank_; ++r) {
      x_real -= correction(r).real() * correction_basis.col(r);
      x_imag -= correction(r).imag() * correction_basis.col(r);
    }
  }
}

Eigen::Map<Eigen::MatrixXd> RealPlusLowRankLu::split_columns(Eigen::Ref<const Eigen::MatrixXcd> columns) {
  const Eigen::Index count = columns.cols();
  columns_.resize(static_cast<std::size_t>(2 * size_ * count));
  Eigen::Map<Eigen::MatrixXd> real_columns(columns_.data(), size_, 2 * count);  // Re B, then Im B
  real_columns.leftCols(count) = columns.real();
  real_columns.rightCols(count) = columns.imag();
  return real_columns;
}

void RealPlusLowRankLu::solve_in_place(Eigen::Ref<Eigen::MatrixXcd> columns) {
  const Eigen::Index n = size_;
  real_lu_.solve_in_place(split_columns(columns));  // R^-1 Re B, R^-1 Im B
  apply_correction(columns, Eigen::Map<const Eigen::MatrixXd>(right_.data(), n, rank_),
                   Eigen::Map<const Eigen::MatrixXd>(inverse_left_.data(), n, rank_), capacitance_inverse_);
}

void RealPlusLowRankLu::solve_transposed_in_place(Eigen::Ref<Eigen::MatrixXcd> columns) {
  const Eigen::Index n = size_;
  if (!transposed_ready_) {
    inverse_transposed_right_.assign(right_.begin(), right_.begin() + rank_ * n);
    real_lu_.solve_transposed_in_place(Eigen::Map<Eigen::MatrixXd>(inverse_transposed_right_.data(), n, rank_));  // Z' = R^-T V
    transposed_ready_ = true;
  }
  real_lu_.solve_transposed_in_place(split_columns(columns));  // R^-T Re B, R^-T Im B
  apply_correction(columns, Eigen::Map<const Eigen::MatrixXd>(left_.data(), n, rank_),
                   Eigen::Map<const Eigen::MatrixXd>(inverse_transposed_right_.data(), n, rank_), capacitance_inverse_.transpose());
}

void InfluenceLu::factorise(Eigen::Map<Eigen::MatrixXcd> matrix) {
  split_ = split_lu_.factorise(Eigen::Map<const Eigen::MatrixXcd>(matrix.data(), matrix.rows(), matrix.cols()));
  if (!split_) complex_lu_.factorise(matrix);
}

void InfluenceLu::solve_in_place(Eigen::Ref<Eigen::MatrixXcd> columns) {
  if (split_) {
    split_lu_.solve_in_place(columns);
  } else {
    complex_lu_.solve_in_place(columns);
  }
}

void InfluenceLu::solve_transposed_in_place(Eigen::Ref<Eigen::MatrixXcd> columns) {
  if (split_) {
    split_lu_.solve_transposed_in_place(columns);
  } else {
    complex_lu_.solve_transposed_in_place(columns);
  }
}

double InfluenceLu::reciprocal_condition() const {
  return split_ ? split_lu_.reciprocal_condition_estimate() : complex_lu_.reciprocal_condition_bound();
}

}  // namespace seastrip::bem2d::detail
