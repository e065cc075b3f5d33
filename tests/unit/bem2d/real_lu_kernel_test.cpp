// The real LU kernel (src/bem2d/real_lu_kernel.hpp) that factorises the section solver's real
// influence matrices: P A = L U to rounding, the pivots LAPACK and Eigen choose, solutions that
// agree with Eigen's PartialPivLU to rounding, a singular matrix left singular, its own solves of
// A X = B and A^T X = B backward stable, and the same factors and solutions to the bit in its two
// builds (core/vector_lanes.hpp).
#include "bem2d/real_lu_kernel.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "core/vector_lanes.hpp"

namespace {

using Eigen::MatrixXd;

MatrixXd random_matrix(int n, unsigned seed) {
  std::mt19937 engine(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  MatrixXd m(n, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) m(i, j) = normal(engine);
  }
  return m;
}

struct Factors {
  MatrixXd lu;
  std::vector<int> transpositions;
};

Factors factorise(const MatrixXd& a) {
  Factors f{a, std::vector<int>(static_cast<std::size_t>(a.rows()))};
  seastrip::bem2d::detail::factorise_real_lu(f.lu.data(), static_cast<int>(a.rows()), f.transpositions.data());
  return f;
}

// P A with P from the transpositions (row k exchanged with row t[k], k = 0, 1, ...).
MatrixXd permuted(MatrixXd a, const std::vector<int>& transpositions) {
  for (std::size_t k = 0; k < transpositions.size(); ++k) a.row(static_cast<Eigen::Index>(k)).swap(a.row(transpositions[k]));
  return a;
}

// Odd and even sizes (the kernel takes two pivot steps per sweep), from 1 to a full contour's.
TEST(RealLuKernel, ReproducesThePermutedMatrixWithLargestPivots) {
  for (int n : {1, 2, 3, 7, 30, 39, 78, 161}) {
    const MatrixXd a = random_matrix(n, 40U + static_cast<unsigned>(n));
    const Factors f = factorise(a);
    const MatrixXd lower = f.lu.triangularView<Eigen::UnitLower>();
    const MatrixXd upper = f.lu.triangularView<Eigen::Upper>();
    // Backward stability of partial pivoting: ||P A - L U|| is a small multiple of n eps ||A||.
    EXPECT_LT((permuted(a, f.transpositions) - lower * upper).norm() / a.norm(), 4.0 * n * 2.2e-16) << "n = " << n;
    // Partial pivoting: every multiplier |l_ik| <= 1, and each transposition points at or below k.
    EXPECT_LE(f.lu.triangularView<Eigen::StrictlyLower>().toDenseMatrix().cwiseAbs().maxCoeff(), 1.0) << "n = " << n;
    for (int k = 0; k < n; ++k) EXPECT_GE(f.transpositions[k], k);
  }
}

TEST(RealLuKernel, SolvesAsEigensPartialPivLu) {
  for (int n : {5, 39, 78}) {
    const MatrixXd a = random_matrix(n, 70U + static_cast<unsigned>(n));
    const MatrixXd b = random_matrix(n, 7U).leftCols(3);
    const Factors f = factorise(a);
    MatrixXd x = permuted(b, f.transpositions);
    f.lu.triangularView<Eigen::UnitLower>().solveInPlace(x);
    f.lu.triangularView<Eigen::Upper>().solveInPlace(x);
    const MatrixXd expected = Eigen::PartialPivLU<MatrixXd>(a).solve(b);
    // Both are backward stable; the solutions differ by the condition number times rounding.
    const double condition = a.norm() * a.inverse().norm();
    EXPECT_LT((x - expected).norm() / expected.norm(), condition * n * 2.2e-16) << "n = " << n;
    // The same pivots as Eigen's (the first entry of largest magnitude).
    Eigen::PartialPivLU<MatrixXd> eigen(a);
    const MatrixXd eigen_permutation = eigen.permutationP().toDenseMatrix().cast<double>();
    EXPECT_TRUE(permuted(MatrixXd::Identity(n, n), f.transpositions) == eigen_permutation) << "n = " << n;
  }
}

TEST(RealLuKernel, LeavesASingularMatrixSingular) {
  MatrixXd a = random_matrix(12, 5U);
  a.col(7) = 2.0 * a.col(3) - a.col(1);  // rank 11
  a.col(9).setZero();                     // an exactly zero column: a zero pivot
  const Factors f = factorise(a);
  EXPECT_TRUE(f.lu.allFinite());  // no division by the zero pivot
  double smallest_pivot = INFINITY;
  for (int k = 0; k < 12; ++k) smallest_pivot = std::min(smallest_pivot, std::abs(f.lu(k, k)));
  EXPECT_LT(smallest_pivot, 1e-14 * f.lu.cwiseAbs().maxCoeff());
}

TEST(RealLuKernel, GivesTheSameFactorsToTheBitInBothBuilds) {
  if (!seastrip::core::detail::four_lane_kernels()) GTEST_SKIP() << "this processor runs the two-lane build only";
  for (int n : {3, 30, 39, 78, 161}) {
    const MatrixXd a = random_matrix(n, 90U + static_cast<unsigned>(n));
    seastrip::core::detail::allow_four_lane_kernels(false);
    const Factors two_lanes = factorise(a);
    seastrip::core::detail::allow_four_lane_kernels(true);
    const Factors four_lanes = factorise(a);
    EXPECT_EQ(std::memcmp(two_lanes.lu.data(), four_lanes.lu.data(), sizeof(double) * static_cast<std::size_t>(n * n)), 0) << "n = " << n;
    EXPECT_EQ(two_lanes.transpositions, four_lanes.transpositions) << "n = " << n;
  }
}

// Its solves, forward and transposed, of 1, 2 and 5 right-hand sides (pairs, then one alone)
// path) in a matrix of larger leading dimension: backward stable, ||A x - b|| a small multiple
// of n eps ||A|| ||x||, and the rows past n untouched.
TEST(RealLuKernel, SolvesForwardAndTransposedBackwardStably) {
  for (int n : {1, 2, 7, 28, 39, 78}) {
    const MatrixXd a = random_matrix(n, 110U + static_cast<unsigned>(n));
    const Factors f = factorise(a);
    for (int count : {1, 2, 5}) {
      const MatrixXd b = random_matrix(std::max(n, count), 11U).topLeftCorner(n, count);
      for (bool transposed : {false, true}) {
        MatrixXd storage = MatrixXd::Constant(n + 3, count, 7.0);  // leading dimension n + 3
        storage.topRows(n) = b;
        if (transposed) {
          seastrip::bem2d::detail::solve_transposed_real_lu(f.lu.data(), n, f.transpositions.data(), storage.data(), count, n + 3);
        } else {
          seastrip::bem2d::detail::solve_real_lu(f.lu.data(), n, f.transpositions.data(), storage.data(), count, n + 3);
        }
        const MatrixXd x = storage.topRows(n);
        const MatrixXd residual = (transposed ? MatrixXd(a.transpose() * x) : MatrixXd(a * x)) - b;
        EXPECT_LT(residual.norm(), 4.0 * n * 2.2e-16 * a.norm() * x.norm()) << "n = " << n << ", " << count << " columns, transposed " << transposed;
        EXPECT_TRUE((storage.bottomRows(3).array() == 7.0).all());
      }
    }
  }
}

TEST(RealLuKernel, GivesTheSameSolutionsToTheBitInBothBuilds) {
  if (!seastrip::core::detail::four_lane_kernels()) GTEST_SKIP() << "this processor runs the two-lane build only";
  for (int n : {3, 28, 39, 78}) {
    const MatrixXd a = random_matrix(n, 130U + static_cast<unsigned>(n));
    const Factors f = factorise(a);
    for (bool transposed : {false, true}) {
      MatrixXd solutions[2];
      for (int build = 0; build < 2; ++build) {
        seastrip::core::detail::allow_four_lane_kernels(build == 1);
        solutions[build] = random_matrix(n, 13U).leftCols(std::min(n, 3));
        const auto solve = transposed ? seastrip::bem2d::detail::solve_transposed_real_lu : seastrip::bem2d::detail::solve_real_lu;
        solve(f.lu.data(), n, f.transpositions.data(), solutions[build].data(), static_cast<int>(solutions[build].cols()), n);
      }
      seastrip::core::detail::allow_four_lane_kernels(true);
      EXPECT_EQ(std::memcmp(solutions[0].data(), solutions[1].data(), sizeof(double) * static_cast<std::size_t>(solutions[0].size())), 0)
          << "n = " << n << ", transposed " << transposed;
    }
  }
}

}  // namespace
