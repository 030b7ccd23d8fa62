// expr::findDiscontinuities: time events computed exactly, root functions for the rest, each
// switch once; and the functions of time the parser writes as comparisons.

#include "ergon/expr/discontinuities.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ergon/expr/builders.h"
#include "ergon/expr/evaluate.h"
#include "ergon/expr/parser.h"
#include "ergon/expr/resolve.h"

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

}  // namespace
}  // namespace ergon::expr
