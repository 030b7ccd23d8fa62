// Tests of parse(): grammar, precedence, numbers, names, positions and errors.

#include "ergon/expr/parser.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ergon/expr/evaluate.h"
#include "expr_test_util.h"

namespace ergon::expr {
namespace {

using testing::parseXyz;

// Value of a text whose names are x, y, z (unknowns set to the given values) or built-ins.
double value(const std::string& text, double x = 0.0, double y = 0.0, double z = 0.0) {
  const double vars[3] = {x, y, z};
  EvalContext context;
  context.y = vars;
  return evaluate(parseXyz(text), context);
}

// The ParseError thrown for `text` (fails the test when none is thrown).
ParseError errorOf(const std::string& text) {
  try {
    parse(text);
  } catch (const ParseError& e) {
    return e;
  }
  ADD_FAILURE() << "no ParseError for '" << text << "'";
  return ParseError(-100, "none");
}

// Precedence and associativity.
TEST(Parser, Precedence) {
  EXPECT_EQ(value("-2^2"), -4.0);
  EXPECT_EQ(value("2^3^2"), 512.0);
  EXPECT_EQ(value("1-2-3"), -4.0);
  EXPECT_EQ(value("8/2/2"), 2.0);
  EXPECT_EQ(value("2^-1"), 0.5);
  EXPECT_EQ(value("1+2*3"), 7.0);
  EXPECT_EQ(value("(1+2)*3"), 9.0);
  EXPECT_EQ(value("2*3^2"), 18.0);
  EXPECT_EQ(value("-x^2", 3.0), -9.0);
  EXPECT_EQ(value("(-x)^2", 3.0), 9.0);
  EXPECT_EQ(value("--3"), 3.0);
  EXPECT_EQ(value("+-+3"), -3.0);
  EXPECT_EQ(value("1 + 2 < 4"), 1.0);
  EXPECT_EQ(value("1 || 0 && 0"), 1.0);
  EXPECT_EQ(value("(1 || 0) && 0"), 0.0);
  EXPECT_EQ(value("!0"), 1.0);
  EXPECT_EQ(value("!1 + 1"), 1.0);
  EXPECT_EQ(value("!(1 + 1)"), 0.0);
  EXPECT_EQ(value("1 != 2 && 2 == 2"), 1.0);
  EXPECT_EQ(value("3 >= 3"), 1.0);
  EXPECT_EQ(value("3 <= 2"), 0.0);
  EXPECT_EQ(value("3 > 2"), 1.0);
  EXPECT_EQ(value("3 < 2"), 0.0);
}

// Tree shapes: left-associative sums, right-associative powers.
TEST(Parser, TreeShape) {
  const ExprPtr sumTree = parse("a-b-c");
  ASSERT_EQ(sumTree->op, Op::Sub);
  EXPECT_EQ(sumTree->args[0]->op, Op::Sub);
  EXPECT_EQ(sumTree->args[1]->name, "c");
  const ExprPtr powTree = parse("a^b^c");
  ASSERT_EQ(powTree->op, Op::Pow);
  EXPECT_EQ(powTree->args[0]->name, "a");
  EXPECT_EQ(powTree->args[1]->op, Op::Pow);
  const ExprPtr negPow = parse("-a^b");
  ASSERT_EQ(negPow->op, Op::Neg);
  EXPECT_EQ(negPow->args[0]->op, Op::Pow);
}

// Number syntax.
TEST(Parser, Numbers) {
  EXPECT_EQ(value("1"), 1.0);
  EXPECT_EQ(value("1.5"), 1.5);
  EXPECT_EQ(value(".5"), 0.5);
  EXPECT_EQ(value("1e-3"), 1e-3);
  EXPECT_EQ(value("2.5E+4"), 2.5e4);
  EXPECT_EQ(value("3e2"), 300.0);
  EXPECT_EQ(value("1."), 1.0);
  EXPECT_EQ(value("0.1"), 0.1);
  EXPECT_EQ(value("007"), 7.0);
  EXPECT_EQ(value("1e-400"), 0.0);
  EXPECT_EQ(value("123456789012345678901234567890"), 123456789012345678901234567890.0);
  const ExprPtr n = parse("  4.25 ");
  EXPECT_EQ(n->op, Op::Constant);
  EXPECT_EQ(n->value, 4.25);
  EXPECT_EQ(n->position, 2);
}

// Names: plain, dotted, indexed; built-ins stay symbols.
TEST(Parser, Names) {
  const ExprPtr dotted = parse("link2.body.Irot.p");
  ASSERT_EQ(dotted->op, Op::Symbol);
  EXPECT_EQ(dotted->name, "link2.body.Irot.p");
  EXPECT_EQ(dotted->symbolIndex, 0);
  const ExprPtr indexed = parse("p[2]");
  ASSERT_EQ(indexed->op, Op::Symbol);
  EXPECT_EQ(indexed->name, "p");
  EXPECT_EQ(indexed->symbolIndex, 2);
  const ExprPtr both = parse("m.J [ 12 ]");
  EXPECT_EQ(both->name, "m.J");
  EXPECT_EQ(both->symbolIndex, 12);
  for (const char* builtin : {"pi", "e", "t", "_x1"}) {
    const ExprPtr s = parse(builtin);
    EXPECT_EQ(s->op, Op::Symbol) << builtin;
    EXPECT_EQ(s->name, builtin);
  }
  EXPECT_EQ(value("pi"), 3.14159265358979323846);
  EXPECT_EQ(value("e"), std::exp(1.0));
}

// Whitespace is allowed anywhere between tokens.
TEST(Parser, Whitespace) {
  EXPECT_EQ(value(" \t1\n+\r2 *\t3 "), 7.0);
  EXPECT_EQ(value("max ( 1 , 2 )"), 2.0);
  EXPECT_EQ(value("1 <= 2"), 1.0);
}

// Every function evaluates to the value of its C++ counterpart.
TEST(Parser, FunctionValues) {
  const double a = 0.3;
  EXPECT_DOUBLE_EQ(value("sin(x)", a), std::sin(a));
  EXPECT_DOUBLE_EQ(value("cos(x)", a), std::cos(a));
  EXPECT_DOUBLE_EQ(value("tan(x)", a), std::tan(a));
  EXPECT_DOUBLE_EQ(value("asin(x)", a), std::asin(a));
  EXPECT_DOUBLE_EQ(value("acos(x)", a), std::acos(a));
  EXPECT_DOUBLE_EQ(value("atan(x)", a), std::atan(a));
  EXPECT_DOUBLE_EQ(value("exp(x)", a), std::exp(a));
  EXPECT_DOUBLE_EQ(value("log(x)", a), std::log(a));
  EXPECT_DOUBLE_EQ(value("sqrt(x)", a), std::sqrt(a));
  EXPECT_EQ(value("abs(x)", -a), a);
  EXPECT_EQ(value("sign(x)", -a), -1.0);
  EXPECT_EQ(value("sign(x)", a), 1.0);
  EXPECT_EQ(value("sign(x)", 0.0), 0.0);
  EXPECT_DOUBLE_EQ(value("atan2(x, y)", a, -2.0), std::atan2(a, -2.0));
  EXPECT_EQ(value("min(x, y)", a, -2.0), -2.0);
  EXPECT_EQ(value("max(x, y)", a, -2.0), a);
  EXPECT_EQ(value("if(x > 0, 10, 20)", a), 10.0);
  EXPECT_EQ(value("if(x > 0, 10, 20)", -a), 20.0);
}

// Nodes carry the offset of their operator, function name or first character.
TEST(Parser, Positions) {
  const ExprPtr e = parse("a + sin(b*c)");
  EXPECT_EQ(e->position, 2);
  EXPECT_EQ(e->args[0]->position, 0);
  const ExprPtr call = e->args[1];
  EXPECT_EQ(call->op, Op::Sin);
  EXPECT_EQ(call->position, 4);
  EXPECT_EQ(call->args[0]->position, 9);
  EXPECT_EQ(call->args[0]->args[0]->position, 8);
  EXPECT_EQ(call->args[0]->args[1]->position, 10);
  const ExprPtr u = parse("(  -x)");
  EXPECT_EQ(u->op, Op::Neg);
  EXPECT_EQ(u->position, 3);
  EXPECT_EQ(u->args[0]->position, 4);
}

// Bad inputs: message and exact 0-based position of the offending character.
TEST(Parser, ErrorPositions) {
  struct Case {
    const char* text;
    int position;
    const char* detail;  // substring of the message
  };
  const Case cases[] = {
      {"", 0, "empty expression"},
      {"   ", 0, "empty expression"},
      {"(1+2", 4, "expected ')'"},
      {"(1+2 3", 5, "expected ')'"},
      {"2*(3,4)", 4, "expected ')'"},
      {"foo(1)", 0, "unknown function 'foo'"},
      {"1 + bar (2)", 4, "unknown function 'bar'"},
      {"a.sin(1)", 0, "unknown function 'a.sin'"},
      {"atan2(1)", 0, "function 'atan2' takes 2 arguments, got 1"},
      {"x + if(1, 2)", 4, "function 'if' takes 3 arguments, got 2"},
      {"sin()", 0, "function 'sin' takes 1 argument, got 0"},
      {"sin(1, 2)", 0, "function 'sin' takes 1 argument, got 2"},
      {"1 +", 3, "unexpected end of expression"},
      {"sin(", 4, "unexpected end of expression"},
      {"1 # 2", 2, "unexpected character '#'"},
      {"1 2", 2, "unexpected character '2'"},
      {"2x", 1, "unexpected character 'x'"},
      {"a = b", 2, "unexpected character '='"},
      {"a & b", 2, "unexpected character '&'"},
      {")", 0, "unexpected character ')'"},
      {"1)", 1, "unmatched ')'"},
      {"*2", 0, "unexpected character '*'"},
      {"1 < 2 < 3", 6, "cannot be chained"},
      {"1e", 2, "exponent"},
      {"1e+", 3, "exponent"},
      {"1.5e-x", 5, "exponent"},
      {"1e999", 0, "out of range"},
      {"p[0]", 2, "positive integer"},
      {"p[x]", 2, "positive integer"},
      {"p[1.5]", 2, "positive integer"},
      {"p[-1]", 2, "positive integer"},
      {"p[2", 3, "expected ']'"},
      {"p[2 x", 4, "expected ']'"},
      {"a..b", 2, "expected a name after '.'"},
      {"a.", 2, "expected a name after '.'"},
      {"a.1", 2, "expected a name after '.'"},
      {"x + \x01", 4, "unexpected character '\\x01'"},
      {"x ^ ^ 2", 4, "unexpected character '^'"},
  };
  for (const Case& c : cases) {
    const ParseError error = errorOf(c.text);
    EXPECT_EQ(error.position(), c.position) << "'" << c.text << "': " << error.what();
    EXPECT_NE(error.detail().find(c.detail), std::string::npos)
        << "'" << c.text << "': " << error.detail();
  }
}

// The message shown to users counts characters from 1.
TEST(Parser, ErrorMessage) {
  const ParseError error = errorOf("1 + #");
  EXPECT_EQ(std::string(error.what()), "at character 5: unexpected character '#'");
  EXPECT_THROW(parse("1 +"), InputError);
}

// Pathological nesting is rejected cleanly instead of exhausting the stack.
TEST(Parser, NestingLimits) {
  EXPECT_NE(errorOf(std::string(10000, '(') + "1").detail().find("nested too deeply"),
            std::string::npos);
  EXPECT_NE(errorOf(std::string(10000, '-') + "1").detail().find("nested too deeply"),
            std::string::npos);
  std::string powers = "2";
  for (int i = 0; i < 5000; ++i)
    powers += "^2";
  EXPECT_NE(errorOf(powers).detail().find("nested too deeply"), std::string::npos);
  std::string calls;
  for (int i = 0; i < 5000; ++i)
    calls += "sin(";
  EXPECT_NE(errorOf(calls).detail().find("nested too deeply"), std::string::npos);
  // Moderate nesting is fine.
  EXPECT_EQ(value(std::string(150, '(') + "1" + std::string(150, ')')), 1.0);
  // Long operator chains are limited too (their trees are deep).
  std::string sum = "1";
  for (int i = 0; i < 1500; ++i)
    sum += "+1";
  EXPECT_EQ(value(sum), 1501.0);
  for (int i = 0; i < 10000; ++i)
    sum += "+1";
  EXPECT_NE(errorOf(sum).detail().find("too long"), std::string::npos);
}

// Literals: the chain of cells parser.h describes, each at the start of its entry or row,
// numbered in its list.
TEST(Parser, LiteralCells) {
  const ExprPtr v = parse("[a, 2*b,  c]");
  ASSERT_EQ(v->op, Op::Call);
  EXPECT_EQ(v->name, literal::kVector);
  EXPECT_EQ(v->position, 1);
  EXPECT_EQ(v->index, 1);
  EXPECT_EQ(v->args[0]->name, "a");
  const ExprPtr second = v->args[1];
  EXPECT_EQ(second->name, literal::kEntries);
  EXPECT_EQ(second->position, 4);
  EXPECT_EQ(second->index, 2);
  EXPECT_EQ(second->args[0]->op, Op::Mul);
  const ExprPtr third = second->args[1];
  EXPECT_EQ(third->position, 10);
  EXPECT_EQ(third->index, 3);
  EXPECT_EQ(third->args.size(), 1u);

  const ExprPtr m = parse("[[1, 2], [3, 4]]");
  EXPECT_EQ(m->name, literal::kMatrix);
  EXPECT_EQ(m->position, 1);
  const ExprPtr row1 = m->args[0];
  EXPECT_EQ(row1->name, literal::kVector);
  EXPECT_EQ(row1->symbolIndex, 1);
  EXPECT_EQ(row1->args[1]->symbolIndex, 1);
  const ExprPtr rows = m->args[1];
  EXPECT_EQ(rows->name, literal::kRows);
  EXPECT_EQ(rows->position, 9);
  EXPECT_EQ(rows->index, 2);
  EXPECT_EQ(rows->args[0]->symbolIndex, 2);
  EXPECT_EQ(rows->args[0]->args[1]->args[0]->value, 4.0);
  EXPECT_TRUE(literal::isLiteral(*m));
  EXPECT_FALSE(literal::isLiteral(*rows));
  EXPECT_TRUE(literal::isCell(*rows));
}

// Literals print as written; a literal inside a vector literal is parenthesised.
TEST(Parser, LiteralsPrintAsWritten) {
  for (const char* text : {"[a, b, c]", "[[1, 2], [3, 4]]", "[[t]]", "[x]", "R*[0, -F, 0] + v",
                           "[sin(t), if(t > 1, 2, 3), -a^2]", "[a, ([b, c])]", "[[a, b]]*[1, 2]",
                           "[[([b, c]), 1]]", "-[1, 2]"})
    EXPECT_EQ(toString(parse(text)), text);
  EXPECT_EQ(toString(parse(" [ 1 ,2 ]")), "[1, 2]");
  // An entry that starts with a literal keeps its parentheses, or it would read as a row.
  EXPECT_EQ(toString(parse("[([1, 2])*2, 3]")), "[([1, 2]*2), 3]");
  EXPECT_EQ(toString(parse("[([1, 2]) + v, 3]")), "[([1, 2] + v), 3]");
  EXPECT_EQ(toString(parse("[2*[1, 2], 3]")), "[2*[1, 2], 3]");
}

// Malformed literals: the message and the 0-based position of the offending character.
TEST(Parser, LiteralErrors) {
  struct Case {
    const char* text;
    int position;
    const char* detail;
  };
  const Case cases[] = {
      {"[[1, 2], [3, 4, 5]]", 9, "row 2 has 3 entries, row 1 has 2"},
      {"[[1, 2], [3]]", 9, "row 2 has 1 entry, row 1 has 2"},
      {"[[1, 2], [3, 4], [5, 6, 7]]", 17, "row 3 has 3 entries, row 1 has 2"},
      {"[]", 1, "empty vector literal"},
      {"[ ]", 2, "empty vector literal"},
      {"[[1], []]", 7, "row 2 is empty"},
      {"[1, [2, 3]]", 4, "entry 2 is a list but entry 1 is not"},
      {"[[1, 2], 3]", 9, "expected '[' to start row 2"},
      {"[[1, [2]]]", 5, "entry 2 of row 1 is a list"},
      {"[[[1]]]", 2, "entry 1 of row 1 is a list"},
      {"[1, 2", 5, "expected ']' (to match '[' at character 1)"},
      {"x + [[1, 2], [3, 4]", 19, "expected ']' (to match '[' at character 5)"},
      {"[1 2]", 3, "expected ',' or ']' after entry 1 but found '2'"},
      {"[[1] 2]", 5, "expected ',' or ']' after row 1 but found '2'"},
      {"[1, ]", 4, "unexpected character ']'"},
      {"[1, 2]]", 6, "unexpected character ']'"},
  };
  for (const Case& c : cases) {
    const ParseError error = errorOf(c.text);
    EXPECT_EQ(error.position(), c.position) << "'" << c.text << "': " << error.what();
    EXPECT_NE(error.detail().find(c.detail), std::string::npos)
        << "'" << c.text << "': " << error.detail();
  }
  EXPECT_EQ(std::string(errorOf("[[1, 2], [3, 4, 5]]").what()),
            "at character 10: row 2 has 3 entries, row 1 has 2");
  // Deep nesting of literals in parentheses is refused like any other nesting.
  std::string deep;
  for (int i = 0; i < 5000; ++i)
    deep += "[(";
  EXPECT_NE(errorOf(deep).detail().find("nested too deeply"), std::string::npos);
}

}  // namespace
}  // namespace ergon::expr
