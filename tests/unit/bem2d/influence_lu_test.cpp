// The section solver's in-place LU (src/bem2d/influence_lu.hpp): Eigen's solutions to the bit,
// and a condition bound that still sees a singular matrix.
#include "bem2d/influence_lu.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <random>
#include <vector>

namespace {

using Eigen::MatrixXcd;
using complex = std::complex<double>;

MatrixXcd random_matrix(Eigen::Index rows, Eigen::Index cols, unsigned seed) {
  std::mt19937 engine(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  MatrixXcd m(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j) {
    for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = complex(normal(engine), normal(engine));
  }
  return m;
}

MatrixXcd random_unitary(Eigen::Index n, unsigned seed) {
  return Eigen::HouseholderQR<MatrixXcd>(random_matrix(n, n, seed)).householderQ();
}

// 1 / (||A||_1 ||A^-1||_1) from the explicit inverse.
double reciprocal_condition(const MatrixXcd& a) {
  const auto l1 = [](const MatrixXcd& m) { return m.cwiseAbs().colwise().sum().maxCoeff(); };
  return 1.0 / (l1(a) * l1(a.inverse()));
}

struct Factorised {
  std::vector<complex> storage;
  seastrip::bem2d::detail::InPlaceComplexLu lu;
  explicit Factorised(const MatrixXcd& a) : storage(a.data(), a.data() + a.size()) {
    lu.factorise(Eigen::Map<MatrixXcd>(storage.data(), a.rows(), a.cols()));
  }
};

TEST(InPlaceComplexLu, GivesEigensPartialPivLuSolutionsToTheBit) {
  for (const Eigen::Index n : {1, 7, 30, 61}) {
    const MatrixXcd a = random_matrix(n, n, 11U + static_cast<unsigned>(n));
    const MatrixXcd b = random_matrix(n, 5, 3U);
    Factorised factorised(a);
    MatrixXcd x = b;
    factorised.lu.solve_in_place(x);
    const MatrixXcd expected = Eigen::PartialPivLU<MatrixXcd>(a).solve(b);
    EXPECT_TRUE((x.array() == expected.array()).all()) << "n = " << n;
  }
}

TEST(InPlaceComplexLu, BoundsTheReciprocalConditionFromAboveAndCloseToIt) {
  // An upper bound by construction (||A^-1||_1 >= ||x||_1 / ||b||_1). On these matrices
  // (condition 1e6) it is within a factor 1.3 of the true value, Eigen's rcond() within 1.6.
  for (const unsigned seed : {1U, 2U, 3U, 4U}) {
    const Eigen::Index n = 40;
    const MatrixXcd u = random_unitary(n, seed), v = random_unitary(n, seed + 100U);
    Eigen::VectorXd singular_values(n);
    for (Eigen::Index i = 0; i < n; ++i) singular_values(i) = std::pow(1e-6, static_cast<double>(i) / (n - 1));
    const MatrixXcd a = u * singular_values.cast<complex>().asDiagonal() * v.adjoint();
    Factorised factorised(a);
    MatrixXcd x = random_matrix(n, 4, seed + 7U);
    factorised.lu.solve_in_place(x);
    const double truth = reciprocal_condition(a);
    const double bound = factorised.lu.reciprocal_condition_bound();
    EXPECT_GE(bound, truth * (1.0 - 1e-9)) << "seed " << seed;
    EXPECT_LE(bound, 2.0 * truth) << "seed " << seed;
  }
}

TEST(InPlaceComplexLu, SeesANearlySingularMatrixThatItsRightHandSidesMiss) {
  // sigma_min = 1e-18: the right-hand sides lie in the span of the other singular vectors, so
  // their solutions stay of order one; the alternating vector reveals the inverse's size.
  const Eigen::Index n = 24;
  const MatrixXcd u = random_unitary(n, 21U), v = random_unitary(n, 22U);
  Eigen::VectorXd singular_values = Eigen::VectorXd::Ones(n);
  singular_values(n - 1) = 1e-18;
  const MatrixXcd a = u * singular_values.cast<complex>().asDiagonal() * v.adjoint();
  MatrixXcd b = a * random_matrix(n, 3, 23U);
  b -= u.col(n - 1) * (u.col(n - 1).adjoint() * b);  // no component along the left null vector
  Factorised factorised(a);
  factorised.lu.solve_in_place(b);
  EXPECT_FALSE(factorised.lu.reciprocal_condition_bound() > 1e-14) << factorised.lu.reciprocal_condition_bound();
}

TEST(InPlaceComplexLu, AnExactlySingularMatrixFailsTheCheck) {
  MatrixXcd a = random_matrix(10, 10, 31U);
  a.col(4).setZero();
  Factorised factorised(a);
  MatrixXcd b = random_matrix(10, 2, 32U);
  factorised.lu.solve_in_place(b);
  EXPECT_FALSE(factorised.lu.reciprocal_condition_bound() > 1e-14);
}

}  // namespace
