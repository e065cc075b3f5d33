// The section solver's LU (src/bem2d/influence_lu.hpp): the in-place complex LU gives Eigen's
// solutions to the bit, with a condition bound that still sees a singular matrix; the real-plus-low-rank
// split solves as the complex LU does, finds the rank of the Green function's imaginary part,
// and declines where it would lose digits.
#include "bem2d/influence_lu.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/QR>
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

using Eigen::MatrixXd;
using seastrip::bem2d::detail::InfluenceLu;
using seastrip::bem2d::detail::RealPlusLowRankLu;

MatrixXd random_real(Eigen::Index rows, Eigen::Index cols, unsigned seed) {
  return random_matrix(rows, cols, seed).real();
}

double relative_difference(const MatrixXcd& x, const MatrixXcd& reference) { return (x - reference).norm() / reference.norm(); }

// R + i U V^T with R well conditioned (a random matrix plus n I).
MatrixXcd real_plus_rank(Eigen::Index n, Eigen::Index rank, unsigned seed) {
  const MatrixXd real = random_real(n, n, seed) + static_cast<double>(n) * MatrixXd::Identity(n, n);
  const MatrixXd imaginary = random_real(n, rank, seed + 1U) * random_real(rank, n, seed + 2U);
  return real.cast<complex>() + complex(0.0, 1.0) * imaginary.cast<complex>();
}

TEST(RealPlusLowRankLu, SolvesAsTheComplexLuDoes) {
  // Woodbury's formula is exact; the two differ by rounding (condition about 3 here).
  for (const Eigen::Index n : {7, 40, 78}) {
    for (const Eigen::Index rank : {0, 1, 2, 4}) {
      const MatrixXcd a = real_plus_rank(n, rank, 40U + static_cast<unsigned>(n + rank));
      const MatrixXcd b = random_matrix(n, 5, 3U);
      RealPlusLowRankLu lu;
      ASSERT_TRUE(lu.factorise(Eigen::Map<const MatrixXcd>(a.data(), n, n))) << "n = " << n << ", rank " << rank;
      EXPECT_EQ(lu.rank(), rank);
      MatrixXcd x = b;
      lu.solve_in_place(x);
      EXPECT_LT(relative_difference(x, Eigen::PartialPivLU<MatrixXcd>(a).solve(b)), 1e-13) << "n = " << n << ", rank " << rank;
      EXPECT_LT(relative_difference(a * x, b), 1e-13);
    }
  }
}

TEST(RealPlusLowRankLu, FindsTheRankOfTheDeepWaterGreenFunctionsImaginaryPart) {
  // Im G = -2 pi e^{K(z + zeta)} cos K(y - eta) (green_function.hpp) is separable: rank 2 on a
  // full contour; a symmetric section's blocks, cos K(y - eta) +- cos K(y + eta), have rank 1.
  std::mt19937 engine(5U);
  std::uniform_real_distribution<double> y_of(-10.0, 10.0), z_of(-8.0, 0.0);
  const Eigen::Index n = 50;
  std::vector<double> y(n), z(n);
  for (Eigen::Index i = 0; i < n; ++i) y[i] = y_of(engine), z[i] = z_of(engine);
  for (const double wave_number : {0.01, 0.3, 2.0}) {
    for (const int parity : {0, 1, -1}) {
      MatrixXd imaginary(n, n);
      for (Eigen::Index i = 0; i < n; ++i) {
        for (Eigen::Index j = 0; j < n; ++j) {
          const double depth_factor = -2.0 * M_PI * std::exp(wave_number * (z[i] + z[j]));
          imaginary(i, j) = depth_factor * (std::cos(wave_number * (y[i] - y[j])) + parity * std::cos(wave_number * (y[i] + y[j])));
        }
      }
      const MatrixXd real = random_real(n, n, 9U) + 10.0 * MatrixXd::Identity(n, n);
      const MatrixXcd a = real.cast<complex>() + complex(0.0, 1.0) * imaginary.cast<complex>();
      RealPlusLowRankLu lu;
      ASSERT_TRUE(lu.factorise(Eigen::Map<const MatrixXcd>(a.data(), n, n))) << "K = " << wave_number << ", parity " << parity;
      EXPECT_EQ(lu.rank(), parity == 0 ? 2 : 1) << "K = " << wave_number << ", parity " << parity;
      const MatrixXcd b = random_matrix(n, 3, 4U);
      MatrixXcd x = b;
      lu.solve_in_place(x);
      EXPECT_LT(relative_difference(x, Eigen::PartialPivLU<MatrixXcd>(a).solve(b)), 1e-12) << "K = " << wave_number << ", parity " << parity;
    }
  }
}

