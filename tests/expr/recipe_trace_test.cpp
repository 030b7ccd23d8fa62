// Recipes and guards (recipe_trace.h): constants folded under a trace re-evaluated for other
// parameter values against the same folding done afresh with those values and against the
// arithmetic written out here, bit for bit; decisions on traced constants broken by the
// values that change them (0, +-1, a sign, equal constants), and kept by the others.

#include "ergon/expr/recipe_trace.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "ergon/expr/builders.h"
#include "ergon/expr/graph.h"
#include "ergon/expr/graph_rewrite.h"
#include "ergon/expr/linear_form.h"
#include "recipe_test_support.h"

namespace ergon::expr {
namespace {

using recipe_test::parameter;
using recipe_test::sameBits;

// A folded expression of k: 2 * (k + 0.5) / sin(k) - k^2.
ExprPtr folded(const ExprPtr& k) {
  return sub(div(mul(constant(2.0), add(k, constant(0.5))), make(Op::Sin, {k})),
             pow(k, constant(2.0)));
}

TEST(RecipeTrace, TreeFoldingsRecipeGivesTheBitsOfAFreshFolding) {
  RecipeTrace trace({"k"});
  ExprPtr result;
  {
    TraceScope scope(trace);
    result = folded(parameter(trace, 0.7));
  }
  ASSERT_TRUE(isConstant(result));
  const int recipe = trace.recipeOf(result.get());
  ASSERT_GE(recipe, 0);
  for (double k : {0.3, 1.7, 2.9, -4.1, 1e-3}) {
    const std::vector<double> values = trace.evaluate({k});
    const ExprPtr fresh = folded(constant(k));  // no trace: plain folding
    EXPECT_TRUE(sameBits(values[static_cast<size_t>(recipe)], fresh->value)) << k;
    const double written = 2.0 * (k + 0.5) / std::sin(k) - std::pow(k, 2.0);
    EXPECT_TRUE(sameBits(values[static_cast<size_t>(recipe)], written)) << k;
    EXPECT_EQ(trace.broken(values), "") << k;
  }
}

TEST(RecipeTrace, AFactorOfOneOrZeroOrASignChangeBreaksAGuard) {
  RecipeTrace trace({"k"});
  {
    TraceScope scope(trace);
    const ExprPtr k = parameter(trace, 2.5);
    const ExprPtr x = variable(0);
    // k * x keeps its factor (k is neither 0 nor +-1); x + k stays an addition (k > 0).
    const ExprPtr product = mul(k, x);
    const ExprPtr sum = add(x, k);
    EXPECT_EQ(product->op, Op::Mul);
    EXPECT_EQ(sum->op, Op::Add);
  }
  EXPECT_GT(trace.guardCount(), 0U);
  EXPECT_EQ(trace.broken(trace.evaluate({3.5})), "");
  EXPECT_EQ(trace.broken(trace.evaluate({0.25})), "");
  for (double k : {0.0, 1.0, -1.0, -2.5})
    EXPECT_NE(trace.broken(trace.evaluate({k})), "") << k;
}

TEST(RecipeTrace, ConditionsOnTracedConstantsAreGuards) {
  RecipeTrace trace({"k"});
  ExprPtr chosen;
  {
    TraceScope scope(trace);
    const ExprPtr k = parameter(trace, 2.0);
    chosen = make(Op::If, {make(Op::Gt, {k, constant(1.5)}), variable(0), variable(1)});
  }
  EXPECT_EQ(chosen->op, Op::Variable);
  EXPECT_EQ(chosen->index, 0);
  EXPECT_EQ(trace.broken(trace.evaluate({1.6})), "");
  EXPECT_NE(trace.broken(trace.evaluate({1.4})), "");
}

TEST(RecipeTrace, LinearFoldingOfTreesKeepsTheCoefficientsRecipes) {
  RecipeTrace trace({"k"});
  ExprPtr out;
  const auto build = [](const ExprPtr& k) {
    const ExprPtr x = variable(0);
    // k x + x / k - (x - 3 k): one term in x, the constant 3 k.
    return foldLinear(sub(add(mul(k, x), div(x, k)), sub(x, mul(constant(3.0), k))));
  };
  {
    TraceScope scope(trace);
    out = build(parameter(trace, 1.9));
  }
  const LinearForm form = linearForm(out);
  ASSERT_EQ(form.terms.size(), 1U);
  for (double k : {1.3, 2.2, 7.0}) {
    const std::vector<double> values = trace.evaluate({k});
    EXPECT_EQ(trace.broken(values), "") << k;
    const LinearForm fresh = linearForm(build(constant(k)));
    ASSERT_EQ(fresh.terms.size(), 1U);
    // The coefficient and the constant of the traced build, rewritten for k.
    RecipeRewriter rewrite(trace, values);
    const LinearForm rewritten = linearForm(rewrite(out));
    EXPECT_TRUE(sameBits(rewritten.terms[0].coefficient, fresh.terms[0].coefficient)) << k;
    EXPECT_TRUE(sameBits(rewritten.constant, fresh.constant)) << k;
    EXPECT_TRUE(sameBits(fresh.terms[0].coefficient, k + 1.0 / k - 1.0)) << k;
  }
  // k = 0 drops the product k x (and the constant 3 k).
  EXPECT_NE(trace.broken(trace.evaluate({0.0})), "");
}

TEST(RecipeTrace, ArenaFoldingAndMergesOfEqualConstantsAreTraced) {
  Graph g;
  RecipeTrace trace({"k"});
  NodeId folded = kNoNode;
  const auto build = [&g](NodeId k) {
    LinearFolder folder(g);
    const NodeId x = g.variable(0);
    // 2 x k + 3 + x: (2 k + 1) x + 3, the literal 3 in the arena beside k.
    return folder.fold(g.add(g.add(g.mul(g.mul(g.constant(2.0), x), k), g.constant(3.0)), x));
  };
  {
    TraceScope scope(trace);
    folded = build(g.constant(2.5, trace.leaf(0)));
  }
  EXPECT_EQ(trace.escaped(), "");
  EXPECT_EQ(trace.broken(trace.evaluate({4.5})), "");
  // k = 3 would be the literal 3's slot; k = 1 is a factor the builders drop; k = -0.5
  // cancels x's coefficient.
  EXPECT_NE(trace.broken(trace.evaluate({3.0})), "");
  EXPECT_NE(trace.broken(trace.evaluate({1.0})), "");
  EXPECT_NE(trace.broken(trace.evaluate({-0.5})), "");
  // The coefficient's recipe against a fresh folding in another arena.
  Graph h;
  LinearFolder folder(h);
  const NodeId x = h.variable(0);
  const NodeId fresh = folder.fold(
      h.add(h.add(h.mul(h.mul(h.constant(2.0), x), h.constant(4.5)), h.constant(3.0)), x));
  // Both are c * x + 3 (a Mul of a constant and x, then the constant 3).
  ASSERT_EQ(g.op(folded), Op::Add);
  ASSERT_EQ(h.op(fresh), Op::Add);
  const NodeId c = g.arg(g.arg(folded, 0), 0);
  const NodeId freshC = h.arg(h.arg(fresh, 0), 0);
  ASSERT_TRUE(g.isConstant(c));
  ASSERT_TRUE(h.isConstant(freshC));
  int recipe = -1;
  {
    TraceScope scope(trace);
    recipe = g.recipeOf(c);
  }
  ASSERT_GE(recipe, 0);
  const double value = trace.evaluate({4.5})[static_cast<size_t>(recipe)];
  EXPECT_TRUE(sameBits(value, h.value(freshC)));
  EXPECT_TRUE(sameBits(value, 2.0 * 4.5 + 1.0));
}

TEST(RecipeTrace, ValuesWithoutATraceRecordNothing) {
  RecipeTrace trace({"k"});
  const ExprPtr k = parameter(trace, 2.0);
  const ExprPtr e = mul(k, add(k, constant(1.0)));  // no active trace
  EXPECT_EQ(trace.recipeOf(e.get()), -1);
  EXPECT_EQ(trace.guardCount(), 0U);
  EXPECT_EQ(activeTrace(), nullptr);
}

}  // namespace
}  // namespace ergon::expr
