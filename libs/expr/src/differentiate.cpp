// Symbolic differentiation by the chain rule.

#include "ergon/expr/differentiate.h"

#include <algorithm>

#include <unordered_map>

#include "ergon/base/error.h"
#include "ergon/expr/builders.h"
#include "ergon/expr/graph.h"
#include "ergon/expr/recipe_trace.h"
#include "ergon/expr/resolve.h"
#include "linear_dependence_rules.h"
#include "node_views.h"
#include "op_math.h"

namespace ergon::expr {

namespace {

// Operators whose derivative is zero wherever it exists: logic, comparisons, sign and a
// table's slope (piecewise constant).
bool hasZeroDerivative(Op op) {
  return detail::isTruthValue(op) || op == Op::Sign || op == Op::TableSlope;
}

// Whether the rule of `e` uses the derivative of operand k: none for leaves and operators
// whose derivative is zero, not the constant exponent of a power, all others.
bool needsOperand(const Node& e, size_t k) {
  if (hasZeroDerivative(e.op)) return false;
  if (e.op == Op::Pow) return k == 0 || !isConstant(e.args[1]);
  return true;
}

ExprPtr zero() {
  return constant(0.0);
}
ExprPtr one() {
  return constant(1.0);
}
ExprPtr fn(Op op, const ExprPtr& a) {
  return make(op, {a});
}

// The derivative of an operator node (not a leaf, not one whose derivative is zero) in terms
// of its operands and their derivatives, d(operand).
template <class OperandDerivative>
ExprPtr operatorRule(const ExprPtr& e, const OperandDerivative& d) {
  const ExprPtr& a = e->args.at(0);
  const ExprPtr& da = d(a);
  switch (e->op) {
    case Op::Neg:
      return neg(da);
    case Op::Add:
      return add(da, d(e->args.at(1)));
    case Op::Sub:
      return sub(da, d(e->args.at(1)));
    case Op::Mul: {
      const ExprPtr& b = e->args.at(1);
      return add(mul(da, b), mul(a, d(b)));
    }
    case Op::Div: {
      // (a/b)' = a'/b - a*b'/b^2
      const ExprPtr& b = e->args.at(1);
      return sub(div(da, b), div(mul(a, d(b)), mul(b, b)));
    }
    case Op::Pow: {
      // (a^b)' = b*a^(b-1)*a' + a^b*log(a)*b'; the second term only for non-constant b
      const ExprPtr& b = e->args.at(1);
      ExprPtr result = mul(mul(b, pow(a, sub(b, one()))), da);
      if (isConstant(b)) return result;
      return add(result, mul(mul(e, fn(Op::Log, a)), d(b)));
    }
    case Op::If:
      return make(Op::If, {a, d(e->args.at(1)), d(e->args.at(2))});
    case Op::Min:
      return make(Op::If, {make(Op::Lt, {a, e->args.at(1)}), da, d(e->args.at(1))});
    case Op::Max:
      return make(Op::If, {make(Op::Gt, {a, e->args.at(1)}), da, d(e->args.at(1))});
    case Op::Atan2: {
      // atan2(a, b)' = (b*a' - a*b') / (a^2 + b^2)
      const ExprPtr& b = e->args.at(1);
      return div(sub(mul(b, da), mul(a, d(b))), add(mul(a, a), mul(b, b)));
    }
    case Op::Sin:
      return mul(fn(Op::Cos, a), da);
    case Op::Cos:
      return mul(neg(fn(Op::Sin, a)), da);
    case Op::Tan: {
      const ExprPtr c = fn(Op::Cos, a);
      return div(da, mul(c, c));
    }
    case Op::Asin:
      return div(da, fn(Op::Sqrt, sub(one(), mul(a, a))));
    case Op::Acos:
      return neg(div(da, fn(Op::Sqrt, sub(one(), mul(a, a)))));
    case Op::Atan:
      return div(da, add(one(), mul(a, a)));
    case Op::Exp:
      return mul(e, da);
    case Op::Log:
      return div(da, a);
    case Op::Sqrt:
      return div(da, mul(constant(2.0), e));
    case Op::Abs:
      return mul(fn(Op::Sign, a), da);
    case Op::Table:
      return mul(make(Op::TableSlope, {a}, e->index), da);
    default:
      throw InternalError("internal error: cannot differentiate operator " +
                          std::to_string(static_cast<int>(e->op)));
  }
}

// The bottom-up walk both differentiations share, without recursion: a node waits on a
// stack until the operands its rule needs (needsOperand) are done, the first on top so that
// they are taken in order; `memo` keeps each node's result, so shared subtrees are done once.
template <class Result, class Rule>
void walkBottomUp(const ExprPtr& root, std::unordered_map<const Node*, Result>& memo,
                  const Rule& rule) {
  struct Pending {
    const ExprPtr* node;
    bool ready;  // its operands queued
  };
  detail::WalkStack<Pending> pending;
  pending.push_back({&root, false});
  while (!pending.empty()) {
    Pending& top = pending.back();
    const ExprPtr& e = *top.node;
    if (memo.count(e.get())) {
      pending.pop();
      continue;
    }
    if (!top.ready) {
      top.ready = true;
      for (size_t k = e->args.size(); k-- > 0;)
        if (needsOperand(*e, k)) pending.push_back({&e->args[k], false});
      continue;
    }
    pending.pop();
    memo.emplace(e.get(), rule(e));
  }
}

// Differentiates node by node; `memo` keeps the result of shared subtrees shared. Bottom-up
// without recursion: a node waits on a stack until the operands its rule needs are
// differentiated.
class Differentiator {
 public:
  explicit Differentiator(const std::function<ExprPtr(const Node&)>& leafDerivative)
      : leafDerivative_(leafDerivative) {}

