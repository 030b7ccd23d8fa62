// Linear combinations of leaves (leaf_form.h) against independent oracles: the coefficients
// against linearDependence(), and the bound on a solved definition against the definition
// itself, built and folded as the reduction builds it (substitute, divide, LinearFolder).

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "ergon/expr/differentiate.h"
#include "ergon/expr/graph.h"
#include "ergon/expr/graph_rewrite.h"
#include "ergon/expr/leaf_form.h"

namespace ergon::expr {
namespace {

// A random linear combination of distinct leaves (variables 0..n-1, a derivative, time)
// with coefficients that are often +-1 or equal to another's, and constants, nested in
// sums, differences, negations, products and quotients by constants.
NodeId randomCombination(Graph& g, std::mt19937& rng, int variables) {
  const double pool[] = {1.0, -1.0, 0.5, 2.0, -0.5, 100.0, 0.01, 3.0, 1.0 / 3.0, 49.0};
  std::uniform_int_distribution<int> pick(0, 9), coin(0, 3);
  std::vector<NodeId> parts;
  for (int v = 0; v < variables; ++v) {
    NodeId leaf = g.variable(v);
    switch (coin(rng)) {
      case 0:
        break;
      case 1:
        leaf = g.mul(g.constant(pool[pick(rng)]), leaf);
        break;
      case 2:
        leaf = g.div(leaf, g.constant(pool[pick(rng)]));
        break;
      default:
        leaf = g.neg(leaf);
        break;
    }
    parts.push_back(leaf);
  }
  if (coin(rng) == 0) parts.push_back(g.mul(g.constant(pool[pick(rng)]), g.derivative(0)));
  if (coin(rng) == 0) parts.push_back(g.time());
  if (coin(rng) != 0) parts.push_back(g.constant(pool[pick(rng)]));
  // Nest: pairs combined at random, some of the sums scaled or negated.
  while (parts.size() > 1) {
    std::uniform_int_distribution<size_t> at(0, parts.size() - 2);
    const size_t k = at(rng);
    NodeId joined = coin(rng) == 0 ? g.sub(parts[k], parts[k + 1]) : g.add(parts[k], parts[k + 1]);
    if (coin(rng) == 0) joined = g.mul(g.constant(pool[pick(rng)]), joined);
    if (coin(rng) == 0) joined = g.neg(joined);
    parts[k] = joined;
    parts.erase(parts.begin() + static_cast<long>(k) + 1);
  }
  return parts.front();
}

TEST(LeafForm, CoefficientsAreTheLinearDependences) {
  std::mt19937 rng(11);
  Graph g;
  LeafLinearForm form;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + trial % 6;
    const NodeId r = randomCombination(g, rng, n);
    ASSERT_TRUE(collectLeafLinearForm(g, r, form));
    for (int v = 0; v < n; ++v) {
      const LinearDependence lin = linearDependence(g, r, v, false);
      double c = 0.0;
      for (const auto& [leaf, coefficient] : form.terms)
        if (g.op(leaf) == Op::Variable && g.index(leaf) == v) c = coefficient;
      ASSERT_TRUE(lin.contains && lin.linear);
      EXPECT_NEAR(c, lin.coefficient, 1e-12 * std::fabs(lin.coefficient));
    }
  }
}

TEST(LeafForm, BoundIsBelowTheFoldedDefinition) {
  std::mt19937 rng(5);
  Graph g;
  LinearFolder folder(g);
  LeafLinearForm form;
  int tight = 0, derivatives = 0, checked = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int n = 1 + trial % 7;
    const NodeId r = folder.fold(randomCombination(g, rng, n));
    if (!collectLeafLinearForm(g, r, form)) continue;  // folding merged nothing: never here
    for (int v = 0; v < n; ++v) {
      const SolvedFormBound bound = solvedFormBound(g, form, v);
      const LinearDependence lin = linearDependence(g, r, v, false);
      if (!lin.contains) {
        EXPECT_FALSE(bound.known);
        continue;
      }
      ASSERT_TRUE(bound.known);
      // The definition as the reduction makes it.
      const NodeId leafV = g.variable(v);
      const NodeId zero = g.constant(0.0);
      const NodeId rest =
          substitute(g, r, [&](NodeId leaf) { return leaf == leafV ? zero : kNoNode; });
      const NodeId def = folder.fold(g.div(g.neg(rest), g.constant(lin.coefficient)));
      const int size = countUpTo(g, def, 1000);
      EXPECT_LE(bound.minSize, size) << "trial " << trial << " unknown " << v;
      if (bound.holdsDerivative) {
        EXPECT_TRUE(containsOp(g, def, Op::Derivative));
        ++derivatives;
      }
      tight += bound.minSize == size;
      ++checked;
    }
  }
  // The bound is of use: often exact, and derivatives found.
  EXPECT_GT(checked, 1000);
  EXPECT_GT(tight, checked / 2);
  EXPECT_GT(derivatives, 50);
}

TEST(LeafForm, RefusesWhatIsNoLinearCombinationOfDistinctLeaves) {
  Graph g;
  LeafLinearForm form;
  const NodeId x = g.variable(0), y = g.variable(1);
  EXPECT_FALSE(collectLeafLinearForm(g, g.add(x, g.mul(g.constant(2.0), x)), form));  // x twice
  EXPECT_FALSE(collectLeafLinearForm(g, g.mul(x, y), form));                          // product
  EXPECT_FALSE(collectLeafLinearForm(g, g.div(g.constant(1.0), x), form));            // quotient
  const NodeId sinX = g.make(Op::Sin, &x, 1);
  EXPECT_FALSE(collectLeafLinearForm(g, g.add(sinX, y), form));  // a function
  // A scale outside the safe range.
  EXPECT_FALSE(collectLeafLinearForm(g, g.add(g.mul(g.constant(1e-120), x), y), form));
  ASSERT_TRUE(
      collectLeafLinearForm(g, g.sub(g.mul(g.constant(3.0), x), g.add(y, g.constant(4.0))), form));
  ASSERT_EQ(form.terms.size(), 2U);
  EXPECT_EQ(form.terms[0].first, x);
  EXPECT_EQ(form.terms[0].second, 3.0);
  EXPECT_EQ(form.terms[1].first, y);
  EXPECT_EQ(form.terms[1].second, -1.0);
  EXPECT_EQ(form.constant, -4.0);
  // 3x - y - 4 = 0 for x: (y + 4)/3 has a non-unit term and a constant: at least 3 + 1 + 1.
  EXPECT_EQ(solvedFormBound(g, form, 0).minSize, 5);
  // For y: 3x - 4: at least 3 + 1 + 1.
  EXPECT_EQ(solvedFormBound(g, form, 1).minSize, 5);
  EXPECT_FALSE(solvedFormBound(g, form, 2).known);  // no such term
}

}  // namespace
}  // namespace ergon::expr
