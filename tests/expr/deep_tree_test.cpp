// Hostile input in the expression code: trees far deeper than the parser makes (substitution
// across chains of definitions can build them) go through every walk of the library without
// recursion; the parser's limits hold at their exact bounds; and messages that quote an
// expression or a name quote at most about kMaxQuotedLength characters of it.

#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <string>
#include <vector>

#include "ergon/base/error.h"
#include "ergon/expr/builders.h"
#include "ergon/expr/differentiate.h"
#include "ergon/expr/evaluate.h"
#include "ergon/expr/parser.h"
#include "ergon/expr/resolve.h"

namespace ergon::expr {
namespace {

// A hundred times deeper than the parser makes, deeper than an 8 MB call stack takes a
// recursive walk of at a few dozen bytes a frame.
constexpr int kDeep = 200000;

// sin(sin(...sin(leaf)...)), `depth` functions deep.
ExprPtr sinChain(int depth, ExprPtr leaf) {
  ExprPtr e = std::move(leaf);
  for (int k = 0; k < depth; ++k)
    e = make(Op::Sin, {e});
  return e;
}

// x + (x + (... + (x + x))) with x = y[0], `depth` sums deep.
ExprPtr sumChain(int depth) {
  ExprPtr e = variable(0);
  for (int k = 0; k < depth; ++k)
    e = add(variable(0), e);
  return e;
}

// The values of sin iterated `depth` times from x, and of its derivative by x, in the order
// the trees compute them.
void iteratedSin(int depth, double x, double* value, double* slope) {
  double s = x, d = 1.0;
  for (int k = 0; k < depth; ++k) {
    d = std::cos(s) * d;
    s = std::sin(s);
  }
  *value = s;
  *slope = d;
}

// The message of the InputError that `f` throws ("" when it throws none).
template <class F>
std::string messageOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// ---------------------------------------------------------------------------------------
// Walks over deep trees
// ---------------------------------------------------------------------------------------

// Evaluation of deeply nested functions and sums, exactly as a loop computes them.
TEST(DeepTree, Evaluate) {
  const double x = 0.7;
  EvalContext context;
  context.y = &x;
  double value = 0.0, slope = 0.0;
  iteratedSin(kDeep, x, &value, &slope);
  EXPECT_EQ(evaluate(sinChain(kDeep, variable(0)), context), value);
  double sum = x;
  for (int k = 0; k < kDeep; ++k)
    sum = x + sum;
  EXPECT_EQ(evaluate(sumChain(kDeep), context), sum);
}

// if, && and || evaluate only what their result needs, also iteratively: the branch not
// taken holds an unresolved name, which would throw.
TEST(DeepTree, EvaluateShortCircuits) {
  double x = 1.0;
  EvalContext context;
  context.y = &x;
  const ExprPtr positive = make(Op::Gt, {variable(0), constant(0.0)});
  const ExprPtr bad = symbol("unresolved");
  ExprPtr choice = variable(0);
  for (int k = 0; k < kDeep / 10; ++k)
    choice = make(Op::If, {positive, choice, bad});
  EXPECT_EQ(evaluate(choice, context), 1.0);
  EXPECT_EQ(evaluate(make(Op::Or, {positive, bad}), context), 1.0);
  EXPECT_EQ(evaluate(make(Op::And, {make(Op::Not, {positive}), bad}), context), 0.0);
  EXPECT_EQ(
      evaluate(make(Op::And, {positive, make(Op::Lt, {variable(0), constant(2.0)})}), context),
      1.0);
  x = -1.0;
  EXPECT_THROW(evaluate(choice, context), InternalError);
  EXPECT_THROW(evaluate(make(Op::Or, {positive, bad}), context), InternalError);
}

// Printing: the text of every level.
TEST(DeepTree, ToString) {
  EXPECT_EQ(toString(sinChain(3, variable(0))), "sin(sin(sin(y[0])))");
  EXPECT_EQ(toString(sumChain(2)), "y[0] + (y[0] + y[0])");
  const std::string text = toString(sinChain(kDeep, variable(0)));
  ASSERT_EQ(text.size(), static_cast<size_t>(kDeep) * 5 + 4);
  EXPECT_EQ(text.substr(0, 12), "sin(sin(sin(");
  EXPECT_EQ(text.substr(static_cast<size_t>(kDeep) * 4, 5), "y[0])");
  EXPECT_EQ(text.find_first_not_of(')', static_cast<size_t>(kDeep) * 4 + 4), std::string::npos);
  // Every sum but the innermost parenthesises its right operand: "y[0] + (...)".
  const std::string sum = toString(sumChain(kDeep));
  EXPECT_EQ(sum.size(), static_cast<size_t>(kDeep) * 9 + 2);
  EXPECT_EQ(sum.substr(0, 16), "y[0] + (y[0] + (");
}

// Differentiation: the chain rule through every level. The derivative shares the chain's
// subtrees (cos(s_k) * d_k down a spine), so a tree-walking evaluation of it would take
// time quadratic in the depth: its values are checked on a shorter chain, its shape on the
// deep one.
TEST(DeepTree, Differentiate) {
  const double x = 0.7;
  EvalContext context;
  context.y = &x;
  double value = 0.0, slope = 0.0;
  iteratedSin(1000, x, &value, &slope);
  EXPECT_EQ(evaluate(partial(sinChain(1000, variable(0)), 0, false), context), slope);
  // d(sin(s)) = cos(s) * ds, with s the chain's own node at each level; at the bottom
  // cos(x) * 1 = cos(x).
  const ExprPtr chain = sinChain(kDeep, variable(0));
  const ExprPtr d = partial(chain, 0, false);
  const Node* s = chain.get();
  const Node* ds = d.get();
  for (int k = 0; k + 1 < kDeep; ++k) {
    ASSERT_EQ(ds->op, Op::Mul) << k;
    ASSERT_EQ(ds->args[0]->op, Op::Cos) << k;
    ASSERT_EQ(ds->args[0]->args[0].get(), s->args[0].get()) << k;
    s = s->args[0].get();
    ds = ds->args[1].get();
  }
  ASSERT_EQ(ds->op, Op::Cos);
  EXPECT_EQ(ds->args[0]->op, Op::Variable);
  // A sum of x's: the derivative folds to the count.
  const ExprPtr sumSlope = partial(sumChain(kDeep), 0, false);
  ASSERT_TRUE(isConstant(sumSlope));
  EXPECT_EQ(sumSlope->value, kDeep + 1.0);
}

// Substitution and symbol resolution rebuild (and fold) every level.
TEST(DeepTree, SubstituteAndResolve) {
  const ExprPtr chain = sinChain(kDeep, variable(0));
  // Nothing replaced: the very same tree.
  EXPECT_EQ(substitute(chain, [](const Node&) { return ExprPtr(); }), chain);
  const ExprPtr moved = substitute(
      chain, [](const Node& leaf) { return leaf.op == Op::Variable ? variable(1) : ExprPtr(); });
  const double y[2] = {0.0, 0.7};
  EvalContext context;
  context.y = y;
  double value = 0.0, slope = 0.0;
  iteratedSin(kDeep, 0.7, &value, &slope);
  EXPECT_EQ(evaluate(moved, context), value);
  // A symbol resolved to a constant folds the whole chain to one constant.
  const ExprPtr folded = resolveSymbols(sinChain(kDeep, symbol("a")), [](const Node& s) {
    return s.name == "a" ? constant(0.7) : ExprPtr();
  });
  ASSERT_TRUE(isConstant(folded));
  EXPECT_EQ(folded->value, value);
  // A DAG that doubles at every level (2^kDeep uses of its leaf): shared subtrees are rebuilt
  // once, so the result is a DAG of the same shape, made in linear time.
  ExprPtr doubling = variable(0);
  for (int k = 0; k < kDeep; ++k)
    doubling = mul(doubling, doubling);
  const ExprPtr doubled = substitute(
      doubling, [](const Node& leaf) { return leaf.op == Op::Variable ? variable(1) : ExprPtr(); });
  // (The leaves are replaced at each use, so only the lowest product has two of them.)
  const Node* level = doubled.get();
  for (int k = 0; k + 1 < kDeep; ++k) {
    ASSERT_EQ(level->op, Op::Mul) << k;
    ASSERT_EQ(level->args[0], level->args[1]) << k;
    level = level->args[0].get();
  }
  ASSERT_EQ(level->op, Op::Mul);
  for (const ExprPtr& leaf : level->args) {
    EXPECT_EQ(leaf->op, Op::Variable);
    EXPECT_EQ(leaf->index, 1);
  }
  // An unknown name at the bottom is still found and reported.
  EXPECT_NE(messageOf([] {
              resolveSymbols(sinChain(kDeep, symbol("zz")), {});
            }).find("unknown name 'zz'"),
            std::string::npos);
}

// Traversal, search, size and the linearity tests.
TEST(DeepTree, TraverseCountAndLinearity) {
  const ExprPtr chain = sumChain(kDeep);
  int nodes = 0;
  const Node* first = nullptr;
  forEachNode(chain, [&](const Node& n) {
    if (!first) first = &n;
    ++nodes;
  });
  EXPECT_EQ(nodes, 2 * kDeep + 1);
  EXPECT_EQ(first, chain.get());  // parents first
  const ExprPtr bottom = sinChain(kDeep, derivative(3));
  EXPECT_TRUE(containsNode(bottom, [](const Node& n) { return n.op == Op::Derivative; }));
  EXPECT_FALSE(containsNode(bottom, [](const Node& n) { return n.op == Op::Variable; }));
  EXPECT_EQ(nodeCount(chain), 2 * kDeep + 1);
  // A DAG that doubles at every level: its tree size saturates.
  ExprPtr doubling = variable(0);
  for (int k = 0; k < 40; ++k)
    doubling = add(doubling, doubling);
  EXPECT_EQ(nodeCount(doubling), INT_MAX);
  // Linear in x with coefficient kDeep + 1, through every sum.
  const LinearDependence lin = linearDependence(chain, 0, false);
  EXPECT_TRUE(lin.contains);
  EXPECT_TRUE(lin.linear);
  EXPECT_EQ(lin.coefficient, kDeep + 1.0);
  const std::vector<LeafDependence> all = linearDependences(chain);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].index, 0);
  EXPECT_EQ(all[0].dependence.coefficient, kDeep + 1.0);
  EXPECT_FALSE(linearDependence(bottom, 3, true).linear);
  EXPECT_FALSE(linearDependences(bottom).at(0).dependence.linear);
}

