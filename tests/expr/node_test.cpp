// The operands stored in a node: a small vector of at most three non-null operands.

#include "ergon/expr/node.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "ergon/expr/builders.h"

namespace ergon::expr {
namespace {

TEST(Operands, ReadLikeASmallVector) {
  Operands ops;
  EXPECT_TRUE(ops.empty());
  EXPECT_EQ(ops.size(), 0u);
  EXPECT_EQ(ops.begin(), ops.end());
  ExprPtr a = variable(0), b = variable(1), c = timeNode();
  ops.push_back(a);
  ops.push_back(b);
  EXPECT_FALSE(ops.empty());
  EXPECT_EQ(ops.size(), 2u);
  EXPECT_EQ(ops[0], a);
  EXPECT_EQ(ops.at(1), b);
  EXPECT_EQ(ops.back(), b);
  EXPECT_THROW(static_cast<void>(ops.at(2)), std::out_of_range);
  ops.push_back(c);
  EXPECT_EQ(ops.size(), 3u);
  const ExprPtr expected[] = {a, b, c};
  size_t seen = 0;
  for (const ExprPtr& op : ops) EXPECT_EQ(op, expected[seen++]);
  EXPECT_EQ(seen, 3u);
}

TEST(Operands, RefuseAFourthOrANullOperand) {
  Operands ops;
  EXPECT_THROW(ops.push_back(nullptr), std::invalid_argument);
  EXPECT_TRUE(ops.empty());
  for (int k = 0; k < 3; ++k) ops.push_back(constant(k));
  EXPECT_THROW(ops.push_back(constant(3)), std::length_error);
  EXPECT_EQ(ops.size(), 3u);
}

// Builders fill them: if() takes three, a sum two, a leaf none.
TEST(Operands, AsTheBuildersFillThem) {
  ExprPtr x = variable(0), y = variable(1);
  EXPECT_TRUE(x->args.empty());
  EXPECT_EQ(add(x, y)->args.size(), 2u);
  ExprPtr choice = make(Op::If, {x, y, timeNode()});
  ASSERT_EQ(choice->args.size(), 3u);
  EXPECT_EQ(choice->args[1], y);
}

}  // namespace
}  // namespace ergon::expr
