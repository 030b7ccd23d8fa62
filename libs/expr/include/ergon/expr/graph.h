#pragma once
// The expression arena of one model: compact nodes with 32-bit ids, hash-consed so that a
// subexpression built twice is one node, constants in a table of their own. Nodes are never
// freed one by one; the arena goes as a whole. Builders fold as the tree builders of
// builders.h do (the same rules, so that an expression prints the same either way).

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <tsl/robin_map.h>
#include <tsl/robin_set.h>

#include "ergon/expr/node.h"

namespace ergon::expr {

/// A node of a Graph, by position in its arena.
using NodeId = std::uint32_t;
/// No node (an absent operand, a kept unknown's missing definition).
inline constexpr NodeId kNoNode = 0xffffffffU;

/// One node in 16 bytes. Leaves keep their payload in `a` (and `b`): Constant, the index of
/// its value in the constant table; Variable and Derivative, the unknown's index; External,
/// its slot (a) and name id (b); Symbol, its name id (a) and 1-based index (b, 0 when
/// absent); Time, nothing. Operators keep their operands in a, b, c (kNoNode when absent);
/// Table and TableSlope their table id in c.
struct GraphNode {
  Op op = Op::Constant;
  std::uint8_t arity = 0;  ///< operands (0 for leaves)
  std::uint16_t unused = 0;
  std::uint32_t a = kNoNode, b = kNoNode, c = kNoNode;
  bool operator==(const GraphNode& o) const {
    return op == o.op && arity == o.arity && a == o.a && b == o.b && c == o.c;
  }
};
static_assert(sizeof(GraphNode) == 16, "a graph node is 16 bytes");

/// A hash for node ids and node addresses as keys of hash maps. (The standard hash of an
/// integer or a pointer is the value itself; ids and addresses come in clustered runs, which
/// makes the long probe sequences of open addressing. This one mixes the bits.)
struct MixHash {
  size_t operator()(std::uint64_t x) const {
    x ^= x >> 33;
    x *= 0xff51afd7ed558ccdULL;
    x ^= x >> 33;
    return static_cast<size_t>(x);
  }
  size_t operator()(const void* p) const { return (*this)(reinterpret_cast<std::uintptr_t>(p)); }
};

/// Values in blocks of fixed size, indexed by node id: appending never moves the values
/// already there (no doubling copy of the whole table at its peak), and the table holds what
/// it holds to within one block.
template <class T>
class BlockTable {
 public:
  const T& operator[](NodeId id) const { return blocks_[id >> kShift][id & kMask]; }
  T& operator[](NodeId id) { return blocks_[id >> kShift][id & kMask]; }
  size_t size() const { return size_; }
  void push_back(const T& value) {
    if ((size_ & kMask) == 0) blocks_.push_back(std::make_unique<T[]>(kBlock));
    blocks_.back()[size_ & kMask] = value;
    ++size_;
  }
  /// Grows to `n` entries, the new ones `fill` (never shrinks).
  void growTo(size_t n, const T& fill) {
    while (size_ < n)
      push_back(fill);
  }
  /// Drops the entries from `n` on, and the blocks they leave empty.
  void truncate(size_t n) {
    if (n >= size_) return;
    size_ = n;
    blocks_.resize((n + kMask) >> kShift);
  }
  /// Frees everything.
  void clear() {
    blocks_ = {};
    size_ = 0;
  }

 private:
  static constexpr int kShift = 14;  // 16384 entries a block (256 kB of nodes)
  static constexpr size_t kBlock = size_t{1} << kShift;
  static constexpr size_t kMask = kBlock - 1;
  std::vector<std::unique_ptr<T[]>> blocks_;
  size_t size_ = 0;
};

/// The nodes of a graph.
using NodeTable = BlockTable<GraphNode>;

class Graph {
 public:
  Graph();
  Graph(const Graph&) = delete;
  Graph& operator=(const Graph&) = delete;
  // (Not movable either: the node index refers to the node table by address. Hold a graph
  // by pointer to pass it on.)
  Graph(Graph&&) = delete;
  Graph& operator=(Graph&&) = delete;

  // Leaves (each distinct leaf is one node).
  NodeId constant(double value);
  /// A constant with its recipe under a recipe trace (recipe_trace.h; -1: a literal).
  NodeId constant(double value, int recipe);
  /// The recipe of a constant under the active recipe trace (-1: none, or no trace).
  int recipeOf(NodeId id) const;
  NodeId variable(int index) {
    const NodeId known = knownLeaf(kVariableLeaves, index);
    return known != kNoNode ? known : leaf(Op::Variable, index);
  }
  NodeId derivative(int index) {
    const NodeId known = knownLeaf(kDerivativeLeaves, index);
    return known != kNoNode ? known : leaf(Op::Derivative, index);
  }
  NodeId time() { return leaf(Op::Time, -1); }
  NodeId external(int slot, std::string_view name);
  NodeId symbol(std::string_view name, int symbolIndex = 0);

