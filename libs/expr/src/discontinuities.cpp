// The switching points of expressions: time events computed up front, root functions for
// the rest.

#include "ergon/expr/discontinuities.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <tuple>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "ergon/expr/builders.h"
#include "ergon/expr/evaluate.h"
#include "op_math.h"

namespace ergon::expr {

namespace {

// What a subexpression depends on.
constexpr std::uint8_t kUsesTime = 1;
constexpr std::uint8_t kUsesUnknowns = 2;

// What every node under the roots depends on, and a hash of its structure (equal trees made
// apart hash alike), by a post-order walk without recursion.
class Dependencies {
 public:
  struct Info {
    std::uint8_t flags = 0;
    std::size_t hash = 0;
  };
  std::uint8_t of(const Node* node) { return info(node).flags; }
  std::size_t hashOf(const Node* node) { return info(node).hash; }

 private:
  const Info& info(const Node* node) {
    auto found = memo_.find(node);
    if (found != memo_.end()) return found->second;
    std::vector<std::pair<const Node*, bool>> pending{{node, false}};
    while (!pending.empty()) {
      auto [n, ready] = pending.back();
      if (memo_.count(n)) {
        pending.pop_back();
        continue;
      }
      if (!ready) {
        pending.back().second = true;
        for (const auto& a : n->args)
          if (!memo_.count(a.get())) pending.emplace_back(a.get(), false);
        continue;
      }
      pending.pop_back();
      Info made;
      switch (n->op) {
        case Op::Time:
          made.flags = kUsesTime;
          break;
        case Op::Variable:
        case Op::Derivative:
        case Op::External:
          made.flags = kUsesUnknowns;
          break;
        default:
          break;
      }
      made.hash = std::hash<int>()(static_cast<int>(n->op)) * 1000003u ^
                  std::hash<double>()(n->value) * 31u ^ std::hash<int>()(n->index);
      for (const auto& a : n->args) {
        const Info& operand = memo_.at(a.get());
        made.flags |= operand.flags;
        made.hash = made.hash * 1000003u + operand.hash;
      }
      memo_.emplace(n, made);
    }
    return memo_.at(node);
  }

  std::unordered_map<const Node*, Info> memo_;
};

// g(t) for a function of t alone.
double valueAt(const ExprPtr& g, double t, const Tables& tables) {
  EvalContext context;
  context.t = t;
  context.tables = &tables;
  return evaluate(g, context);
}

// g(t) = a t + b, when g is linear in t (checked at a few points, to rounding); false otherwise.
bool linearInTime(const ExprPtr& g, const Tables& tables, double& a, double& b) {
  b = valueAt(g, 0.0, tables);
  a = valueAt(g, 1.0, tables) - b;
  if (!std::isfinite(a) || !std::isfinite(b) || a == 0.0) return false;
  for (double t : {-3.7, 0.37, 2.9, 1234.5}) {
    const double expected = a * t + b;
    const double scale = std::fabs(a * t) + std::fabs(b);
    if (!(std::fabs(valueAt(g, t, tables) - expected) <= 1e-12 * scale)) return false;
  }
  return true;
}

// Gathers switching functions; keeps each (operator, operands) once.
class Collector {
 public:
  Collector(const Tables& tables, bool rootsOfUnknowns)
      : tables_(tables), rootsOfUnknowns_(rootsOfUnknowns) {}

  void visit(const ExprPtr& root) {
    std::vector<const Node*> pending{root.get()};
    while (!pending.empty()) {
      const Node* n = pending.back();
      pending.pop_back();
      if (!visited_.insert(n).second) continue;
      for (const auto& a : n->args)
        pending.push_back(a.get());
      consider(*n);
    }
  }

  Discontinuities finish() {
    std::sort(
        result_.times.begin(), result_.times.end(),
        [](const Discontinuities::Time& x, const Discontinuities::Time& y) { return x.t < y.t; });
    // One entry per time: a jump when any switch there is one.
    std::vector<Discontinuities::Time> merged;
    for (const auto& time : result_.times) {
      if (!merged.empty() && merged.back().t == time.t)
        merged.back().jump = merged.back().jump || time.jump;
      else
        merged.push_back(time);
    }
    result_.times = std::move(merged);
    return std::move(result_);
  }

 private:
  // The switching function of a node, if it has one.
  void consider(const Node& n) {
    switch (n.op) {
      case Op::Lt:
      case Op::Le:
      case Op::Gt:
      case Op::Ge:
        add(n, n.args[0], n.args[1], true, true);
        break;
      case Op::Min:
      case Op::Max:
        add(n, n.args[0], n.args[1], false, false);
        break;
      case Op::Sign:
        add(n, n.args[0], nullptr, true, true);
        break;
      case Op::Abs:
        add(n, n.args[0], nullptr, false, false);
        break;
      case Op::If: {
        // A condition that is not itself a comparison or logic switches where it is zero.
        if (!detail::isTruthValue(n.args[0]->op)) add(n, n.args[0], nullptr, true, true);
        break;
      }
      case Op::Table:
        addTable(n);
        break;
      default:
        break;
    }
  }

