#pragma once
// Walking and rewriting expressions of a Graph: node counts, leaf substitution, linear
// folding and the linearity test, as the tree versions (resolve.h, linear_form.h,
// differentiate.h) define them. Counts are of the expression as a tree (a subexpression used
// twice counts twice), whatever the graph shares. Nothing recurses: expressions can be deep.

#include <utility>
#include <vector>

#include <tsl/robin_map.h>

#include "ergon/expr/differentiate.h"
#include "ergon/expr/graph.h"
#include "ergon/expr/resolve.h"

namespace ergon::expr {

/// Calls visit(id) for every node of the expression at `root` as a tree: a node used twice is
/// visited twice (the order is a pre-order).
template <class Visit>
void forEachUse(const Graph& g, NodeId root, Visit&& visit) {
  detail::WalkStack<NodeId, 64> pending;
  pending.push_back(root);
  while (!pending.empty()) {
    const NodeId id = pending.pop();
    visit(id);
    for (int k = g.arity(id); k-- > 0;)
      pending.push_back(g.arg(id, k));
  }
}

/// Nodes of the expression at `root` as a tree, counting stops once past `limit`.
int countUpTo(const Graph& g, NodeId root, int limit);

/// True when the expression at `root` holds a node of kind `op`.
bool containsOp(const Graph& g, NodeId root, Op op);

/// What ids became in one rewrite: a short list searched linearly for the small expressions
/// of most equations, a hash map once it grows.
class RewriteMemo {
 public:
  NodeId find(NodeId id) const;
  void add(NodeId id, NodeId result);
  void clear();

 private:
  static constexpr size_t kLinearSearch = 32;
  std::vector<std::pair<NodeId, NodeId>> list_;
  tsl::robin_map<NodeId, NodeId, MixHash> map_;
};

/// The expression at `root` with leaves replaced: replace(leaf) gives the replacement, or
/// kNoNode to keep the leaf; an operator whose operands changed is rebuilt with the graph's
/// folding builders, one that did not stays the same node. Each shared node is rebuilt once.
template <class Replace>
NodeId substitute(Graph& g, NodeId root, Replace&& replace);

/// Folds linear combinations (linear_form.h's foldLinear on a graph): sums of sums
/// flattened, constant factors distributed, equal terms merged, cancelled terms dropped; a
/// combination with nothing to fold stays the same node. What a node folds to is kept, so a
/// node shared by many expressions, or met again after a substitution, is folded once.
/// Folding in a draft of the graph (graph.h) is allowed: what was learnt of the draft's
/// nodes follows them when the draft closes (settle(), called by the next fold), so at most
/// one draft may close between two folds.
class LinearFolder {
 public:
  explicit LinearFolder(Graph& graph) : g_(graph), settled_(graph.draftsClosed()) {}
  NodeId fold(NodeId root);
  /// Takes in the draft that closed last: what its kept nodes fold to under their kept ids,
  /// what arena nodes fold to among them, nothing of the dropped ones.
  void settle();

 private:
  NodeId foldedOf(NodeId id) const {
    if (g_.isLeaf(id)) return id;
    return id < folded_.size() ? folded_[id] : kNoNode;
  }
  NodeId foldOne(NodeId id);
  Graph& g_;
  std::vector<std::pair<NodeId, double>> terms_;  ///< scratch of foldOne()
  std::vector<NodeId> parts_;                     ///< scratch of foldOne()
  /// By node id: what it folds to, kNoNode when not yet known (as many entries as the graph
  /// has nodes, in blocks).
  BlockTable<NodeId> folded_;
  /// Arena nodes (made before the open draft) found to fold to a node of the draft.
  std::vector<NodeId> foldedIntoDraft_;
  std::uint64_t settled_;  ///< drafts of the graph closed when last settled
  std::vector<std::pair<NodeId, bool>> stack_;
  std::vector<NodeId> inputs_;
};

/// linearDependence() of differentiate.h on a graph: whether `root` contains the unknown
/// `index` (or its derivative), only through +, -, unary minus and products or quotients by
/// constants, and with which coefficient.
LinearDependence linearDependence(const Graph& g, NodeId root, int index, bool isDerivative);

// The substitution's walk: post-order on an explicit stack; operands' results wait on
// `results` while their operator waits on `frames`.
namespace detail {
struct RewriteFrame {
  NodeId id;
  int next;            ///< operand to visit next
  size_t firstResult;  ///< where its operands' results start
};
struct RewriteScratch {
  std::vector<RewriteFrame> frames;
  std::vector<NodeId> results;
  RewriteMemo memo;
};
RewriteScratch& rewriteScratch();
NodeId rebuild(Graph& g, NodeId id, const NodeId* args);
}  // namespace detail

template <class Replace>
NodeId substitute(Graph& g, NodeId root, Replace&& replace) {
  detail::RewriteScratch& s = detail::rewriteScratch();
  s.frames.clear();
  s.results.clear();
  s.memo.clear();
  // A leaf's result at once; an operator waits for its operands (or is known already).
  auto enter = [&](NodeId id) {
    if (g.isLeaf(id)) {
      const NodeId r = replace(id);
      s.results.push_back(r == kNoNode ? id : r);
      return;
    }
    const NodeId known = s.memo.find(id);
    if (known != kNoNode) {
      s.results.push_back(known);
      return;
    }
    s.frames.push_back({id, 0, s.results.size()});
  };
  enter(root);
  while (!s.frames.empty()) {
    detail::RewriteFrame& top = s.frames.back();
    if (top.next < g.arity(top.id)) {
      const NodeId operand = g.arg(top.id, top.next++);
      enter(operand);
      continue;
    }
    const detail::RewriteFrame done = top;
    s.frames.pop_back();
    const NodeId result = detail::rebuild(g, done.id, &s.results[done.firstResult]);
    s.results.resize(done.firstResult);
    s.memo.add(done.id, result);
    s.results.push_back(result);
  }
  return s.results.back();
}

}  // namespace ergon::expr
