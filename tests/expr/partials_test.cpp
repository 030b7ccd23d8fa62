// Tests of partials(): every partial derivative of an expression in one walk against
// partial() for each leaf (the one-leaf walk), value for value at random points, on random
// expressions with every operator and with shared subtrees; and a known case.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "ergon/expr/builders.h"
#include "ergon/expr/differentiate.h"
#include "ergon/expr/evaluate.h"
#include "ergon/expr/resolve.h"

namespace ergon::expr {
namespace {

const Tables kTables{{{-1.0, 0.0, 2.0}, {1.0, 3.0, -1.0}, Interpolation::Linear, {}}};

// A random expression over y[0..3], y'[0..3], t and constants with every operator the
// differentiation has a rule for; `shared` holds subtrees made so far, reused (shared
// subtrees: the expression is a graph, as the reduction makes them).
class RandomExpression {
 public:
  explicit RandomExpression(unsigned seed) : random_(seed) {}

  ExprPtr make(int depth) {
    ExprPtr e = node(depth);
    shared_.push_back(e);
    return e;
  }

 private:
  ExprPtr node(int depth) {
    std::uniform_int_distribution<int> pick(0, depth <= 0 ? 4 : 22);
    std::uniform_int_distribution<int> leaf(0, 3);
    const double constants[] = {2.0, -0.5, 3.0, 0.1, 1.0 / 3.0};
    auto sub1 = [&] { return make(depth - 1); };
    switch (pick(random_)) {
      case 0:
        return variable(leaf(random_));
      case 1:
        return derivative(leaf(random_));
      case 2:
        return constant(constants[std::uniform_int_distribution<int>(0, 4)(random_)]);
      case 3:
        return timeNode();
      case 4:
        if (!shared_.empty())
          return shared_[std::uniform_int_distribution<size_t>(0, shared_.size() - 1)(random_)];
        return variable(leaf(random_));
      case 5:
        return neg(sub1());
      case 6:
        return add(sub1(), sub1());
      case 7:
        return expr::sub(sub1(), sub1());
      case 8:
        return mul(sub1(), sub1());
      case 9:
        return div(sub1(), add(constant(3.0), mul(sub1(), sub1())));
      case 10:
        return pow(add(constant(2.0), mul(sub1(), sub1())), constant(1.5));
      case 11:
        return pow(add(constant(1.5), mul(sub1(), sub1())), expr::make(Op::Sin, {sub1()}));
      case 12:
        return expr::make(Op::If, {expr::make(Op::Gt, {sub1(), sub1()}), sub1(), sub1()});
      case 13:
        return expr::make(Op::Min, {sub1(), sub1()});
      case 14:
        return expr::make(Op::Max, {sub1(), sub1()});
      case 15:
        return expr::make(Op::Atan2, {sub1(), add(constant(2.0), mul(sub1(), sub1()))});
      case 16:
        return expr::make(Op::Sin, {sub1()});
      case 17:
        return expr::make(Op::Cos, {sub1()});
      case 18:
        return expr::make(Op::Exp, {mul(constant(0.1), sub1())});
      case 19:
        return expr::make(Op::Log, {add(constant(1.0), mul(sub1(), sub1()))});
      case 20:
        return expr::make(Op::Sqrt, {add(constant(1.0), mul(sub1(), sub1()))});
      case 21:
        return expr::make(Op::Abs, {sub1()});
      default:
        return expr::make(Op::Table, {sub1()}, 0);
    }
  }

  std::mt19937 random_;
  std::vector<ExprPtr> shared_;
};

// Value of `e` at (t, y, y').
double at(const ExprPtr& e, double t, const double* y, const double* yp) {
  EvalContext context;
  context.t = t;
  context.y = y;
  context.yp = yp;
  context.tables = &kTables;
  return evaluate(e, context);
}

// The same value: equal (a zero of either sign), or both not a number (a derivative may be
// NaN where e is finite: sqrt at 0, for one).
bool sameValue(double a, double b) {
  return a == b || (std::isnan(a) && std::isnan(b));
}

TEST(Partials, EqualPartialOfEachLeafAtRandomPoints) {
  std::mt19937 points(11);
  std::uniform_real_distribution<double> value(-2.0, 2.0);
  const std::vector<UnknownLeaf> leaves = {{0, false}, {0, true}, {1, false}, {1, true},
                                           {2, false}, {2, true}, {3, false}, {3, true}};
  for (int trial = 0; trial < 400; ++trial) {
    RandomExpression random(static_cast<unsigned>(trial));
    const ExprPtr e = random.make(1 + trial % 5);
    const std::vector<ExprPtr> all = partials(e, leaves);
    ASSERT_EQ(all.size(), leaves.size());
    for (size_t k = 0; k < leaves.size(); ++k) {
      const ExprPtr one = partial(e, leaves[k].index, leaves[k].isDerivative);
      for (int p = 0; p < 5; ++p) {
        double y[4], yp[4];
        for (int i = 0; i < 4; ++i) {
          y[i] = value(points);
          yp[i] = value(points);
        }
        const double t = value(points);
        // (Where e itself is not finite, partial() may give NaN for a leaf that partials()
        // knows e has not: 0 times a NaN it did not fold.)
        if (!std::isfinite(at(e, t, y, yp))) continue;
        const double a = at(all[k], t, y, yp), b = at(one, t, y, yp);
        ASSERT_TRUE(sameValue(a, b))
            << toString(e) << "\nleaf " << leaves[k].index << (leaves[k].isDerivative ? "'" : "")
            << ": " << a << " (partials) vs " << b << " (partial)";
      }
    }
  }
}

// A known case: e = x*sin(y) + y'^2 with x = y[0], y = y[1]: d/dx = sin(y), d/dy = x cos(y),
// d/dy' = 2 y', and 0 for a leaf e does not have (y[2]).
TEST(Partials, KnownCase) {
  const ExprPtr x = variable(0), y = variable(1), yDot = derivative(1);
  const ExprPtr e = add(mul(x, expr::make(Op::Sin, {y})), mul(yDot, yDot));
  const std::vector<ExprPtr> d = partials(e, {{0, false}, {1, false}, {1, true}, {2, false}});
  ASSERT_EQ(d.size(), 4u);
  const double yv[3] = {1.5, 0.7, 0.0}, ypv[3] = {0.0, -0.4, 0.0};
  EXPECT_DOUBLE_EQ(at(d[0], 0.0, yv, ypv), std::sin(0.7));
  EXPECT_DOUBLE_EQ(at(d[1], 0.0, yv, ypv), 1.5 * std::cos(0.7));
  EXPECT_DOUBLE_EQ(at(d[2], 0.0, yv, ypv), -0.8);
  EXPECT_TRUE(isConstant(d[3]));
  EXPECT_EQ(at(d[3], 0.0, yv, ypv), 0.0);
  EXPECT_TRUE(partials(e, {}).empty());
}

}  // namespace
}  // namespace ergon::expr
