#include "pivoted_qr_quality.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "ergon/base/error.h"

namespace ergon::dae {

namespace {

// The Gram matrix's pivots are the squares of the |R_kk|, each with a rounding error of about
// n eps times its largest diagonal entry (n its size). A pivot more than this factor above
// that error is known to about 1e-6 of itself, far closer than any decision on the quality
// needs; below it (a quality of about 1e-4 for 20 rows of unit length) the QR itself is taken.
constexpr double kGramPivotMargin = 1e6;

// The QR of the matrix itself (dense, Eigen's Householder QR with column pivoting).
double smallestByHouseholder(const SparseRows& m) {
  const auto size = static_cast<Eigen::Index>(m.size);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(size, size);
  for (std::size_t r = 0; r < m.size; ++r)
    for (int k = m.rowStart[r]; k < m.rowStart[r + 1]; ++k)
      dense(static_cast<Eigen::Index>(r), m.entries[static_cast<std::size_t>(k)].first) =
          m.entries[static_cast<std::size_t>(k)].second;
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(dense);
  return qr.matrixR().diagonal().cwiseAbs().minCoeff();
}

}  // namespace

// R depends on the columns' inner products alone (R^T R = P^T A^T A P), and the pivoted QR's
// choice of the column with the most left off the span of those taken is the choice of the
// largest diagonal entry of the Gram matrix's Schur complement: so the |R_kk| are the square
// roots of the pivots of the Gram matrix's Cholesky factorisation with that diagonal
// pivoting. Made from the sparse rows, that costs about half the Householder QR of the
// matrix. Where a pivot is too small for the Gram matrix's rounding (kGramPivotMargin), the
// Householder QR gives the answer.
double smallestPivotedQrDiagonal(const SparseRows& m) {
  const std::size_t n = m.size;
  ERGON_ASSERT(m.rowStart.size() == n + 1);
  if (n == 0) return 0.0;

  // The Gram matrix (column-major, whole) from each row's pairs of entries.
  std::vector<double> gram(n * n, 0.0);
  auto entry = [&](std::size_t i, std::size_t j) -> double& { return gram[j * n + i]; };
  for (std::size_t r = 0; r < n; ++r)
    for (int a = m.rowStart[r]; a < m.rowStart[r + 1]; ++a)
      for (int b = m.rowStart[r]; b <= a; ++b) {
        const auto& [i, vi] = m.entries[static_cast<std::size_t>(a)];
        const auto& [j, vj] = m.entries[static_cast<std::size_t>(b)];
        ERGON_ASSERT(j <= i);  // a row's entries in increasing column order
        entry(static_cast<std::size_t>(i), static_cast<std::size_t>(j)) += vi * vj;
        if (i != j) entry(static_cast<std::size_t>(j), static_cast<std::size_t>(i)) += vi * vj;
      }

  // Its Cholesky factorisation with diagonal pivoting, right-looking: at each step the column
  // with the largest diagonal entry of the Schur complement left (the first of them in the
  // order the swaps leave, as the pivoted QR takes them) is swapped to the front of what is
  // left and eliminated.
  double largest = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    largest = std::max(largest, entry(i, i));
  const double roundingOfPivots =
      std::numeric_limits<double>::epsilon() * static_cast<double>(n) * largest;
  double smallest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t pivot = k;
    for (std::size_t c = k + 1; c < n; ++c)
      if (entry(c, c) > entry(pivot, pivot)) pivot = c;
    if (pivot != k) {
      for (std::size_t i = 0; i < n; ++i)
        std::swap(entry(i, k), entry(i, pivot));
      for (std::size_t j = 0; j < n; ++j)
        std::swap(entry(k, j), entry(pivot, j));
    }
    const double d = entry(k, k);
    if (!(d > kGramPivotMargin * roundingOfPivots)) return smallestByHouseholder(m);
    smallest = std::min(smallest, std::sqrt(d));
    // The Schur complement of the pivot (column by column, the pivot's column scaled).
    const double* pivotColumn = &gram[k * n];
    for (std::size_t j = k + 1; j < n; ++j) {
      const double f = entry(k, j) / d;
      if (f == 0.0) continue;
      double* column = &gram[j * n];
      for (std::size_t i = k + 1; i < n; ++i)
        column[i] -= pivotColumn[i] * f;
    }
  }
  return smallest;
}

}  // namespace ergon::dae
