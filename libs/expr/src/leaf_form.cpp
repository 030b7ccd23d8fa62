// Linear combinations of leaves and the size of what solving one makes (see leaf_form.h).

#include "ergon/expr/leaf_form.h"

#include <cmath>

#include "ergon/expr/resolve.h"

namespace ergon::expr {

namespace {

// Whether a leaf can be a term of the form: an unknown, its derivative, time or an input.
bool isTermLeaf(Op op) {
  return op == Op::Variable || op == Op::Derivative || op == Op::Time || op == Op::External;
}

// Whether a nonzero magnitude is one that no product or quotient of the folding can take
// below the smallest normal double or past the largest.
bool inSafeRange(double x) {
  const double m = std::fabs(x);
  return m >= 1e-100 && m <= 1e100;
}

}  // namespace

// A pre-order walk with the scale each node is multiplied by (as LinearFolder collects).
bool collectLeafLinearForm(const Graph& g, NodeId root, LeafLinearForm& form) {
  form.constant = 0.0;
  form.constantUses = 0;
  form.terms.clear();
  detail::WalkStack<std::pair<NodeId, double>, 64> pending;
  pending.push_back({root, 1.0});
  while (!pending.empty()) {
    const auto [id, scale] = pending.pop();
    const Op op = g.op(id);
    if (op == Op::Constant) {
      form.constant += scale * g.value(id);
      ++form.constantUses;
      continue;
    }
    if (isTermLeaf(op)) {
      for (const auto& term : form.terms)
        if (term.first == id) return false;  // a leaf twice: folding may merge or cancel it
      if (form.terms.size() == kMaxLeafFormTerms) return false;
      form.terms.emplace_back(id, scale);
      continue;
    }
    const NodeId a = g.arg(id, 0);
    switch (op) {
      case Op::Add:
        pending.push_back({g.arg(id, 1), scale});
        pending.push_back({a, scale});
        break;
      case Op::Sub:
        pending.push_back({g.arg(id, 1), -scale});
        pending.push_back({a, scale});
        break;
      case Op::Neg:
        pending.push_back({a, -scale});
        break;
      case Op::Mul:
      case Op::Div: {
        // (Every scale in the safe range, so that the folder's scales, which differ from
        // these by the factor 1/a of solvedFormBound, neither underflow nor overflow.)
        const NodeId b = g.arg(id, 1);
        double scaled = 0.0;
        if (op == Op::Mul && g.isConstant(a))
          pending.push_back({b, scaled = scale * g.value(a)});
        else if (g.isConstant(b))
          pending.push_back({a, scaled = op == Op::Mul ? scale * g.value(b) : scale / g.value(b)});
        else
          return false;
        if (!inSafeRange(scaled)) return false;
        break;
      }
      default:  // another operator, or a Symbol
        return false;
    }
  }
  return true;
}

// The folded definition is a sum of parts, one per other term and one for a nonzero
// constant: a term whose coefficient is not +-1 is at least a product with a constant (3
// nodes, the sign absorbed into the sum), any other term at least its leaf; k parts need at
// least k - 1 sums. (The constant counts only when it is one constant of the expression:
// several may cancel in one order of summation and not in another.) Folding keeps every term: each
// leaf is there once, and no coefficient can round to 0 in the safe range. A combination the folder
// leaves as it is has the same bound: there a coefficient that is not +-1 is a product or quotient
// on the leaf itself.
SolvedFormBound solvedFormBound(const Graph& g, const LeafLinearForm& form, int index) {
  SolvedFormBound bound;
  double a = 0.0;
  bool found = false;
  for (const auto& [leaf, c] : form.terms) {
    if (!inSafeRange(c)) return bound;
    if (g.op(leaf) == Op::Variable && g.index(leaf) == index) {
      a = c;
      found = true;
    }
  }
  if (!found || (form.constant != 0.0 && !inSafeRange(form.constant))) return bound;
  // (A ratio this far from +-1 cannot become +-1 by the rounding of the folder's own
  // products, which differ from c / a by a few units in the last place.)
  constexpr double kUnitTolerance = 1e-9;
  int parts = 0;
  int size = 0;
  for (const auto& [leaf, c] : form.terms) {
    if (g.op(leaf) == Op::Variable && g.index(leaf) == index) continue;
    ++parts;
    const double ratio = std::fabs(c / a);
    size += std::fabs(ratio - 1.0) > kUnitTolerance ? 3 : 1;
    bound.holdsDerivative = bound.holdsDerivative || g.op(leaf) == Op::Derivative;
  }
  if (form.constantUses == 1 && form.constant != 0.0) {
    ++parts;
    ++size;
  }
  bound.minSize = parts == 0 ? 1 : size + parts - 1;
  bound.known = true;
  return bound;
}

}  // namespace ergon::expr
