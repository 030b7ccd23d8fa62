// The expression arena: interning, the folding builders, and trees at the boundary.

#include "ergon/expr/graph.h"

#include <cmath>
#include <cstring>
#include <utility>

#include "ergon/base/error.h"
#include "ergon/expr/builders.h"
#include "ergon/expr/recipe_trace.h"
#include "node_alloc.h"
#include "op_math.h"

namespace ergon::expr {

// A node's hash: its 16 bytes mixed as two 64-bit words.
size_t Graph::NodeHash::operator()(const GraphNode& n) const {
  std::uint64_t w0 = 0, w1 = 0;
  static_assert(sizeof(GraphNode) == 2 * sizeof(std::uint64_t));
  std::memcpy(&w0, &n, sizeof w0);
  std::memcpy(&w1, reinterpret_cast<const char*>(&n) + sizeof w0, sizeof w1);
  std::uint64_t h = w0 * 0x9e3779b97f4a7c15ULL;
  h ^= (w1 + 0x632be59bd9b4e019ULL) * 0xbf58476d1ce4e5b9ULL;
  return static_cast<size_t>(h ^ (h >> 31));
}

// A fuller index than the library's default of 0.5: a node is 16 bytes, its bucket 8, and
// robin hood probing stays short up to 0.9-0.95 (the instructions of the lookups:
// docs/performance.md, session 16).
constexpr float kIndexLoad = 0.9F;

Graph::Graph()
    : index_(0, NodeHash{&nodes_}, NodeEqual{&nodes_}),
      draftIndex_(0, NodeHash{&nodes_}, NodeEqual{&nodes_}) {
  index_.max_load_factor(kIndexLoad);
  draftIndex_.max_load_factor(kIndexLoad);
}

void Graph::releaseIndex() {
  decltype(index_)(0, NodeHash{&nodes_}, NodeEqual{&nodes_}).swap(index_);
  index_.max_load_factor(kIndexLoad);
  decltype(draftIndex_)(0, NodeHash{&nodes_}, NodeEqual{&nodes_}).swap(draftIndex_);
  draftIndex_.max_load_factor(kIndexLoad);
  indexed_ = false;
}

// The index made again after releaseIndex(): the arena's nodes in index_, an open draft's in
// its own.
void Graph::reindex() {
  const size_t own = inDraft() ? draftBegin_ : nodes_.size();
  index_.reserve(own);
  for (size_t id = 0; id < own; ++id)
    index_.insert(static_cast<NodeId>(id));
  for (size_t id = own; id < nodes_.size(); ++id)
    draftIndex_.insert(static_cast<NodeId>(id));
  indexed_ = true;
}

// Interning: the node with this content, made once (the index made again first when it was
// released); in a draft, looked up in the arena and then among the draft's nodes.
NodeId Graph::intern(const GraphNode& n) {
  if (!indexed_) reindex();
  auto it = index_.find(n);
  if (it != index_.end()) return *it;
  if (inDraft()) {
    auto drafted = draftIndex_.find(n);
    if (drafted != draftIndex_.end()) return *drafted;
  }
  if (nodes_.size() >= kNoNode) throw InputError("expression arena full (2^32 nodes)");
  const auto id = static_cast<NodeId>(nodes_.size());
  nodes_.push_back(n);
  (inDraft() ? draftIndex_ : index_).insert(id);
  return id;
}

namespace {

// A draft's index emptied while its nodes (ids from `begin` to `end`) are still in place: a
// few nodes erased one by one (clearing walks every bucket, and the index keeps the buckets
// of the largest draft), many cleared at once.
template <class Index>
void emptyDraftIndex(Index& index, NodeId begin, size_t end) {
  if ((end - begin) * 8 < index.bucket_count()) {
    for (size_t id = begin; id < end; ++id)
      index.erase(static_cast<NodeId>(id));
    return;
  }
  index.clear();
}

}  // namespace

void Graph::beginDraft() {
  ERGON_ASSERT(!inDraft());
  draftBegin_ = static_cast<NodeId>(nodes_.size());
}

// Marks what the roots reach among the draft's nodes, then moves those down in id order
// (operands before users, so each operand is renumbered before its user is moved), and
// indexes them as the arena's own.
void Graph::commitDraft(NodeId* roots, size_t count) {
  ERGON_ASSERT(inDraft());
  const NodeId begin = draftBegin_;
  const size_t made = nodes_.size() - begin;
  constexpr NodeId kReached = 0;  // (a mark until the move gives the kept id)
  draftKept_.assign(made, kNoNode);
  draftPending_.clear();
  for (size_t k = 0; k < count; ++k)
    if (roots[k] != kNoNode && roots[k] >= begin) draftPending_.push_back(roots[k]);
  while (!draftPending_.empty()) {
    const NodeId id = draftPending_.back();
    draftPending_.pop_back();
    NodeId& mark = draftKept_[id - begin];
    if (mark != kNoNode) continue;
    mark = kReached;
    const GraphNode& n = nodes_[id];
    const NodeId operands[3] = {n.a, n.b, n.c};
    for (int k = 0; k < n.arity; ++k)
      if (operands[k] >= begin) draftPending_.push_back(operands[k]);
  }
  emptyDraftIndex(draftIndex_, begin, nodes_.size());
  NodeId next = begin;
  for (size_t k = 0; k < made; ++k) {
    if (draftKept_[k] == kNoNode) continue;
    GraphNode n = nodes_[static_cast<NodeId>(begin + k)];
    NodeId* operands[3] = {&n.a, &n.b, &n.c};
    for (int j = 0; j < n.arity; ++j)
      if (*operands[j] >= begin) *operands[j] = draftKept_[*operands[j] - begin];
    nodes_[next] = n;
    draftKept_[k] = next++;
  }
  nodes_.truncate(next);
  if (indexed_)
    for (NodeId id = begin; id < next; ++id)
      index_.insert(id);
  closeDraft(begin);
  for (size_t k = 0; k < count; ++k)
    if (roots[k] != kNoNode) roots[k] = draftMap(roots[k]);
}

void Graph::discardDraft() {
  ERGON_ASSERT(inDraft());
  const NodeId begin = draftBegin_;
  emptyDraftIndex(draftIndex_, begin, nodes_.size());
  nodes_.truncate(begin);
  draftKept_.clear();
  closeDraft(begin);
}

// (A draft index grown large, by a draft of many nodes, is freed rather than kept.)
void Graph::closeDraft(NodeId begin) {
  constexpr size_t kKeptBuckets = 4096;
  if (draftIndex_.bucket_count() > kKeptBuckets) {
    decltype(draftIndex_)(0, NodeHash{&nodes_}, NodeEqual{&nodes_}).swap(draftIndex_);
    draftIndex_.max_load_factor(kIndexLoad);
  }
  lastDraftBegin_ = begin;
  draftBegin_ = kNoNode;
  ++draftsClosed_;
  settleLeafCache();
}

NodeId Graph::leaf(Op op, int index) {
  GraphNode n;
  n.op = op;
  n.a = static_cast<std::uint32_t>(index);
  if (index >= 0 && (op == Op::Variable || op == Op::Derivative))
    return cachedLeaf(op == Op::Variable ? kVariableLeaves : kDerivativeLeaves, n.a, n);
  return intern(n);
}

// A leaf from its cache, interned (and remembered) the first time; one made in a draft is
// listed so that settleLeafCache() can follow it.
NodeId Graph::cachedLeaf(int kind, std::uint32_t key, const GraphNode& n) {
  std::vector<NodeId>& cache = leafCache_[kind];
  if (key < cache.size() && cache[key] != kNoNode) return cache[key];
  const NodeId id = intern(n);
  if (key >= cache.size()) cache.resize(size_t{key} + 1, kNoNode);
  cache[key] = id;
  if (inDraft() && id >= draftBegin_) draftLeaves_.emplace_back(kind, key);
  return id;
}

// After a draft closed: the cached leaves it made are its kept nodes' new ids, or forgotten.
void Graph::settleLeafCache() {
  for (const auto& [kind, key] : draftLeaves_) {
    NodeId& entry = leafCache_[kind][key];
    entry = draftMap(entry);
  }
  draftLeaves_.clear();
}

// Constants by bit pattern: -0 and 0 stay apart, NaN payloads too (as sameConstant does).
// Under a recipe trace each one is registered with its recipe (-1: a literal).
NodeId Graph::constant(double value) {
  return constant(value, -1);
}

int Graph::recipeOf(NodeId id) const {
  const RecipeTrace* trace = activeTrace();
  if (!trace || !isConstant(id)) return -1;
  std::uint64_t bits = 0;
  std::memcpy(&bits, &constants_[nodes_[id].a], sizeof bits);
  return trace->arenaRecipe(this, bits);
}

NodeId Graph::constant(double value, int recipe) {
  if (RecipeTrace* trace = activeTrace()) trace->interned(this, value, recipe);
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  auto it = constantIndex_.find(bits);
  std::uint32_t slot = 0;
  if (it != constantIndex_.end()) {
    slot = it->second;
  } else {
    slot = static_cast<std::uint32_t>(constants_.size());
    constants_.push_back(value);
    constantIndex_.emplace(bits, slot);
  }
  GraphNode n;
  n.op = Op::Constant;
  n.a = slot;
  return cachedLeaf(kConstantLeaves, slot, n);
}

std::uint32_t Graph::nameId(std::string_view name) {
  auto it = nameIndex_.find(std::string(name));
  if (it != nameIndex_.end()) return it->second;
  const auto id = static_cast<std::uint32_t>(names_.size());
  names_.emplace_back(name);
  nameIndex_.emplace(std::string(name), id);
  return id;
}

NodeId Graph::external(int slot, std::string_view name) {
  GraphNode n;
  n.op = Op::External;
  n.a = static_cast<std::uint32_t>(slot);
  n.b = nameId(name);
  return intern(n);
}

NodeId Graph::symbol(std::string_view name, int symbolIndex) {
  GraphNode n;
  n.op = Op::Symbol;
  n.a = nameId(name);
  n.b = static_cast<std::uint32_t>(symbolIndex);
  return intern(n);
}

const std::string& Graph::name(NodeId id) const {
  const GraphNode& n = nodes_[id];
  ERGON_ASSERT(n.op == Op::Symbol || n.op == Op::External);
  return names_[n.op == Op::Symbol ? n.a : n.b];
}

NodeId Graph::operatorNode(Op op, NodeId a, NodeId b, NodeId c, int table) {
  GraphNode n;
  n.op = op;
  n.arity = static_cast<std::uint8_t>(c != kNoNode ? 3 : b != kNoNode ? 2 : 1);
  n.a = a;
  n.b = b;
  n.c = table >= 0 ? static_cast<std::uint32_t>(table) : c;
  return intern(n);
}

// The same unknown, derivative, external or time leaf, or the same (non-constant) node: with
// interning, one test of ids.
bool Graph::sameLeaf(NodeId a, NodeId b) const {
  return a == b && !isConstant(a);
}

bool Graph::sameConstant(NodeId a, NodeId b) const {
  return a == b && isConstant(a);
}

// Under a recipe trace: a constant folded from constant operands keeps the recipe of its
// operands' (`b` kNoNode for one operand), and decisions on constants with recipes are guards.
NodeId Graph::folded(double v, Op op, NodeId a, NodeId b) {
  RecipeTrace* trace = activeTrace();
  if (!trace) return constant(v);
  const RecipeOperand ra{recipeOf(a), value(a)};
  const RecipeOperand rb = b == kNoNode ? RecipeOperand{} : RecipeOperand{recipeOf(b), value(b)};
  if (ra.recipe < 0 && rb.recipe < 0) return constant(v);
  return constant(v, trace->apply(op, ra, rb));
}

// (The constants' side of constantIs and negativeConstant: `id` is a Constant.)
bool Graph::constantEquals(NodeId id, double v) const {
  if (!activeTrace()) return value(id) == v;
  return traced::equals({value(id), recipeOf(id)}, v, "a constant compared");
}

bool Graph::constantNegative(NodeId id) const {
  if (!activeTrace()) return value(id) < 0;
  return traced::less({value(id), recipeOf(id)}, 0.0, "a negative constant term");
}

// The builders: the rules of builders.cpp, operand for operand, so that expressions come out
// alike whichever representation built them.
NodeId Graph::neg(NodeId a) {
  if (isConstant(a)) return folded(-value(a), Op::Neg, a);
  if (op(a) == Op::Neg) return arg(a, 0);
  if (op(a) == Op::Sub) return sub(arg(a, 1), arg(a, 0));
  return operatorNode(Op::Neg, a);
}

NodeId Graph::add(NodeId a, NodeId b) {
  if (isConstant(a) && isConstant(b)) return folded(value(a) + value(b), Op::Add, a, b);
  if (constantIs(b, 0.0)) return a;
  if (constantIs(a, 0.0)) return b;
  if (op(b) == Op::Neg) return sub(a, arg(b, 0));
  if (negativeConstant(b)) return operatorNode(Op::Sub, a, folded(-value(b), Op::Neg, b));
  if (op(a) == Op::Neg) return sub(b, arg(a, 0));
  return operatorNode(Op::Add, a, b);
}

NodeId Graph::sub(NodeId a, NodeId b) {
  if (isConstant(a) && isConstant(b)) return folded(value(a) - value(b), Op::Sub, a, b);
  if (sameLeaf(a, b)) return constant(0.0);
  if (constantIs(b, 0.0)) return a;
  if (constantIs(a, 0.0)) return neg(b);
  if (op(b) == Op::Neg) return add(a, arg(b, 0));
  if (negativeConstant(b)) return operatorNode(Op::Add, a, folded(-value(b), Op::Neg, b));
  if (op(a) == Op::Neg) return neg(add(arg(a, 0), b));
  return operatorNode(Op::Sub, a, b);
}

NodeId Graph::mul(NodeId a, NodeId b) {
  if (isConstant(a) && isConstant(b)) return folded(value(a) * value(b), Op::Mul, a, b);
  if (constantIs(a, 0.0) || constantIs(b, 0.0)) return constant(0.0);
  if (constantIs(a, 1.0)) return b;
  if (constantIs(b, 1.0)) return a;
  if (constantIs(a, -1.0)) return neg(b);
  if (constantIs(b, -1.0)) return neg(a);
  if (op(a) == Op::Neg && op(b) == Op::Neg) return mul(arg(a, 0), arg(b, 0));
  if (op(a) == Op::Neg) return neg(mul(arg(a, 0), b));
  if (op(b) == Op::Neg) return neg(mul(a, arg(b, 0)));
  return operatorNode(Op::Mul, a, b);
}

NodeId Graph::div(NodeId a, NodeId b) {
  if (isConstant(a) && isConstant(b)) return folded(value(a) / value(b), Op::Div, a, b);
  if (constantIs(b, 1.0)) return a;
  if (constantIs(b, -1.0)) return neg(a);
  if (constantIs(a, 0.0)) return constant(0.0);
  if (op(a) == Op::Neg && op(b) == Op::Neg) return div(arg(a, 0), arg(b, 0));
  if (op(a) == Op::Neg) return neg(div(arg(a, 0), b));
  if (op(b) == Op::Neg) return neg(div(a, arg(b, 0)));
  return operatorNode(Op::Div, a, b);
}

NodeId Graph::pow(NodeId a, NodeId b) {
  if (isConstant(a) && isConstant(b)) return folded(std::pow(value(a), value(b)), Op::Pow, a, b);
  if (constantIs(b, 1.0)) return a;
  if (constantIs(b, 0.0)) return constant(1.0);
  return operatorNode(Op::Pow, a, b);
}

// Generic construction: arithmetic through the builders above, operators whose operands are
// all constant evaluated.
NodeId Graph::make(Op op, const NodeId* args, size_t count, int table) {
  const int arity = detail::arityOf(op);
  ERGON_ASSERT(arity > 0);
  ERGON_ASSERT(static_cast<int>(count) == arity);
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
      if (isConstant(args[0])) return constantIs(args[0], 0.0) ? args[2] : args[1];
      if (args[1] == args[2] || sameConstant(args[1], args[2])) return args[1];
      return operatorNode(op, args[0], args[1], args[2]);
    case Op::Table:
    case Op::TableSlope:
      return operatorNode(op, args[0], kNoNode, kNoNode, table);
    default:
      break;
  }
  if (arity == 1 && isConstant(args[0]))
    return folded(detail::applyUnary(op, value(args[0])), op, args[0]);
  if (arity == 2 && isConstant(args[0]) && isConstant(args[1]))
    return folded(detail::applyBinary(op, value(args[0]), value(args[1])), op, args[0], args[1]);
  return operatorNode(op, args[0], arity > 1 ? args[1] : kNoNode, arity > 2 ? args[2] : kNoNode);
}

