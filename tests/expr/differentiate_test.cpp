// Tests of symbolic differentiation against central finite differences.

#include "ergon/expr/differentiate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "ergon/expr/builders.h"
#include "ergon/expr/evaluate.h"
#include "ergon/expr/graph.h"
#include "ergon/expr/resolve.h"
#include "expr_test_util.h"

namespace ergon::expr {
namespace {

using testing::parseXyz;

const Tables kTables{{{-1.0, 0.0, 2.0}, {1.0, 3.0, -1.0}, Interpolation::Linear, {}}};

// Value of `e` at unknowns (x, y).
double at(const ExprPtr& e, double x, double y) {
  const double vars[3] = {x, y, 0.0};
  EvalContext context;
  context.y = vars;
  context.tables = &kTables;
  return evaluate(e, context);
}

// A formula, the range of x to sample and a fixed y.
struct Case {
  const char* text;
  double lo, hi;
  double y;
};

// Checks d/dx and d/dy of `c.text` against central differences on a grid of x.
void checkAgainstFiniteDifferences(const Case& c) {
  const ExprPtr e = parseXyz(c.text);
  const ExprPtr dx = partial(e, 0, false);
  const ExprPtr dy = partial(e, 1, false);
  const int points = 23;
  for (int i = 0; i < points; ++i) {
    const double x = c.lo + (c.hi - c.lo) * (i + 0.5) / points;
    const double hx = 1e-5 * std::max(1.0, std::fabs(x));
    const double hy = 1e-5 * std::max(1.0, std::fabs(c.y));
    const double fdx = (at(e, x + hx, c.y) - at(e, x - hx, c.y)) / (2 * hx);
    const double fdy = (at(e, x, c.y + hy) - at(e, x, c.y - hy)) / (2 * hy);
    const double sx = at(dx, x, c.y);
    const double sy = at(dy, x, c.y);
    EXPECT_NEAR(sx, fdx, 1e-6 * std::max(1.0, std::fabs(fdx)))
        << c.text << " d/dx at x=" << x << " y=" << c.y;
    EXPECT_NEAR(sy, fdy, 1e-6 * std::max(1.0, std::fabs(fdy)))
        << c.text << " d/dy at x=" << x << " y=" << c.y;
  }
}

// Every operator and function, alone and composed.
TEST(Differentiate, MatchesFiniteDifferences) {
  const Case cases[] = {
      {"x", -2, 2, 0.5},
      {"-x*y", -2, 2, 0.5},
      {"x + y", -2, 2, 0.5},
      {"x - y", -2, 2, 0.5},
      {"x*y", -2, 2, 0.7},
      {"x/y", -2, 2, 0.7},
      {"y/x", 0.3, 3, 0.7},
      {"x^3", -2, 2, 0.5},
      {"x^-2", 0.2, 2, 0.5},
      {"2^x", -2, 2, 0.5},
      {"x^y", 0.2, 3, 1.7},
      {"y^x", -2, 2, 1.7},
      {"x^x", 0.2, 3, 0.0},
      {"sin(x)", -3, 3, 0.0},
      {"cos(x)", -3, 3, 0.0},
      {"tan(x)", -1.4, 1.4, 0.0},
      {"asin(x)", -0.9, 0.9, 0.0},
      {"acos(x)", -0.9, 0.9, 0.0},
      {"atan(x)", -3, 3, 0.0},
      {"exp(x)", -3, 3, 0.0},
      {"log(x)", 0.1, 5, 0.0},
      {"sqrt(x)", 0.1, 5, 0.0},
      {"abs(x)", -2.05, 2, 0.0},
      {"sign(x)*y", -2.05, 2, 0.3},
      {"atan2(x, y)", -2, 2, 0.7},
      {"atan2(y, x)", -2, 2, 0.7},
      {"atan2(x, y)", -2.05, 2, -0.7},
      {"min(x, y)", -2.05, 2, 0.3},
      {"max(x, y)", -2.05, 2, 0.3},
      {"min(x*x, y)", -2.05, 2, 0.3},
      {"if(x > y, x^2, y*sin(x))", -2.05, 2, 0.3},
      {"if(x > 0 && y > 0, x*y, -x)", -2.05, 2, 0.3},
      {"(x < y) + (x >= y)*x", -2.05, 2, 0.3},
      {"!(x > 0) * y", -2.05, 2, 0.3},
      {"sin(x*y)/(1 + x^2)", -2, 2, 0.8},
      {"exp(-x^2)*cos(3*x)", -2, 2, 0.0},
      {"log(1 + x^2)^y", -2.05, 2, 1.3},
      {"sqrt(abs(x) + y)", -2.05, 2, 0.5},
      {"x*tan(y)", -2, 2, 0.5},
      {"atan(x/y)*asin(y)", -2, 2, 0.5},
  };
  for (const Case& c : cases)
    checkAgainstFiniteDifferences(c);
}

// Tables: the derivative is the segment slope times the inner derivative.
TEST(Differentiate, Table) {
  const ExprPtr x = variable(0);
  const ExprPtr e = make(Op::Table, {mul(constant(2.0), x)}, 0);
  const ExprPtr d = partial(e, 0, false);
  ASSERT_EQ(d->op, Op::Mul);
  EXPECT_TRUE(
      containsNode(d, [](const Node& n) { return n.op == Op::TableSlope && n.index == 0; }));
  for (double v : {-0.7, -0.2, 0.3, 0.9})
    EXPECT_DOUBLE_EQ(at(d, v, 0.0), 2.0 * kTables[0].slope(2.0 * v)) << v;
  EXPECT_DOUBLE_EQ(at(d, 0.5, 0.0), -4.0);
  const ExprPtr slope = make(Op::TableSlope, {x}, 0);
  EXPECT_TRUE(isConstant(partial(slope, 0, false), 0.0));
}

// Derivatives of constants and of expressions free of the variable fold to the constant 0.
TEST(Differentiate, FoldsToZero) {
  EXPECT_TRUE(isConstant(partial(constant(3.0), 0, false), 0.0));
  EXPECT_TRUE(isConstant(partial(parseXyz("sin(y)*exp(z) + 2"), 0, false), 0.0));
  EXPECT_TRUE(isConstant(partial(parseXyz("sign(x)"), 0, false), 0.0));
  EXPECT_TRUE(isConstant(partial(parseXyz("x < y"), 0, false), 0.0));
  EXPECT_TRUE(isConstant(partial(parseXyz("x && y || !x"), 0, false), 0.0));
  EXPECT_TRUE(isConstant(partial(parseXyz("if(x > 0, 1, 2)"), 0, false), 0.0));
  EXPECT_TRUE(isConstant(partial(parseXyz("x"), 0, false), 1.0));
  EXPECT_TRUE(isConstant(partial(parseXyz("3*x"), 0, false), 3.0));
}

// A constant exponent gives only the power-rule term (no logarithm of the base).
TEST(Differentiate, PowerRule) {
  const ExprPtr d = partial(parseXyz("x^3"), 0, false);
  EXPECT_FALSE(containsNode(d, [](const Node& n) { return n.op == Op::Log; }));
  EXPECT_EQ(at(d, 2.0, 0.0), 12.0);
  // Negative bases are fine with a constant exponent.
  EXPECT_EQ(at(d, -2.0, 0.0), 12.0);
  // The logarithm appears only when the exponent depends on the variable.
  EXPECT_FALSE(containsNode(partial(parseXyz("x^y"), 0, false),
                            [](const Node& n) { return n.op == Op::Log; }));
  const ExprPtr general = partial(parseXyz("x^y"), 1, false);
  EXPECT_TRUE(containsNode(general, [](const Node& n) { return n.op == Op::Log; }));
}

// Partial derivatives by y'[j] and a total time derivative through the leaf callback.
TEST(Differentiate, LeafDerivatives) {
  const ExprPtr e = parseXyz("x*xd + 2*xd^2 + t");
  const ExprPtr byXd = partial(e, 0, true);
  const double y[3] = {3.0, 0.0, 0.0};
  const double yp[1] = {5.0};
  EvalContext context;
  context.y = y;
  context.yp = yp;
  EXPECT_EQ(evaluate(byXd, context), 3.0 + 4.0 * 5.0);
  EXPECT_EQ(evaluate(partial(e, 0, false), context), 5.0);
  const ExprPtr dt = differentiate(parseXyz("x^2 + t^2"), [](const Node& leaf) -> ExprPtr {
    if (leaf.op == Op::Time) return constant(1.0);
    if (leaf.op == Op::Variable) return derivative(leaf.index);
    return nullptr;
  });
  context.t = 0.5;
  EXPECT_EQ(evaluate(dt, context), 2.0 * 3.0 * 5.0 + 1.0);
  EXPECT_TRUE(isConstant(differentiate(parseXyz("x"), {}), 0.0));
}

// Shared subtrees stay shared: differentiating a deep DAG is fast.
TEST(Differentiate, SharedSubtrees) {
  ExprPtr e = variable(0);
  for (int i = 0; i < 60; ++i)
    e = mul(add(e, constant(1.0)), add(e, constant(2.0)));
  const ExprPtr d = partial(e, 0, false);
  EXPECT_FALSE(isConstant(d));
}

// A random tree over y[0..3], y'[0..3], t and constants, with the operators the linearity
// test distinguishes (and a few it treats as nonlinear).
ExprPtr randomTree(std::mt19937& random, int depth) {
  std::uniform_int_distribution<int> pick(0, depth <= 0 ? 3 : 11);
  std::uniform_int_distribution<int> leaf(0, 3);
  const double constants[] = {2.0, -0.5, 3.0, 0.1, -7.25, 1.0 / 3.0};
  switch (pick(random)) {
    case 0:
      return variable(leaf(random));
    case 1:
      return derivative(leaf(random));
    case 2:
      return constant(constants[std::uniform_int_distribution<int>(0, 5)(random)]);
    case 3:
      return timeNode();
    case 4:
      return neg(randomTree(random, depth - 1));
    case 5:
      return add(randomTree(random, depth - 1), randomTree(random, depth - 1));
    case 6:
      return sub(randomTree(random, depth - 1), randomTree(random, depth - 1));
    case 7:
      return mul(randomTree(random, depth - 1), randomTree(random, depth - 1));
    case 8:
      return div(randomTree(random, depth - 1), randomTree(random, depth - 1));
    case 9:
      return mul(randomTree(random, depth - 1),
                 constant(constants[std::uniform_int_distribution<int>(0, 5)(random)]));
    case 10:
      return div(randomTree(random, depth - 1),
                 constant(constants[std::uniform_int_distribution<int>(0, 5)(random)]));
    default:
      return make(Op::Sin, {randomTree(random, depth - 1)});
  }
}

// All leaves at once give, bit for bit, what the test for one leaf gives (a zero coefficient
// may differ in sign: an absent operand counts as +0 here, as -0 under a minus there).
TEST(LinearDependences, MatchTheOneLeafTestBitForBit) {
  std::mt19937 random(2026);
  for (int trial = 0; trial < 3000; ++trial) {
    const ExprPtr e = randomTree(random, 1 + trial % 6);
    const std::vector<LeafDependence> all = linearDependences(e);
    for (size_t k = 1; k < all.size(); ++k)
      ASSERT_LT(2 * all[k - 1].index + all[k - 1].isDerivative,
                2 * all[k].index + all[k].isDerivative)
          << "sorted, once each";
    for (int index = 0; index < 4; ++index)
      for (bool isDerivative : {false, true}) {
        const LinearDependence one = linearDependence(e, index, isDerivative);
        LinearDependence fromAll;
        for (const auto& d : all)
          if (d.index == index && d.isDerivative == isDerivative) fromAll = d.dependence;
        SCOPED_TRACE(toString(e) + ", leaf " + std::to_string(index) + (isDerivative ? "'" : ""));
        ASSERT_EQ(fromAll.contains, one.contains);
        if (!one.contains) continue;  // (the coefficient says nothing then)
        ASSERT_EQ(fromAll.linear, one.linear);
        // The same bits, but for the sign of a zero.
        ASSERT_TRUE(fromAll.coefficient == one.coefficient &&
                    (one.coefficient == 0.0 ||
                     std::memcmp(&fromAll.coefficient, &one.coefficient, sizeof(double)) == 0))
            << fromAll.coefficient << " vs " << one.coefficient;
      }
  }
}

// From an arena's node, the same entries as from the tree it was imported from (the one-leaf
// test on the tree is the oracle, as above).
TEST(LinearDependences, OfArenaNodesAsOfTheirTrees) {
  std::mt19937 random(1225);
  for (int trial = 0; trial < 3000; ++trial) {
    const ExprPtr e = randomTree(random, 1 + trial % 6);
    Graph g;
    const NodeId id = TreeImporter(g).node(e);
    const std::vector<LeafDependence> fromNode = linearDependences(g, id);
    const std::vector<LeafDependence> fromTree = linearDependences(e);
    ASSERT_EQ(fromNode.size(), fromTree.size()) << toString(e);
    for (size_t k = 0; k < fromNode.size(); ++k) {
      SCOPED_TRACE(toString(e) + ", entry " + std::to_string(k));
      const LinearDependence one = linearDependence(e, fromNode[k].index, fromNode[k].isDerivative);
      EXPECT_EQ(fromNode[k].index, fromTree[k].index);
      EXPECT_EQ(fromNode[k].isDerivative, fromTree[k].isDerivative);
      EXPECT_EQ(fromNode[k].dependence.contains, one.contains);
      EXPECT_EQ(fromNode[k].dependence.linear, one.linear);
      EXPECT_EQ(std::memcmp(&fromNode[k].dependence.coefficient,
                            &fromTree[k].dependence.coefficient, sizeof(double)),
                0);
      if (one.linear) {
        EXPECT_EQ(fromNode[k].dependence.coefficient, one.coefficient);
      }
    }
  }
}

// A known case: 3 x - (x' / 2) + sin(y) has x linearly (3), x' linearly (-0.5), y not.
TEST(LinearDependences, KnownCase) {
  const ExprPtr e = add(sub(mul(constant(3.0), variable(0)), div(derivative(0), constant(2.0))),
                        make(Op::Sin, {variable(1)}));
  const std::vector<LeafDependence> all = linearDependences(e);
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0].index, 0);
  EXPECT_FALSE(all[0].isDerivative);
  EXPECT_TRUE(all[0].dependence.linear);
  EXPECT_EQ(all[0].dependence.coefficient, 3.0);
  EXPECT_TRUE(all[1].isDerivative);
  EXPECT_EQ(all[1].dependence.coefficient, -0.5);
  EXPECT_EQ(all[2].index, 1);
  EXPECT_TRUE(all[2].dependence.contains);
  EXPECT_FALSE(all[2].dependence.linear);
}

}  // namespace
}  // namespace ergon::expr
