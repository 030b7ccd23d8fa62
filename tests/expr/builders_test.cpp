// Tests of the folding builders.

#include "ergon/expr/builders.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ergon/base/error.h"
#include "ergon/expr/resolve.h"

namespace ergon::expr {
namespace {

// A constant node with exactly this value.
void expectConstant(const ExprPtr& e, double value) {
  ASSERT_TRUE(isConstant(e));
  EXPECT_EQ(e->value, value);
}

// Leaves carry their data.
TEST(Builders, Leaves) {
  expectConstant(constant(2.5), 2.5);
  const ExprPtr s = symbol("m.J", 2);
  EXPECT_EQ(s->op, Op::Symbol);
  EXPECT_EQ(s->name, "m.J");
  EXPECT_EQ(s->symbolIndex, 2);
  EXPECT_EQ(variable(3)->op, Op::Variable);
  EXPECT_EQ(variable(3)->index, 3);
  EXPECT_EQ(derivative(4)->op, Op::Derivative);
  EXPECT_EQ(derivative(4)->index, 4);
  EXPECT_EQ(timeNode()->op, Op::Time);
  EXPECT_EQ(constant(1.0)->position, -1);
}

// Arithmetic on constants folds.
TEST(Builders, FoldsConstants) {
  expectConstant(add(constant(2), constant(3)), 5.0);
  expectConstant(sub(constant(2), constant(3)), -1.0);
  expectConstant(mul(constant(2), constant(3)), 6.0);
  expectConstant(div(constant(3), constant(2)), 1.5);
  expectConstant(pow(constant(2), constant(10)), 1024.0);
  expectConstant(neg(constant(2)), -2.0);
}

// Neutral and absorbing operands are dropped.
TEST(Builders, NeutralOperands) {
  const ExprPtr x = variable(0);
  EXPECT_EQ(add(x, constant(0)), x);
  EXPECT_EQ(add(constant(0), x), x);
  EXPECT_EQ(sub(x, constant(0)), x);
  const ExprPtr negX = sub(constant(0), x);
  ASSERT_EQ(negX->op, Op::Neg);
  EXPECT_EQ(negX->args[0], x);
  EXPECT_EQ(mul(x, constant(1)), x);
  EXPECT_EQ(mul(constant(1), x), x);
  expectConstant(mul(x, constant(0)), 0.0);
  expectConstant(mul(constant(0), x), 0.0);
  EXPECT_EQ(div(x, constant(1)), x);
  expectConstant(div(constant(0), x), 0.0);
  EXPECT_EQ(pow(x, constant(1)), x);
  expectConstant(pow(x, constant(0)), 1.0);
  EXPECT_EQ(neg(neg(x)), x);
}

// Nothing folds when an operand is not constant.
TEST(Builders, KeepsNonConstant) {
  const ExprPtr x = variable(0);
  const ExprPtr s = add(x, constant(2));
  EXPECT_EQ(s->op, Op::Add);
  EXPECT_EQ(s->args[0], x);
  EXPECT_EQ(mul(constant(2), x)->op, Op::Mul);
  EXPECT_EQ(div(constant(2), x)->op, Op::Div);
  EXPECT_EQ(div(x, constant(0))->op, Op::Div);
  EXPECT_EQ(pow(constant(2), x)->op, Op::Pow);
  EXPECT_EQ(neg(x)->op, Op::Neg);
}

// Folding follows IEEE arithmetic: no special cases for NaN or infinity.
TEST(Builders, IeeeFolding) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(add(constant(nan), constant(1))->value));
  EXPECT_TRUE(std::isinf(div(constant(1), constant(0))->value));
  EXPECT_TRUE(std::isnan(div(constant(0), constant(0))->value));
  EXPECT_TRUE(std::isnan(make(Op::Sqrt, {constant(-1)})->value));
  EXPECT_TRUE(std::signbit(neg(constant(0))->value));
}

