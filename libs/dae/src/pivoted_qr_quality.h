#pragma once
// The smallest |R_kk| of a sparse square matrix's QR factorisation with column pivoting
// (Businger-Golub: at each step the column with the most left off the span of those taken),
// the quality dynamic state selection rates a choice of dummy derivatives by
// (index_reduction.cpp).

#include <cstddef>
#include <utility>
#include <vector>

namespace ergon::dae {

/// A square matrix by rows: row r's entries are entries[rowStart[r] .. rowStart[r + 1]), each
/// (column, value), in increasing column order; rowStart has size + 1 items.
struct SparseRows {
  std::size_t size = 0;
  std::vector<int> rowStart;
  std::vector<std::pair<int, double>> entries;
};

/// The smallest |R_kk| of the QR factorisation with column pivoting of `m`: 0 for a singular
/// matrix (to rounding), at most the largest column length.
double smallestPivotedQrDiagonal(const SparseRows& m);

}  // namespace ergon::dae