// ---------------------------------------------------------------------------------------
// The parser's limits, at their bounds
// ---------------------------------------------------------------------------------------

// kMaxExpressionNesting levels parse (the whole text is one, each parenthesis one more);
// one more is refused just inside the parenthesis that opens it.
TEST(ParserLimits, NestingAtTheBound) {
  const int n = kMaxExpressionNesting - 1;
  EXPECT_NO_THROW(parse(std::string(n, '(') + "1" + std::string(n, ')')));
  try {
    parse(std::string(n + 1, '(') + "1" + std::string(n + 1, ')'));
    FAIL() << "nesting beyond the limit was accepted";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.position(), n + 1);
    EXPECT_NE(e.detail().find("nested too deeply (more than 200 levels)"), std::string::npos);
  }
}

// A chain of operators makes a tree kMaxExpressionDepth deep at most; the operator that
// would go deeper is the position of the error.
TEST(ParserLimits, TreeDepthAtTheBound) {
  std::string sum = "1";
  for (int k = 1; k < kMaxExpressionDepth; ++k)
    sum += "+1";
  EXPECT_NO_THROW(parse(sum));
  sum += "+1";
  try {
    parse(sum);
    FAIL() << "a tree deeper than the limit was accepted";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.position(), static_cast<int>(sum.size()) - 2);
    EXPECT_NE(e.detail().find("more than 2000 nested operators"), std::string::npos);
  }
}

