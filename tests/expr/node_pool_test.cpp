// The node pool: blocks are distinct and aligned, and nodes may be made, shared and released
// on different threads, including threads that end while others still hold their nodes.

#include "node_pool.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <thread>
#include <vector>

#include "ergon/expr/builders.h"
#include "ergon/expr/evaluate.h"

namespace ex = ergon::expr;

// Blocks handed out at once never overlap, are aligned for any node, and come back for reuse.
TEST(NodePool, BlocksAreDistinctAlignedAndReused) {
  std::vector<void*> blocks;
  std::set<std::uintptr_t> starts;
  for (int k = 0; k < 5000; ++k) {
    void* b = ex::detail::allocateNodeBlock();
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(b) % alignof(std::max_align_t), 0u);
    starts.insert(reinterpret_cast<std::uintptr_t>(b));
    blocks.push_back(b);
  }
  ASSERT_EQ(starts.size(), blocks.size());
  for (auto it = std::next(starts.begin()); it != starts.end(); ++it)
    ASSERT_GE(*it - *std::prev(it), ex::detail::kNodeBlockSize) << "blocks overlap";
  void* last = blocks.back();
  for (void* b : blocks) ex::detail::releaseNodeBlock(b);
  // The last block released is the first handed out again (this thread's list is a stack).
  void* again = ex::detail::allocateNodeBlock();
  if (ex::detail::kNodePool) {
    EXPECT_EQ(again, last);
  }
  ex::detail::releaseNodeBlock(again);
}

// Sum of x_k for k = 1..n built as a chain, evaluated at y[k] = k.
static ex::ExprPtr chainSum(int n) {
  ex::ExprPtr s = ex::variable(0);
  for (int k = 1; k < n; ++k) s = ex::add(s, ex::variable(k));
  return s;
}

// Trees made on threads that have ended stay intact; releasing them on this thread and
// making new ones reuses the memory without disturbing trees still alive.
TEST(NodePool, NodesOutliveTheThreadsThatMadeThem) {
  std::vector<double> y(200);
  for (size_t k = 0; k < y.size(); ++k) y[k] = static_cast<double>(k);
  ex::EvalContext ctx;
  ctx.y = y.data();

  std::vector<ex::ExprPtr> made(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&made, t] { made[static_cast<size_t>(t)] = chainSum(50 + 50 * t); });
  for (auto& th : threads) th.join();
  for (int t = 0; t < 4; ++t) {
    const int n = 50 + 50 * t;
    EXPECT_EQ(ex::evaluate(made[static_cast<size_t>(t)], ctx), n * (n - 1) / 2.0);
  }

  // Share one tree with a thread that extends and drops it, then ends.
  ex::ExprPtr shared = made[3];
  std::thread([shared] {
    ex::ExprPtr extended = ex::mul(shared, ex::constant(2.0));
    ex::ExprPtr dropped = chainSum(120);
  }).join();
  made[0].reset();
  made[2].reset();
  ex::ExprPtr fresh = chainSum(150);
  EXPECT_EQ(ex::evaluate(fresh, ctx), 150 * 149 / 2.0);
  EXPECT_EQ(ex::evaluate(made[1], ctx), 100 * 99 / 2.0);
  EXPECT_EQ(ex::evaluate(shared, ctx), 200 * 199 / 2.0);
}
