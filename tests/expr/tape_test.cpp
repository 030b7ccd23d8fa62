// Tests of compiled tapes: agreement with evaluate(), sharing, selection.

#include "ergon/expr/tape.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "ergon/base/error.h"
#include "ergon/expr/differentiate.h"
#include "ergon/expr/graph.h"
#include "expr_test_util.h"
#include "op_math.h"

namespace ergon::expr {
namespace {

using testing::parseXyz;

// Tape values of single outputs.
double runTape(const Tape& tape, double t, const double* y, const double* yp) {
  std::vector<double> scratch(static_cast<size_t>(tape.registerCount()));
  double out = 0.0;
  tape.evaluate(t, y, yp, scratch.data(), &out);
  return out;
}

// Several outputs, each equal to its tree value.
TEST(Tape, Outputs) {
  const std::vector<ExprPtr> outputs = {parseXyz("x + y*z"), parseXyz("sin(x) - t"), constant(4.0),
                                        parseXyz("xd^2")};
  const Tape tape(outputs);
  EXPECT_EQ(tape.outputCount(), 4);
  const double y[3] = {0.5, 2.0, -3.0};
  const double yp[1] = {1.5};
  std::vector<double> scratch(static_cast<size_t>(tape.registerCount()));
  double out[4];
  tape.evaluate(2.0, y, yp, scratch.data(), out);
  EXPECT_EQ(out[0], 0.5 + 2.0 * -3.0);
  EXPECT_EQ(out[1], std::sin(0.5) - 2.0);
  EXPECT_EQ(out[2], 4.0);
  EXPECT_EQ(out[3], 1.5 * 1.5);
  const Tape empty({});
  EXPECT_EQ(empty.outputCount(), 0);
  empty.evaluate(0.0, nullptr, nullptr, nullptr, nullptr);
}

// Identical subtrees are computed once, even when built separately.
TEST(Tape, CommonSubexpressions) {
  const ExprPtr e = parseXyz("x*y + sin(x*y)");
  EXPECT_EQ(nodeCount(e), 8);
  const Tape tape({e});
  EXPECT_EQ(tape.instructionCount(), 5);  // x, y, x*y, sin, +
  EXPECT_LT(tape.instructionCount(), nodeCount(e));
  const double y[2] = {0.3, 0.7};
  EXPECT_EQ(runTape(tape, 0.0, y, nullptr), 0.3 * 0.7 + std::sin(0.3 * 0.7));
  // Across outputs too.
  const Tape two({parseXyz("exp(x*y)"), parseXyz("cos(x*y) + 1")});
  EXPECT_EQ(two.instructionCount(), 7);  // x, y, x*y, exp, cos, 1, +
  // A function and its derivative share most of their work.
  const ExprPtr f = parseXyz("sin(x*y)*exp(x)");
  const Tape both({f, partial(f, 0, false)});
  EXPECT_LT(both.instructionCount(), nodeCount(f) + nodeCount(partial(f, 0, false)));
}

// If selects its branch: NaN or infinity in the branch not taken does not leak.
TEST(Tape, IfSelects) {
  const Tape tape({parseXyz("if(x > 0, sqrt(x), 0)"), parseXyz("if(x != 0, 1/x, 5)"),
                   parseXyz("if(x < 0, 0, log(x))")});
  const double y[1] = {-1.0};
  std::vector<double> scratch(static_cast<size_t>(tape.registerCount()));
  double out[3];
  tape.evaluate(0.0, y, nullptr, scratch.data(), out);
  EXPECT_EQ(out[0], 0.0);
  EXPECT_EQ(out[2], 0.0);
  const double zero[1] = {0.0};
  tape.evaluate(0.0, zero, nullptr, scratch.data(), out);
  EXPECT_EQ(out[1], 5.0);
}

// Tables are read through the referenced list.
TEST(Tape, Tables) {
  const Tables tables{{{0.0, 1.0}, {0.0, 2.0}, Interpolation::Linear, {}}};
  const ExprPtr e = add(make(Op::Table, {variable(0)}, 0), make(Op::TableSlope, {variable(0)}, 0));
  const double y[1] = {0.25};
  EXPECT_EQ(runTape(Tape({e}, &tables), 0.0, y, nullptr), 0.5 + 2.0);
  const Tape noTables({e});
  EXPECT_THROW(runTape(noTables, 0.0, y, nullptr), InternalError);
}

// Long generated sums compile without recursion and share their repeated terms.
TEST(Tape, LongSums) {
  std::vector<ExprPtr> terms;
  for (int i = 0; i < 10000; ++i)
    terms.push_back(mul(variable(i % 10), variable((i + 1) % 10)));
  const ExprPtr total = sum(terms);
  const Tape tape({total});
  // At most: leaves, distinct products, additions (balanced halves may repeat and share).
  EXPECT_LE(tape.instructionCount(), 10 + 10 + 9999);
  std::vector<double> y(10, 1.5);
  EXPECT_EQ(runTape(tape, 0.0, y.data(), nullptr), 10000 * 2.25);
}

// A left-folded chain 100000 deep (built without sum()) compiles and is released safely.
TEST(Tape, DeepChain) {
  ExprPtr chain = variable(0);
  for (int i = 0; i < 100000; ++i)
    chain = add(chain, constant(1.0));
  const Tape tape({chain});
  const double y[1] = {0.0};
  EXPECT_EQ(runTape(tape, 0.0, y, nullptr), 100000.0);
  chain.reset();
}

// The registers' layout: t, the leaves of each array in slot order, the constants, then the
// operations, each instruction writing the next register; evaluation gives the tree's value
// and wants each array a leaf reads.
TEST(Tape, LeavesAndConstantsComeBeforeTheOperations) {
  const ExprPtr e = add(
      add(mul(constant(2.5), variable(7)), sub(variable(1), derivative(0))),
      add(mul(external(1, "e"), heldRelation(0)), add(timeNode(), div(variable(2), variable(3)))));
  const Tape tape({e, variable(3), constant(-1.5)});
  const std::vector<Tape::Instruction> code = tape.instructions();
  ASSERT_EQ(static_cast<int>(code.size()), tape.instructionCount());
  EXPECT_EQ(tape.registerCount(), tape.instructionCount());
  // The leaves and constants first, in this order, then only operations on earlier registers.
  const std::vector<std::pair<Op, int>> leaves = {
      {Op::Time, -1},     {Op::Variable, 1},   {Op::Variable, 2}, {Op::Variable, 3},
      {Op::Variable, 7},  {Op::Derivative, 0}, {Op::External, 1}, {Op::Held, 0},
      {Op::Constant, -1}, {Op::Constant, -1}};
  ASSERT_GT(code.size(), leaves.size());
  for (size_t k = 0; k < code.size(); ++k) {
    EXPECT_EQ(code[k].dst, static_cast<int>(k));
    if (k < leaves.size()) {
      EXPECT_EQ(code[k].op, leaves[k].first) << "instruction " << k;
      if (leaves[k].second >= 0) {
        EXPECT_EQ(code[k].a, leaves[k].second) << "instruction " << k;
      }
    } else {
      EXPECT_GT(detail::arityOf(code[k].op), 0) << "instruction " << k;
      EXPECT_TRUE(code[k].a >= 0 && code[k].a < code[k].dst && code[k].b < code[k].dst);
    }
  }
  EXPECT_EQ(tape.constants(), (std::vector<double>{2.5, -1.5}));
  EXPECT_EQ(tape.outputRegisters()[1], 3);
  EXPECT_EQ(tape.outputRegisters()[2], 9);
  EXPECT_TRUE(tape.usesExternals());
  EXPECT_FALSE(Tape({parseXyz("x + t")}).usesExternals());

  // The values, twice with one scratch, as the trees evaluate.
  const double y[8] = {9.0, 0.5, 2.0, -4.0, 9.0, 9.0, 9.0, 1.25};
  const double yp[1] = {-0.75}, externals[2] = {9.0, 3.0}, modes[1] = {-1.0};
  std::vector<double> scratch(static_cast<size_t>(tape.registerCount()));
  double out[3];
  const EvalContext context{0.4, y, yp, nullptr, externals, modes};
  for (int pass = 0; pass < 2; ++pass) {
    tape.evaluate(0.4, y, yp, externals, modes, scratch.data(), out);
    EXPECT_EQ(out[0], evaluate(e, context));
    EXPECT_EQ(out[1], -4.0);
    EXPECT_EQ(out[2], -1.5);
  }
  // Each array that a leaf reads must be there.
  const auto missing = [&](const double* yy, const double* yyp, const double* ee, const double* mm,
                           const std::string& what) {
    try {
      tape.evaluate(0.4, yy, yyp, ee, mm, scratch.data(), out);
      ADD_FAILURE() << "no error without " << what;
    } catch (const InternalError& error) {
      EXPECT_EQ(std::string(error.what()), "internal error: tape evaluated without " + what);
    }
  };
  missing(nullptr, yp, externals, modes, "unknowns");
  missing(y, nullptr, externals, modes, "derivatives");
  missing(y, yp, nullptr, modes, "external values");
  missing(y, yp, externals, nullptr, "held relations");
}

// Unresolved names cannot be compiled.
TEST(Tape, RejectsSymbols) {
  EXPECT_THROW(Tape({parse("k*2")}), InternalError);
  EXPECT_THROW(Tape({nullptr}), InternalError);
}

// Same values as evaluate() on many random expressions: bit for bit (NaN matches NaN).
TEST(Tape, MatchesEvaluate) {
  const Tables tables{{{-1.0, 0.0, 0.5, 2.0}, {3.0, -1.0, 0.0, 4.0}, Interpolation::Linear, {}}};
  testing::RandomExpr random(12345u, true);
  int compared = 0;
  for (int n = 0; n < 1000; ++n) {
    std::vector<ExprPtr> outputs;
    const int count = random.uniformInt(1, 3);
    for (int k = 0; k < count; ++k)
      outputs.push_back(random(random.uniformInt(1, 6)));
    const Tape tape(outputs, &tables);
    std::vector<double> scratch(static_cast<size_t>(tape.registerCount()));
    std::vector<double> out(outputs.size());
    for (int sample = 0; sample < 3; ++sample) {
      const double y[3] = {random.uniform(-2, 2), random.uniform(-2, 2), random.uniform(-2, 2)};
      const double yp[1] = {random.uniform(-2, 2)};
      const double t = random.uniform(0, 3);
      tape.evaluate(t, y, yp, scratch.data(), out.data());
      EvalContext context{t, y, yp, &tables};
      for (size_t k = 0; k < outputs.size(); ++k) {
        const double expected = evaluate(outputs[k], context);
        if (std::isnan(expected)) {
          EXPECT_TRUE(std::isnan(out[k])) << toString(outputs[k]);
        } else {
          EXPECT_EQ(std::memcmp(&expected, &out[k], sizeof(double)), 0)
              << toString(outputs[k]) << ": " << expected << " vs " << out[k];
        }
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 3000);
}

// Two tapes with the same instructions (operators, registers, constants' bits) and outputs.
void expectSameTape(const Tape& a, const Tape& b) {
  const std::vector<Tape::Instruction> xs = a.instructions(), ys = b.instructions();
  ASSERT_EQ(xs.size(), ys.size());
  for (size_t k = 0; k < xs.size(); ++k) {
    const Tape::Instruction& x = xs[k];
    const Tape::Instruction& y = ys[k];
    EXPECT_TRUE(x.op == y.op && x.dst == y.dst && x.a == y.a && x.b == y.b && x.c == y.c &&
                std::memcmp(&x.value, &y.value, sizeof(double)) == 0)
        << "instruction " << k;
  }
  EXPECT_EQ(a.outputRegisters(), b.outputRegisters());
}

// Random expressions in an arena (hash-consed: what they share is one node) compile from
// their nodes to the tape of their exported trees, and evaluate bit for bit as evaluate()
// does the expressions as written.
TEST(Tape, ArenaNodesCompileAsTheirExportedTrees) {
  const Tables tables{{{-1.0, 0.0, 0.5, 2.0}, {3.0, -1.0, 0.0, 4.0}, Interpolation::Linear, {}}};
  testing::RandomExpr random(20261225u, true);
  int compared = 0;
  for (int n = 0; n < 500; ++n) {
    Graph g;
    TreeImporter importer(g);
    std::vector<ExprPtr> written;
    std::vector<NodeId> nodes;
    const int count = random.uniformInt(1, 5);
    for (int k = 0; k < count; ++k) {
      written.push_back(random(random.uniformInt(1, 6)));
      nodes.push_back(importer.node(written.back()));
    }
    // A node used twice in the outputs, as residuals share subexpressions.
    nodes.push_back(nodes.front());
    written.push_back(written.front());
    TreeExporter exporter(g);
    std::vector<ExprPtr> exported;
    for (NodeId id : nodes)
      exported.push_back(exporter.tree(id));
    const Tape fromNodes(g, nodes, &tables);
    const Tape fromTrees(exported, &tables);
    expectSameTape(fromNodes, fromTrees);

    std::vector<double> scratch(static_cast<size_t>(fromNodes.registerCount()));
    std::vector<double> out(nodes.size());
    const double y[3] = {random.uniform(-2, 2), random.uniform(-2, 2), random.uniform(-2, 2)};
    const double yp[1] = {random.uniform(-2, 2)};
    const double t = random.uniform(0, 3);
    fromNodes.evaluate(t, y, yp, scratch.data(), out.data());
    EvalContext context{t, y, yp, &tables};
    for (size_t k = 0; k < written.size(); ++k) {
      const double expected = evaluate(written[k], context);
      if (std::isnan(expected)) {
        EXPECT_TRUE(std::isnan(out[k])) << toString(written[k]);
      } else {
        EXPECT_EQ(std::memcmp(&expected, &out[k], sizeof(double)), 0)
            << toString(written[k]) << ": " << expected << " vs " << out[k];
      }
      ++compared;
    }
  }
  EXPECT_GT(compared, 1500);
}

// Outputs from trees, arena nodes and constants in one tape: each output has its value, and
// equal instructions are one register whichever kind of output made them.
TEST(TapeCompiler, MixesTreesNodesAndConstants) {
  Graph g;
  const NodeId sum = g.add(g.variable(0), g.mul(g.constant(2.0), g.variable(1)));
  TapeCompiler compiler;
  compiler.add(g, sum);
  compiler.add(parseXyz("x + 2*y"));  // the same instructions as the node
  compiler.addConstant(2.0);          // the constant already there
  compiler.addConstant(-0.0);         // a constant of its own bits
  compiler.add(parseXyz("sin(x)"));
  const Tape tape = compiler.finish();
  ASSERT_EQ(tape.outputCount(), 5);
  // x, 2, y, 2*y, x + 2*y, -0, sin(x)
  EXPECT_EQ(tape.instructionCount(), 7);
  EXPECT_EQ(tape.outputRegisters()[0], tape.outputRegisters()[1]);
  const double y[2] = {0.5, -3.0};
  std::vector<double> scratch(static_cast<size_t>(tape.registerCount()));
  double out[5];
  tape.evaluate(0.0, y, nullptr, scratch.data(), out);
  EXPECT_EQ(out[0], 0.5 + 2.0 * -3.0);
  EXPECT_EQ(out[1], out[0]);
  EXPECT_EQ(out[2], 2.0);
  EXPECT_TRUE(out[3] == 0.0 && std::signbit(out[3]));
  EXPECT_EQ(out[4], std::sin(0.5));
}

}  // namespace
}  // namespace ergon::expr