  // The switch a - b (or a alone): a time event when it is linear in t, a root function when
  // it depends on unknowns (if `stateEvent`) or is not linear in t.
  void add(const Node& n, const ExprPtr& a, const ExprPtr& b, bool jump, bool stateEvent) {
    const std::uint8_t flags = dependencies_.of(a.get()) | (b ? dependencies_.of(b.get()) : 0);
    if (flags == 0) return;
    if (stateEvent && (flags & kUsesUnknowns) && !rootsOfUnknowns_) return;  // held
    if (!seen_.insert({n.op, dependencies_.hashOf(a.get()), b ? dependencies_.hashOf(b.get()) : 0})
             .second)
      return;
    const ExprPtr g = b ? sub(a, b) : a;
    if (flags == kUsesTime) {
      double slope = 0.0, offset = 0.0;
      if (linearInTime(g, tables_, slope, offset)) {
        result_.times.push_back({-offset / slope, jump});
        return;
      }
      result_.roots.push_back(g);
      return;
    }
    if (stateEvent) result_.roots.push_back(g);
  }

  // A table in t: its breakpoints, where its slope changes (a cubic table's only at its
  // ends, where it is held).
  void addTable(const Node& n) {
    const ExprPtr& at = n.args[0];
    if (dependencies_.of(at.get()) != kUsesTime || n.index < 0 ||
        static_cast<std::size_t>(n.index) >= tables_.size())
      return;
    if (!seenTables_.insert({dependencies_.hashOf(at.get()), n.index}).second) return;
    double slope = 0.0, offset = 0.0;
    if (!linearInTime(at, tables_, slope, offset)) return;
    const Table& table = tables_[static_cast<std::size_t>(n.index)];
    if (table.interpolation == Interpolation::Cubic) {
      result_.times.push_back({(table.x.front() - offset) / slope, false});
      if (table.x.size() > 1) result_.times.push_back({(table.x.back() - offset) / slope, false});
      return;
    }
    for (double x : table.x)
      result_.times.push_back({(x - offset) / slope, false});
  }

  // A switch by its operator and the structure of its operands.
  struct Key {
    Op op;
    std::size_t a, b;
    bool operator==(const Key& other) const {
      return op == other.op && a == other.a && b == other.b;
    }
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      return k.a * 31u + k.b * 7u + static_cast<std::size_t>(k.op);
    }
  };

  const Tables& tables_;
  bool rootsOfUnknowns_ = true;
  Dependencies dependencies_;
  std::unordered_set<const Node*> visited_;
  std::unordered_set<Key, KeyHash> seen_;
  std::set<std::pair<std::size_t, int>> seenTables_;  ///< (argument's hash, table id)
  Discontinuities result_;
};

// Replaces the relations of unknowns by Held leaves, bottom up without recursion; a node
// whose operands did not change is kept as it is.
class RelationHolder {
 public:
  HeldRelations run(const std::vector<ExprPtr>& expressions) {
    for (const auto& e : expressions)
      result_.expressions.push_back(e ? rewrite(e) : e);
    return std::move(result_);
  }

 private:
  ExprPtr rewrite(const ExprPtr& root) {
    std::vector<std::pair<const ExprPtr*, bool>> pending{{&root, false}};
    while (!pending.empty()) {
      auto [e, ready] = pending.back();
      const Node* n = e->get();
      if (done_.count(n)) {
        pending.pop_back();
        continue;
      }
      if (!ready) {
        pending.back().second = true;
        for (const auto& a : (*e)->args)
          if (!done_.count(a.get())) pending.emplace_back(&a, false);
        continue;
      }
      pending.pop_back();
      done_.emplace(n, rule(*e));
    }
    return done_.at(root.get());
  }

  // The node with its operands rewritten, or the Held leaf that replaces it.
  ExprPtr rule(const ExprPtr& e) {
    const Node& n = *e;
    std::vector<ExprPtr> args;
    bool changed = false;
    for (const auto& a : n.args) {
      args.push_back(done_.at(a.get()));
      changed = changed || args.back() != a;
    }
    auto unknowns = [&](const ExprPtr& a) { return (dependencies_.of(a.get()) & kUsesUnknowns); };
    switch (n.op) {
      case Op::Lt:
      case Op::Le:
      case Op::Gt:
      case Op::Ge:
        if (unknowns(n.args[0]) || unknowns(n.args[1])) {
          const bool greater = n.op == Op::Gt || n.op == Op::Ge;
          return hold(n.op, greater ? HeldRelations::Kind::Greater : HeldRelations::Kind::Less, e,
                      args[0], args[1]);
        }
        break;
      case Op::Sign:
        if (unknowns(n.args[0])) return hold(n.op, HeldRelations::Kind::Sign, e, args[0], nullptr);
        break;
      case Op::If: {
        if (!detail::isTruthValue(n.args[0]->op) && unknowns(n.args[0])) {
          args[0] = hold(Op::Ne, HeldRelations::Kind::NonZero,
                         make(Op::Ne, {n.args[0], constant(0.0)}), args[0], nullptr);
          changed = true;
        }
        break;
      }
      default:
        break;
    }
    if (!changed) return e;
    return make(n.op, std::move(args), n.index);
  }

