#pragma once
// Expressions whose values are vectors and matrices: a parsed tree (parse()) expanded into a
// matrix of scalar trees, one per entry. Element properties, signal blocks and signals use
// this; every later stage (reduction, differentiation, tapes) sees only scalar trees.

#include <functional>
#include <string>
#include <vector>

#include "ergon/expr/node.h"

namespace ergon::expr {

/// A matrix of expressions (rows x cols, row-major); a scalar is 1 x 1, a vector n x 1.
struct ExprMatrix {
  int rows = 0, cols = 0;
  std::vector<ExprPtr> data;  ///< row-major

  ExprMatrix() = default;
  ExprMatrix(int r, int c) : rows(r), cols(c), data(static_cast<size_t>(r * c)) {}
  /// A 1 x 1 matrix holding `e`.
  static ExprMatrix scalar(ExprPtr e) {
    ExprMatrix m(1, 1);
    m.data[0] = std::move(e);
    return m;
  }

  const ExprPtr& at(int r, int c) const { return data[static_cast<size_t>(r * cols + c)]; }
  ExprPtr& at(int r, int c) { return data[static_cast<size_t>(r * cols + c)]; }
  bool isScalar() const { return rows == 1 && cols == 1; }
  bool empty() const { return data.empty(); }
  int size() const { return rows * cols; }
  bool sameShape(const ExprMatrix& o) const { return rows == o.rows && cols == o.cols; }
};

/// The size of a matrix as messages write it: "a scalar", "a 3-vector", "a 3x3 matrix".
std::string shapeText(int rows, int cols);
inline std::string shapeText(const ExprMatrix& m) {
  return shapeText(m.rows, m.cols);
}

/// a * b: a scalar times a matrix (either way round) or the matrix product; the sizes must
/// fit (a.cols == b.rows when neither is a scalar).
ExprMatrix multiply(const ExprMatrix& a, const ExprMatrix& b);

/// The value a Symbol names (the whole vector or matrix when it is one; an index written
/// after it is applied by expandMatrix), or an empty matrix when it names nothing.
using MatrixLookup = std::function<ExprMatrix(const Node& symbol)>;

/// Expands the parsed tree `parsed` into one scalar tree per entry. Symbols go through
/// `lookup` first; names it does not know are the built-ins (pi, e, t) or an error.
///  - `[a, b, c]` is a column vector, `[[a, b], [c, d]]` a matrix by rows (parser.h); the
///    entries must be scalars.
///  - `x[k]` is entry k (1-based, row-major) of a vector or matrix, `x[i, j]` row i,
///    column j of a matrix; a scalar takes no index.
///  - `+`, `-`: entrywise, between equal shapes; unary `-` on any shape.
///  - `*`: a scalar times anything; otherwise the matrix product (inner sizes equal).
///  - `/`: anything divided by a scalar.
///  - `if(c, a, b)`: c a scalar, a and b of one shape, entrywise.
///  - transpose(M); skew(v) (the 3x3 matrix with skew(v) w = cross(v, w)); cross(a, b) of
///    3-vectors; dot(a, b) of n-vectors; norm(v) = sqrt(dot(v, v)); identity(n) the n x n
///    identity (n a constant).
///  - every other operator and function takes scalars.
/// Operators are built with the folding builders (builders.h). Throws ParseError at the
/// offending position for shape errors and unknown names. Iterative: trees of any depth.
ExprMatrix expandMatrix(const ExprPtr& parsed, const MatrixLookup& lookup);

}  // namespace ergon::expr
