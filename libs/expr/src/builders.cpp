// Expression builders with constant folding.

#include "ergon/expr/builders.h"

#include <cstring>
#include <initializer_list>
#include <unordered_set>
#include <utility>
#include <vector>

#include "ergon/base/error.h"
#include "ergon/expr/recipe_trace.h"
#include "node_alloc.h"
#include "op_math.h"

namespace ergon::expr {

// Iterative teardown: freeing a node drops its operands' counts directly, and the operands
// that reach zero wait in a queue instead of being freed by recursion.
namespace detail {

namespace {

// Nodes whose last reference has gone, waiting to be freed: a stack that lives on the call
// stack for the usual small trees (no allocation) and spills to the heap only for large ones.
class ReleaseQueue {
 public:
  void push(const Node* n) {
    if (size_ < kInline)
      inline_[size_++] = n;
    else
      spill_.push_back(n);
  }
  bool empty() const { return size_ == 0 && spill_.empty(); }
  const Node* pop() {
    if (!spill_.empty()) {
      const Node* n = spill_.back();
      spill_.pop_back();
      return n;
    }
    return inline_[--size_];
  }

 private:
  static constexpr size_t kInline = 64;
  const Node* inline_[kInline];
  size_t size_ = 0;
  std::vector<const Node*> spill_;
};

}  // namespace

// A loop instead of recursion: each freed node hands the operands it held last to the queue.
void destroyNode(const Node* node) noexcept {
  ReleaseQueue queue;
  queue.push(node);
  while (!queue.empty()) {
    Node* n = const_cast<Node*>(queue.pop());
    for (ExprPtr& a : n->args) {
      const Node* operand = a.detach();
      if (operand->references.fetch_sub(1, std::memory_order_acq_rel) == 1) queue.push(operand);
    }
    n->~Node();
    releaseNodeBlock(n);
  }
}

}  // namespace detail

namespace {

// A fresh operator node with the given operands.
ExprPtr node(Op op, const ExprPtr* args, size_t count, int index) {
  auto n = detail::newNode();
  n->op = op;
  n->index = index;
  for (size_t k = 0; k < count; ++k)
    n->args.push_back(args[k]);
  return n;
}
ExprPtr node(Op op, std::initializer_list<ExprPtr> args) {
  return node(op, args.begin(), args.size(), -1);
}

// Bit-identical constants (distinguishes -0 from 0, keeps NaN payloads apart); under a
// recipe trace, the decision is a guard when either constant has a recipe.
bool sameConstant(const ExprPtr& a, const ExprPtr& b) {
  if (!isConstant(a) || !isConstant(b)) return false;
  const bool same = std::memcmp(&a->value, &b->value, sizeof(double)) == 0;
  if (RecipeTrace* trace = activeTrace()) {
    const RecipeOperand ra = traced::operandOf(*trace, a), rb = traced::operandOf(*trace, b);
    if (ra.recipe >= 0 || rb.recipe >= 0)
      trace->guard(ra, GuardTest::SameBits, rb, same, "if() with equal branches");
  }
  return same;
}

// A constant folded from constant operands (`b` null for one operand): under a recipe trace
// it keeps the recipe `op` of its operands' recipes when one has a recipe.
ExprPtr folded(double value, Op op, const ExprPtr& a, const ExprPtr* b = nullptr) {
  ExprPtr c = constant(value);
  if (RecipeTrace* trace = activeTrace()) {
    const RecipeOperand ra = traced::operandOf(*trace, a);
    const RecipeOperand rb = b ? traced::operandOf(*trace, *b) : RecipeOperand{};
    if (ra.recipe >= 0 || rb.recipe >= 0) trace->tag(c, trace->apply(op, ra, rb));
  }
  return c;
}

// A negative constant (the builders turn + into -), a guard under a trace.
bool negativeConstant(const ExprPtr& e) {
  if (!isConstant(e)) return false;
  RecipeTrace* trace = activeTrace();
  if (!trace) return e->value < 0;
  return traced::less({e->value, trace->recipeOf(e.get())}, 0.0, "a negative constant term");
}

}  // namespace

// Leaves.
ExprPtr constant(double value) {
  auto n = detail::newNode();
  n->op = Op::Constant;
  n->value = value;
  return n;
}

ExprPtr symbol(const std::string& name, int symbolIndex) {
  auto n = detail::newNode();
  n->op = Op::Symbol;
  n->name = name;
  n->symbolIndex = symbolIndex;
  return n;
}

ExprPtr variable(int index) {
  auto n = detail::newNode();
  n->op = Op::Variable;
  n->index = index;
  return n;
}

ExprPtr derivative(int index) {
  auto n = detail::newNode();
  n->op = Op::Derivative;
  n->index = index;
  return n;
}

ExprPtr timeNode() {
  auto n = detail::newNode();
  n->op = Op::Time;
  return n;
}

ExprPtr external(int index, const std::string& name) {
  auto n = detail::newNode();
  n->op = Op::External;
  n->index = index;
  n->name = name;
  return n;
}

ExprPtr heldRelation(int index) {
  auto n = detail::newNode();
  n->op = Op::Held;
  n->index = index;
  return n;
}

// Walks the DAG once: shared operator nodes are expanded a single time (leaves and nodes
// with one owner, which a walk meets once, need no record).
bool usesExternal(const ExprPtr& e, int first, int count) {
  std::vector<const ExprPtr*> pending;
  std::unordered_set<const Node*> seen;
  if (e) pending.push_back(&e);
  while (!pending.empty()) {
    const ExprPtr& n = *pending.back();
    pending.pop_back();
    if (n->op == Op::External && (count <= 0 || (n->index >= first && n->index < first + count)))
      return true;
    if (n->args.empty() || (n.use_count() > 1 && !seen.insert(n.get()).second)) continue;
    for (const auto& a : n->args)
      pending.push_back(&a);
  }
  return false;
}

// Predicates.
bool isConstant(const ExprPtr& e) {
  return e && e->op == Op::Constant;
}

const ExprPtr& LeafCache::leaf(std::vector<ExprPtr>& leaves, int index, bool isDerivative) {
  if (static_cast<size_t>(index) >= leaves.size()) leaves.resize(static_cast<size_t>(index) + 1);
  ExprPtr& made = leaves[static_cast<size_t>(index)];
  if (!made) made = isDerivative ? expr::derivative(index) : expr::variable(index);
  return made;
}

// Under a recipe trace the comparison of a constant with a recipe is a guard.
bool isConstant(const ExprPtr& e, double value) {
  if (!isConstant(e)) return false;
  RecipeTrace* trace = activeTrace();
  if (!trace) return e->value == value;
  return traced::equals({e->value, trace->recipeOf(e.get())}, value, "a constant compared");
}

// Arithmetic with folding of constants and neutral operands.
// Negations are pulled outward (exact in IEEE arithmetic): x*-1 = -x, a + -b = a - b, ...
ExprPtr neg(const ExprPtr& a) {
  if (isConstant(a)) return folded(-a->value, Op::Neg, a);
  if (a->op == Op::Neg) return a->args[0];
  if (a->op == Op::Sub) return sub(a->args[1], a->args[0]);
  return node(Op::Neg, {a});
}

ExprPtr add(const ExprPtr& a, const ExprPtr& b) {
  if (isConstant(a) && isConstant(b)) return folded(a->value + b->value, Op::Add, a, &b);
  if (isConstant(b, 0.0)) return a;
  if (isConstant(a, 0.0)) return b;
  if (b->op == Op::Neg) return sub(a, b->args[0]);
  if (negativeConstant(b)) return node(Op::Sub, {a, folded(-b->value, Op::Neg, b)});
  if (a->op == Op::Neg) return sub(b, a->args[0]);
  return node(Op::Add, {a, b});
}

// The same unknown, derivative or time leaf (or the very same node).
static bool sameLeaf(const ExprPtr& a, const ExprPtr& b) {
  if (a == b) return a->op != Op::Constant;
  if (a->op != b->op) return false;
  if (a->op == Op::Variable || a->op == Op::Derivative || a->op == Op::External)
    return a->index == b->index;
  return a->op == Op::Time;
}

ExprPtr sub(const ExprPtr& a, const ExprPtr& b) {
  if (isConstant(a) && isConstant(b)) return folded(a->value - b->value, Op::Sub, a, &b);
  if (sameLeaf(a, b)) return constant(0.0);
  if (isConstant(b, 0.0)) return a;
  if (isConstant(a, 0.0)) return neg(b);
  if (b->op == Op::Neg) return add(a, b->args[0]);
  if (negativeConstant(b)) return node(Op::Add, {a, folded(-b->value, Op::Neg, b)});
  if (a->op == Op::Neg) return neg(add(a->args[0], b));
  return node(Op::Sub, {a, b});
}

ExprPtr mul(const ExprPtr& a, const ExprPtr& b) {
  if (isConstant(a) && isConstant(b)) return folded(a->value * b->value, Op::Mul, a, &b);
  if (isConstant(a, 0.0) || isConstant(b, 0.0)) return constant(0.0);
  if (isConstant(a, 1.0)) return b;
  if (isConstant(b, 1.0)) return a;
  if (isConstant(a, -1.0)) return neg(b);
  if (isConstant(b, -1.0)) return neg(a);
  if (a->op == Op::Neg && b->op == Op::Neg) return mul(a->args[0], b->args[0]);
  if (a->op == Op::Neg) return neg(mul(a->args[0], b));
  if (b->op == Op::Neg) return neg(mul(a, b->args[0]));
  return node(Op::Mul, {a, b});
}

ExprPtr div(const ExprPtr& a, const ExprPtr& b) {
  if (isConstant(a) && isConstant(b)) return folded(a->value / b->value, Op::Div, a, &b);
  if (isConstant(b, 1.0)) return a;
  if (isConstant(b, -1.0)) return neg(a);
  if (isConstant(a, 0.0)) return constant(0.0);
  if (a->op == Op::Neg && b->op == Op::Neg) return div(a->args[0], b->args[0]);
  if (a->op == Op::Neg) return neg(div(a->args[0], b));
  if (b->op == Op::Neg) return neg(div(a, b->args[0]));
  return node(Op::Div, {a, b});
}

ExprPtr pow(const ExprPtr& a, const ExprPtr& b) {
  if (isConstant(a) && isConstant(b)) return folded(std::pow(a->value, b->value), Op::Pow, a, &b);
  if (isConstant(b, 1.0)) return a;
  if (isConstant(b, 0.0)) return constant(1.0);
  return node(Op::Pow, {a, b});
}

// Generic construction: checks the operand count, routes arithmetic through the builders
// above and evaluates operators whose operands are all constant.
ExprPtr make(Op op, std::vector<ExprPtr> args, int index) {
  return detail::make(op, args.data(), args.size(), index);
}

namespace detail {

ExprPtr make(Op op, const ExprPtr* args, size_t count, int index) {
  const int arity = arityOf(op);
  ERGON_ASSERT(arity > 0);
  ERGON_ASSERT(static_cast<int>(count) == arity);
  for (size_t k = 0; k < count; ++k)
    ERGON_ASSERT(args[k] != nullptr);
  switch (op) {
    case Op::Neg:
      return neg(args[0]);
    case Op::Add:
      return add(args[0], args[1]);
    case Op::Sub:
      return sub(args[0], args[1]);
    case Op::Mul:
      return mul(args[0], args[1]);
    case Op::Div:
      return div(args[0], args[1]);
    case Op::Pow:
      return pow(args[0], args[1]);
    case Op::If:
      if (isConstant(args[0])) return isConstant(args[0], 0.0) ? args[2] : args[1];
      if (args[1] == args[2] || sameConstant(args[1], args[2])) return args[1];
      return node(op, args, count, index);
    case Op::Table:
    case Op::TableSlope:
      return node(op, args, count, index);
    default:
      break;
  }
  if (arity == 1 && isConstant(args[0])) return folded(applyUnary(op, args[0]->value), op, args[0]);
  if (arity == 2 && isConstant(args[0]) && isConstant(args[1]))
    return folded(applyBinary(op, args[0]->value, args[1]->value), op, args[0], &args[1]);
  return node(op, args, count, index);
}

}  // namespace detail

// Sum of terms[first, last): left to right for short runs (readable, conventional order),
// halved recursively beyond, so that long generated sums stay shallow trees.
namespace {

ExprPtr sumRange(const std::vector<ExprPtr>& terms, size_t first, size_t last) {
  constexpr size_t kChain = 16;
  if (last - first <= kChain) {
    ExprPtr total = terms[first];
    for (size_t i = first + 1; i < last; ++i)
      total = add(total, terms[i]);
    return total;
  }
  const size_t middle = first + (last - first + 1) / 2;
  return add(sumRange(terms, first, middle), sumRange(terms, middle, last));
}

}  // namespace

ExprPtr sum(const std::vector<ExprPtr>& terms) {
  if (terms.empty()) return constant(0.0);
  return sumRange(terms, 0, terms.size());
}

}  // namespace ergon::expr
