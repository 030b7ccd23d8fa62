#include "ergon/dae/reduction.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "ergon/base/error.h"
#include "ergon/expr/builders.h"
#include "ergon/expr/differentiate.h"
#include "ergon/expr/resolve.h"

namespace ergon::dae {

namespace ex = ergon::expr;

namespace {

// Unknowns referenced by an expression, split by Variable and Derivative.
void collectLeaves(const ex::ExprPtr& e, std::vector<int>& vars, std::vector<int>& ders) {
  ex::forEachNode(e, [&](const ex::Node& n) {
    if (n.op == ex::Op::Variable) vars.push_back(n.index);
    if (n.op == ex::Op::Derivative) ders.push_back(n.index);
  });
}

// Number of nodes of `e`, counting shared subtrees at each use, stopping past `limit`.
int countUpTo(const ex::ExprPtr& e, int limit) {
  int count = 1;
  for (const auto& a : e->args) {
    if (count > limit) break;
    count += countUpTo(a, limit - count);
  }
  return count;
}

// The constant coefficient c when `e` = c * y[v] + (terms without y[v]); nullopt when
// y[v] enters otherwise (or not at all). Walks +, -, unary minus, products and quotients
// by constants; anything else that holds y[v] makes it non-linear.
struct Linear {
  bool contains = false;
  bool linear = true;
  double coefficient = 0.0;
};
Linear linearIn(const ex::ExprPtr& e, int v) {
  switch (e->op) {
    case ex::Op::Variable:
      return e->index == v ? Linear{true, true, 1.0} : Linear{};
    case ex::Op::Constant: case ex::Op::Derivative: case ex::Op::Time: case ex::Op::Symbol:
      return {};
    case ex::Op::Neg: {
      Linear a = linearIn(e->args[0], v);
      a.coefficient = -a.coefficient;
      return a;
    }
    case ex::Op::Add: case ex::Op::Sub: {
      Linear a = linearIn(e->args[0], v), b = linearIn(e->args[1], v);
      double sign = e->op == ex::Op::Add ? 1.0 : -1.0;
      return {a.contains || b.contains, a.linear && b.linear, a.coefficient + sign * b.coefficient};
    }
    case ex::Op::Mul: {
      Linear a = linearIn(e->args[0], v), b = linearIn(e->args[1], v);
      if (!a.contains && !b.contains) return {};
      if (a.contains && !b.contains && ex::isConstant(e->args[1]))
        return {true, a.linear, a.coefficient * e->args[1]->value};
      if (b.contains && !a.contains && ex::isConstant(e->args[0]))
        return {true, b.linear, b.coefficient * e->args[0]->value};
      return {true, false, 0.0};
    }
    case ex::Op::Div: {
      Linear a = linearIn(e->args[0], v), b = linearIn(e->args[1], v);
      if (!a.contains && !b.contains) return {};
      if (a.contains && !b.contains && ex::isConstant(e->args[1]))
        return {true, a.linear, a.coefficient / e->args[1]->value};
      return {true, false, 0.0};
    }
    default: {
      for (const auto& arg : e->args)
        if (linearIn(arg, v).contains) return {true, false, 0.0};
      return {};
    }
  }
}

// How strongly we want to keep an unknown's name: states and element variables are kept in
// preference to junction and port variables, which are eliminated first.
int eliminationPreference(const Unknown& u) {
  if (u.role == UnknownRole::State) return 0;
  if (u.element.find('-') != std::string::npos) return 3;  // junction-to-junction bond
  return 1;
}

class Reducer {
 public:
  Reducer(const EquationSystem& full, const ReductionOptions& options)
      : full_(full), options_(options), n_(static_cast<int>(full.unknowns.size())) {}

  ReducedSystem run() {
    equations_ = full_.equations;
    alive_.assign(equations_.size(), true);
    definition_.assign(static_cast<size_t>(n_), nullptr);
    differential_.assign(static_cast<size_t>(n_), false);
    occurrences_.assign(static_cast<size_t>(n_), {});
    for (size_t i = 0; i < equations_.size(); ++i) index(static_cast<int>(i));

    // First aliases and constants (tiny definitions), then general substitution.
    pass(3);
    pass(options_.maxDefinitionSize);
    return finish();
  }

