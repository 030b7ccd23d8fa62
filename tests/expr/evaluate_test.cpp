// Tests of tree-walking evaluation.

#include "ergon/expr/evaluate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "ergon/base/error.h"
#include "ergon/expr/graph.h"
#include "expr_test_util.h"

namespace ergon::expr {
namespace {

using testing::parseXyz;

// Leaves read the context.
TEST(Evaluate, Leaves) {
  const double y[2] = {1.5, -2.0};
  const double yp[2] = {0.25, 4.0};
  EvalContext context;
  context.t = 7.0;
  context.y = y;
  context.yp = yp;
  EXPECT_EQ(evaluate(constant(3.0), context), 3.0);
  EXPECT_EQ(evaluate(variable(1), context), -2.0);
  EXPECT_EQ(evaluate(derivative(1), context), 4.0);
  EXPECT_EQ(evaluate(timeNode(), context), 7.0);
  EXPECT_EQ(evaluate(parseXyz("x*t + xd"), context), 1.5 * 7.0 + 0.25);
}

// Each operator and function.
TEST(Evaluate, Operators) {
  const double y[2] = {0.6, -1.5};
  EvalContext c;
  c.y = y;
  auto v = [&](const char* text) { return evaluate(parseXyz(text), c); };
  EXPECT_EQ(v("-x"), -0.6);
  EXPECT_EQ(v("x + y"), 0.6 + -1.5);
  EXPECT_EQ(v("x - y"), 0.6 - -1.5);
  EXPECT_EQ(v("x * y"), 0.6 * -1.5);
  EXPECT_EQ(v("x / y"), 0.6 / -1.5);
  EXPECT_EQ(v("x ^ y"), std::pow(0.6, -1.5));
  EXPECT_EQ(v("x < y"), 0.0);
  EXPECT_EQ(v("x <= x"), 1.0);
  EXPECT_EQ(v("x > y"), 1.0);
  EXPECT_EQ(v("y >= x"), 0.0);
  EXPECT_EQ(v("x == x"), 1.0);
  EXPECT_EQ(v("x != x"), 0.0);
  EXPECT_EQ(v("x && y"), 1.0);
  EXPECT_EQ(v("x && 0"), 0.0);
  EXPECT_EQ(v("0 || y"), 1.0);
  EXPECT_EQ(v("0 || 0*x"), 0.0);
  EXPECT_EQ(v("!x"), 0.0);
  EXPECT_EQ(v("sin(x)"), std::sin(0.6));
  EXPECT_EQ(v("cos(x)"), std::cos(0.6));
  EXPECT_EQ(v("tan(x)"), std::tan(0.6));
  EXPECT_EQ(v("asin(x)"), std::asin(0.6));
  EXPECT_EQ(v("acos(x)"), std::acos(0.6));
  EXPECT_EQ(v("atan(y)"), std::atan(-1.5));
  EXPECT_EQ(v("exp(y)"), std::exp(-1.5));
  EXPECT_EQ(v("log(x)"), std::log(0.6));
  EXPECT_EQ(v("sqrt(x)"), std::sqrt(0.6));
  EXPECT_EQ(v("abs(y)"), 1.5);
  EXPECT_EQ(v("sign(y)"), -1.0);
  EXPECT_EQ(v("atan2(y, x)"), std::atan2(-1.5, 0.6));
  EXPECT_EQ(v("min(x, y)"), -1.5);
  EXPECT_EQ(v("max(x, y)"), 0.6);
  EXPECT_EQ(v("if(x > y, 1, 2)"), 1.0);
  EXPECT_EQ(v("if(x < y, 1, 2)"), 2.0);
  EXPECT_TRUE(std::isnan(v("sqrt(y)")));
}

// If evaluates only the chosen branch; And/Or short-circuit (an unresolved name in the
// skipped operand would throw).
TEST(Evaluate, LazyBranches) {
  const double y[1] = {2.0};
  EvalContext c;
  c.y = y;
  const ExprPtr bad = symbol("unresolved");
  EXPECT_EQ(evaluate(make(Op::If, {make(Op::Gt, {variable(0), constant(0)}), variable(0), bad}), c),
            2.0);
  EXPECT_EQ(evaluate(make(Op::If, {make(Op::Lt, {variable(0), constant(0)}), bad, variable(0)}), c),
            2.0);
  EXPECT_EQ(evaluate(make(Op::And, {make(Op::Lt, {variable(0), constant(0)}), bad}), c), 0.0);
  EXPECT_EQ(evaluate(make(Op::Or, {make(Op::Gt, {variable(0), constant(0)}), bad}), c), 1.0);
  EXPECT_THROW(evaluate(make(Op::And, {variable(0), bad}), c), InternalError);
}

// Tables come from the context.
TEST(Evaluate, Tables) {
  const Tables tables{{{0.0, 1.0}, {0.0, 2.0}, Interpolation::Linear, {}},
                      {{0.0}, {5.0}, Interpolation::Linear, {}}};
  const double y[1] = {0.25};
  EvalContext c;
  c.y = y;
  c.tables = &tables;
  EXPECT_EQ(evaluate(make(Op::Table, {variable(0)}, 0), c), 0.5);
  EXPECT_EQ(evaluate(make(Op::TableSlope, {variable(0)}, 0), c), 2.0);
  EXPECT_EQ(evaluate(make(Op::Table, {variable(0)}, 1), c), 5.0);
  EXPECT_THROW(evaluate(make(Op::Table, {variable(0)}, 2), c), InternalError);
  c.tables = nullptr;
  EXPECT_THROW(evaluate(make(Op::Table, {variable(0)}, 0), c), InternalError);
}

// Missing inputs are defects, reported as InternalError.
TEST(Evaluate, MissingInputs) {
  EvalContext c;
  EXPECT_THROW(evaluate(symbol("k"), c), InternalError);
  EXPECT_THROW(evaluate(variable(0), c), InternalError);
  EXPECT_THROW(evaluate(derivative(0), c), InternalError);
  EXPECT_THROW(evaluate(nullptr, c), InternalError);
  EXPECT_EQ(evaluate(timeNode(), c), 0.0);
}

// An arena's node evaluates bit for bit as the expression it was imported from (the tree
// walk is the oracle), lazy branches, tables and missing inputs alike.
TEST(Evaluate, ArenaNodesAsTheirTrees) {
  const Tables tables{{{-1.0, 0.0, 0.5, 2.0}, {3.0, -1.0, 0.0, 4.0}, Interpolation::Linear, {}}};
  testing::RandomExpr random(4242u, true);
  for (int n = 0; n < 2000; ++n) {
    const ExprPtr e = random(random.uniformInt(1, 6));
    Graph g;
    const NodeId id = TreeImporter(g).node(e);
    const double y[3] = {random.uniform(-2, 2), random.uniform(-2, 2), random.uniform(-2, 2)};
    const double yp[1] = {random.uniform(-2, 2)};
    const EvalContext context{random.uniform(0, 3), y, yp, &tables};
    const double expected = evaluate(e, context);
    const double got = evaluate(g, id, context);
    if (std::isnan(expected))
      EXPECT_TRUE(std::isnan(got)) << toString(e);
    else
      EXPECT_EQ(std::memcmp(&expected, &got, sizeof(double)), 0) << toString(e);
  }
  Graph g;
  EXPECT_THROW(evaluate(g, g.variable(0), EvalContext{}), InternalError);
  EXPECT_THROW(evaluate(g, g.symbol("k"), EvalContext{}), InternalError);
}

}  // namespace
}  // namespace ergon::expr
