// The expression arena: interning, the folding builders against the tree builders (the
// established implementation, as the oracle), trees in and out, and the rewrites of
// graph_rewrite.h against their tree versions and direct evaluation.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "ergon/expr/differentiate.h"
#include "ergon/expr/evaluate.h"
#include "ergon/expr/graph.h"
#include "ergon/expr/graph_rewrite.h"
#include "ergon/expr/linear_form.h"
#include "expr_test_util.h"

namespace ergon::expr {
namespace {

using testing::parseXyz;
using testing::RandomExpr;
using testing::sameTree;

// `e` rebuilt node by node with the graph's builders (recursion: the test trees are shallow).
NodeId rebuildInGraph(Graph& g, const ExprPtr& e) {
  switch (e->op) {
    case Op::Constant:
      return g.constant(e->value);
    case Op::Variable:
      return g.variable(e->index);
    case Op::Derivative:
      return g.derivative(e->index);
    case Op::Time:
      return g.time();
    case Op::External:
      return g.external(e->index, e->name);
    case Op::Symbol:
      return g.symbol(e->name, e->symbolIndex);
    default:
      break;
  }
  NodeId args[3] = {kNoNode, kNoNode, kNoNode};
  for (size_t k = 0; k < e->args.size(); ++k)
    args[k] = rebuildInGraph(g, e->args[k]);
  return g.make(e->op, args, e->args.size(), e->index);
}

// `e` rebuilt node by node with the tree builders.
ExprPtr rebuildTree(const ExprPtr& e) {
  if (e->args.empty()) return e;
  std::vector<ExprPtr> args;
  for (const auto& a : e->args)
    args.push_back(rebuildTree(a));
  return make(e->op, std::move(args), e->index);
}

int treeSize(const ExprPtr& e) {
  int n = 1;
  for (const auto& a : e->args)
    n += treeSize(a);
  return n;
}

double valueAt(const ExprPtr& e, const std::vector<double>& y) {
  const std::vector<double> yp = {0.7, -0.2, 0.1};
  EvalContext ctx;
  ctx.t = 0.3;
  ctx.y = y.data();
  ctx.yp = yp.data();
  return evaluate(e, ctx);
}

// Equal, or both NaN.
bool sameValue(double a, double b, double tolerance) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  if (std::isinf(a) || std::isinf(b)) return a == b;
  return std::fabs(a - b) <= tolerance * (1.0 + std::fabs(a));
}

TEST(Graph, LeavesAndSubexpressionsAreStoredOnce) {
  Graph g;
  const NodeId x = g.variable(0), y = g.variable(1);
  EXPECT_EQ(g.variable(0), x);
  EXPECT_NE(g.derivative(0), x);
  const NodeId sum = g.add(x, y);
  EXPECT_EQ(g.add(g.variable(0), g.variable(1)), sum);
  EXPECT_NE(g.add(y, x), sum);  // no reordering: the written order is kept
  const size_t before = g.size();
  EXPECT_EQ(g.mul(g.add(x, y), g.add(x, y)), g.mul(sum, sum));
  EXPECT_EQ(g.size(), before + 1);  // only the product is new
  EXPECT_EQ(g.external(3, "vis.px"), g.external(3, "vis.px"));
  EXPECT_EQ(g.name(g.external(3, "vis.px")), "vis.px");
  EXPECT_EQ(g.index(g.symbol("J", 2)), 2);
  EXPECT_EQ(g.name(g.symbol("J", 2)), "J");
}

// Released, the index comes back when a node is made: the same content is the same node.
TEST(Graph, AReleasedIndexComesBackWhenANodeIsMade) {
  Graph g;
  const NodeId sum = g.add(g.variable(0), g.constant(2.0));
  const size_t before = g.size();
  g.releaseIndex();
  EXPECT_EQ(g.op(sum), Op::Add);  // nodes are still read as before
  EXPECT_EQ(g.add(g.variable(0), g.constant(2.0)), sum);
  EXPECT_EQ(g.size(), before);
  EXPECT_NE(g.mul(sum, sum), sum);
  EXPECT_EQ(g.size(), before + 1);
}

// A draft keeps what its root reaches, with the content a graph without drafts gives it
// (the oracle: the same expressions built in a second graph that never drafts, exported as
// trees), and indexes it as the arena's own; what it made besides is dropped.
TEST(Graph, ADraftKeepsWhatItsRootReaches) {
  Graph g;
  Graph plain;
  auto base = [](Graph& h) { return h.add(h.variable(0), h.mul(h.constant(2.0), h.variable(1))); };
  auto kept = [](Graph& h, NodeId e) {
    const NodeId sine = h.make(Op::Sin, &e, 1);
    return h.sub(h.mul(h.constant(3.0), sine), h.variable(2));
  };
  const NodeId e = base(g);
  const size_t before = g.size();
  g.beginDraft();
  EXPECT_TRUE(g.inDraft());
  const NodeId unused = g.div(g.make(Op::Cos, &e, 1), g.variable(3));  // dropped
  const NodeId draftRoot = kept(g, e);
  EXPECT_EQ(kept(g, e), draftRoot);  // found again within the draft
  EXPECT_GE(draftRoot, g.draftBegin());
  const NodeId root = g.commitDraft(draftRoot);
  EXPECT_FALSE(g.inDraft());
  EXPECT_EQ(g.draftMap(unused), kNoNode);
  EXPECT_EQ(g.draftMap(draftRoot), root);
  EXPECT_EQ(g.draftMap(e), e);  // made before the draft: itself

  const NodeId plainRoot = kept(plain, base(plain));
  EXPECT_EQ(g.size(), plain.size());
  EXPECT_GT(g.size(), before);
  TreeExporter exporter(g);
  TreeExporter plainExporter(plain);
  EXPECT_TRUE(sameTree(exporter.tree(root), plainExporter.tree(plainRoot)))
      << toString(exporter.tree(root));
  // Kept nodes are the arena's: made again, they are found.
  EXPECT_EQ(kept(g, e), root);
  EXPECT_EQ(g.size(), plain.size());
}

TEST(Graph, ADiscardedDraftLeavesTheArenaAsItWas) {
  Graph g;
  const NodeId e = g.add(g.variable(0), g.constant(1.0));
  const size_t before = g.size();
  g.beginDraft();
  const NodeId drafted = g.mul(e, g.variable(4));
  g.discardDraft();
  EXPECT_EQ(g.size(), before);
  EXPECT_EQ(g.draftMap(drafted), kNoNode);
  // Made again outside a draft, it is a new node of the arena, and found after that.
  const NodeId made = g.mul(e, g.variable(4));
  EXPECT_EQ(g.mul(e, g.variable(4)), made);
  EXPECT_EQ(g.op(made), Op::Mul);
  EXPECT_EQ(g.arg(made, 0), e);
  // A draft whose index was released indexes itself again when a node is made.
  g.beginDraft();
  const NodeId inDraft = g.neg(made);
  g.releaseIndex();
  EXPECT_EQ(g.neg(made), inDraft);
  EXPECT_EQ(g.commitDraft(inDraft), inDraft);  // nothing before it was dropped
  EXPECT_EQ(g.neg(made), inDraft);
}

TEST(Graph, ConstantsKeepTheirBits) {
  Graph g;
  EXPECT_EQ(g.constant(2.5), g.constant(2.5));
  EXPECT_NE(g.constant(0.0), g.constant(-0.0));
  EXPECT_TRUE(std::signbit(g.value(g.constant(-0.0))));
  const NodeId nan = g.constant(std::nan(""));
  EXPECT_EQ(g.constant(std::nan("")), nan);
  EXPECT_TRUE(std::isnan(g.value(nan)));
}

// The graph's builders fold as the tree builders do. Where the arena shares what the trees
// built twice (sin(x) - sin(x) is 0 only with interning) the graph's result may be smaller,
// never larger, and its value is the same.
TEST(Graph, BuildersFoldAsTheTreeBuildersDo) {
  RandomExpr random(20261218);
  const std::vector<double> y = {0.37, -1.21, 2.05};
  int identical = 0;
  for (int k = 0; k < 4000; ++k) {
    const ExprPtr e = random(6);
    Graph g;
    TreeExporter exporter(g);
    const ExprPtr fromGraph = exporter.tree(rebuildInGraph(g, e));
    const ExprPtr fromTrees = rebuildTree(e);
    if (sameTree(fromGraph, fromTrees)) {
      ++identical;
      continue;
    }
    EXPECT_LT(treeSize(fromGraph), treeSize(fromTrees)) << toString(e);
    EXPECT_TRUE(sameValue(valueAt(fromGraph, y), valueAt(fromTrees, y), 1e-12)) << toString(e);
  }
  EXPECT_GT(identical, 3900);
}

TEST(Graph, TreesGoInAndComeOutTheSame) {
  const char* texts[] = {"x + y*z - 3", "if(x > 1, sin(y), -z)", "atan2(x, y)^2 / (1 - xd)",
                         "-(x - y)", "min(x, max(y, 0.5)) + abs(sign(z))"};
  Graph g;
  TreeImporter importer(g);
  TreeExporter exporter(g);
  for (const char* text : texts) {
    const ExprPtr e = parseXyz(text);
    EXPECT_TRUE(sameTree(exporter.tree(importer.node(e)), e)) << text;
  }
  // Unresolved symbols, external slots and tables come through too.
  const ExprPtr withSymbol = parse("k * J[2]");
  EXPECT_TRUE(sameTree(exporter.tree(importer.node(withSymbol)), withSymbol));
  const ExprPtr withExternal = add(external(4, "vis.px"), make(Op::Table, {variable(0)}, 3));
  EXPECT_TRUE(sameTree(exporter.tree(importer.node(withExternal)), withExternal));
}

TEST(GraphRewrite, CountsAreOfTheTree) {
  Graph g;
  const NodeId s = g.add(g.variable(0), g.variable(1));
  const NodeId square = g.mul(s, s);
  EXPECT_EQ(countUpTo(g, square, 100), 7);
  EXPECT_GT(countUpTo(g, square, 3), 3);  // stops soon past the limit
  int uses = 0;
  forEachUse(g, square, [&](NodeId id) { uses += g.op(id) == Op::Variable ? 1 : 0; });
  EXPECT_EQ(uses, 4);
  EXPECT_TRUE(containsOp(g, square, Op::Add));
  EXPECT_FALSE(containsOp(g, square, Op::Derivative));
}

// Substitution against the tree version: the same values at random points.
TEST(GraphRewrite, SubstituteMatchesTheTreeSubstitution) {
  RandomExpr random(7);
  const std::vector<double> y = {0.37, -1.21, 2.05};
  for (int k = 0; k < 2000; ++k) {
    const ExprPtr e = random(5);
    const ExprPtr replacement = random(2);
    const ExprPtr byTrees = substitute(e, [&](const Node& leaf) -> ExprPtr {
      return leaf.op == Op::Variable && leaf.index == 1 ? replacement : nullptr;
    });
    Graph g;
    TreeImporter importer(g);
    const NodeId into = importer.node(replacement);
    const NodeId target = g.variable(1);
    const NodeId byGraph = substitute(g, importer.node(e),
                                      [&](NodeId leaf) { return leaf == target ? into : kNoNode; });
    TreeExporter exporter(g);
    EXPECT_TRUE(sameValue(valueAt(exporter.tree(byGraph), y), valueAt(byTrees, y), 1e-12))
        << toString(e);
  }
  // Nothing to replace: the very same node.
  Graph g;
  const NodeId e = g.add(g.variable(0), g.constant(2.0));
  EXPECT_EQ(substitute(g, e, [](NodeId) { return kNoNode; }), e);
}

// Linear folding against the tree version: the same values, at most as many nodes.
TEST(GraphRewrite, FoldingMatchesTheTreeFolding) {
  RandomExpr random(11);
  const std::vector<double> y = {0.37, -1.21, 2.05};
  for (int k = 0; k < 3000; ++k) {
    const ExprPtr e = random(6);
    const ExprPtr byTrees = foldLinear(e);
    Graph g;
    TreeImporter importer(g);
    LinearFolder folder(g);
    TreeExporter exporter(g);
    const ExprPtr byGraph = exporter.tree(folder.fold(importer.node(e)));
    EXPECT_LE(treeSize(byGraph), treeSize(byTrees)) << toString(e);
    EXPECT_TRUE(sameValue(valueAt(byGraph, y), valueAt(byTrees, y), 1e-11)) << toString(e);
  }
  // The sums of sums of substitution: 1 - (1 - x/0.01 - 2*y) is 100 x + 2 y.
  Graph g;
  TreeImporter importer(g);
  LinearFolder folder(g);
  TreeExporter exporter(g);
  const ExprPtr folded =
      exporter.tree(folder.fold(importer.node(parseXyz("1 - (1 - x/0.01 - 2*y)"))));
  EXPECT_TRUE(sameTree(folded, foldLinear(parseXyz("1 - (1 - x/0.01 - 2*y)")))) << toString(folded);
  EXPECT_EQ(treeSize(folded), 7);
}

// Folding in drafts (each substitution and fold in a draft, committed or discarded, as the
// reduction does) against folding in a graph without drafts: the same trees, and the graph
// with drafts holds no more nodes.
TEST(GraphRewrite, FoldingInDraftsMatchesFoldingWithout) {
  RandomExpr random(17);
  Graph drafted;
  Graph plain;
  TreeImporter draftedImporter(drafted);
  TreeImporter plainImporter(plain);
  LinearFolder draftedFolder(drafted);
  LinearFolder plainFolder(plain);
  for (int k = 0; k < 1500; ++k) {
    const ExprPtr e = random(6);
    const ExprPtr replacement = random(3);
    auto step = [&](Graph& g, TreeImporter& importer, LinearFolder& folder, bool draft) {
      const NodeId into = folder.fold(importer.node(replacement));
      const NodeId target = g.variable(1);
      const NodeId from = folder.fold(importer.node(e));
      if (draft) g.beginDraft();
      const NodeId folded = folder.fold(
          substitute(g, from, [&](NodeId leaf) { return leaf == target ? into : kNoNode; }));
      if (!draft) return folded;
      if (k % 5 == 0) {
        g.discardDraft();
        return kNoNode;
      }
      return g.commitDraft(folded);
    };
    const NodeId byDrafts = step(drafted, draftedImporter, draftedFolder, true);
    const NodeId byPlain = step(plain, plainImporter, plainFolder, false);
    if (byDrafts == kNoNode) continue;
    TreeExporter draftedExporter(drafted);
    TreeExporter plainExporter(plain);
    EXPECT_TRUE(sameTree(draftedExporter.tree(byDrafts), plainExporter.tree(byPlain)))
        << toString(e);
  }
  EXPECT_LT(drafted.size(), plain.size());
}

TEST(GraphRewrite, LinearDependenceMatchesTheTreeTest) {
  RandomExpr random(13);
  for (int k = 0; k < 3000; ++k) {
    const ExprPtr e = random(5);
    Graph g;
    TreeImporter importer(g);
    const NodeId id = importer.node(e);
    for (int v = 0; v < 3; ++v)
      for (bool isDerivative : {false, true}) {
        const LinearDependence byTree = linearDependence(e, v, isDerivative);
        const LinearDependence byGraph = linearDependence(g, id, v, isDerivative);
        EXPECT_EQ(byGraph.contains, byTree.contains) << toString(e);
        EXPECT_EQ(byGraph.linear, byTree.linear) << toString(e);
        if (byTree.contains && byTree.linear) {
          EXPECT_TRUE(sameValue(byGraph.coefficient, byTree.coefficient, 0.0)) << toString(e);
        }
      }
  }
}

// A sum 200 000 terms deep: every walk and rewrite keeps its work off the call stack.
TEST(GraphRewrite, DeepExpressionsNeedNoRecursion) {
  Graph g;
  NodeId total = g.variable(0);
  int nodes = 1;  // as a tree: each step adds the sum and its term (c*y, or y when c = 1)
  for (int k = 1; k < 200000; ++k) {
    total = g.add(total, g.mul(g.constant(k % 7 + 1.0), g.variable(k % 3)));
    nodes += k % 7 == 0 ? 2 : 4;
  }
  EXPECT_EQ(countUpTo(g, total, 2000000), nodes);
  LinearFolder folder(g);
  const NodeId folded = folder.fold(total);
  EXPECT_LE(countUpTo(g, folded, 100), 11);  // c0 x + c1 y + c2 z
  const NodeId replaced = substitute(
      g, total, [&](NodeId leaf) { return leaf == g.variable(2) ? g.variable(1) : kNoNode; });
  EXPECT_FALSE(containsOp(g, replaced, Op::Time));
  TreeExporter exporter(g);
  const ExprPtr tree = exporter.tree(folded);
  const std::vector<double> y = {1.0, 1.0, 1.0};
  // Each k adds (k % 7 + 1): the sum over k = 1..199999 plus the first x.
  double expected = 1.0;
  for (int k = 1; k < 200000; ++k)
    expected += k % 7 + 1.0;
  EXPECT_NEAR(valueAt(tree, y), expected, 1e-9 * expected);
  Graph other;
  TreeImporter importer(other);
  EXPECT_EQ(countUpTo(other, importer.node(exporter.tree(total)), 2000000), nodes);
}

}  // namespace
}  // namespace ergon::expr
