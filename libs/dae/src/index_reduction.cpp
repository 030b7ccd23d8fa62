#include "ergon/dae/index_reduction.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>

#include <Eigen/Dense>

#include "ergon/base/error.h"
#include "ergon/expr/builders.h"
#include "ergon/expr/differentiate.h"
#include "ergon/expr/evaluate.h"
#include "ergon/expr/resolve.h"

namespace ergon::dae {

namespace ex = ergon::expr;

namespace {

/// During reduction, x_j^(m) (m-th time derivative of unknown j) is the leaf
/// Variable(j * kOrders + m).
constexpr int kOrders = 16;

int encode(int unknown, int order) {
  return unknown * kOrders + order;
}
int unknownOf(int code) {
  return code / kOrders;
}
int orderOf(int code) {
  return code % kOrders;
}

// Rewrites Variable j / Derivative j of the input into encoded order-0 / order-1 leaves.
ex::ExprPtr toEncoded(const ex::ExprPtr& e) {
  return ex::substitute(e, [](const ex::Node& leaf) -> ex::ExprPtr {
    if (leaf.op == ex::Op::Variable) return ex::variable(encode(leaf.index, 0));
    if (leaf.op == ex::Op::Derivative) return ex::variable(encode(leaf.index, 1));
    return nullptr;
  });
}

// d/dt of an encoded expression: x^(m) -> x^(m+1), t -> 1.
ex::ExprPtr timeDerivative(const ex::ExprPtr& e) {
  return ex::differentiate(e, [](const ex::Node& leaf) -> ex::ExprPtr {
    if (leaf.op == ex::Op::Variable) {
      if (orderOf(leaf.index) + 1 >= kOrders)
        throw InputError("index reduction needs derivatives of order 16 or more");
      return ex::variable(leaf.index + 1);
    }
    if (leaf.op == ex::Op::Time) return ex::constant(1.0);
    return nullptr;
  });
}

std::string derivativeName(const std::string& name, int order) {
  if (order == 0) return name;
  if (order == 1) return "der(" + name + ")";
  return "der" + std::to_string(order) + "(" + name + ")";
}

// The right-hand side f of an equation c*x' + g(t, y) = 0 that defines the derivative of one
// state x explicitly (c a non-zero constant, no other derivative in it): f = -g/c, with
// `state` set to x. nullptr when the equation is not of that form.
ex::ExprPtr explicitDerivative(const Equation& eq, int& state) {
  std::vector<int> derivatives;
  ex::forEachNode(eq.residual, [&](const ex::Node& node) {
    if (node.op == ex::Op::Derivative) derivatives.push_back(node.index);
  });
  std::sort(derivatives.begin(), derivatives.end());
  derivatives.erase(std::unique(derivatives.begin(), derivatives.end()), derivatives.end());
  if (derivatives.size() != 1) return nullptr;
  const ex::LinearDependence lin = ex::linearDependence(eq.residual, derivatives.front(), true);
  if (!lin.contains || !lin.linear || lin.coefficient == 0.0) return nullptr;
  state = derivatives.front();
  const ex::ExprPtr rest = ex::substitute(eq.residual, [&](const ex::Node& leaf) -> ex::ExprPtr {
    return leaf.op == ex::Op::Derivative ? ex::constant(0.0) : nullptr;
  });
  return ex::neg(ex::div(rest, ex::constant(lin.coefficient)));
}

}  // namespace

IndexReduction reduceIndex(const EquationSystem& sys, const StructureReport& structure) {
  const int n = static_cast<int>(sys.unknowns.size());
  const int m = static_cast<int>(sys.equations.size());

  // 1. The equations and their time derivatives F_i^(k), k = 0..nu_i.
  std::vector<int> nu(static_cast<size_t>(m), 0);
  for (const auto& [eq, times] : structure.differentiatedEquations)
    nu[static_cast<size_t>(eq)] = times;
  std::vector<std::vector<ex::ExprPtr>> derivatives(static_cast<size_t>(m));
  for (int i = 0; i < m; ++i) {
    derivatives[static_cast<size_t>(i)].push_back(
        toEncoded(sys.equations[static_cast<size_t>(i)].residual));
    for (int k = 1; k <= nu[static_cast<size_t>(i)]; ++k)
      derivatives[static_cast<size_t>(i)].push_back(
          timeDerivative(derivatives[static_cast<size_t>(i)].back()));
  }

  // 2. Highest order of each unknown in the differentiated system.
  std::vector<int> highest(static_cast<size_t>(n), 0);
  for (const auto& list : derivatives)
    for (const auto& e : list)
      ex::forEachNode(e, [&](const ex::Node& node) {
        if (node.op == ex::Op::Variable)
          highest[static_cast<size_t>(unknownOf(node.index))] =
              std::max(highest[static_cast<size_t>(unknownOf(node.index))], orderOf(node.index));
      });

  // Numeric point for the selection: start values, derivatives 0; a seeded random point
  // when the start point happens to be degenerate.
  std::vector<double> point(static_cast<size_t>(n * kOrders), 0.0);
  for (int j = 0; j < n; ++j)
    point[static_cast<size_t>(encode(j, 0))] = sys.unknowns[static_cast<size_t>(j)].start;
  std::mt19937 random(12345);

  // 3. Dummy derivatives, level by level (Mattsson-Soederlind).
  std::set<int> dummies;  // encoded
  int maxNu = 0;
  for (int v : nu)
    maxNu = std::max(maxNu, v);
  std::set<int> candidates;  // encoded x_j^(m)
  for (int j = 0; j < n; ++j)
    if (highest[static_cast<size_t>(j)] >= 1)
      candidates.insert(encode(j, highest[static_cast<size_t>(j)]));
  for (int s = 0; s < maxNu; ++s) {
    std::vector<ex::ExprPtr> level;
    std::vector<int> levelSource;
    for (int i = 0; i < m; ++i)
      if (nu[static_cast<size_t>(i)] - s >= 1) {
        level.push_back(derivatives[static_cast<size_t>(i)]
                                   [static_cast<size_t>(nu[static_cast<size_t>(i)] - s)]);
        levelSource.push_back(i);
      }
    if (level.empty()) break;

    // Candidates in order of preference: derivatives of unknowns without a given start
    // value first, then of storage states (momenta of inertias in derivative causality),
    // integrator states (positions, orientations) last, so that those stay integrated.
    std::vector<int> order(candidates.begin(), candidates.end());
    auto rank = [&](int code) {
      const Unknown& u = sys.unknowns[static_cast<size_t>(unknownOf(code))];
      return !u.fixedStart ? 0 : u.storage ? 1 : 2;
    };
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      if (rank(a) != rank(b)) return rank(a) < rank(b);
      return a > b;
    });
    // Which candidates each level equation holds: partial derivatives only where they can
    // be non-zero.
    std::vector<std::set<int>> holds(level.size());
    for (size_t r = 0; r < level.size(); ++r)
      ex::forEachNode(level[r], [&](const ex::Node& node) {
        if (node.op == ex::Op::Variable) holds[r].insert(node.index);
      });
    std::vector<std::vector<ex::ExprPtr>> partials(order.size());
    for (size_t c = 0; c < order.size(); ++c)
      for (size_t r = 0; r < level.size(); ++r)
        partials[c].push_back(holds[r].count(order[c]) ? ex::partial(level[r], order[c], false)
                                                       : nullptr);