  ExprPtr run(const ExprPtr& root) {
    walkBottomUp(root, memo_, [this](const ExprPtr& e) { return rule(e); });
    return memo_.at(root.get());
  }

 private:
  // The derivative of operand k, made before its parent's.
  const ExprPtr& d(const ExprPtr& operand) const { return memo_.at(operand.get()); }

  // The derivative of one node in terms of its operands and their derivatives.
  ExprPtr rule(const ExprPtr& e) {
    switch (e->op) {
      case Op::Constant:
      case Op::External:  // held constant between exchanges
      case Op::Held:      // held constant between events
        return zero();
      case Op::Symbol:
      case Op::Variable:
      case Op::Derivative:
      case Op::Time: {
        ExprPtr d = leafDerivative_ ? leafDerivative_(*e) : nullptr;
        return d ? d : zero();
      }
      default:
        if (hasZeroDerivative(e->op)) return zero();
        break;
    }
    return operatorRule(e, [this](const ExprPtr& operand) -> const ExprPtr& { return d(operand); });
  }

  const std::function<ExprPtr(const Node&)>& leafDerivative_;
  std::unordered_map<const Node*, ExprPtr> memo_;
};

}  // namespace

ExprPtr differentiate(const ExprPtr& e,
                      const std::function<ExprPtr(const Node& leaf)>& leafDerivative) {
  ERGON_ASSERT(e != nullptr);
  Differentiator differentiator(leafDerivative);
  return differentiator.run(e);
}

ExprPtr partial(const ExprPtr& e, int index, bool isDerivative) {
  return differentiate(e, [&](const Node& leaf) -> ExprPtr {
    const Op wanted = isDerivative ? Op::Derivative : Op::Variable;
    if (leaf.op == wanted && leaf.index == index) return constant(1.0);
    return nullptr;
  });
}

namespace {

// Partial derivatives by several leaves in one walk: each node keeps the derivatives by the
// leaves below it (slot, derivative), sorted by slot; a node without any is not
// differentiated.
class PartialsWalk {
 public:
  explicit PartialsWalk(const std::vector<UnknownLeaf>& leaves)
      : slots_(leaves.size()), zero_(constant(0.0)) {
    for (size_t k = 0; k < leaves.size(); ++k)
      slotOf_.emplace(code(leaves[k].index, leaves[k].isDerivative), static_cast<int>(k));
  }

  std::vector<ExprPtr> run(const ExprPtr& root) {
    walkBottomUp(root, memo_, [this](const ExprPtr& e) { return rule(e); });
    std::vector<ExprPtr> out(slots_);
    for (const auto& [slot, derivative] : memo_.at(root.get()))
      out[static_cast<size_t>(slot)] = derivative;
    for (auto& d : out)
      if (!d) d = constant(0.0);
    return out;
  }

 private:
  using Sparse = std::vector<std::pair<int, ExprPtr>>;  // (slot, derivative), by slot

  static long code(int index, bool isDerivative) { return 2L * index + (isDerivative ? 1 : 0); }

  // The derivative of `operand` by the leaf of `slot` (the constant 0 when it has none).
  const ExprPtr& lookup(const ExprPtr& operand, int slot) const {
    const Sparse& entries = memo_.at(operand.get());
    auto it = std::lower_bound(entries.begin(), entries.end(), slot,
                               [](const auto& entry, int s) { return entry.first < s; });
    return it != entries.end() && it->first == slot ? it->second : zero_;
  }

