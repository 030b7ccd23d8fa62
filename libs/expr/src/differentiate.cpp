// Symbolic differentiation by the chain rule.

#include "ergon/expr/differentiate.h"

#include <algorithm>

#include <unordered_map>

#include "ergon/base/error.h"
#include "ergon/expr/builders.h"

namespace ergon::expr {

namespace {

// Differentiates node by node; `memo` keeps the result of shared subtrees shared.
class Differentiator {
 public:
  explicit Differentiator(const std::function<ExprPtr(const Node&)>& leafDerivative)
      : leafDerivative_(leafDerivative) {}

  ExprPtr run(const ExprPtr& e) {
    if (auto it = memo_.find(e.get()); it != memo_.end()) return it->second;
    ExprPtr d = rule(e);
    memo_.emplace(e.get(), d);
    return d;
  }

 private:
  static ExprPtr zero() { return constant(0.0); }
  static ExprPtr one() { return constant(1.0); }
  static ExprPtr fn(Op op, const ExprPtr& a) { return make(op, {a}); }

  // The derivative of one node in terms of its operands and their derivatives.
  ExprPtr rule(const ExprPtr& e) {
    switch (e->op) {
      case Op::Constant:
      case Op::External:  // held constant between exchanges
        return zero();
      case Op::Symbol:
      case Op::Variable:
      case Op::Derivative:
      case Op::Time: {
        ExprPtr d = leafDerivative_ ? leafDerivative_(*e) : nullptr;
        return d ? d : zero();
      }
      case Op::Not: case Op::Lt: case Op::Le: case Op::Gt: case Op::Ge: case Op::Eq:
      case Op::Ne: case Op::And: case Op::Or: case Op::Sign: case Op::TableSlope:
        return zero();
      default:
        break;
    }
    const ExprPtr& a = e->args.at(0);
    const ExprPtr da = run(a);
    switch (e->op) {
      case Op::Neg: return neg(da);
      case Op::Add: return add(da, run(e->args.at(1)));
      case Op::Sub: return sub(da, run(e->args.at(1)));
      case Op::Mul: {
        const ExprPtr& b = e->args.at(1);
        return add(mul(da, b), mul(a, run(b)));
      }
      case Op::Div: {
        // (a/b)' = a'/b - a*b'/b^2
        const ExprPtr& b = e->args.at(1);
        return sub(div(da, b), div(mul(a, run(b)), mul(b, b)));
      }
      case Op::Pow: {
        // (a^b)' = b*a^(b-1)*a' + a^b*log(a)*b'; the second term only for non-constant b
        const ExprPtr& b = e->args.at(1);
        ExprPtr result = mul(mul(b, pow(a, sub(b, one()))), da);
        if (isConstant(b)) return result;
        return add(result, mul(mul(e, fn(Op::Log, a)), run(b)));
      }
      case Op::If:
        return make(Op::If, {a, run(e->args.at(1)), run(e->args.at(2))});
      case Op::Min:
        return make(Op::If, {make(Op::Lt, {a, e->args.at(1)}), da, run(e->args.at(1))});
      case Op::Max:
        return make(Op::If, {make(Op::Gt, {a, e->args.at(1)}), da, run(e->args.at(1))});
      case Op::Atan2: {
        // atan2(a, b)' = (b*a' - a*b') / (a^2 + b^2)
        const ExprPtr& b = e->args.at(1);
        return div(sub(mul(b, da), mul(a, run(b))), add(mul(a, a), mul(b, b)));
      }
      case Op::Sin: return mul(fn(Op::Cos, a), da);
      case Op::Cos: return mul(neg(fn(Op::Sin, a)), da);
      case Op::Tan: {
        const ExprPtr c = fn(Op::Cos, a);
        return div(da, mul(c, c));
      }
      case Op::Asin: return div(da, fn(Op::Sqrt, sub(one(), mul(a, a))));
      case Op::Acos: return neg(div(da, fn(Op::Sqrt, sub(one(), mul(a, a)))));
      case Op::Atan: return div(da, add(one(), mul(a, a)));
      case Op::Exp: return mul(e, da);
      case Op::Log: return div(da, a);
      case Op::Sqrt: return div(da, mul(constant(2.0), e));
      case Op::Abs: return mul(fn(Op::Sign, a), da);
      case Op::Table: return mul(make(Op::TableSlope, {a}, e->index), da);
      default:
        throw InternalError("internal error: cannot differentiate operator " +
                            std::to_string(static_cast<int>(e->op)));
    }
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

// Structural linearity test: see the header.
LinearDependence linearDependence(const ExprPtr& e, int index, bool isDerivative) {
  const Op leafOp = isDerivative ? Op::Derivative : Op::Variable;
  switch (e->op) {
    case Op::Variable: case Op::Derivative:
      return e->op == leafOp && e->index == index ? LinearDependence{true, true, 1.0} : LinearDependence{};
    case Op::Constant: case Op::Time: case Op::Symbol: case Op::External:
      return {};
    case Op::Neg: {
      LinearDependence a = linearDependence(e->args[0], index, isDerivative);
      a.coefficient = -a.coefficient;
      return a;
    }
    case Op::Add: case Op::Sub: {
      LinearDependence a = linearDependence(e->args[0], index, isDerivative);
      LinearDependence b = linearDependence(e->args[1], index, isDerivative);
      double sign = e->op == Op::Add ? 1.0 : -1.0;
      return {a.contains || b.contains, a.linear && b.linear, a.coefficient + sign * b.coefficient};
    }
    case Op::Mul: {
      LinearDependence a = linearDependence(e->args[0], index, isDerivative);
      LinearDependence b = linearDependence(e->args[1], index, isDerivative);
      if (!a.contains && !b.contains) return {};
      if (a.contains && !b.contains && isConstant(e->args[1]))
        return {true, a.linear, a.coefficient * e->args[1]->value};
      if (b.contains && !a.contains && isConstant(e->args[0]))
        return {true, b.linear, b.coefficient * e->args[0]->value};
      return {true, false, 0.0};
    }
    case Op::Div: {
      LinearDependence a = linearDependence(e->args[0], index, isDerivative);
      LinearDependence b = linearDependence(e->args[1], index, isDerivative);
      if (!a.contains && !b.contains) return {};
      if (a.contains && !b.contains && isConstant(e->args[1]))
        return {true, a.linear, a.coefficient / e->args[1]->value};
      return {true, false, 0.0};
    }
    default:
      for (const auto& arg : e->args)
        if (linearDependence(arg, index, isDerivative).contains) return {true, false, 0.0};
      return {};
  }
}

namespace {

// The walk behind linearDependences(): each subtree leaves its entries, sorted by key
// (2 * index + isDerivative), at the end of `out`; operators combine their operands' runs
// with the same arithmetic, in the same order, as linearDependence() does for one leaf.
class DependenceWalk {
 public:
  struct Entry {
    int key;
    LinearDependence dependence;
  };
  std::vector<Entry> out;

  void walk(const Node& e) {
    switch (e.op) {
      case Op::Variable: case Op::Derivative:
        out.push_back({2 * e.index + (e.op == Op::Derivative ? 1 : 0), LinearDependence{true, true, 1.0}});
        return;
      case Op::Constant: case Op::Time: case Op::Symbol: case Op::External:
        return;
      case Op::Neg: {
        const size_t first = out.size();
        walk(*e.args[0]);
        for (size_t k = first; k < out.size(); ++k) out[k].dependence.coefficient = -out[k].dependence.coefficient;
        return;
      }
      case Op::Add: case Op::Sub: {
        const size_t first = out.size();
        walk(*e.args[0]);
        const size_t middle = out.size();
        walk(*e.args[1]);
        combineSum(first, middle, e.op == Op::Add ? 1.0 : -1.0);
        return;
      }
      case Op::Mul: case Op::Div: {
        const size_t first = out.size();
        walk(*e.args[0]);
        walk(*e.args[1]);
        const bool constantRight = isConstant(e.args[1]);
        if (constantRight) {
          // Only the left operand has entries: a x * c, a x / c.
          const double c = e.args[1]->value;
          for (size_t k = first; k < out.size(); ++k) {
            double& coefficient = out[k].dependence.coefficient;
            coefficient = e.op == Op::Mul ? coefficient * c : coefficient / c;
          }
        } else if (e.op == Op::Mul && isConstant(e.args[0])) {
          // Only the right operand has entries: c * b x.
          const double c = e.args[0]->value;
          for (size_t k = first; k < out.size(); ++k) out[k].dependence.coefficient *= c;
        } else {
          makeNonlinear(first);
        }
        return;
      }
      default: {
        const size_t first = out.size();
        for (const auto& a : e.args) walk(*a);
        makeNonlinear(first);
        return;
      }
    }
  }

 private:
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
      if (takeLeft) ++i;
      if (takeRight) ++j;
    }
    out.resize(first);
    out.insert(out.end(), merged_.begin(), merged_.end());
  }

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

  std::vector<Entry> merged_;
};

}  // namespace

std::vector<LeafDependence> linearDependences(const ExprPtr& e) {
  DependenceWalk walk;
  walk.walk(*e);
  std::vector<LeafDependence> result;
  result.reserve(walk.out.size());
  for (const auto& entry : walk.out) result.push_back({entry.key / 2, entry.key % 2 == 1, entry.dependence});
  return result;
}

}  // namespace ergon::expr
