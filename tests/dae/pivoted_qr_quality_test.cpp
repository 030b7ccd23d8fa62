// The smallest |R_kk| of a sparse square matrix's QR with column pivoting, made from its Gram
// matrix (libs/dae/src/pivoted_qr_quality.h), against Eigen's Householder QR with column
// pivoting of the dense matrix and against the smallest singular value (which no |R_kk| of
// any QR is below): random sparse matrices with unit rows as the state selection makes them,
// ties (permutations and the identity), and near-singular and singular ones.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "pivoted_qr_quality.h"

namespace ergon::dae::test {
namespace {

// A sparse square matrix as SparseRows and as a dense matrix.
struct Sample {
  SparseRows rows;
  Eigen::MatrixXd dense;
};

Sample fromDense(const Eigen::MatrixXd& dense) {
  Sample s;
  s.dense = dense;
  s.rows.size = static_cast<std::size_t>(dense.rows());
  s.rows.rowStart.push_back(0);
  for (Eigen::Index r = 0; r < dense.rows(); ++r) {
    for (Eigen::Index c = 0; c < dense.cols(); ++c)
      if (dense(r, c) != 0.0) s.rows.entries.emplace_back(static_cast<int>(c), dense(r, c));
    s.rows.rowStart.push_back(static_cast<int>(s.rows.entries.size()));
  }
  return s;
}

// A random n x n matrix with about `density` of its entries set and every row scaled to unit
// length (a row of zeros gets one entry), as the state selection scales its Jacobians.
Eigen::MatrixXd randomUnitRows(int n, double density, std::mt19937& random) {
  std::uniform_real_distribution<double> value(-1.0, 1.0), pick(0.0, 1.0);
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c)
      if (pick(random) < density) m(r, c) = value(random);
    if (m.row(r).norm() == 0.0) m(r, r) = 1.0;
    m.row(r) /= m.row(r).norm();
  }
  return m;
}

double householderQuality(const Eigen::MatrixXd& m) {
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(m);
  return qr.matrixR().diagonal().cwiseAbs().minCoeff();
}

double smallestSingularValue(const Eigen::MatrixXd& m) {
  return Eigen::JacobiSVD<Eigen::MatrixXd>(m).singularValues().minCoeff();
}

TEST(PivotedQrQuality, RandomSparseMatricesAgreeWithHouseholder) {
  std::mt19937 random(20261225);
  int compared = 0;
  for (int n = 1; n <= 40; ++n)
    for (const double density : {0.1, 0.25, 0.6}) {
      const Sample s = fromDense(randomUnitRows(n, density, random));
      const double expected = householderQuality(s.dense);
      const double quality = smallestPivotedQrDiagonal(s.rows);
      // Pivots far above rounding are known to about 1e-6 of themselves, the rest exactly.
      EXPECT_NEAR(quality, expected, 1e-6 * expected + 1e-15)
          << "n = " << n << ", density " << density;
      EXPECT_LE(smallestSingularValue(s.dense), quality * (1 + 1e-9) + 1e-15) << "n = " << n;
      ++compared;
    }
  EXPECT_EQ(compared, 120);
}

TEST(PivotedQrQuality, PermutationsAndTheIdentityHaveQualityOne) {
  for (int n : {1, 2, 7, 21}) {
    Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
    EXPECT_DOUBLE_EQ(smallestPivotedQrDiagonal(fromDense(identity).rows), 1.0) << n;
    // A cyclic permutation with signs: every column a unit vector, all tied.
    Eigen::MatrixXd permutation = Eigen::MatrixXd::Zero(n, n);
    for (int r = 0; r < n; ++r)
      permutation(r, (r + 3) % n) = r % 2 == 0 ? 1.0 : -1.0;
    EXPECT_DOUBLE_EQ(smallestPivotedQrDiagonal(fromDense(permutation).rows), 1.0) << n;
  }
}

TEST(PivotedQrQuality, ATwoByTwoAgreesWithItsClosedForm) {
  // Columns a = (1, 0), b = (cos phi, sin phi) (rows of unit length need not hold here): the
  // pivoted QR takes the longer first; both have length 1 and ties go to the first, so
  // R = [1, cos phi; 0, sin phi] and the smallest |R_kk| is |sin phi|.
  for (const double phi : {1.2, 0.3, 1e-3, 1e-6, 1e-9}) {
    Eigen::MatrixXd m(2, 2);
    m << 1.0, std::cos(phi), 0.0, std::sin(phi);
    const double quality = smallestPivotedQrDiagonal(fromDense(m).rows);
    EXPECT_NEAR(quality, std::sin(phi), 1e-6 * std::sin(phi)) << "phi = " << phi;
  }
}

TEST(PivotedQrQuality, NearSingularAndSingularMatricesAreTheQrsOwn) {
  // The last column a combination of the others plus a small part of its own: the
  // quality falls with that part, down to the rounding of the singular matrix.
  std::mt19937 random(7);
  for (const double own : {1e-3, 1e-5, 1e-8, 1e-12, 0.0}) {
    const int n = 12;
    Eigen::MatrixXd m = randomUnitRows(n, 0.5, random);
    Eigen::VectorXd combination = m.leftCols(n - 1) * Eigen::VectorXd::Ones(n - 1) / n;
    m.col(n - 1) = combination;
    m(0, n - 1) += own;
    const Sample s = fromDense(m);
    const double expected = householderQuality(s.dense);
    const double quality = smallestPivotedQrDiagonal(s.rows);
    EXPECT_NEAR(quality, expected, 1e-6 * expected + 1e-15) << "own part " << own;
    if (own == 0.0) {
      EXPECT_LT(quality, 1e-13);
    } else {
      EXPECT_GT(quality, 0.05 * own) << "own part " << own;
    }
  }
}

TEST(PivotedQrQuality, AnEmptyRowIsSingular) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Identity(3, 3);
  m(1, 1) = 0.0;
  EXPECT_EQ(smallestPivotedQrDiagonal(fromDense(m).rows), 0.0);
}

}  // namespace
}  // namespace ergon::dae::test