  // The derivatives of one node by the leaves below it.
  Sparse rule(const ExprPtr& e) {
    if (e->op == Op::Variable || e->op == Op::Derivative) {
      auto it = slotOf_.find(code(e->index, e->op == Op::Derivative));
      if (it == slotOf_.end()) return {};
      return {{it->second, constant(1.0)}};
    }
    if (e->args.empty() || hasZeroDerivative(e->op)) return {};
    // The slots below: the union of the needed operands'.
    std::vector<int> slots;
    for (size_t k = 0; k < e->args.size(); ++k) {
      if (!needsOperand(*e, k)) continue;
      for (const auto& entry : memo_.at(e->args[k].get()))
        slots.push_back(entry.first);
    }
    std::sort(slots.begin(), slots.end());
    slots.erase(std::unique(slots.begin(), slots.end()), slots.end());
    Sparse out;
    out.reserve(slots.size());
    for (int slot : slots)
      out.emplace_back(slot,
                       operatorRule(e, [this, slot](const ExprPtr& operand) -> const ExprPtr& {
                         return lookup(operand, slot);
                       }));
    return out;
  }

  size_t slots_;
  ExprPtr zero_;
  std::unordered_map<long, int> slotOf_;
  std::unordered_map<const Node*, Sparse> memo_;
};

}  // namespace

std::vector<ExprPtr> partials(const ExprPtr& e, const std::vector<UnknownLeaf>& leaves) {
  ERGON_ASSERT(e != nullptr);
  if (leaves.empty()) return {};
  return PartialsWalk(leaves).run(e);
}

namespace {

// The tree and the graph as linearDependenceOf() and leafDependences() read them.
using detail::GraphView;
using detail::TreeView;

}  // namespace

// Structural linearity test: see the header. Bottom-up without recursion: an operator
// waits on a stack while its operands' dependences are found, onto `found`.
LinearDependence linearDependence(const ExprPtr& e, int index, bool isDerivative) {
  return detail::linearDependenceOf(TreeView{}, e.get(), index, isDerivative);
}

namespace {

// The walk behind linearDependences(): each subtree leaves its entries, sorted by key
// (2 * index + isDerivative), at the end of `out`; operators combine their operands' runs
// with the same arithmetic, in the same order, as linearDependence() does for one leaf.
// `View` reads a tree or an arena's nodes (TreeView, GraphView): the same walk either way.
template <class View>
class DependenceWalk {
 public:
  struct Entry {
    int key;
    LinearDependence dependence;
  };
  std::vector<Entry> out;
  using Ref = typename View::Ref;

  explicit DependenceWalk(View view) : view_(view) {}

  // Without recursion: an operator waits on `pending_` while its operands leave their runs,
  // one after the other, at the end of `out`; `middle` marks where the second one starts.
  void walk(Ref root) {
    enter(root);
    while (!pending_.empty()) {
      Pending& top = pending_.back();
      const Ref e = top.node;
      if (top.next < view_.arity(e)) {
        if (top.next == 1) top.middle = out.size();
        const Ref operand = view_.arg(e, top.next++);
        enter(operand);
        continue;
      }
      const Pending done = pending_.pop();
      finish(e, done.first, done.middle);
    }
  }

 private:
  // An operator whose operands are being walked.
  struct Pending {
    Ref node;
    size_t first;   ///< where its run starts in `out`
    size_t middle;  ///< where its second operand's run starts
    size_t next;    ///< the operand to walk next
  };

  // A leaf's entry at once; an operator waits for its operands.
  void enter(Ref e) {
    const Op op = view_.op(e);
    switch (op) {
      case Op::Variable:
      case Op::Derivative:
        out.push_back({2 * view_.index(e) + (op == Op::Derivative ? 1 : 0),
                       LinearDependence{true, true, 1.0}});
        return;
      case Op::Constant:
      case Op::Time:
      case Op::Symbol:
      case Op::External:
      case Op::Held:
        return;
      default:
        pending_.push_back({e, out.size(), out.size(), 0});
    }
  }