TEST(RealPlusLowRankLu, DeclinesAnImaginaryPartOfFullRank) {
  const MatrixXcd a = random_matrix(20, 20, 51U);
  RealPlusLowRankLu lu;
  EXPECT_FALSE(lu.factorise(Eigen::Map<const MatrixXcd>(a.data(), 20, 20)));
}

TEST(RealPlusLowRankLu, DeclinesANearlySingularRealPartThatTheComplexLuSolves) {
  // R with singular value 1e-13 and M = u v^T not orthogonal to its null vectors: A itself is
  // well conditioned, but the formula would divide by R's small pivot.
  const Eigen::Index n = 30;
  const MatrixXd q1 = Eigen::HouseholderQR<MatrixXd>(random_real(n, n, 61U)).householderQ();
  const MatrixXd q2 = Eigen::HouseholderQR<MatrixXd>(random_real(n, n, 62U)).householderQ();
  Eigen::VectorXd singular_values = Eigen::VectorXd::Ones(n);
  singular_values(n - 1) = 1e-13;
  const MatrixXd real = q1 * singular_values.asDiagonal() * q2.transpose();
  const MatrixXd imaginary = q1.col(n - 1) * q2.col(n - 1).transpose();
  const MatrixXcd a = real.cast<complex>() + complex(0.0, 1.0) * imaginary.cast<complex>();
  ASSERT_GT(reciprocal_condition(a), 1e-3);
  RealPlusLowRankLu split;
  EXPECT_FALSE(split.factorise(Eigen::Map<const MatrixXcd>(a.data(), n, n)));
  MatrixXcd storage = a;
  InfluenceLu lu;
  lu.factorise(Eigen::Map<MatrixXcd>(storage.data(), n, n));
  EXPECT_FALSE(lu.split());
  const MatrixXcd b = random_matrix(n, 2, 63U);
  MatrixXcd x = b;
  lu.solve_in_place(x);
  EXPECT_LT(relative_difference(a * x, b), 1e-13);
  EXPECT_GT(lu.reciprocal_condition(), 1e-4);
}

TEST(RealPlusLowRankLu, EstimatesTheReciprocalConditionWithinAFactorOfTen) {
  // ||R^-1|| by the real LU's estimate, times the bound 1 + ||Z|| ||S^-1|| ||V^T|| of the
  // correction: on these matrices the estimate lies between a tenth of the truth and twice it.
  for (const unsigned seed : {71U, 72U, 73U}) {
    for (const Eigen::Index rank : {1, 2}) {
      const Eigen::Index n = 40;
      const MatrixXcd a = real_plus_rank(n, rank, seed);
      RealPlusLowRankLu lu;
      ASSERT_TRUE(lu.factorise(Eigen::Map<const MatrixXcd>(a.data(), n, n)));
      const double truth = reciprocal_condition(a);
      EXPECT_LE(lu.reciprocal_condition_estimate(), 2.0 * truth) << "seed " << seed << ", rank " << rank;
      EXPECT_GE(lu.reciprocal_condition_estimate(), 0.1 * truth) << "seed " << seed << ", rank " << rank;
    }
  }
}