// ---------------------------------------------------------------------------------------
// Messages that quote expressions
// ---------------------------------------------------------------------------------------

// Short text is quoted whole; long text as a window around the position, marked where cut.
TEST(Excerpt, WindowAroundThePosition) {
  EXPECT_EQ(excerpt("k*q^3"), "k*q^3");
  EXPECT_EQ(excerpt(std::string(kMaxQuotedLength, 'a'), 7), std::string(kMaxQuotedLength, 'a'));
  std::string text;
  for (int k = 0; k < 100000; ++k)
    text += std::to_string(k % 10);
  const size_t bound = kMaxQuotedLength + 6;  // the window and two "..."
  const std::string middle = excerpt(text, 50000);
  EXPECT_LE(middle.size(), bound);
  EXPECT_EQ(middle.substr(0, 3), "...");
  EXPECT_EQ(middle.substr(middle.size() - 3), "...");
  EXPECT_NE(middle.find(text.substr(50000 - 90, 180)), std::string::npos);
  const std::string start = excerpt(text);
  EXPECT_EQ(start, text.substr(0, kMaxQuotedLength) + "...");
  const std::string end = excerpt(text, static_cast<int>(text.size()));
  EXPECT_EQ(end, "..." + text.substr(text.size() - kMaxQuotedLength));
}

