// Walks and rewrites of graph expressions (see graph_rewrite.h).

#include "ergon/expr/graph_rewrite.h"

#include <utility>

#include "ergon/base/error.h"
#include "ergon/expr/recipe_trace.h"
#include "linear_dependence_rules.h"
#include "node_views.h"

namespace ergon::expr {

int countUpTo(const Graph& g, NodeId root, int limit) {
  int count = 0;
  detail::WalkStack<NodeId, 64> pending;
  pending.push_back(root);
  while (!pending.empty() && count <= limit) {
    const NodeId id = pending.pop();
    ++count;
    for (int k = g.arity(id); k-- > 0;)
      pending.push_back(g.arg(id, k));
  }
  return count;
}

bool containsOp(const Graph& g, NodeId root, Op op) {
  detail::WalkStack<NodeId, 64> pending;
  pending.push_back(root);
  while (!pending.empty()) {
    const NodeId id = pending.pop();
    if (g.op(id) == op) return true;
    for (int k = g.arity(id); k-- > 0;)
      pending.push_back(g.arg(id, k));
  }
  return false;
}

// The rewrite memo: linear search while short, a hash map from then on.
NodeId RewriteMemo::find(NodeId id) const {
  if (!map_.empty()) {
    auto it = map_.find(id);
    return it == map_.end() ? kNoNode : it->second;
  }
  for (const auto& [from, to] : list_)
    if (from == id) return to;
  return kNoNode;
}

void RewriteMemo::add(NodeId id, NodeId result) {
  if (map_.empty() && list_.size() < kLinearSearch) {
    list_.emplace_back(id, result);
    return;
  }
  if (map_.empty())
    for (const auto& [from, to] : list_)
      map_.emplace(from, to);
  map_.emplace(id, result);
}

void RewriteMemo::clear() {
  list_.clear();
  if (!map_.empty()) map_.clear();
}

namespace detail {

RewriteScratch& rewriteScratch() {
  static thread_local RewriteScratch scratch;  // substitute() never runs inside itself
  return scratch;
}

// `id` with operands `args`: the same node when none changed, else made again (folding).
NodeId rebuild(Graph& g, NodeId id, const NodeId* args) {
  const int arity = g.arity(id);
  bool changed = false;
  for (int k = 0; k < arity; ++k)
    changed = changed || args[k] != g.arg(id, k);
  if (!changed) return id;
  return g.make(g.op(id), args, static_cast<size_t>(arity), g.index(id));
}

}  // namespace detail

namespace {

// The operators a linear combination is made of: +, -, unary minus, and a product or
// quotient with a constant factor (the quotient by a constant denominator only).
bool isLinearOperator(const Graph& g, NodeId id) {
  switch (g.op(id)) {
    case Op::Add:
    case Op::Sub:
    case Op::Neg:
      return true;
    case Op::Mul:
      return g.isConstant(g.arg(id, 0)) || g.isConstant(g.arg(id, 1));
    case Op::Div:
      return g.isConstant(g.arg(id, 1));
    default:
      return false;
  }
}

// The numbers the linear folding computes with: doubles, or under a recipe trace numbers
// with their recipes (recipe_trace.h), with the same operations in the same order.
double numberOf(const Graph& g, NodeId id, double /*kind*/) {
  return g.value(id);
}
TracedNumber numberOf(const Graph& g, NodeId id, TracedNumber /*kind*/) {
  return {g.value(id), g.recipeOf(id)};
}
double times(double a, double b) {
  return a * b;
}
TracedNumber times(TracedNumber a, TracedNumber b) {
  return traced::apply(Op::Mul, a, b);
}
double over(double a, double b) {
  return a / b;
}
TracedNumber over(TracedNumber a, TracedNumber b) {
  return traced::apply(Op::Div, a, b);
}
double plus(double a, double b) {
  return a + b;
}
TracedNumber plus(TracedNumber a, TracedNumber b) {
  return traced::apply(Op::Add, a, b);
}
double minus(double a) {
  return -a;
}
TracedNumber minus(TracedNumber a) {
  return traced::apply(Op::Neg, a);
}
bool equals(double a, double than) {
  return a == than;
}
bool equals(TracedNumber a, double than) {
  return traced::equals(a, than, "a linear coefficient");
}
bool negative(double a) {
  return a < 0.0;
}
bool negative(TracedNumber a) {
  return traced::less(a, 0.0, "a linear coefficient's sign");
}
NodeId constantNode(Graph& g, double c) {
  return g.constant(c);
}
NodeId constantNode(Graph& g, TracedNumber c) {
  return g.constant(c.value, c.recipe);
}

// c0 + sum_k coefficient_k * term_k, terms in order of first appearance (the terms' buffer
// is the caller's, reused).
template <class Num>
struct GraphLinearForm {
  Num constant{};
  std::vector<std::pair<NodeId, Num>>& terms;
};

// What collect() met, to tell whether rebuilding from the form would change anything
// (linear_form.cpp's CollectCensus).
struct CollectCensus {
  int termUses = 0;
  int constants = 0;
  int scaledSums = 0;
  bool mappedTerm = false;
};

// Collects the linear structure of `root` into `form`, every term through `mapTerm`; equal
// terms (one id, with interning) merged, cancelled ones dropped.
template <class Num, class MapTerm>
void collect(const Graph& g, NodeId root, GraphLinearForm<Num>& form, const MapTerm& mapTerm,
             CollectCensus& census) {
  constexpr size_t kLinearSearch = 16;
  tsl::robin_map<NodeId, size_t, MixHash> where;  // used once the form is long
  auto addTerm = [&](NodeId term, Num c) {
    size_t at = form.terms.size();
    if (!where.empty()) {
      auto it = where.find(term);
      if (it != where.end()) at = it->second;
    } else {
      for (size_t k = 0; k < form.terms.size(); ++k)
        if (form.terms[k].first == term) at = k;
    }
    if (at == form.terms.size()) {
      form.terms.emplace_back(term, Num{});
      if (!where.empty() || form.terms.size() > kLinearSearch)
        for (size_t k = where.size(); k < form.terms.size(); ++k)
          where.emplace(form.terms[k].first, k);
    }
    form.terms[at].second = plus(form.terms[at].second, c);
  };
  detail::WalkStack<std::pair<NodeId, Num>, 64> pending;
  pending.push_back({root, Num{1.0}});
  while (!pending.empty()) {
    const auto [id, scale] = pending.pop();
    if (g.isConstant(id)) {
      form.constant = plus(form.constant, times(scale, numberOf(g, id, scale)));
      ++census.constants;
      continue;
    }
    if (!isLinearOperator(g, id)) {
      const NodeId mapped = mapTerm(id);
      ++census.termUses;
      census.mappedTerm = census.mappedTerm || mapped != id;
      addTerm(mapped, scale);
      continue;
    }
    const Op op = g.op(id);
    const NodeId a = g.arg(id, 0);
    if (op == Op::Mul || op == Op::Div) {
      const NodeId other = op == Op::Mul && g.isConstant(a) ? g.arg(id, 1) : a;
      if (isLinearOperator(g, other)) ++census.scaledSums;
    }
    // Right operand first, so that terms come out in written order.
    switch (op) {
      case Op::Add:
        pending.push_back({g.arg(id, 1), scale});
        pending.push_back({a, scale});
        break;
      case Op::Sub:
        pending.push_back({g.arg(id, 1), minus(scale)});
        pending.push_back({a, scale});
        break;
      case Op::Neg:
        pending.push_back({a, minus(scale)});
        break;
      case Op::Mul:
        if (g.isConstant(a))
          pending.push_back({g.arg(id, 1), times(scale, numberOf(g, a, scale))});
        else
          pending.push_back({a, times(scale, numberOf(g, g.arg(id, 1), scale))});
        break;
      default:  // Div by a constant
        pending.push_back({a, over(scale, numberOf(g, g.arg(id, 1), scale))});
        break;
    }
  }
  size_t kept = 0;
  for (auto& t : form.terms)
    if (!equals(t.second, 0.0)) form.terms[kept++] = t;
  form.terms.resize(kept);
}

// The form as an expression (linear_form.cpp's fromLinearForm).
template <class Num>
NodeId fromForm(Graph& g, const GraphLinearForm<Num>& form, std::vector<NodeId>& parts) {
  parts.clear();
  for (const auto& [term, c] : form.terms) {
    if (equals(c, 1.0))
      parts.push_back(term);
    else if (equals(c, -1.0))
      parts.push_back(g.neg(term));
    else if (negative(c))
      parts.push_back(g.neg(g.mul(constantNode(g, minus(c)), term)));
    else
      parts.push_back(g.mul(constantNode(g, c), term));
  }
  if (!equals(form.constant, 0.0) || parts.empty()) parts.push_back(constantNode(g, form.constant));
  return g.sum(parts);
}

// One combination folded: its form collected over the folded terms, rebuilt unless it has
// nothing to merge, fold or distribute.
template <class Num, class MapTerm>
NodeId foldCombination(Graph& g, NodeId id, std::vector<std::pair<NodeId, Num>>& terms,
                       std::vector<NodeId>& parts, const MapTerm& mapTerm) {
  terms.clear();
  GraphLinearForm<Num> form{Num{}, terms};
  CollectCensus census;
  collect(g, id, form, mapTerm, census);
  const bool same = !census.mappedTerm && census.scaledSums == 0 && census.constants <= 1 &&
                    static_cast<int>(form.terms.size()) == census.termUses &&
                    (census.constants == 0 || !equals(form.constant, 0.0));
  return same ? id : fromForm(g, form, parts);
}

// The operator nodes whose folded versions `id`'s is made of: the terms of a combination,
// or the operands of another operator (leaves need no folding).
void foldInputs(const Graph& g, NodeId id, std::vector<NodeId>& out) {
  out.clear();
  if (!isLinearOperator(g, id)) {
    for (int k = 0; k < g.arity(id); ++k)
      if (!g.isLeaf(g.arg(id, k))) out.push_back(g.arg(id, k));
    return;
  }
  detail::WalkStack<NodeId, 64> pending;
  pending.push_back(id);
  while (!pending.empty()) {
    const NodeId x = pending.pop();
    if (g.isLeaf(x)) continue;
    if (!isLinearOperator(g, x)) {
      out.push_back(x);
      continue;
    }
    for (int k = 0; k < g.arity(x); ++k)
      pending.push_back(g.arg(x, k));
  }
}

}  // namespace

// One node whose inputs are folded: a combination rebuilt from its folded terms (kept when
// it has nothing to merge, fold or distribute), another operator rebuilt when an operand
// folded.
NodeId LinearFolder::foldOne(NodeId id) {
  if (isLinearOperator(g_, id)) {
    auto mapTerm = [&](NodeId t) { return foldedOf(t); };
    if (activeTrace()) {
      std::vector<std::pair<NodeId, TracedNumber>> terms;
      return foldCombination(g_, id, terms, parts_, mapTerm);
    }
    return foldCombination(g_, id, terms_, parts_, mapTerm);
  }
  NodeId args[3] = {kNoNode, kNoNode, kNoNode};
  for (int k = 0; k < g_.arity(id); ++k)
    args[k] = foldedOf(g_.arg(id, k));
  return detail::rebuild(g_, id, args);
}

// Post-order over the operator nodes not folded yet, iteratively.
NodeId LinearFolder::fold(NodeId root) {
  settle();
  if (g_.isLeaf(root)) return root;
  if (foldedOf(root) != kNoNode) return foldedOf(root);
  stack_.assign(1, {root, false});
  while (!stack_.empty()) {
    auto [id, expanded] = stack_.back();
    if (foldedOf(id) != kNoNode) {
      stack_.pop_back();
      continue;
    }
    if (!expanded) {
      stack_.back().second = true;
      foldInputs(g_, id, inputs_);
      for (NodeId input : inputs_)
        if (foldedOf(input) == kNoNode) stack_.emplace_back(input, false);
      continue;
    }
    stack_.pop_back();
    const NodeId result = foldOne(id);
    folded_.growTo(g_.size(), kNoNode);
    folded_[id] = result;
    if (id < g_.draftBegin() && result >= g_.draftBegin() && g_.inDraft())
      foldedIntoDraft_.push_back(id);
  }
  return folded_[root];
}

// The entries of the last draft's nodes moved to their kept ids (a kept id is never above
// the draft id, and lower entries are done first, so nothing is overwritten before it is
// read), the results renumbered, the entries past the graph's end dropped.
void LinearFolder::settle() {
  if (settled_ == g_.draftsClosed()) return;
  ERGON_ASSERT(g_.draftsClosed() == settled_ + 1);
  const NodeId begin = g_.lastDraftBegin();
  for (NodeId id : foldedIntoDraft_)
    folded_[id] = g_.draftMap(folded_[id]);
  foldedIntoDraft_.clear();
  for (size_t id = begin; id < folded_.size(); ++id) {
    const NodeId result = folded_[static_cast<NodeId>(id)];
    if (result == kNoNode) continue;
    folded_[static_cast<NodeId>(id)] = kNoNode;
    const NodeId kept = g_.draftMap(static_cast<NodeId>(id));
    if (kept != kNoNode) folded_[kept] = g_.draftMap(result);
  }
  folded_.truncate(g_.size());
  settled_ = g_.draftsClosed();
}

namespace {}  // namespace

LinearDependence linearDependence(const Graph& g, NodeId root, int index, bool isDerivative) {
  return detail::linearDependenceOf(detail::GraphView{&g}, root, index, isDerivative);
}

}  // namespace ergon::expr