  // Arithmetic with the folding of builders.h.
  NodeId neg(NodeId a);
  NodeId add(NodeId a, NodeId b);
  NodeId sub(NodeId a, NodeId b);
  NodeId mul(NodeId a, NodeId b);
  NodeId div(NodeId a, NodeId b);
  NodeId pow(NodeId a, NodeId b);
  /// Any operator or function node (`count` operands), folded to a constant when every
  /// operand is constant; `table` is the table id of Table and TableSlope.
  NodeId make(Op op, const NodeId* args, size_t count, int table = -1);
  /// Sum of terms, as builders.h's sum() shapes it (empty: 0).
  NodeId sum(const std::vector<NodeId>& terms);

  // Reading.
  const GraphNode& node(NodeId id) const { return nodes_[id]; }
  Op op(NodeId id) const { return nodes_[id].op; }
  int arity(NodeId id) const { return nodes_[id].arity; }
  /// Operand k (0-based) of an operator.
  NodeId arg(NodeId id, int k) const {
    const GraphNode& n = nodes_[id];
    return k == 0 ? n.a : k == 1 ? n.b : n.c;
  }
  bool isLeaf(NodeId id) const { return nodes_[id].arity == 0; }
  bool isConstant(NodeId id) const { return nodes_[id].op == Op::Constant; }
  bool isConstant(NodeId id, double value) const {
    return isConstant(id) && constants_[nodes_[id].a] == value;
  }
  /// The value of a Constant.
  double value(NodeId id) const { return constants_[nodes_[id].a]; }
  /// The same, by reference into the constant table (stable until the next constant is made).
  const double& constantValue(NodeId id) const { return constants_[nodes_[id].a]; }
  /// The unknown of a Variable or Derivative, the slot of an External, the table of a Table
  /// or TableSlope, the 1-based index of a Symbol; -1 otherwise.
  int index(NodeId id) const {
    const GraphNode& n = nodes_[id];
    switch (n.op) {
      case Op::Variable:
      case Op::Derivative:
      case Op::External:
        return static_cast<int>(n.a);
      case Op::Symbol:
        return static_cast<int>(n.b);
      case Op::Table:
      case Op::TableSlope:
        return static_cast<int>(n.c);
      default:
        return -1;
    }
  }
  /// The name of a Symbol or External.
  const std::string& name(NodeId id) const;

  /// Nodes in the arena (with a draft's, while there is one).
  size_t size() const { return nodes_.size(); }
  /// Frees the index that finds a node by its content (half the arena's memory), when the
  /// nodes that will be made are made: the nodes stay as they are; a node made afterwards
  /// indexes the arena again first.
  void releaseIndex();

  // Drafts: nodes made for one rewrite whose intermediate results are not wanted (a
  // substitution then folded, a definition tried and refused). While a draft is open, new
  // nodes are made after the arena's (ids from draftBegin()), indexed apart, and found as
  // usual; the arena's own nodes do not change. commitDraft keeps the draft nodes that the
  // given roots reach, moved down in the order they were made (so every node still follows
  // its operands), and drops the rest; discardDraft drops them all. Ids of dropped nodes,
  // and draft ids of kept ones, mean nothing afterwards: draftMap() tells what each became.
  // Drafts do not nest.
  /// Opens a draft.
  void beginDraft();
  bool inDraft() const { return draftBegin_ != kNoNode; }
  /// The first id of the open draft (kNoNode: none), of the last closed one.
  NodeId draftBegin() const { return draftBegin_; }
  NodeId lastDraftBegin() const { return lastDraftBegin_; }
  /// Keeps what `roots` reach (each root replaced by its kept id) and closes the draft.
  void commitDraft(NodeId* roots, size_t count);
  NodeId commitDraft(NodeId root) {
    commitDraft(&root, 1);
    return root;
  }
  /// Drops the draft's nodes and closes it.
  void discardDraft();
  /// What node `id` became when the last draft closed: itself when it was made before the
  /// draft, the kept node, or kNoNode when dropped.
  NodeId draftMap(NodeId id) const {
    if (id < lastDraftBegin_) return id;
    const size_t k = id - lastDraftBegin_;
    return k < draftKept_.size() ? draftKept_[k] : kNoNode;
  }
  /// Drafts closed so far (a memo by node id that outlives a draft checks it).
  std::uint64_t draftsClosed() const { return draftsClosed_; }