  // Combines the runs of the operands of `e` (from `first`, the second's from `middle`).
  void finish(Ref e, size_t first, size_t middle) {
    const Op op = view_.op(e);
    switch (op) {
      case Op::Neg:
        if (trace_) {
          scaleTraced(first, Op::Neg, {});
          return;
        }
        for (size_t k = first; k < out.size(); ++k)
          out[k].dependence.coefficient = -out[k].dependence.coefficient;
        return;
      case Op::Add:
      case Op::Sub:
        combineSum(first, middle, op == Op::Add ? 1.0 : -1.0);
        return;
      case Op::Mul:
      case Op::Div: {
        const Ref right = view_.arg(e, 1);
        const Ref left = view_.arg(e, 0);
        if (const double* rightValue = view_.constantOf(right)) {
          // Only the left operand has entries: a x * c, a x / c.
          const double c = *rightValue;
          if (trace_) {
            scaleTraced(first, op, {c, view_.recipeOf(right)});
            return;
          }
          for (size_t k = first; k < out.size(); ++k) {
            double& coefficient = out[k].dependence.coefficient;
            coefficient = op == Op::Mul ? coefficient * c : coefficient / c;
          }
        } else if (const double* leftValue = op == Op::Mul ? view_.constantOf(left) : nullptr) {
          // Only the right operand has entries: c * b x.
          const double c = *leftValue;
          if (trace_) {
            scaleTraced(first, Op::Mul, {c, view_.recipeOf(left)});
            return;
          }
          for (size_t k = first; k < out.size(); ++k)
            out[k].dependence.coefficient *= c;
        } else {
          makeNonlinear(first);
        }
        return;
      }
      default:
        makeNonlinear(first);
        return;
    }
  }

  // Merges the sorted runs [first, middle) and [middle, end): a + sign * b per key, with a
  // missing side taken as LinearDependence{}.
  void combineSum(size_t first, size_t middle, double sign) {
    merged_.clear();
    size_t i = first, j = middle;
    const size_t end = out.size();
    const LinearDependence none{};
    while (i < middle || j < end) {
      const bool takeLeft = j >= end || (i < middle && out[i].key <= out[j].key);
      const bool takeRight = i >= middle || (j < end && out[j].key <= out[i].key);
      const int key = takeLeft ? out[i].key : out[j].key;
      const LinearDependence& a = takeLeft ? out[i].dependence : none;
      const LinearDependence& b = takeRight ? out[j].dependence : none;
      merged_.push_back({key, LinearDependence{a.contains || b.contains, a.linear && b.linear,
                                               a.coefficient + sign * b.coefficient}});
      if (trace_ && merged_.back().dependence.linear)
        merged_.back().dependence.recipe =
            traced::apply(Op::Add, number(a),
                          traced::apply(Op::Mul, TracedNumber{sign, -1}, number(b)))
                .recipe;
      if (takeLeft) ++i;
      if (takeRight) ++j;
    }
    out.resize(first);
    out.insert(out.end(), merged_.begin(), merged_.end());
  }

  // Under a recipe trace: the coefficients from `first` on, each `op` (Neg, or Mul or Div by
  // `c`) of itself, with their recipes (the same arithmetic as without a trace).
  void scaleTraced(size_t first, Op op, TracedNumber c) {
    for (size_t k = first; k < out.size(); ++k) {
      LinearDependence& d = out[k].dependence;
      const TracedNumber r =
          op == Op::Neg ? traced::apply(Op::Neg, number(d)) : traced::apply(op, number(d), c);
      d.coefficient = r.value;
      d.recipe = d.linear ? r.recipe : -1;
    }
  }

  static TracedNumber number(const LinearDependence& d) { return {d.coefficient, d.recipe}; }

  // Every key from `first` on, once, as contained but not linearly.
  void makeNonlinear(size_t first) {
    std::sort(out.begin() + static_cast<long>(first), out.end(),
              [](const Entry& a, const Entry& b) { return a.key < b.key; });
    size_t kept = first;
    for (size_t k = first; k < out.size(); ++k) {
      if (kept > first && out[kept - 1].key == out[k].key) continue;
      out[kept++] = {out[k].key, LinearDependence{true, false, 0.0}};
    }
    out.resize(kept);
  }

  View view_;
  std::vector<Entry> merged_;
  detail::WalkStack<Pending> pending_;
  RecipeTrace* trace_ = activeTrace();  ///< null without a recipe trace (the usual case)
};

// The walk's entries as LeafDependence, in order.
template <class View>
std::vector<LeafDependence> leafDependences(View view, typename View::Ref root) {
  DependenceWalk<View> walk(view);
  walk.walk(root);
  std::vector<LeafDependence> result;
  result.reserve(walk.out.size());
  for (const auto& entry : walk.out)
    result.push_back({entry.key / 2, entry.key % 2 == 1, entry.dependence});
  return result;
}

}  // namespace

std::vector<LeafDependence> linearDependences(const ExprPtr& e) {
  ERGON_ASSERT(e != nullptr);
  return leafDependences(TreeView{}, e.get());
}

std::vector<LeafDependence> linearDependences(const Graph& g, NodeId root) {
  return leafDependences(GraphView{&g}, root);
}

}  // namespace ergon::expr