 private:
  // Records which unknowns equation i uses.
  void index(int i) {
    std::vector<int> vars, ders;
    collectLeaves(equations_[static_cast<size_t>(i)].residual, vars, ders);
    for (int v : vars) occurrences_[static_cast<size_t>(v)].insert(i);
    for (int v : ders) {
      occurrences_[static_cast<size_t>(v)].insert(i);
      differential_[static_cast<size_t>(v)] = true;
    }
  }

  // Tries to eliminate one unknown with each live equation, defining it by the equation;
  // equations changed by a substitution are tried again.
  void pass(int maxSize) {
    std::vector<int> work;
    for (size_t i = equations_.size(); i-- > 0;)
      if (alive_[i]) work.push_back(static_cast<int>(i));
    queued_.assign(equations_.size(), true);
    while (!work.empty()) {
      int i = work.back();
      work.pop_back();
      queued_[static_cast<size_t>(i)] = false;
      if (!alive_[static_cast<size_t>(i)]) continue;
      touched_.clear();
      if (!eliminateWith(i, maxSize)) continue;
      for (int j : touched_)
        if (alive_[static_cast<size_t>(j)] && !queued_[static_cast<size_t>(j)]) {
          queued_[static_cast<size_t>(j)] = true;
          work.push_back(j);
        }
    }
  }

  bool eliminateWith(int i, int maxSize) {
    const ex::ExprPtr& r = equations_[static_cast<size_t>(i)].residual;
    if (countUpTo(r, options_.maxEquationSize) > options_.maxEquationSize) return false;
    std::vector<int> vars, ders;
    collectLeaves(r, vars, ders);
    std::sort(vars.begin(), vars.end());
    vars.erase(std::unique(vars.begin(), vars.end()), vars.end());

    // Candidates: algebraic unknowns in which the residual is linear with a constant
    // coefficient; the least telling name goes first.
    std::sort(vars.begin(), vars.end(), [&](int a, int b) {
      int pa = eliminationPreference(full_.unknowns[static_cast<size_t>(a)]);
      int pb = eliminationPreference(full_.unknowns[static_cast<size_t>(b)]);
      return pa != pb ? pa > pb : a > b;
    });
    for (int v : vars) {
      if (differential_[static_cast<size_t>(v)]) continue;
      Linear lin = linearIn(r, v);
      if (!lin.contains || !lin.linear || lin.coefficient == 0.0 || !std::isfinite(lin.coefficient)) continue;
      ex::ExprPtr slope = ex::constant(lin.coefficient);
      ex::ExprPtr rest = ex::substitute(r, [&](const ex::Node& leaf) -> ex::ExprPtr {
        return leaf.op == ex::Op::Variable && leaf.index == v ? ex::constant(0.0) : nullptr;
      });
      ex::ExprPtr def = ex::div(ex::neg(rest), slope);
      if (countUpTo(def, maxSize) > maxSize) continue;
      // A definition holding derivatives would carry them out of the equations, hiding
      // from the solver which unknowns are differential: such equations stay.
      if (ex::containsNode(def, [](const ex::Node& node) { return node.op == ex::Op::Derivative; }))
        continue;
      eliminate(v, def, i);
      return true;
    }
    return false;
  }

  void eliminate(int v, const ex::ExprPtr& def, int definingEquation) {
    definition_[static_cast<size_t>(v)] = def;
    order_.push_back(v);
    bool alias = countUpTo(def, 3) <= 3;
    (alias ? aliasCount_ : substitutedCount_)++;
    alive_[static_cast<size_t>(definingEquation)] = false;
    removed_++;

    // Substitute into every other equation that uses v.
    std::set<int> users = occurrences_[static_cast<size_t>(v)];
    occurrences_[static_cast<size_t>(v)].clear();
    for (int j : users) {
      if (!alive_[static_cast<size_t>(j)]) continue;
      Equation& eq = equations_[static_cast<size_t>(j)];
      eq.residual = ex::substitute(eq.residual, [&](const ex::Node& leaf) -> ex::ExprPtr {
        return leaf.op == ex::Op::Variable && leaf.index == v ? def : nullptr;
      });
      if (ex::isConstant(eq.residual)) {
        double c = eq.residual->value;
        if (c != 0.0 && !(std::fabs(c) < 1e-300))
          throw InputError("equations of element '" + eq.element + "' contradict the rest of the model (" +
                           eq.what + " reduces to 0 = " + std::to_string(c) + ")");
        alive_[static_cast<size_t>(j)] = false;
        removed_++;
        continue;
      }
      index(j);
      touched_.push_back(j);
    }
  }