// Left to right for short runs, halved beyond (builders.cpp's sumRange).
NodeId Graph::sumRange(const std::vector<NodeId>& terms, size_t first, size_t last) {
  constexpr size_t kChain = 16;
  if (last - first <= kChain) {
    NodeId total = terms[first];
    for (size_t i = first + 1; i < last; ++i)
      total = add(total, terms[i]);
    return total;
  }
  const size_t middle = first + (last - first + 1) / 2;
  return add(sumRange(terms, first, middle), sumRange(terms, middle, last));
}

NodeId Graph::sum(const std::vector<NodeId>& terms) {
  if (terms.empty()) return constant(0.0);
  return sumRange(terms, 0, terms.size());
}

// A tree into the graph: post-order on an explicit stack; operands' ids wait on results_.
// Only shared nodes are remembered (a node with one owner is met once).
NodeId TreeImporter::node(const ExprPtr& e) {
  stack_.assign(1, {e.get(), false});
  results_.clear();
  if (!shared_.empty()) shared_.clear();
  while (!stack_.empty()) {
    auto [n, expanded] = stack_.back();
    const bool shared = n->references.load(std::memory_order_relaxed) > 1;
    if (shared) {
      auto it = shared_.find(n);
      if (it != shared_.end()) {
        stack_.pop_back();
        results_.push_back(it->second);
        continue;
      }
    }
    if (!expanded && !n->args.empty()) {
      stack_.back().second = true;
      // Pushed right to left so that operands are imported (and their ids wait) in order.
      for (size_t k = n->args.size(); k-- > 0;)
        stack_.emplace_back(n->args[k].get(), false);
      continue;
    }
    stack_.pop_back();
    Graph& g = graph_;
    NodeId id = kNoNode;
    switch (n->op) {
      case Op::Constant: {
        const RecipeTrace* trace = activeTrace();
        id = g.constant(n->value, trace ? trace->recipeOf(n) : -1);
        break;
      }
      case Op::Symbol:
        id = g.symbol(n->name, n->symbolIndex);
        break;
      case Op::Variable:
        id = g.variable(n->index);
        break;
      case Op::Derivative:
        id = g.derivative(n->index);
        break;
      case Op::Time:
        id = g.time();
        break;
      case Op::External:
        id = g.external(n->index, n->name);
        break;
      default: {
        const size_t count = n->args.size();
        NodeId ids[3] = {kNoNode, kNoNode, kNoNode};
        for (size_t k = 0; k < count; ++k)
          ids[k] = results_[results_.size() - count + k];
        results_.resize(results_.size() - count);
        const bool table = n->op == Op::Table || n->op == Op::TableSlope;
        id = g.operatorNode(n->op, ids[0], ids[1], ids[2], table ? n->index : -1);
      }
    }
    if (shared) shared_.emplace(n, id);
    results_.push_back(id);
  }
  return results_.back();
}

