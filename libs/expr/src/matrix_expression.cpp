// Expanding parsed expressions with vector and matrix values into scalar trees, entry by
// entry (see matrix_expression.h).

#include "ergon/expr/matrix_expression.h"

#include <algorithm>
#include <cstddef>
#include <unordered_map>
#include <utility>

#include "ergon/expr/builders.h"
#include "ergon/expr/parser.h"
#include "ergon/expr/recipe_trace.h"
#include "ergon/expr/resolve.h"

namespace ergon::expr {

namespace {

// What an operator or function is called in messages.
std::string operationText(const Node& n) {
  switch (n.op) {
    case Op::Pow:
      return "'^'";
    case Op::Lt:
    case Op::Le:
    case Op::Gt:
    case Op::Ge:
    case Op::Eq:
    case Op::Ne:
      return "a comparison";
    case Op::And:
    case Op::Or:
    case Op::Not:
      return "a logical operator";
    default:
      return functionName(n.op) ? std::string(functionName(n.op)) + "()" : "this operation";
  }
}

[[noreturn]] void fail(const Node& n, const std::string& message) {
  throw ParseError(n.position < 0 ? 0 : n.position, message);
}

// A scalar operator over scalar operands, keeping the source position on a fresh node.
ExprPtr scalarOp(const Node& n, std::vector<ExprPtr> args) {
  ExprPtr result = make(n.op, args, n.index);
  bool fresh = true;
  for (const auto& a : args)
    fresh = fresh && result != a;
  if (fresh && result->position < 0) const_cast<Node&>(*result).position = n.position;
  return result;
}

// The entry a Symbol's index picks from `value`, or the whole value without an index.
ExprMatrix indexed(const Node& s, ExprMatrix value) {
  if (s.symbolIndex == 0) return value;
  const int i = s.symbolIndex;
  const int j = s.symbolColumn;
  auto range = [&]() -> std::string {
    if (value.cols == 1)
      return "write " + s.name + "[1] to " + s.name + "[" + std::to_string(value.rows) + "]";
    return "write " + s.name + "[1, 1] to " + s.name + "[" + std::to_string(value.rows) + ", " +
           std::to_string(value.cols) + "] (or " + s.name + "[1] to " + s.name + "[" +
           std::to_string(value.size()) + "], row by row)";
  };
  if (value.isScalar() && (i != 1 || (j != 0 && j != 1)))
    fail(s, "'" + excerpt(s.name) + "' is a scalar, not indexed");
  if (j == 0) {
    if (i > value.size())
      fail(s, "'" + excerpt(s.name) + "' is " + shapeText(value) + ": " + range());
    return ExprMatrix::scalar(value.data[static_cast<size_t>(i - 1)]);
  }
  if (i > value.rows || j > value.cols)
    fail(s, "'" + excerpt(s.name) + "' is " + shapeText(value) + ": " + range());
  return ExprMatrix::scalar(value.at(i - 1, j - 1));
}

// A Symbol: through the lookup, then the built-ins.
ExprMatrix symbolValue(const ExprPtr& e, const MatrixLookup& lookup) {
  const Node& s = *e;
  ExprMatrix found = lookup ? lookup(s) : ExprMatrix();
  if (!found.empty()) return indexed(s, std::move(found));
  // The built-ins (pi, e, t), or the error for a name that is none of them.
  return ExprMatrix::scalar(resolveSymbols(e, {}));
}

// Entry by entry: f(a[k], b[k]) for matrices of one shape.
template <class F>
ExprMatrix entrywise(const ExprMatrix& a, const ExprMatrix& b, F f) {
  ExprMatrix out(a.rows, a.cols);
  for (size_t k = 0; k < a.data.size(); ++k)
    out.data[k] = f(a.data[k], b.data[k]);
  return out;
}

ExprMatrix scaled(const ExprPtr& s, const ExprMatrix& m, bool scalarFirst) {
  ExprMatrix out(m.rows, m.cols);
  for (size_t k = 0; k < m.data.size(); ++k)
    out.data[k] = scalarFirst ? mul(s, m.data[k]) : mul(m.data[k], s);
  return out;
}

// Operations an entry of a matrix product may have when written out as a tree: the entries
// share their operands, so a chain of products grows as a graph, but printing an equation and
// evaluating a parameter walk it as a tree, exponentially often in the chain's length.
constexpr double kMaxProductTree = 1e5;

// The size of `e` written out as a tree (shared subtrees counted at each use), found over the
// graph once per node; it stops growing past `cap`.
double treeSizeUpTo(const ExprPtr& e, double cap, std::unordered_map<const Node*, double>& size) {
  auto known = size.find(e.get());
  if (known != size.end()) return known->second;
  double total = 1.0;
  for (const auto& arg : e->args) {
    total += treeSizeUpTo(arg, cap, size);
    if (total > cap) break;
  }
  size.emplace(e.get(), total);
  return total;
}

ExprMatrix product(const Node& n, const ExprMatrix& a, const ExprMatrix& b) {
  if (!a.isScalar() && !b.isScalar() && a.cols != b.rows)
    fail(n, "'*' of " + shapeText(a) + " and " + shapeText(b) +
                ": the sizes do not fit a matrix product" +
                (a.cols == 1 && b.cols == 1 ? " (for vectors, use dot() or cross())" : ""));
  ExprMatrix out = multiply(a, b);
  std::unordered_map<const Node*, double> size;
  for (const auto& entry : out.data)
    if (treeSizeUpTo(entry, kMaxProductTree, size) > kMaxProductTree)
      fail(n, "'*' of " + shapeText(a) + " and " + shapeText(b) +
                  ": an entry of the product would have more than 100000 operations written "
                  "out (a chain of matrix products too long to expand; split it with "
                  "parameters)");
  return out;
}

}  // namespace

ExprMatrix multiply(const ExprMatrix& a, const ExprMatrix& b) {
  if (a.isScalar()) return scaled(a.data[0], b, true);
  if (b.isScalar()) return scaled(b.data[0], a, false);
  ExprMatrix out(a.rows, b.cols);
  for (int r = 0; r < a.rows; ++r)
    for (int c = 0; c < b.cols; ++c) {
      std::vector<ExprPtr> terms;
      for (int k = 0; k < a.cols; ++k)
        terms.push_back(mul(a.at(r, k), b.at(k, c)));
      out.at(r, c) = sum(terms);
    }
  return out;
}

namespace {

ExprMatrix transposed(const ExprMatrix& m) {
  ExprMatrix out(m.cols, m.rows);
  for (int r = 0; r < m.rows; ++r)
    for (int c = 0; c < m.cols; ++c)
      out.at(c, r) = m.at(r, c);
  return out;
}

void requireVector(const Node& n, const ExprMatrix& v, int size, const char* what) {
  const bool ok = v.cols == 1 && (size == 0 ? v.rows >= 1 : v.rows == size);
  if (!ok)
    fail(n, std::string(what) + " takes " + (size == 3 ? "3-vectors" : "vectors") + ", not " +
                shapeText(v));
}

// skew(v): the cross-product matrix, skew(v) w = v x w.
ExprMatrix skewOf(const ExprMatrix& v) {
  const ExprPtr zero = constant(0.0);
  ExprMatrix out(3, 3);
  const ExprPtr& x = v.data[0];
  const ExprPtr& y = v.data[1];
  const ExprPtr& z = v.data[2];
  out.data = {zero, neg(z), y, z, zero, neg(x), neg(y), x, zero};
  return out;
}

ExprPtr dotOf(const ExprMatrix& a, const ExprMatrix& b) {
  std::vector<ExprPtr> terms;
  for (size_t k = 0; k < a.data.size(); ++k)
    terms.push_back(mul(a.data[k], b.data[k]));
  return sum(terms);
}

// A cell of a literal (parser.h): its entry on top of the column of the entries after it, or
// its row (a column, laid down) on top of the rows after it.
ExprMatrix literalCell(const Node& n, const ExprMatrix* a, size_t count) {
  const ExprMatrix* rest = count > 1 ? &a[1] : nullptr;
  if (n.name == literal::kVector || n.name == literal::kEntries) {
    if (!a[0].isScalar())
      fail(n, (n.symbolIndex > 0 ? "row " + std::to_string(n.symbolIndex) + ", " : std::string()) +
                  "entry " + std::to_string(n.index) + " of the literal is " + shapeText(a[0]) +
                  ": the entries of a literal are scalars");
    ExprMatrix out(1 + (rest ? rest->rows : 0), 1);
    out.data[0] = a[0].data[0];
    if (rest) std::copy(rest->data.begin(), rest->data.end(), out.data.begin() + 1);
    return out;
  }
  // A row: the parser has made every row as long as the first.
  const ExprMatrix& row = a[0];
  if (rest && rest->cols != row.rows)
    fail(n, "row " + std::to_string(n.index) + " has " + std::to_string(row.rows) +
                " entries, the rows after it " + std::to_string(rest->cols));
  ExprMatrix out(1 + (rest ? rest->rows : 0), row.rows);
  std::copy(row.data.begin(), row.data.end(), out.data.begin());
  if (rest) std::copy(rest->data.begin(), rest->data.end(), out.data.begin() + row.rows);
  return out;
}

// The matrix functions and the cells of literals (Op::Call).
ExprMatrix call(const Node& n, ExprMatrix* a, size_t count) {
  if (literal::isCell(n)) return literalCell(n, a, count);
  const std::string& f = n.name;
  if (f == "transpose") return transposed(a[0]);
  if (f == "identity") {
    const bool size = a[0].isScalar() && isConstant(a[0].data[0]) && a[0].data[0]->value >= 1 &&
                      a[0].data[0]->value <= 1000 &&
                      a[0].data[0]->value == static_cast<int>(a[0].data[0]->value);
    if (!size) fail(n, "identity() takes a size: a whole number from 1 to 1000");
    // (A size is a decision no recipe follows: under a recipe trace, one made from varied
    // parameters makes the trace escape.)
    if (RecipeTrace* trace = activeTrace())
      if (trace->recipeOf(a[0].data[0].get()) >= 0)
        trace->escape("identity(): its size is made from varied parameters");
    const int dim = static_cast<int>(a[0].data[0]->value);
    ExprMatrix out(dim, dim);
    for (int r = 0; r < dim; ++r)
      for (int c = 0; c < dim; ++c)
        out.at(r, c) = constant(r == c ? 1.0 : 0.0);
    return out;
  }
  if (f == "skew") {
    requireVector(n, a[0], 3, "skew()");
    return skewOf(a[0]);
  }
  if (f == "cross") {
    requireVector(n, a[0], 3, "cross()");
    requireVector(n, a[1], 3, "cross()");
    return product(n, skewOf(a[0]), a[1]);
  }
  if (f == "dot" || f == "norm") {
    const ExprMatrix& b = f == "dot" ? a[1] : a[0];
    requireVector(n, a[0], 0, (f + "()").c_str());
    requireVector(n, b, 0, (f + "()").c_str());
    if (a[0].rows != b.rows)
      fail(n, "dot() of " + shapeText(a[0]) + " and " + shapeText(b) + ": the sizes differ");
    ExprPtr d = dotOf(a[0], b);
    return ExprMatrix::scalar(f == "dot" ? d : make(Op::Sqrt, {d}));
  }
  fail(n, "unknown function '" + excerpt(f) + "'");
}

// One node, its operands expanded already.
ExprMatrix apply(const ExprPtr& e, ExprMatrix* a, size_t count, const MatrixLookup& lookup) {
  const Node& n = *e;
  switch (n.op) {
    case Op::Constant:
    case Op::Time:
    case Op::Variable:
    case Op::Derivative:
    case Op::External:
      return ExprMatrix::scalar(e);
    case Op::Symbol:
      return symbolValue(e, lookup);
    case Op::Call:
      return call(n, a, count);
    case Op::Neg: {
      ExprMatrix out(a[0].rows, a[0].cols);
      for (size_t k = 0; k < a[0].data.size(); ++k)
        out.data[k] = a[0].isScalar() ? scalarOp(n, {a[0].data[k]}) : neg(a[0].data[k]);
      return out;
    }
    case Op::Add:
    case Op::Sub:
      if (a[0].isScalar() && a[1].isScalar())
        return ExprMatrix::scalar(scalarOp(n, {a[0].data[0], a[1].data[0]}));
      if (!a[0].sameShape(a[1]))
        fail(n, std::string("'") + (n.op == Op::Add ? "+" : "-") + "' of " + shapeText(a[0]) +
                    " and " + shapeText(a[1]) + ": the shapes differ");
      return entrywise(a[0], a[1], [&](const ExprPtr& x, const ExprPtr& y) {
        return n.op == Op::Add ? add(x, y) : sub(x, y);
      });
    case Op::Mul:
      if (a[0].isScalar() && a[1].isScalar())
        return ExprMatrix::scalar(scalarOp(n, {a[0].data[0], a[1].data[0]}));
      return product(n, a[0], a[1]);
    case Op::Div:
      if (!a[1].isScalar()) fail(n, "'/' by " + shapeText(a[1]) + ": divide by scalars only");
      if (a[0].isScalar()) return ExprMatrix::scalar(scalarOp(n, {a[0].data[0], a[1].data[0]}));
      return entrywise(a[0], a[0],
                       [&](const ExprPtr& x, const ExprPtr&) { return div(x, a[1].data[0]); });
    case Op::If:
      if (!a[0].isScalar())
        fail(n, "the condition of if() is " + shapeText(a[0]) + ", not a scalar");
      if (!a[1].sameShape(a[2]))
        fail(n, "if() chooses between " + shapeText(a[1]) + " and " + shapeText(a[2]) +
                    ": the shapes differ");
      return entrywise(a[1], a[2], [&](const ExprPtr& x, const ExprPtr& y) {
        return scalarOp(n, {a[0].data[0], x, y});
      });
    default:
      break;
  }
  // Every other operator and function: scalars only.
  std::vector<ExprPtr> args;
  for (size_t k = 0; k < count; ++k) {
    if (!a[k].isScalar()) fail(n, operationText(n) + " takes scalars, not " + shapeText(a[k]));
    args.push_back(a[k].data[0]);
  }
  return ExprMatrix::scalar(scalarOp(n, std::move(args)));
}

}  // namespace

std::string shapeText(int rows, int cols) {
  if (rows == 1 && cols == 1) return "a scalar";
  if (cols == 1) return "a " + std::to_string(rows) + "-vector";
  return "a " + std::to_string(rows) + "x" + std::to_string(cols) + " matrix";
}

ExprMatrix expandMatrix(const ExprPtr& parsed, const MatrixLookup& lookup) {
  // Post-order without recursion: a frame waits while its operands are expanded, left to
  // right, onto `values`.
  struct Frame {
    const ExprPtr* node;
    size_t next;
  };
  detail::WalkStack<Frame> frames;
  std::vector<ExprMatrix> values;
  frames.push_back({&parsed, 0});
  while (!frames.empty()) {
    Frame& top = frames.back();
    const Node& n = **top.node;
    if (top.next < n.args.size()) {
      const ExprPtr* operand = &n.args[top.next++];
      frames.push_back({operand, 0});
      continue;
    }
    const Frame done = frames.pop();
    const size_t count = (*done.node)->args.size();
    ExprMatrix result = apply(*done.node, values.data() + (values.size() - count), count, lookup);
    values.resize(values.size() - count);
    values.push_back(std::move(result));
  }
  return std::move(values.back());
}

}  // namespace ergon::expr