 private:
  friend class TreeImporter;
  NodeId leaf(Op op, int index);
  NodeId intern(const GraphNode& n);
  NodeId cachedLeaf(int kind, std::uint32_t key, const GraphNode& n);
  /// The cached leaf of that kind and index, kNoNode when not made yet.
  NodeId knownLeaf(int kind, int index) const {
    const std::vector<NodeId>& cache = leafCache_[kind];
    return index >= 0 && static_cast<size_t>(index) < cache.size()
               ? cache[static_cast<size_t>(index)]
               : kNoNode;
  }
  void settleLeafCache();
  void reindex();
  void closeDraft(NodeId begin);
  NodeId operatorNode(Op op, NodeId a, NodeId b = kNoNode, NodeId c = kNoNode, int table = -1);
  bool sameLeaf(NodeId a, NodeId b) const;
  bool sameConstant(NodeId a, NodeId b) const;
  // Folding under a recipe trace (graph.cpp): a folded constant with its recipe, and the
  // builders' decisions on constants recorded as guards.
  NodeId folded(double v, Op op, NodeId a, NodeId b = kNoNode);
  // Whether an operand is the constant v, or a negative constant: inline for the usual
  // operand, which is no constant; a constant's test (traced or not) in graph.cpp.
  bool constantIs(NodeId id, double v) const { return isConstant(id) && constantEquals(id, v); }
  bool negativeConstant(NodeId id) const { return isConstant(id) && constantNegative(id); }
  bool constantEquals(NodeId id, double v) const;
  bool constantNegative(NodeId id) const;
  NodeId sumRange(const std::vector<NodeId>& terms, size_t first, size_t last);
  std::uint32_t nameId(std::string_view name);

  // Hashing of nodes by content, looked up by id (the set stores ids only).
  struct NodeHash {
    using is_transparent = void;
    const NodeTable* nodes;
    size_t operator()(const GraphNode& n) const;
    size_t operator()(NodeId id) const { return (*this)((*nodes)[id]); }
  };
  struct NodeEqual {
    using is_transparent = void;
    const NodeTable* nodes;
    bool operator()(NodeId x, NodeId y) const { return x == y; }
    bool operator()(const GraphNode& n, NodeId id) const { return n == (*nodes)[id]; }
    bool operator()(NodeId id, const GraphNode& n) const { return n == (*nodes)[id]; }
  };

  NodeTable nodes_;
  std::vector<double> constants_;
  std::vector<std::string> names_;
  // (Ids only, hashes not stored: a rehash computes them again from the nodes. 8 bytes a
  // bucket.)
  tsl::robin_set<NodeId, NodeHash, NodeEqual> index_;
  bool indexed_ = true;  ///< false after releaseIndex() until the next node is made
  // The open draft: its first id (kNoNode: none) and its own index; of the last closed
  // one, its first id and what each of its nodes became (kNoNode: dropped).
  NodeId draftBegin_ = kNoNode;
  tsl::robin_set<NodeId, NodeHash, NodeEqual> draftIndex_;
  NodeId lastDraftBegin_ = kNoNode;
  std::vector<NodeId> draftKept_;
  std::vector<NodeId> draftPending_;  ///< scratch of commitDraft()
  std::uint64_t draftsClosed_ = 0;
  tsl::robin_map<std::uint64_t, std::uint32_t, MixHash> constantIndex_;  ///< by bit pattern
  // The leaves looked up most, found without hashing: Variable and Derivative nodes by the
  // unknown's index, Constant nodes by their slot in the constant table (kNoNode: not made
  // yet). Entries made in the open draft are listed (kind, key), to follow their nodes when
  // it closes.
  static constexpr int kVariableLeaves = 0, kDerivativeLeaves = 1, kConstantLeaves = 2;
  std::vector<NodeId> leafCache_[3];
  std::vector<std::pair<int, std::uint32_t>> draftLeaves_;
  tsl::robin_map<std::string, std::uint32_t> nameIndex_;
};

/// Expression trees (the parser's and the flattening's) into a graph, node for node without
/// folding again. A node shared within one tree is imported once; nothing is remembered from
/// one tree to the next (a freed node's address may come back as another node).
class TreeImporter {
 public:
  explicit TreeImporter(Graph& graph) : graph_(graph) {}
  /// `e` as a node of the graph.
  NodeId node(const ExprPtr& e);

 private:
  Graph& graph_;
  tsl::robin_map<const Node*, NodeId, MixHash> shared_;
  std::vector<std::pair<const Node*, bool>> stack_;
  std::vector<NodeId> results_;
};

/// Trees made from a graph's nodes: one exporter keeps what it made, so that expressions
/// exported one after the other share their common subtrees (and leaves) as trees.
class TreeExporter {
 public:
  explicit TreeExporter(const Graph& graph) : graph_(graph) {}
  /// Node `id` as an expression tree.
  ExprPtr tree(NodeId id);

 private:
  const Graph& graph_;
  tsl::robin_map<NodeId, ExprPtr, MixHash> made_;
};

}  // namespace ergon::expr