// A graph node into a tree: post-order, each node made once per exporter.
ExprPtr TreeExporter::tree(NodeId root) {
  std::vector<std::pair<NodeId, bool>> stack{{root, false}};
  while (!stack.empty()) {
    auto& [id, expanded] = stack.back();
    if (made_.count(id)) {
      stack.pop_back();
      continue;
    }
    const int arity = graph_.arity(id);
    if (!expanded && arity > 0) {
      expanded = true;
      const NodeId self = id;
      for (int k = 0; k < arity; ++k)
        if (!made_.count(graph_.arg(self, k))) stack.emplace_back(graph_.arg(self, k), false);
      continue;
    }
    const NodeId done = id;
    stack.pop_back();
    ExprPtr t;
    switch (graph_.op(done)) {
      case Op::Constant:
        t = constant(graph_.value(done));
        if (RecipeTrace* trace = activeTrace()) trace->tag(t, graph_.recipeOf(done));
        break;
      case Op::Symbol:
        t = symbol(graph_.name(done), graph_.index(done));
        break;
      case Op::Variable:
        t = variable(graph_.index(done));
        break;
      case Op::Derivative:
        t = derivative(graph_.index(done));
        break;
      case Op::Time:
        t = timeNode();
        break;
      case Op::External:
        t = external(graph_.index(done), graph_.name(done));
        break;
      default: {
        // As the graph has it, without folding again.
        auto n = detail::newNode();
        n->op = graph_.op(done);
        n->index = graph_.index(done);
        for (int k = 0; k < arity; ++k)
          n->args.push_back(made_.at(graph_.arg(done, k)));
        t = std::move(n);
      }
    }
    made_.emplace(done, std::move(t));
  }
  return made_.at(root);
}

}  // namespace ergon::expr
