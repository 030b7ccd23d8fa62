#pragma once
// A graph expression read as a linear combination of leaves, and what solving it for one of
// its unknowns and folding (graph_rewrite.h: LinearFolder) makes at the least, so that the
// reduction can refuse a definition that could not fit without building it.

#include <utility>
#include <vector>

#include "ergon/expr/graph.h"

namespace ergon::expr {

/// constant + sum_k terms[k].second * terms[k].first, each term a leaf that is no constant
/// (Variable, Derivative, Time, External), each leaf once, terms in the order in which a
/// pre-order walk meets them. Coefficients are dimensionless factors of the leaves' values.
struct LeafLinearForm {
  double constant = 0.0;
  int constantUses = 0;  ///< constants met (several may sum differently when scaled)
  std::vector<std::pair<NodeId, double>> terms;
};

/// Collects `root` into `form` (its buffer reused) when it is such a combination: only +, -,
/// unary minus, products with a constant and quotients by a constant over leaves, no leaf
/// twice, at most kMaxLeafFormTerms terms. False otherwise (the form is then meaningless).
inline constexpr size_t kMaxLeafFormTerms = 64;
bool collectLeafLinearForm(const Graph& g, NodeId root, LeafLinearForm& form);

/// What LinearFolder::fold(-(rest) / a) is at least, where rest is the form's expression with
/// the unknown `index` (a Variable leaf with coefficient a) replaced by 0: `minSize`, a lower
/// bound on its node count as a tree (countUpTo), and `holdsDerivative`, whether it surely
/// holds a Derivative leaf. `known` is false when nothing is claimed: the unknown is not a
/// term, or a coefficient or the constant lies outside [1e-100, 1e100] (so that no product
/// of the folding can underflow to a dropped term).
struct SolvedFormBound {
  bool known = false;
  int minSize = 0;
  bool holdsDerivative = false;
};
SolvedFormBound solvedFormBound(const Graph& g, const LeafLinearForm& form, int index);

}  // namespace ergon::expr
