// expr::holdRelations (discontinuity locking): the relations of unknowns become Held leaves,
// those of t alone stay; with every mode at its relation's live value the expressions give
// what they gave as written (tree evaluation of the originals is the oracle), and the tapes
// read the same modes.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "ergon/base/error.h"
#include "ergon/expr/builders.h"
#include "ergon/expr/discontinuities.h"
#include "ergon/expr/evaluate.h"
#include "ergon/expr/parser.h"
#include "ergon/expr/resolve.h"
#include "ergon/expr/tape.h"

namespace ergon::expr {
namespace {

// Parses `text` with y0 as "x" and y1 as "v", one leaf each (as the build shares them).
ExprPtr parsed(const std::string& text) {
  static const ExprPtr x = variable(0), v = variable(1);
  return resolveSymbols(parse(text), [](const Node& symbol) -> ExprPtr {
    if (symbol.name == "x") return x;
    if (symbol.name == "v") return v;
    return nullptr;
  });
}

// Whether `e` has a node of `op`.
bool has(const ExprPtr& e, Op op) {
  bool found = false;
  forEachNode(e, [&](const Node& n) { found = found || n.op == op; });
  return found;
}

const std::vector<std::string> kWritten = {
    "if(x > 0.5, v, -v) + sign(v)*x",        // a comparison and a sign
    "if(x, 1, 2)",                           // a condition that is not logic
    "if(t > 1, x, 0) + step(2)",             // of t alone: not held
    "if(x > 0.5 && v <= 1, 3, 4)",           // the same x > 0.5 once; v <= 1 inside logic
    "if(if(x >= 0, v, 0) > 1, 1, 0) + x*v",  // one relation inside another's operand
    "min(x, v) + abs(x)"};                   // kinks: not held

TEST(HeldRelations, RelationsOfUnknownsBecomeHeldLeavesAndThoseOfTimeStay) {
  std::vector<ExprPtr> written;
  for (const auto& text : kWritten)
    written.push_back(parsed(text));
  const HeldRelations held = holdRelations(written);
  ASSERT_EQ(held.expressions.size(), written.size());
  // x > 0.5, sign(v), x != 0, v <= 1, x >= 0, if(held, v, 0) > 1.
  ASSERT_EQ(held.relations.size(), 6u);
  using Kind = HeldRelations::Kind;
  std::vector<int> kinds(4, 0);
  int holding = -1;  // the relation whose operand holds another
  for (size_t k = 0; k < held.relations.size(); ++k) {
    ++kinds[static_cast<size_t>(held.relations[k].kind)];
    if (has(held.relations[k].switching, Op::Held)) holding = static_cast<int>(k);
  }
  EXPECT_EQ(kinds[static_cast<size_t>(Kind::Greater)], 3);
  EXPECT_EQ(kinds[static_cast<size_t>(Kind::Less)], 1);
  EXPECT_EQ(kinds[static_cast<size_t>(Kind::Sign)], 1);
  EXPECT_EQ(kinds[static_cast<size_t>(Kind::NonZero)], 1);
  // The inner relation is held in the outer one's switching function, not in its value, and
  // comes before it.
  ASSERT_GE(holding, 0);
  EXPECT_FALSE(has(held.relations[static_cast<size_t>(holding)].value, Op::Held));
  forEachNode(held.relations[static_cast<size_t>(holding)].switching, [&](const Node& n) {
    if (n.op == Op::Held) {
      EXPECT_LT(n.index, holding);
    }
  });
  // No comparison or sign of unknowns is left; those of t are, and min/abs stay.
  for (size_t k : {0u, 1u, 3u, 4u}) {
    EXPECT_FALSE(has(held.expressions[k], Op::Gt) || has(held.expressions[k], Op::Ge) ||
                 has(held.expressions[k], Op::Le) || has(held.expressions[k], Op::Sign))
        << kWritten[k];
  }
  EXPECT_TRUE(has(held.expressions[2], Op::Gt) || has(held.expressions[2], Op::Ge));
  EXPECT_FALSE(has(held.expressions[2], Op::Held));
  EXPECT_EQ(held.expressions[5], written[5]);  // unchanged: the same node
  // The held expressions give no roots of unknowns; the time events stay.
  const Tables none;
  const Discontinuities all = findDiscontinuities(written, none);
  const Discontinuities rest = findDiscontinuities(written, none, false);
  EXPECT_FALSE(all.roots.empty());
  EXPECT_TRUE(rest.roots.empty());
  EXPECT_EQ(rest.times.size(), all.times.size());
}

TEST(HeldRelations, LiveModesGiveTheWrittenValuesAndTheSidesTheirCrossings) {
  std::vector<ExprPtr> written;
  for (const auto& text : kWritten)
    written.push_back(parsed(text));
  const HeldRelations held = holdRelations(written);
  const size_t m = held.relations.size();
  std::vector<ExprPtr> values, switching;
  for (const auto& relation : held.relations) {
    values.push_back(relation.value);
    switching.push_back(relation.switching);
  }
  const Tape tape(held.expressions);
  std::vector<double> scratch(static_cast<size_t>(tape.registerCount()));
  std::vector<double> out(held.expressions.size());
  std::mt19937 random(17);
  std::uniform_real_distribution<double> draw(-2.0, 2.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double y[2] = {draw(random), draw(random)};
    const double t = draw(random) + 1.0;
    EvalContext live;
    live.t = t;
    live.y = y;
    std::vector<double> modes(m);
    for (size_t k = 0; k < m; ++k)
      modes[k] = evaluate(values[k], live);
    EvalContext withModes = live;
    withModes.modes = modes.data();
    tape.evaluate(t, y, nullptr, nullptr, modes.data(), scratch.data(), out.data());
    for (size_t i = 0; i < written.size(); ++i) {
      const double expected = evaluate(written[i], live);
      EXPECT_DOUBLE_EQ(evaluate(held.expressions[i], withModes), expected) << kWritten[i];
      EXPECT_DOUBLE_EQ(out[i], expected) << kWritten[i];
    }
    // Each relation's live value is the one its kind gives on the side of its g.
    for (size_t k = 0; k < m; ++k) {
      const double g = evaluate(switching[k], withModes);
      if (g == 0.0) continue;
      const int side = g > 0.0 ? 1 : -1;
      EXPECT_EQ(heldValueOnSide(held.relations[k].kind, side), modes[k]) << "relation " << k;
      if (held.relations[k].kind != HeldRelations::Kind::NonZero) {
        EXPECT_EQ(sideOfHeldValue(held.relations[k].kind, modes[k]), side) << "relation " << k;
      }
    }
  }
  // Without modes a held leaf is an internal error, not a silent zero.
  EvalContext bare;
  EXPECT_THROW(evaluate(held.expressions[0], bare), InternalError);
}

}  // namespace
}  // namespace ergon::expr