// A cut never splits a UTF-8 sequence; control characters are written as \xNN so that a
// message stays on one line.
TEST(Excerpt, WholeCharactersOnOneLine) {
  std::string text;
  for (int k = 0; k < 1000; ++k)
    text += "\xC3\xA9";  // é
  for (int position : {0, 1, 2, 3, 101, 999, 1000, 1999}) {
    const std::string e = excerpt(text, position);
    EXPECT_LE(e.size(), kMaxQuotedLength + 6);
    const bool cutStart = e.compare(0, 3, "...") == 0;
    const bool cutEnd = e.size() >= 3 && e.compare(e.size() - 3, 3, "...") == 0;
    const std::string body =
        e.substr(cutStart ? 3 : 0, e.size() - (cutStart ? 3 : 0) - (cutEnd ? 3 : 0));
    ASSERT_GE(body.size(), 2u);
    EXPECT_EQ(body.size() % 2, 0u) << position;
    EXPECT_EQ(static_cast<unsigned char>(body.front()), 0xC3u) << position;
    EXPECT_EQ(static_cast<unsigned char>(body.back()), 0xA9u) << position;
  }
  EXPECT_EQ(excerpt("a\nb\tc"), "a\\x0Ab\\x09c");
}

// The parser's and the resolver's messages quote a bounded part of what they name.
TEST(Excerpt, ParserMessagesAreBounded) {
  const std::string name(100000, 'f');
  const std::string call = messageOf([&] { parse(name + "(1)"); });
  EXPECT_NE(call.find("unknown function 'fff"), std::string::npos) << call.substr(0, 300);
  EXPECT_LT(call.size(), 300u);
  const std::string unknown = messageOf([&] { resolveSymbols(parse("1 + " + name), {}); });
  EXPECT_NE(unknown.find("at character 5: unknown name 'fff"), std::string::npos)
      << unknown.substr(0, 300);
  EXPECT_LT(unknown.size(), 300u);
  // The nesting and depth errors name a position, not the text.
  EXPECT_LT(messageOf([] { parse(std::string(100000, '(') + "1"); }).size(), 100u);
}

}  // namespace
}  // namespace ergon::expr
