// The operands stored in a node (a small vector of at most three non-null operands) and the
// counted pointer that holds nodes.

#include "ergon/expr/node.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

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

// Copies count, moves hand over, reset and assignment release; equality is identity.
TEST(ExprPtr, CountsReferencesLikeASharedPointer) {
  ExprPtr none;
  EXPECT_FALSE(none);
  EXPECT_EQ(none, nullptr);
  EXPECT_EQ(none.use_count(), 0);
  ExprPtr a = variable(3);
  EXPECT_EQ(a.use_count(), 1);
  {
    ExprPtr b = a;
    EXPECT_EQ(a.use_count(), 2);
    EXPECT_EQ(b, a);
    ExprPtr c = std::move(b);
    EXPECT_EQ(b, nullptr);
    EXPECT_EQ(a.use_count(), 2);
    const ExprPtr& same = c;
    c = same;  // self-assignment keeps the count
    EXPECT_EQ(a.use_count(), 2);
    c = variable(3);  // an equal node, not the same one
    EXPECT_NE(c, a);
    EXPECT_EQ(a.use_count(), 1);
  }
  ExprPtr sum = add(a, timeNode());
  EXPECT_EQ(a.use_count(), 2);
  sum.reset();
  EXPECT_EQ(a.use_count(), 1);
  EXPECT_EQ(a->index, 3);
  EXPECT_EQ((*a).op, Op::Variable);
}

// A chain a million operators deep is freed by a loop, not by recursion (which would overflow
// the stack), and shared operands survive the parents that die.
TEST(ExprPtr, DeepTreesAreFreedWithoutRecursion) {
  ExprPtr leaf = variable(0);
  ExprPtr chain = leaf;
  for (int k = 0; k < 1000000; ++k) chain = make(Op::Sin, {chain});
  EXPECT_EQ(leaf.use_count(), 2);
  chain.reset();
  EXPECT_EQ(leaf.use_count(), 1);
  EXPECT_EQ(leaf->op, Op::Variable);
}

// Threads copying and dropping references to the same nodes keep the counts exact.
TEST(ExprPtr, CountsStayExactAcrossThreads) {
  ExprPtr shared = add(variable(0), variable(1));
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([shared] {
      for (int k = 0; k < 20000; ++k) {
        ExprPtr copy = shared;
        ExprPtr parent = mul(copy, constant(2.0));
      }
    });
  for (auto& th : threads) th.join();
  EXPECT_EQ(shared.use_count(), 1);
  EXPECT_EQ(shared->args.size(), 2u);
}

}  // namespace
}  // namespace ergon::expr