// make() evaluates any operator over constants, except tables.
TEST(Builders, MakeFolds) {
  expectConstant(make(Op::Sin, {constant(0)}), 0.0);
  expectConstant(make(Op::Exp, {constant(0)}), 1.0);
  expectConstant(make(Op::Lt, {constant(1), constant(2)}), 1.0);
  expectConstant(make(Op::Ge, {constant(1), constant(2)}), 0.0);
  expectConstant(make(Op::And, {constant(1), constant(0)}), 0.0);
  expectConstant(make(Op::Not, {constant(0)}), 1.0);
  expectConstant(make(Op::Max, {constant(1), constant(2)}), 2.0);
  expectConstant(make(Op::Atan2, {constant(0), constant(1)}), 0.0);
  expectConstant(make(Op::If, {constant(1), constant(2), constant(3)}), 2.0);
  expectConstant(make(Op::If, {constant(0), constant(2), constant(3)}), 3.0);
  expectConstant(make(Op::Add, {constant(1), constant(2)}), 3.0);
  const ExprPtr table = make(Op::Table, {constant(1)}, 4);
  EXPECT_EQ(table->op, Op::Table);
  EXPECT_EQ(table->index, 4);
  EXPECT_EQ(make(Op::TableSlope, {constant(1)}, 4)->op, Op::TableSlope);
}

// make() with a variable operand builds the node; If with a constant condition picks a branch.
TEST(Builders, MakeBuilds) {
  const ExprPtr x = variable(0);
  const ExprPtr s = make(Op::Sin, {x});
  EXPECT_EQ(s->op, Op::Sin);
  EXPECT_EQ(s->args[0], x);
  EXPECT_EQ(make(Op::Mul, {x, constant(1)}), x);
  EXPECT_EQ(make(Op::If, {constant(1), x, constant(3)}), x);
  EXPECT_EQ(make(Op::If, {x, constant(2), constant(3)})->op, Op::If);
  expectConstant(make(Op::If, {x, constant(2), constant(2)}), 2.0);
  EXPECT_EQ(make(Op::Atan2, {x, constant(1)})->op, Op::Atan2);
}

// Wrong operand counts are defects.
TEST(Builders, MakeChecksArity) {
  EXPECT_THROW(make(Op::Sin, {}), InternalError);
  EXPECT_THROW(make(Op::Add, {constant(1)}), InternalError);
  EXPECT_THROW(make(Op::If, {constant(1), constant(2)}), InternalError);
  EXPECT_THROW(make(Op::Constant, {}), InternalError);
  EXPECT_THROW(make(Op::Sin, {nullptr}), InternalError);
}

// Sums.
TEST(Builders, Sum) {
  expectConstant(sum({}), 0.0);
  const ExprPtr x = variable(0);
  EXPECT_EQ(sum({x}), x);
  const ExprPtr s = sum({x, variable(1), constant(0)});
  EXPECT_EQ(s->op, Op::Add);
  EXPECT_EQ(s->args[0], x);
  expectConstant(sum({constant(1), constant(2), constant(3)}), 6.0);
  // Long sums are balanced: shallow trees with every term.
  std::vector<ExprPtr> many;
  for (int i = 0; i < 1000; ++i) many.push_back(variable(i));
  const ExprPtr total = sum(many);
  EXPECT_EQ(nodeCount(total), 1999);
  int depth = 0;
  for (ExprPtr n = total; n->op == Op::Add; n = n->args[0]) ++depth;
  EXPECT_LT(depth, 30);
}

// Constant tests.
TEST(Builders, IsConstant) {
  EXPECT_TRUE(isConstant(constant(2)));
  EXPECT_TRUE(isConstant(constant(2), 2.0));
  EXPECT_FALSE(isConstant(constant(2), 3.0));
  EXPECT_FALSE(isConstant(variable(0)));
  EXPECT_FALSE(isConstant(nullptr));
  EXPECT_FALSE(isConstant(constant(std::nan("")), std::nan("")));
}

}  // namespace
}  // namespace ergon::expr
