// expr::findDiscontinuities: time events computed exactly, root functions for the rest, each
// switch once; and the functions of time the parser writes as comparisons.

#include "ergon/expr/discontinuities.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ergon/expr/builders.h"
#include "ergon/expr/evaluate.h"
#include "ergon/expr/graph.h"
#include "ergon/expr/parser.h"
#include "ergon/expr/resolve.h"
#include "expr_test_util.h"

namespace ergon::expr {
namespace {

// Parses `text` with y0 as "x" and y1 as "v".
ExprPtr parsed(const std::string& text) {
  return resolveSymbols(parse(text), [](const Node& symbol) -> ExprPtr {
    if (symbol.name == "x") return variable(0);
    if (symbol.name == "v") return variable(1);
    return nullptr;
  });
}

// The value of a function of t alone.
double at(const ExprPtr& e, double t) {
  EvalContext context;
  context.t = t;
  return evaluate(e, context);
}

TEST(Discontinuities, StepPulseAndRampAreComparisonsOfTime) {
  const ExprPtr step = parsed("step(2)");
  EXPECT_EQ(at(step, 1.999), 0.0);
  EXPECT_EQ(at(step, 2.0), 1.0);
  const ExprPtr pulse = parsed("pulse(1, 0.5)");
  EXPECT_EQ(at(pulse, 0.99), 0.0);
  EXPECT_EQ(at(pulse, 1.0), 1.0);
  EXPECT_EQ(at(pulse, 1.49), 1.0);
  EXPECT_EQ(at(pulse, 1.5), 0.0);
  const ExprPtr ramp = parsed("ramp(3)");
  EXPECT_EQ(at(ramp, 2.0), 0.0);
  EXPECT_DOUBLE_EQ(at(ramp, 4.5), 1.5);
  // A parameter named t does not capture the t of these functions (a Time leaf is made).
  const ExprPtr shadowed = resolveSymbols(parse("step(1)"), [](const Node& s) -> ExprPtr {
    return s.name == "t" ? constant(100.0) : nullptr;
  });
  EXPECT_EQ(at(shadowed, 0.5), 0.0);
  EXPECT_THROW(parse("pulse(1)"), ParseError);
}

TEST(Discontinuities, TimeSwitchesGiveExactTimesOnce) {
  const Tables none;
  const Discontinuities d = findDiscontinuities(
      {parsed("5*pulse(1.1, 0.2) + if(t > 3, 1, 0)"), parsed("2*step(1.1) + ramp(4)"),
       parsed("if(2*t - 1 >= 0, x, v)"), parsed("abs(t - 7)")},
      none);
  ASSERT_EQ(d.times.size(), 6u);
  EXPECT_EQ(d.times[0].t, 0.5);
  EXPECT_TRUE(d.times[0].jump);
  EXPECT_EQ(d.times[1].t, 1.1);  // pulse and step: one entry
  EXPECT_TRUE(d.times[1].jump);
  EXPECT_DOUBLE_EQ(d.times[2].t, 1.3);
  EXPECT_EQ(d.times[3].t, 3.0);
  EXPECT_EQ(d.times[4].t, 4.0);
  EXPECT_FALSE(d.times[4].jump);  // ramp: a kink
  EXPECT_EQ(d.times[5].t, 7.0);
  EXPECT_FALSE(d.times[5].jump);
  EXPECT_TRUE(d.roots.empty());
}

TEST(Discontinuities, StateConditionsAndNonlinearTimeAreRoots) {
  const Tables none;
  const Discontinuities d = findDiscontinuities(
      {parsed("if(x > 0.5, 1, 0) + if(x > 0.5, 2, 3)"), parsed("sign(v)"),
       parsed("if(sin(t) > 0, 1, 0)"), parsed("abs(x) + min(x, v)"), parsed("7 > 3")},
      none);
  EXPECT_TRUE(d.times.empty());
  // x - 0.5 (once), v, sin(t); abs and min of unknowns are kinks, a constant switches never.
  ASSERT_EQ(d.roots.size(), 3u);
  // Their values at t = 1, x = 0.75, v = -2.
  const double y[2] = {0.75, -2.0};
  std::vector<double> values;
  for (const auto& g : d.roots)
    values.push_back(evaluate(g, EvalContext{1.0, y, y, nullptr, nullptr}));
  std::sort(values.begin(), values.end());
  EXPECT_DOUBLE_EQ(values[0], -2.0);
  EXPECT_DOUBLE_EQ(values[1], 0.25);
  EXPECT_DOUBLE_EQ(values[2], std::sin(1.0));
}

TEST(Discontinuities, TableBreakpointsInTimeAreKinks) {
  Tables tables(1);
  tables[0].x = {0.0, 1.0, 2.5};
  tables[0].y = {0.0, 3.0, 1.0};
  // The table at 2 t + 1: breakpoints where 2 t + 1 = x_i.
  const ExprPtr e = make(Op::Table, {add(mul(constant(2.0), timeNode()), constant(1.0))}, 0);
  const Discontinuities d = findDiscontinuities({e, make(Op::Table, {variable(0)}, 0)}, tables);
  ASSERT_EQ(d.times.size(), 3u);
  EXPECT_EQ(d.times[0].t, -0.5);
  EXPECT_EQ(d.times[1].t, 0.0);
  EXPECT_EQ(d.times[2].t, 0.75);
  EXPECT_FALSE(d.times[1].jump);
  EXPECT_TRUE(d.roots.empty());  // a table of an unknown gives no events
}

// The arena's quick tests against what they stand for: where mayHoldRelations is false,
// holdRelations holds nothing and returns the trees as they are; where maySwitch is false,
// findDiscontinuities finds nothing (on the trees the arena's nodes export to).
TEST(Discontinuities, ArenaTestsPromiseNoRelationsAndNoSwitches) {
  const Tables tables{{{-1.0, 0.0, 0.5, 2.0}, {3.0, -1.0, 0.0, 4.0}, Interpolation::Linear, {}}};
  testing::RandomExpr random(77u, true);
  int smooth = 0, held = 0;
  for (int n = 0; n < 3000; ++n) {
    Graph g;
    TreeImporter importer(g);
    std::vector<NodeId> nodes;
    for (int k = random.uniformInt(1, 3); k > 0; --k)
      nodes.push_back(importer.node(random(random.uniformInt(1, 4))));
    TreeExporter exporter(g);
    std::vector<ExprPtr> trees;
    for (NodeId id : nodes)
      trees.push_back(exporter.tree(id));
    if (!mayHoldRelations(g, nodes)) {
      const HeldRelations h = holdRelations(trees);
      EXPECT_TRUE(h.relations.empty());
      EXPECT_EQ(h.expressions, trees);
    } else {
      ++held;
    }
    if (!maySwitch(g, nodes)) {
      const Discontinuities d = findDiscontinuities(trees, tables);
      EXPECT_TRUE(d.times.empty() && d.roots.empty());
      ++smooth;
    }
  }
  // Both kinds occur.
  EXPECT_GT(smooth, 100);
  EXPECT_GT(held, 100);
  // A comparison of unknowns deep in a shared subexpression is found.
  Graph g;
  const NodeId x = g.variable(0);
  const NodeId shared = g.mul(x, g.make(Op::Gt, std::vector<NodeId>{x, g.variable(1)}.data(), 2));
  const std::vector<NodeId> roots{g.add(shared, g.constant(1.0)), shared};
  EXPECT_TRUE(mayHoldRelations(g, roots));
  EXPECT_TRUE(maySwitch(g, roots));
  EXPECT_FALSE(maySwitch(g, {g.add(x, g.constant(2.0))}));
}

}  // namespace
}  // namespace ergon::expr