TEST(InfluenceLu, AnExactlySingularMatrixFailsTheCheckOnEitherPath) {
  // Complex with an imaginary part of full rank (the complex LU), and real (rank 0, declined by
  // the split since R is singular, then the complex LU).
  for (const bool real_only : {false, true}) {
    MatrixXcd a = random_matrix(10, 10, 81U);
    if (real_only) a = a.real().cast<complex>();
    a.col(4).setZero();
    InfluenceLu lu;
    lu.factorise(Eigen::Map<MatrixXcd>(a.data(), 10, 10));
    EXPECT_FALSE(lu.split());
    MatrixXcd b = random_matrix(10, 2, 82U);
    lu.solve_in_place(b);
    EXPECT_FALSE(lu.reciprocal_condition() > 1e-14) << "real only: " << real_only;
  }
}

// The transposed solves give the adjoint functionals of the section solver's diffraction outputs
// (c^T A^-1 b = (A^-T c)^T b): A^T x = b to rounding on both paths, and the same x as a complex
// LU of the explicit transpose. A transpose taken as the adjoint (conjugated) fails both.
TEST(InfluenceLu, SolvesTheTransposedSystemOnEitherPath) {
  for (const Eigen::Index n : {7, 31, 78}) {
    for (const Eigen::Index rank : {Eigen::Index{1}, Eigen::Index{2}, Eigen::Index{4}, n}) {  // rank n: the split declines, the complex LU solves
      MatrixXcd a = rank == n ? MatrixXcd(random_matrix(n, n, 95U) + static_cast<double>(n) * MatrixXcd::Identity(n, n))
                              : real_plus_rank(n, rank, 96U + static_cast<unsigned>(n + rank));
      const MatrixXcd original = a;
      const MatrixXcd b = random_matrix(n, 6, 97U);
      InfluenceLu lu;
      lu.factorise(Eigen::Map<MatrixXcd>(a.data(), n, n));
      EXPECT_EQ(lu.split(), rank < n) << "n = " << n << ", rank " << rank;
      MatrixXcd forward = random_matrix(n, 2, 98U);  // as the solver does: its modes first
      lu.solve_in_place(forward);
      for (int repeat = 0; repeat < 2; ++repeat) {  // the split forms R^-T V once per factorise
        MatrixXcd x = b;
        lu.solve_transposed_in_place(x);
        EXPECT_LT(relative_difference(original.transpose() * x, b), 1e-13) << "n = " << n << ", rank " << rank;
        EXPECT_LT(relative_difference(x, Eigen::PartialPivLU<MatrixXcd>(original.transpose()).solve(b)), 1e-13);
      }
    }
  }
}

TEST(InPlaceLu, SolvesTheTransposedRealSystem) {
  const MatrixXd a = random_real(23, 23, 99U);
  std::vector<double> storage(a.data(), a.data() + a.size());
  seastrip::bem2d::detail::InPlaceRealLu lu;
  lu.factorise(Eigen::Map<MatrixXd>(storage.data(), 23, 23));
  MatrixXd x = random_real(23, 3, 100U);
  const MatrixXd b = x;
  lu.solve_transposed_in_place(x);
  EXPECT_LT((a.transpose() * x - b).norm() / b.norm(), 1e-13);
}

TEST(InfluenceLu, ANanEntryIsNotHiddenBySplitting) {
  MatrixXcd a = real_plus_rank(12, 1, 91U);
  a(3, 5) = complex(std::nan(""), 0.0);
  InfluenceLu lu;
  lu.factorise(Eigen::Map<MatrixXcd>(a.data(), 12, 12));
  EXPECT_FALSE(lu.split());
  MatrixXcd b = random_matrix(12, 1, 92U);
  lu.solve_in_place(b);
  EXPECT_FALSE(lu.reciprocal_condition() > 1e-14);
}

}  // namespace
