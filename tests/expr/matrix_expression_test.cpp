// Tests of expandMatrix(): matrix and vector expressions expanded entry by entry, checked
// against Eigen's products of the same numbers, and the shape errors with their positions.

#include "ergon/expr/matrix_expression.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "ergon/expr/builders.h"
#include "ergon/expr/evaluate.h"
#include "ergon/expr/parser.h"
#include "ergon/expr/resolve.h"

namespace ergon::expr {
namespace {

// The values of the unknowns: R (3x3, y[0..8] row by row), a (y[9..11]), b (y[12..14]),
// k (y[15]).
constexpr int kR = 0, kA = 9, kB = 12, kK = 15;
const double kValues[16] = {0.36, 0.48, -0.8, -0.8, 0.6, 0.0, 0.48, 0.64,
                            0.6,  1.5,  -2.0, 0.25, 0.3, 0.7, -1.1, 2.5};

ExprMatrix unknowns(int first, int rows, int cols) {
  ExprMatrix m(rows, cols);
  for (int k = 0; k < rows * cols; ++k)
    m.data[static_cast<size_t>(k)] = variable(first + k);
  return m;
}

// R, a, b and k as unknowns; every other name is not the lookup's.
ExprMatrix lookup(const Node& s) {
  if (s.name == "R") return unknowns(kR, 3, 3);
  if (s.name == "a") return unknowns(kA, 3, 1);
  if (s.name == "b") return unknowns(kB, 3, 1);
  if (s.name == "k") return unknowns(kK, 1, 1);
  return {};
}

ExprMatrix expand(const std::string& text) {
  return expandMatrix(parse(text), lookup);
}

// The numbers of an expanded matrix at kValues.
Eigen::MatrixXd valueOf(const ExprMatrix& m) {
  EvalContext context;
  context.y = kValues;
  Eigen::MatrixXd out(m.rows, m.cols);
  for (int r = 0; r < m.rows; ++r)
    for (int c = 0; c < m.cols; ++c)
      out(r, c) = evaluate(m.at(r, c), context);
  return out;
}

Eigen::Matrix3d R() {
  Eigen::Matrix3d m;
  m << kValues[0], kValues[1], kValues[2], kValues[3], kValues[4], kValues[5], kValues[6],
      kValues[7], kValues[8];
  return m;
}
Eigen::Vector3d vec(int first) {
  return {kValues[first], kValues[first + 1], kValues[first + 2]};
}

// The ParseError of expanding `text`, or a test failure.
ParseError errorOf(const std::string& text) {
  try {
    expand(text);
  } catch (const ParseError& e) {
    return e;
  }
  ADD_FAILURE() << "no ParseError for '" << text << "'";
  return ParseError(-100, "none");
}

TEST(MatrixExpression, ProductsMatchEigen) {
  const Eigen::Matrix3d r = R();
  const Eigen::Vector3d a = vec(kA), b = vec(kB);
  const double k = kValues[kK];
  Eigen::Matrix3d skewA;
  skewA << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  EXPECT_TRUE(valueOf(expand("R*a")).isApprox(r * a, 1e-15));
  EXPECT_TRUE(valueOf(expand("R*skew(a)")).isApprox(r * skewA, 1e-15));
  EXPECT_TRUE(valueOf(expand("transpose(R)*R")).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_TRUE(valueOf(expand("cross(a, b)")).isApprox(a.cross(b), 1e-15));
  EXPECT_TRUE(valueOf(expand("k*a - b/2")).isApprox(k * a - b / 2, 1e-15));
  EXPECT_TRUE(valueOf(expand("a*k + -b")).isApprox(a * k - b, 1e-15));
  EXPECT_NEAR(valueOf(expand("dot(a, R*b)"))(0, 0), a.dot(r * b), 1e-15);
  EXPECT_NEAR(valueOf(expand("norm(a)"))(0, 0), a.norm(), 1e-15);
  EXPECT_TRUE(valueOf(expand("transpose(a)*R")).isApprox(a.transpose() * r, 1e-15));
  EXPECT_TRUE(valueOf(expand("if(k > 1, a, b)")).isApprox(a, 0.0));
  EXPECT_TRUE(valueOf(expand("(identity(3) + skew(a))*b")).isApprox(b + a.cross(b), 1e-15));
}

TEST(MatrixExpression, EntriesByOneOrTwoIndices) {
  const Eigen::Matrix3d r = R();
  EXPECT_EQ(valueOf(expand("R[2, 3]"))(0, 0), r(1, 2));
  EXPECT_EQ(valueOf(expand("R[6]"))(0, 0), r(1, 2));  // row-major
  EXPECT_EQ(valueOf(expand("a[3]"))(0, 0), kValues[kA + 2]);
  EXPECT_EQ(valueOf(expand("a[3, 1]"))(0, 0), kValues[kA + 2]);
  EXPECT_EQ(valueOf(expand("k[1] + sin(pi*t)*0"))(0, 0), kValues[kK]);
  const ExprMatrix scalar = expand("k*2");
  EXPECT_TRUE(scalar.isScalar());
}

TEST(MatrixExpression, ScalarsAreUnchanged) {
  // A scalar expression expands to the tree that resolving its names gives.
  const ExprPtr parsed = parse("k^2 + max(t, 3)");
  const ExprMatrix m = expandMatrix(parsed, lookup);
  ASSERT_TRUE(m.isScalar());
  EXPECT_EQ(toString(m.data[0]), "y[15]^2 + max(t, 3)");
}

TEST(MatrixExpression, ShapeErrorsNameTheShapesAndPosition) {
  ParseError e = errorOf("R*a + a*b");
  EXPECT_EQ(e.position(), 7);
  EXPECT_NE(e.detail().find("'*' of a 3-vector and a 3-vector"), std::string::npos) << e.what();
  EXPECT_NE(e.detail().find("dot() or cross()"), std::string::npos);
  e = errorOf("a + k");
  EXPECT_EQ(e.detail(), "'+' of a 3-vector and a scalar: the shapes differ");
  e = errorOf("k / a");
  EXPECT_NE(e.detail().find("'/' by a 3-vector"), std::string::npos);
  e = errorOf("sin(R)");
  EXPECT_EQ(e.detail(), "sin() takes scalars, not a 3x3 matrix");
  e = errorOf("skew(R)");
  EXPECT_EQ(e.detail(), "skew() takes 3-vectors, not a 3x3 matrix");
  e = errorOf("R[4, 1]");
  EXPECT_EQ(e.position(), 0);
  EXPECT_NE(e.detail().find("'R' is a 3x3 matrix: write R[1, 1] to R[3, 3]"), std::string::npos)
      << e.what();
  e = errorOf("a[4]");
  EXPECT_EQ(e.detail(), "'a' is a 3-vector: write a[1] to a[3]");
  e = errorOf("k[2]");
  EXPECT_EQ(e.detail(), "'k' is a scalar, not indexed");
  e = errorOf("2*kk");
  EXPECT_EQ(e.position(), 2);
  EXPECT_EQ(e.detail(), "unknown name 'kk'");
  e = errorOf("identity(k)");
  EXPECT_EQ(e.detail(), "identity() takes a size: a whole number from 1 to 1000");
  e = errorOf("if(a, k, k)");
  EXPECT_NE(e.detail().find("the condition of if() is a 3-vector"), std::string::npos);
}

TEST(MatrixExpression, LongChainsNeedNoRecursion) {
  // A sum of 1999 vectors: the deepest tree the parser makes.
  std::string text = "a";
  for (int k = 0; k < 1998; ++k)
    text += " + a";
  const ExprMatrix m = expand(text);
  ASSERT_EQ(m.rows, 3);
  EXPECT_NEAR(valueOf(m)(1, 0), 1999 * kValues[kA + 1], 1e-9);
}

TEST(MatrixExpression, ParsedCallsPrintAsWritten) {
  EXPECT_EQ(toString(parse("cross(a, R*b)")), "cross(a, R*b)");
  EXPECT_EQ(toString(parse("R[1, 2] + R[3]")), "R[1, 2] + R[3]");
  EXPECT_THROW(parse("cross(a)"), ParseError);
  EXPECT_THROW(parse("R[1, 0]"), ParseError);
}

// Literals against the same matrices written out by hand in Eigen.
TEST(MatrixExpression, LiteralsMatchHandWrittenMatrices) {
  const Eigen::Matrix3d r = R();
  const Eigen::Vector3d a = vec(kA);
  const double k = kValues[kK];

  Eigen::Vector3d column(k, 2.0, -a.y());
  EXPECT_TRUE(valueOf(expand("[k, 2, -a[2]]")).isApprox(column, 0.0));
  ASSERT_EQ(expand("[k, 2, -a[2]]").cols, 1);

  Eigen::Matrix<double, 2, 3> byRows;
  byRows << 1.0, k, 0.5, a.x() * k, 0.0, std::sin(k);
  EXPECT_TRUE(valueOf(expand("[[1, k, 1/2], [a[1]*k, 0, sin(k)]]")).isApprox(byRows, 0.0));

  Eigen::RowVector3d row(3.0, 4.0, k);
  EXPECT_TRUE(valueOf(expand("[[3, 4, k]]")).isApprox(row, 0.0));
  Eigen::Vector2d rowsOfOne(k, 7.0);
  EXPECT_TRUE(valueOf(expand("[[k], [7]]")).isApprox(rowsOfOne, 0.0));
  EXPECT_TRUE(expand("[k]").isScalar());

  // In products, sums and the matrix functions like any other value.
  const Eigen::Vector3d f(0.0, 2.0 * k, 0.0);
  EXPECT_TRUE(valueOf(expand("R*[0, 2*k, 0]")).isApprox(r * f, 1e-15));
  EXPECT_TRUE(valueOf(expand("a + [1, 2, 3]")).isApprox(a + Eigen::Vector3d(1, 2, 3), 1e-15));
  EXPECT_TRUE(
      valueOf(expand("cross([1, 0, 0], a)")).isApprox(Eigen::Vector3d(1, 0, 0).cross(a), 1e-15));
  Eigen::Matrix3d diag = Eigen::Vector3d(1.0, k, 3.0).asDiagonal();
  EXPECT_TRUE(valueOf(expand("transpose(R)*[[1, 0, 0], [0, k, 0], [0, 0, 3]]*R"))
                  .isApprox(r.transpose() * diag * r, 1e-14));
  EXPECT_TRUE(valueOf(expand("[[1, 2], [3, 4]]*[1, -1]")).isApprox(Eigen::Vector2d(-1, -1), 0.0));
  EXPECT_TRUE(valueOf(expand("if(k > 1, [1, 2], [3, 4])")).isApprox(Eigen::Vector2d(1, 2), 0.0));

  // Entries of time and of the unknowns stay expressions: [r cos(w t), r sin(w t), 0] at t.
  EvalContext context;
  context.y = kValues;
  context.t = 0.7;
  const ExprMatrix turning = expand("[k*cos(2*t), k*sin(2*t), 0]");
  ASSERT_EQ(turning.rows, 3);
  EXPECT_EQ(evaluate(turning.data[0], context), k * std::cos(2 * 0.7));
  EXPECT_EQ(evaluate(turning.data[1], context), k * std::sin(2 * 0.7));
  EXPECT_EQ(evaluate(turning.data[2], context), 0.0);
}

// An entry that is not a scalar is refused at its own position, naming its row and number.
TEST(MatrixExpression, LiteralEntriesAreScalars) {
  ParseError e = errorOf("[1, a, 2]");
  EXPECT_EQ(e.position(), 4);
  EXPECT_EQ(e.detail(),
            "entry 2 of the literal is a 3-vector: the entries of a literal are scalars");
  e = errorOf("[[1, 2], [k, R*a]]");
  EXPECT_EQ(e.position(), 13);
  EXPECT_EQ(e.detail(),
            "row 2, entry 2 of the literal is a 3-vector: the entries of a literal are scalars");
  e = errorOf("[([1, 2]), 3]");
  EXPECT_EQ(e.position(), 1);
  EXPECT_NE(e.detail().find("entry 1 of the literal is a 2-vector"), std::string::npos);
  e = errorOf("[1, 2] + [1, 2, 3]");
  EXPECT_EQ(e.detail(), "'+' of a 2-vector and a 3-vector: the shapes differ");
  e = errorOf("[1, kk]");
  EXPECT_EQ(e.position(), 4);
  EXPECT_EQ(e.detail(), "unknown name 'kk'");
}

// A scalar rewrite (resolveSymbols) refuses a literal, saying so.
TEST(MatrixExpression, ScalarRewritesRefuseLiterals) {
  try {
    resolveSymbols(parse("1 + [1, 2]"), {});
    ADD_FAILURE() << "a literal was resolved as a scalar";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.detail(), "a vector or matrix literal is not allowed here");
  }
}

TEST(MatrixExpression, ShapeText) {
  EXPECT_EQ(shapeText(1, 1), "a scalar");
  EXPECT_EQ(shapeText(3, 1), "a 3-vector");
  EXPECT_EQ(shapeText(2, 4), "a 2x4 matrix");
}

}  // namespace
}  // namespace ergon::expr