  ReducedSystem finish() {
    ReducedSystem out;
    out.aliasCount = aliasCount_;
    out.substitutedCount = substitutedCount_;
    out.removedEquations = removed_;
    out.system.tables = full_.tables;

    // Renumber the kept unknowns.
    out.reducedIndex.assign(static_cast<size_t>(n_), -1);
    for (int v = 0; v < n_; ++v) {
      if (definition_[static_cast<size_t>(v)]) continue;
      out.reducedIndex[static_cast<size_t>(v)] = static_cast<int>(out.system.unknowns.size());
      out.system.unknowns.push_back(full_.unknowns[static_cast<size_t>(v)]);
    }
    // One shared leaf per renumbered unknown and derivative.
    std::vector<ex::ExprPtr> varLeaf(out.system.unknowns.size()), derLeaf(out.system.unknowns.size());
    for (size_t k = 0; k < varLeaf.size(); ++k) {
      varLeaf[k] = ex::variable(static_cast<int>(k));
      derLeaf[k] = ex::derivative(static_cast<int>(k));
    }
    auto renumber = [&](const ex::ExprPtr& e) {
      return ex::substitute(e, [&](const ex::Node& leaf) -> ex::ExprPtr {
        if (leaf.op == ex::Op::Variable) return varLeaf[static_cast<size_t>(out.reducedIndex[static_cast<size_t>(leaf.index)])];
        if (leaf.op == ex::Op::Derivative)
          return derLeaf[static_cast<size_t>(out.reducedIndex[static_cast<size_t>(leaf.index)])];
        return nullptr;
      });
    };

    // Definitions in terms of kept unknowns only: resolve in reverse elimination order.
    std::vector<ex::ExprPtr> finalDef(static_cast<size_t>(n_));
    for (auto it = order_.rbegin(); it != order_.rend(); ++it) {
      int v = *it;
      finalDef[static_cast<size_t>(v)] = ex::substitute(definition_[static_cast<size_t>(v)],
                                                         [&](const ex::Node& leaf) -> ex::ExprPtr {
        if (leaf.op == ex::Op::Variable && finalDef[static_cast<size_t>(leaf.index)])
          return finalDef[static_cast<size_t>(leaf.index)];
        return nullptr;
      });
    }
    out.valueOf.resize(static_cast<size_t>(n_));
    for (int v = 0; v < n_; ++v) {
      out.valueOf[static_cast<size_t>(v)] =
          finalDef[static_cast<size_t>(v)] ? renumber(finalDef[static_cast<size_t>(v)])
                                           : varLeaf[static_cast<size_t>(out.reducedIndex[static_cast<size_t>(v)])];
    }
    for (size_t i = 0; i < equations_.size(); ++i) {
      if (!alive_[i]) continue;
      Equation eq = equations_[i];
      eq.residual = renumber(eq.residual);
      out.system.equations.push_back(std::move(eq));
    }
    return out;
  }

  const EquationSystem& full_;
  ReductionOptions options_;
  int n_;
  std::vector<Equation> equations_;
  std::vector<bool> alive_;
  std::vector<ex::ExprPtr> definition_;
  std::vector<bool> differential_;
  std::vector<std::set<int>> occurrences_;
  std::vector<int> order_;
  std::vector<bool> queued_;
  std::vector<int> touched_;
  int aliasCount_ = 0, substitutedCount_ = 0, removed_ = 0;
};

}  // namespace

ReducedSystem reduce(const EquationSystem& full, const ReductionOptions& options) {
  return Reducer(full, options).run();
}

}  // namespace ergon::dae