  // The Held leaf of the relation `op` over the rewritten operands a, b (b null: of one).
  ExprPtr hold(Op op, HeldRelations::Kind kind, const ExprPtr& value, const ExprPtr& a,
               const ExprPtr& b) {
    // A constant operand by its value, any other by its node.
    auto nodeOf = [](const ExprPtr& e) { return e && e->op != Op::Constant ? e.get() : nullptr; };
    auto constantOf = [](const ExprPtr& e) { return e && e->op == Op::Constant ? e->value : 0.0; };
    const auto key =
        std::make_tuple(static_cast<int>(op), nodeOf(a), nodeOf(b), constantOf(a), constantOf(b));
    auto found = slots_.find(key);
    if (found != slots_.end()) return heldRelation(found->second);
    const int slot = static_cast<int>(result_.relations.size());
    HeldRelations::Relation relation;
    relation.kind = kind;
    relation.value = value;
    relation.switching = b ? sub(a, b) : a;
    relation.scale = b ? add(make(Op::Abs, {a}), make(Op::Abs, {b})) : make(Op::Abs, {a});
    result_.relations.push_back(std::move(relation));
    slots_.emplace(key, slot);
    return heldRelation(slot);
  }

  Dependencies dependencies_;
  std::unordered_map<const Node*, ExprPtr> done_;
  std::map<std::tuple<int, const Node*, const Node*, double, double>, int> slots_;
  HeldRelations result_;
};

}  // namespace

HeldRelations holdRelations(const std::vector<ExprPtr>& expressions) {
  return RelationHolder().run(expressions);
}

namespace {

// Whether a node of the expressions at `roots` has an operator `pred` accepts; each node
// looked at once, however often the expressions share it.
template <class Pred>
bool anyOperator(const Graph& g, const std::vector<NodeId>& roots, Pred&& pred) {
  std::vector<bool> seen(g.size(), false);
  std::vector<NodeId> pending(roots.begin(), roots.end());
  while (!pending.empty()) {
    const NodeId id = pending.back();
    pending.pop_back();
    if (seen[id]) continue;
    seen[id] = true;
    if (pred(g.op(id))) return true;
    for (int k = 0; k < g.arity(id); ++k)
      pending.push_back(g.arg(id, k));
  }
  return false;
}

}  // namespace

bool mayHoldRelations(const Graph& g, const std::vector<NodeId>& roots) {
  return anyOperator(g, roots, [](Op op) {
    switch (op) {
      case Op::Lt:
      case Op::Le:
      case Op::Gt:
      case Op::Ge:
      case Op::Sign:
      case Op::If:
        return true;
      default:
        return false;
    }
  });
}

bool maySwitch(const Graph& g, const std::vector<NodeId>& roots) {
  return anyOperator(g, roots, [](Op op) {
    switch (op) {
      case Op::Lt:
      case Op::Le:
      case Op::Gt:
      case Op::Ge:
      case Op::Min:
      case Op::Max:
      case Op::Abs:
      case Op::Sign:
      case Op::If:
      case Op::Table:
      case Op::TableSlope:
        return true;
      default:
        return false;
    }
  });
}

double heldValueOnSide(HeldRelations::Kind kind, int side) {
  switch (kind) {
    case HeldRelations::Kind::Greater:
      return side > 0 ? 1.0 : 0.0;
    case HeldRelations::Kind::Less:
      return side < 0 ? 1.0 : 0.0;
    case HeldRelations::Kind::Sign:
      return side > 0 ? 1.0 : -1.0;
    case HeldRelations::Kind::NonZero:
      return 1.0;
  }
  return 0.0;
}

int sideOfHeldValue(HeldRelations::Kind kind, double value) {
  switch (kind) {
    case HeldRelations::Kind::Greater:
      return value != 0.0 ? 1 : -1;
    case HeldRelations::Kind::Less:
      return value != 0.0 ? -1 : 1;
    case HeldRelations::Kind::Sign:
      return value > 0.0 ? 1 : value < 0.0 ? -1 : 0;
    case HeldRelations::Kind::NonZero:
      return 0;
  }
  return 0;
}

Discontinuities findDiscontinuities(const std::vector<ExprPtr>& expressions, const Tables& tables,
                                    bool rootsOfUnknowns) {
  Collector collector(tables, rootsOfUnknowns);
  for (const auto& e : expressions)
    if (e) collector.visit(e);
  return collector.finish();
}

}  // namespace ergon::expr