    // Selection of columns that raise the numeric rank: Gram-Schmidt with column pivoting
    // within each preference tier (of the candidates of the best tier left, the one farthest,
    // relative to its own length, from the span of those chosen so far), so that the choice
    // is the best-conditioned one at the start point and does not depend on the order the
    // elements are written in (a pendulum in Cartesian coordinates keeps as its state the
    // coordinate whose constraint gradient is small). At a second point if the first is
    // degenerate.
    std::vector<int> selected;
    const Eigen::Index rows = static_cast<Eigen::Index>(level.size());
    for (int attempt = 0;
         attempt < 2 && static_cast<int>(selected.size()) < static_cast<int>(level.size());
         ++attempt) {
      selected.clear();
      if (attempt == 1)
        for (auto& v : point)
          v = std::uniform_real_distribution<double>(0.3, 1.7)(random);
      ex::EvalContext ctx;
      ctx.t = 0.0;
      ctx.y = point.data();
      ctx.tables = &sys.tables;
      // Each candidate's column, its length and what is left of it off the chosen span.
      std::vector<Eigen::VectorXd> rest(order.size());
      std::vector<double> length(order.size(), 0.0);
      std::vector<bool> open(order.size(), false);
      for (size_t c = 0; c < order.size(); ++c) {
        rest[c] = Eigen::VectorXd::Zero(rows);
        for (size_t r = 0; r < level.size(); ++r)
          if (partials[c][r])
            rest[c][static_cast<Eigen::Index>(r)] = ex::evaluate(partials[c][r], ctx);
        length[c] = rest[c].norm();
        open[c] = length[c] > 0.0 && std::isfinite(length[c]);
      }
      for (int tier = 0; tier <= 2; ++tier)
        while (selected.size() < level.size()) {
          size_t best = order.size();
          double bestLeft = 1e-10;  // accepted only when more than this fraction remains
          for (size_t c = 0; c < order.size(); ++c) {
            if (!open[c] || rank(order[c]) != tier) continue;
            const double left = rest[c].norm() / length[c];
            if (left > bestLeft) {
              bestLeft = left;
              best = c;
            }
          }
          if (best == order.size()) break;
          open[best] = false;
          selected.push_back(order[best]);
          // The others lose their part along the new direction (twice, for stability).
          const Eigen::VectorXd direction = rest[best] / rest[best].norm();
          for (size_t c = 0; c < order.size(); ++c)
            if (open[c])
              for (int pass = 0; pass < 2; ++pass)
                rest[c] -= direction.dot(rest[c]) * direction;
        }
    }
    if (selected.size() < level.size()) {
      std::set<std::string> elements;
      for (int i : levelSource)
        elements.insert(sys.equations[static_cast<size_t>(i)].element);
      std::string list;
      for (const auto& e : elements)
        list += (list.empty() ? "" : ", ") + e;
      throw InputError("index reduction failed: the differentiated constraints of " + list +
                       " are dependent (the model is singular or over-constrained)");
    }
    candidates.clear();
    for (int code : selected) {
      dummies.insert(code);
      if (orderOf(code) >= 1) candidates.insert(code - 1);
    }
  }

  // 4. New unknowns: for unknown j with top non-dummy order r, orders 0..r-1 are states,
  // order r is the derivative of state r-1 (or algebraic when r = 0), orders above r
  // are algebraic dummy derivatives.
  IndexReduction out;
  out.system.tables = sys.tables;
  std::vector<ex::ExprPtr> leafOf(static_cast<size_t>(n * kOrders));
  auto addUnknown = [&](const Unknown& base, int order, UnknownRole role) {
    Unknown u = base;
    u.name = derivativeName(base.name, order);
    if (order > 0) {
      u.role = role;
      u.start = 0.0;
      u.fixedStart = false;
    }
    out.system.unknowns.push_back(u);
    return static_cast<int>(out.system.unknowns.size()) - 1;
  };
  std::vector<std::pair<int, int>> chains;  // der(a) = b
  for (int j = 0; j < n; ++j) {
    const Unknown& u = sys.unknowns[static_cast<size_t>(j)];
    int c = highest[static_cast<size_t>(j)];
    int dummyCount = 0;
    for (int k = 0; k <= c; ++k)
      dummyCount += dummies.count(encode(j, k)) ? 1 : 0;
    int r = c - dummyCount;
    int previousState = -1;
    for (int k = 0; k <= c; ++k) {
      int code = encode(j, k);
      if (k < r) {
        int id = addUnknown(u, k, u.role);
        if (previousState >= 0) chains.push_back({previousState, id});
        leafOf[static_cast<size_t>(code)] = ex::variable(id);
        previousState = id;
      } else if (k == r && r >= 1) {
        leafOf[static_cast<size_t>(code)] = ex::derivative(previousState);
      } else {
        int id = addUnknown(u, k, u.role);
        leafOf[static_cast<size_t>(code)] = ex::variable(id);
        if (k > r && k >= 1) out.dummyDerivatives.push_back(derivativeName(u.name, k));
        if (k == 0 && u.fixedStart && c >= 1) out.statesMadeAlgebraic.push_back(u.name);
      }
    }
    if (c >= 1 && r == 0 && u.fixedStart) out.statesMadeAlgebraic.push_back(u.name);
  }
  std::sort(out.statesMadeAlgebraic.begin(), out.statesMadeAlgebraic.end());
  out.statesMadeAlgebraic.erase(
      std::unique(out.statesMadeAlgebraic.begin(), out.statesMadeAlgebraic.end()),
      out.statesMadeAlgebraic.end());

  // 5. Equations over the new unknowns.
  auto decode = [&](const ex::ExprPtr& e) {
    return ex::substitute(e, [&](const ex::Node& leaf) -> ex::ExprPtr {
      if (leaf.op != ex::Op::Variable) return nullptr;
      const ex::ExprPtr& mapped = leafOf[static_cast<size_t>(leaf.index)];
      if (!mapped) throw InternalError("index reduction: unmapped derivative");
      return mapped;
    });
  };
  for (int i = 0; i < m; ++i) {
    const Equation& eq = sys.equations[static_cast<size_t>(i)];
    for (size_t k = 0; k < derivatives[static_cast<size_t>(i)].size(); ++k) {
      Equation d = eq;
      d.residual = decode(derivatives[static_cast<size_t>(i)][k]);
      if (k > 0)
        d.what = eq.what +
                 (k == 1 ? ", differentiated" : ", differentiated " + std::to_string(k) + " times");
      out.system.equations.push_back(std::move(d));
    }
  }
  for (const auto& [a, b] : chains)
    out.system.equations.push_back({ex::sub(ex::derivative(a), ex::variable(b)),
                                    out.system.unknowns[static_cast<size_t>(a)].element,
                                    "state chain"});

  // The differentiated equations in terms of the states' own right-hand sides: a derivative
  // x' of a state that an undifferentiated equation or a chain defines explicitly (x' = f(t, y))
  // is replaced by f there. The dummy derivatives and everything computed from them (the
  // efforts of a kinematically driven mechanism) are then functions of t and y alone, as in
  // a semi-explicit index-1 DAE. Left as x', they would follow the solver's BDF derivative
  // x'_n = (alpha/h)(x_n - x_pred) + ..., which multiplies the Newton and rounding error of
  // the states by alpha/h: that error grows as the step shrinks, so an error test on these
  // algebraic unknowns with a small absolute tolerance would fail at any step size.
  std::map<int, ex::ExprPtr> rateOf;  // state (new numbering) -> f
  std::vector<bool> differentiated;   // per equation of out.system
  for (int i = 0; i < m; ++i)
    for (size_t k = 0; k < derivatives[static_cast<size_t>(i)].size(); ++k)
      differentiated.push_back(k > 0);
  differentiated.resize(out.system.equations.size(), false);  // the chains
  for (size_t e = 0; e < out.system.equations.size(); ++e) {
    if (differentiated[e]) continue;
    int state = -1;
    if (ex::ExprPtr f = explicitDerivative(out.system.equations[e], state))
      rateOf.emplace(state, f);
  }
  for (size_t e = 0; e < out.system.equations.size(); ++e) {
    if (!differentiated[e]) continue;
    Equation& eq = out.system.equations[e];
    eq.residual = ex::substitute(eq.residual, [&](const ex::Node& leaf) -> ex::ExprPtr {
      if (leaf.op != ex::Op::Derivative) return nullptr;
      auto rate = rateOf.find(leaf.index);
      return rate == rateOf.end() ? nullptr : rate->second;
    });
  }

  // 6. Values of the input's unknowns and derivatives.
  for (int j = 0; j < n; ++j) {
    out.valueOf.push_back(leafOf[static_cast<size_t>(encode(j, 0))]);
    ex::ExprPtr d =
        highest[static_cast<size_t>(j)] >= 1 ? leafOf[static_cast<size_t>(encode(j, 1))] : nullptr;
    out.derivativeOf.push_back(d ? d : ex::constant(0.0));
  }
  return out;
}

}  // namespace ergon::dae
