// Recipes through the compile of a model's tapes (recipe_trace.h, tape.h, differentiate.h):
// the linearity test's coefficients and the partial derivatives made under a trace, and a
// tape compiled from them, re-evaluated for other parameter values against the same
// expressions built and compiled afresh with those values (no trace), slot for slot and bit
// for bit, and against the arithmetic written out here; a constant slot that a recipe shares
// with a literal is a decision that other values break.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "ergon/expr/builders.h"
#include "ergon/expr/differentiate.h"
#include "ergon/expr/recipe_trace.h"
#include "ergon/expr/tape.h"
#include "recipe_test_support.h"

namespace ergon::expr {
namespace {

using recipe_test::parameter;
using recipe_test::sameBits;

// A residual of k over y0, y1 and y1': k y0 + y1 / k - 3 (k y1') + k sin(y0) y1 - 2.5.
ExprPtr residual(const ExprPtr& k) {
  const ExprPtr y0 = variable(0), y1 = variable(1), dy1 = derivative(1);
  return sub(add(sub(add(mul(k, y0), div(y1, k)), mul(constant(3.0), mul(k, dy1))),
                 mul(mul(k, make(Op::Sin, {y0})), y1)),
             constant(2.5));
}

// The residual and its partial derivatives by y0, y1 and y1' (the outputs of a Jacobian).
std::vector<ExprPtr> withPartials(const ExprPtr& r) {
  std::vector<ExprPtr> out{r};
  for (const ExprPtr& d : partials(r, {{0, false}, {1, false}, {1, true}}))
    out.push_back(d);
  return out;
}

TEST(TapeRecipes, LinearDependencesCoefficientsKeepTheirRecipes) {
  RecipeTrace trace({"k"});
  std::vector<LeafDependence> traced;
  {
    TraceScope scope(trace);
    const ExprPtr k = parameter(trace, 1.7);
    traced = linearDependences(sub(add(mul(k, variable(0)), div(variable(1), k)),
                                   mul(constant(3.0), mul(k, derivative(1)))));
  }
  // y0 (coefficient k), y1 (1 / k), y1' (-3 k): each linear, each with a recipe.
  ASSERT_EQ(traced.size(), 3U);
  for (const auto& d : traced) {
    EXPECT_TRUE(d.dependence.linear);
    EXPECT_GE(d.dependence.recipe, 0);
  }
  for (double k : {0.3, 2.9, -4.1, 1e3}) {
    const std::vector<double> values = trace.evaluate({k});
    EXPECT_EQ(trace.broken(values), "") << k;
    const ExprPtr c = constant(k);
    const std::vector<LeafDependence> fresh = linearDependences(sub(
        add(mul(c, variable(0)), div(variable(1), c)), mul(constant(3.0), mul(c, derivative(1)))));
    ASSERT_EQ(fresh.size(), 3U);
    const double written[] = {k, 1.0 / k, -(3.0 * k)};
    for (size_t i = 0; i < 3; ++i) {
      const double v = values[static_cast<size_t>(traced[i].dependence.recipe)];
      EXPECT_TRUE(sameBits(v, fresh[i].dependence.coefficient)) << k << " entry " << i;
      EXPECT_DOUBLE_EQ(v, written[i]) << k << " entry " << i;
    }
  }
}

TEST(TapeRecipes, ATapeWithRecipeValuesIsTheTapeCompiledForThem) {
  RecipeTrace trace({"k"});
  std::vector<ExprPtr> outputs;
  std::vector<Tape> tapes;
  {
    TraceScope scope(trace);
    outputs = withPartials(residual(parameter(trace, 1.7)));
    tapes.emplace_back(outputs);
  }
  const Tape& base = tapes.front();
  EXPECT_FALSE(base.recipeSlots().empty());
  EXPECT_EQ(trace.escaped(), "");
  const double y[] = {0.4, -1.3}, yp[] = {0.0, 0.8};
  for (double k : {0.3, 2.9, -4.1, 1e3}) {
    const std::vector<double> values = trace.evaluate({k});
    ASSERT_EQ(trace.broken(values), "") << k;
    const Tape copied = base.withRecipeValues(values, nullptr);
    const Tape fresh(withPartials(residual(constant(k))));
    ASSERT_EQ(copied.instructionCount(), fresh.instructionCount()) << k;
    const std::vector<double> a = copied.constants(), b = fresh.constants();
    ASSERT_EQ(a.size(), b.size());
    for (size_t s = 0; s < a.size(); ++s)
      EXPECT_TRUE(sameBits(a[s], b[s])) << k << " slot " << s << ": " << a[s] << " " << b[s];
    // The values: the tapes alike, and the residual and its partials written out.
    std::vector<double> scratch(static_cast<size_t>(copied.registerCount()));
    std::vector<double> got(4), want(4);
    copied.evaluate(0.0, y, yp, scratch.data(), got.data());
    scratch.assign(static_cast<size_t>(fresh.registerCount()), 0.0);
    fresh.evaluate(0.0, y, yp, scratch.data(), want.data());
    const double written[] = {
        k * y[0] + y[1] / k - 3.0 * k * yp[1] + k * std::sin(y[0]) * y[1] - 2.5,
        k + k * std::cos(y[0]) * y[1], 1.0 / k + k * std::sin(y[0]), -3.0 * k};
    for (size_t i = 0; i < 4; ++i) {
      EXPECT_TRUE(sameBits(got[i], want[i])) << k << " output " << i;
      EXPECT_NEAR(got[i], written[i], 1e-12 * (1.0 + std::fabs(written[i]))) << k << " " << i;
    }
  }
}

TEST(TapeRecipes, AConstantSlotSharedWithALiteralIsADecision) {
  RecipeTrace trace({"k"});
  std::vector<Tape> tapes;
  {
    TraceScope scope(trace);
    // k = 2.5 and the literal 2.5 are one slot of the tape.
    const ExprPtr k = parameter(trace, 2.5);
    tapes.emplace_back(std::vector<ExprPtr>{mul(k, variable(0)), mul(constant(2.5), variable(1))});
  }
  EXPECT_EQ(tapes.front().constants().size(), 1U);
  EXPECT_EQ(trace.broken(trace.evaluate({2.5})), "");
  EXPECT_NE(trace.broken(trace.evaluate({3.0})), "");

  // Kept apart at k = 1.5, the literal 2.5 and k must stay apart.
  RecipeTrace apart({"k"});
  std::vector<Tape> more;
  {
    TraceScope scope(apart);
    const ExprPtr k = parameter(apart, 1.5);
    more.emplace_back(std::vector<ExprPtr>{mul(k, variable(0)), mul(constant(2.5), variable(1))});
  }
  EXPECT_EQ(more.front().constants().size(), 2U);
  EXPECT_EQ(apart.broken(apart.evaluate({3.0})), "");
  EXPECT_NE(apart.broken(apart.evaluate({2.5})), "");
}

}  // namespace
}  // namespace ergon::expr
