// Tests of substitution, symbol resolution, traversal and printing.

#include "ergon/expr/resolve.h"

#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <string>
#include <vector>

#include "ergon/expr/evaluate.h"
#include "expr_test_util.h"

namespace ergon::expr {
namespace {

using testing::parseXyz;
using testing::sameTree;

// Leaves are replaced, operators rebuilt with folding.
TEST(Resolve, Substitute) {
  const ExprPtr e = parseXyz("x*y + z");
  const ExprPtr s = substitute(e, [](const Node& leaf) -> ExprPtr {
    if (leaf.op == Op::Variable && leaf.index == 1) return constant(1.0);
    return nullptr;
  });
  ASSERT_EQ(s->op, Op::Add);
  EXPECT_EQ(s->args[0]->op, Op::Variable);  // x*1 folded to x
  EXPECT_EQ(s->position, e->position);
  const ExprPtr allConstant = substitute(e, [](const Node&) { return constant(2.0); });
  ASSERT_TRUE(isConstant(allConstant));
  EXPECT_EQ(allConstant->value, 6.0);
  // Nothing to replace: same value, leaves shared.
  const ExprPtr same = substitute(e, [](const Node&) -> ExprPtr { return nullptr; });
  EXPECT_TRUE(sameTree(same, e));
}

// Names: lookup first, then the built-ins pi, e and t, else a ParseError at the name.
TEST(Resolve, ResolveSymbols) {
  const ExprPtr e = parse("k*t + pi + e");
  const ExprPtr r = resolveSymbols(e, [](const Node& s) -> ExprPtr {
    return s.name == "k" ? constant(2.0) : nullptr;
  });
  EvalContext c;
  c.t = 3.0;
  EXPECT_DOUBLE_EQ(evaluate(r, c), 6.0 + 3.14159265358979323846 + std::exp(1.0));
  const ExprPtr overridden = resolveSymbols(parse("pi"), [](const Node&) { return constant(3.0); });
  EXPECT_TRUE(isConstant(overridden, 3.0));
  EXPECT_EQ(resolveSymbols(parse("t"), {})->op, Op::Time);
  try {
    resolveSymbols(parse("1 + a.b[3]"), [](const Node&) -> ExprPtr { return nullptr; });
    FAIL() << "no error";
  } catch (const ParseError& error) {
    EXPECT_EQ(error.position(), 4);
    EXPECT_EQ(error.detail(), "unknown name 'a.b[3]'");
  }
  // An indexed built-in name is not the built-in.
  EXPECT_THROW(resolveSymbols(parse("pi[1]"), {}), ParseError);
  // Symbols are offered with their index.
  const ExprPtr indexed = resolveSymbols(parse("p[2]"), [](const Node& s) {
    return constant(static_cast<double>(s.symbolIndex));
  });
  EXPECT_TRUE(isConstant(indexed, 2.0));
}

// Traversal order and counts.
TEST(Resolve, Traversal) {
  const ExprPtr e = parse("a + sin(b)");
  std::vector<Op> order;
  forEachNode(e, [&](const Node& n) { order.push_back(n.op); });
  EXPECT_EQ(order, (std::vector<Op>{Op::Add, Op::Symbol, Op::Sin, Op::Symbol}));
  EXPECT_EQ(nodeCount(e), 4);
  EXPECT_TRUE(containsNode(e, [](const Node& n) { return n.name == "b"; }));
  EXPECT_FALSE(containsNode(e, [](const Node& n) { return n.op == Op::Cos; }));
  // Shared subtrees count at each use; huge DAGs saturate instead of overflowing.
  ExprPtr doubling = variable(0);
  for (int i = 0; i < 3; ++i) doubling = add(doubling, doubling);
  EXPECT_EQ(nodeCount(doubling), 15);
  for (int i = 0; i < 60; ++i) doubling = add(doubling, doubling);
  EXPECT_EQ(nodeCount(doubling), INT_MAX);
}

// Printing with the minimum of parentheses.
TEST(Resolve, ToString) {
  const std::pair<const char*, const char*> cases[] = {
      {"a-(b-c)", "a - (b - c)"},
      {"(a-b)-c", "a - b - c"},
      {"(a*b)*c", "a*b*c"},
      {"a*(b*c)", "a*(b*c)"},
      {"a/(b*c)", "a/(b*c)"},
      {"(a+b)*c", "(a + b)*c"},
      {"a+b*c", "a + b*c"},
      {"-2^2", "-2^2"},
      {"(-2)^2", "(-2)^2"},
      {"2^3^2", "2^3^2"},
      {"(2^3)^2", "(2^3)^2"},
      {"2^-x", "2^-x"},
      {"-(a+b)", "-(a + b)"},
      {"-a*b", "-a*b"},
      {"-(a*b)", "-(a*b)"},
      {"a--b", "a - -b"},
      {"!(a<b)", "!(a < b)"},
      {"(a<b)==(c<d)", "(a < b) == (c < d)"},
      {"a<b&&c||d", "a < b && c || d"},
      {"a&&(b||c)", "a && (b || c)"},
      {"if(a<b,1,2)", "if(a < b, 1, 2)"},
      {"atan2(y,x)+max(a,b)", "atan2(y, x) + max(a, b)"},
      {"sin(x)^2", "sin(x)^2"},
      {"p[2]*m.J", "p[2]*m.J"},
      {"0.1+1e-3+2.5E+4", "0.1 + 0.001 + 25000"},
      {"1e21*1e-7", "1e+21*1e-07"},
      {"t", "t"},
  };
  for (const auto& [text, expected] : cases) EXPECT_EQ(toString(parse(text)), expected) << text;
  EXPECT_EQ(toString(constant(1.0 / 3.0)), "0.3333333333333333");
  EXPECT_EQ(toString(constant(-2.5)), "-2.5");
  EXPECT_EQ(toString(pow(constant(-2.0), variable(0))), "(-2)^y[0]");
  EXPECT_EQ(toString(timeNode()), "t");
  EXPECT_EQ(toString(add(variable(3), derivative(1))), "y[3] + der(y[1])");
  EXPECT_EQ(toString(add(variable(3), derivative(1)),
                     [](const Node& n) {
                       return (n.op == Op::Variable ? "v" : "dv") + std::to_string(n.index);
                     }),
            "v3 + dv1");
  EXPECT_EQ(toString(constant(std::nan(""))), "0/0");
  EXPECT_EQ(toString(mul(variable(0), constant(-INFINITY))), "y[0]*(-1/0)");
}

// Printed text parses back to the same tree.
TEST(Resolve, RoundTripTexts) {
  const char* texts[] = {
      "a-(b-c)", "(a*b)*c", "-2^2", "2^3^2", "(2^3)^2", "1-2-3", "8/2/2", "-(-a)", "!!a",
      "a^-b^c", "(-a)^b", "a*-b", "(a+b)/(c-d)", "a/b/c", "a/(b/c)", "if(a, b, c) + 1",
      "min(a, max(b, c))^2", "a<b", "(a<b)<c", "a<(b<c)", "a||b||c", "a||(b||c)",
      "a&&b||c&&d", "(a||b)&&(c||d)", "!(a&&b)", "0.1", "1e300", "4.9e-324", "123456.789",
      "link2.body.Irot.p[3]^2", "sign(abs(x))", "atan2(-a, -b)", "-a-b", "-(a-b)",
      ".5 + 1. + 0.30000000000000004",
  };
  for (const char* text : texts) {
    const ExprPtr e = parse(text);
    const std::string printed = toString(e);
    EXPECT_TRUE(sameTree(parse(printed), e)) << text << " -> " << printed;
  }
}

// Random folded expressions: print, parse, resolve gives the same tree.
TEST(Resolve, RoundTripRandom) {
  testing::RandomExpr random(777u);
  const auto names = [](const Node& n) -> std::string {
    if (n.op == Op::Variable) return "v" + std::to_string(n.index);
    return "d" + std::to_string(n.index);
  };
  const auto lookup = [](const Node& s) -> ExprPtr {
    if (s.name[0] == 'v') return variable(s.name[1] - '0');
    if (s.name[0] == 'd') return derivative(s.name[1] - '0');
    return nullptr;
  };
  for (int n = 0; n < 1000; ++n) {
    const ExprPtr e = random(random.uniformInt(0, 7));
    const std::string printed = toString(e, names);
    const ExprPtr back = resolveSymbols(parse(printed), lookup);
    EXPECT_TRUE(sameTree(back, e)) << printed << " -> " << toString(back, names);
  }
}

}  // namespace
}  // namespace ergon::expr
