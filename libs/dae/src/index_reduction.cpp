#include "ergon/dae/index_reduction.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <set>

#include <Eigen/Dense>

#include "ergon/base/error.h"
#include "ergon/expr/builders.h"
#include "ergon/expr/differentiate.h"
#include "ergon/expr/evaluate.h"
#include "ergon/expr/recipe_trace.h"
#include "ergon/expr/resolve.h"
#include "ergon/expr/tape.h"
#include "pivoted_qr_quality.h"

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
  if (!lin.contains || !lin.linear ||
      ex::traced::equals({lin.coefficient, lin.recipe}, 0.0, "a derivative's coefficient"))
    return nullptr;
  state = derivatives.front();
  const ex::ExprPtr rest = ex::substitute(eq.residual, [&](const ex::Node& leaf) -> ex::ExprPtr {
    return leaf.op == ex::Op::Derivative ? ex::constant(0.0) : nullptr;
  });
  ex::ExprPtr coefficient = ex::constant(lin.coefficient);
  if (ex::RecipeTrace* trace = ex::activeTrace()) trace->tag(coefficient, lin.recipe);
  return ex::neg(ex::div(rest, coefficient));
}

}  // namespace

// The equations and their time derivatives, the orders they reach, and for each level of
// the dummy-derivative selection its equations and the partial derivatives of those with
// respect to every unknown that can be a candidate there: what choosing the dummy
// derivatives at any point needs, kept for the run (read only).
struct DerivativeLevels {
  EquationSystem input;
  int n = 0;
  int m = 0;
  std::vector<int> nu;                                ///< per equation: times differentiated
  std::vector<std::vector<ex::ExprPtr>> derivatives;  ///< per equation: F_i^(k), encoded
  std::vector<int> highest;                           ///< per unknown: highest order
  struct Level {
    std::vector<ex::ExprPtr> rows;  ///< the equations of this level (encoded)
    std::vector<int> source;        ///< the input equation of each row
    /// For each unknown's code that can be a candidate here (x_j^(highest_j - s)): the
    /// partial derivative of each row (nullptr where the row does not hold it).
    std::map<int, std::vector<ex::ExprPtr>> partials;
    /// The non-null partials compiled, in `partials` order (column by column, row by row),
    /// with the row and column of each output.
    std::unique_ptr<ex::Tape> tape;
    std::vector<std::pair<int, int>> entries;  ///< (row, column) of each tape output
  };
  std::vector<Level> levels;

  /// Per unknown: whether it is a rate of an integrator state (an equation
  /// c x' + sum k_i u_i = 0 with x an integrator, c and the k_i constants: a joint rate, or the
  /// momenta whose velocities make one).
  std::vector<bool> integratorRate;

  // Preference tier of a candidate: derivatives of unknowns without a given start value
  // first, then of storage states (momenta of inertias in derivative causality), then of the
  // rates of integrator states, integrator states (positions, orientations) last, so that
  // those stay integrated. A rate of a position keeps its derivative, the position's second
  // derivative, while it can: in a tree of joints the joint rates never become singular
  // states, whereas a body's momentum chosen instead can (the forward robot,
  // docs/mechanics3d.md).
  int rank(int code) const {
    const auto j = static_cast<size_t>(unknownOf(code));
    const Unknown& u = input.unknowns[j];
    if (u.fixedStart && !u.storage) return 3;
    if (integratorRate[j]) return 2;
    return !u.fixedStart ? 0 : 1;
  }
};

namespace {

// The Jacobian of a level's rows with respect to all its possible candidates at (t, point),
// each row scaled to unit length (so that the equations' units do not matter), with the
// candidates' codes in `codes` (column order).
Eigen::MatrixXd levelJacobian(const DerivativeLevels::Level& level, double t, const double* point,
                              std::vector<int>& codes) {
  codes.clear();
  for (const auto& entry : level.partials)
    codes.push_back(entry.first);
  const auto rows = static_cast<Eigen::Index>(level.rows.size());
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(rows, static_cast<Eigen::Index>(codes.size()));
  std::vector<double> scratch(static_cast<size_t>(level.tape->registerCount()));
  std::vector<double> values(level.entries.size());
  level.tape->evaluate(t, point, nullptr, scratch.data(), values.data());
  for (size_t k = 0; k < values.size(); ++k)
    jacobian(level.entries[k].first, level.entries[k].second) = values[k];
  for (Eigen::Index r = 0; r < rows; ++r) {
    const double norm = jacobian.row(r).norm();
    if (norm > 0.0 && std::isfinite(norm)) jacobian.row(r) /= norm;
  }
  return jacobian;
}

// Selection of columns that raise the numeric rank: Gram-Schmidt with column pivoting
// within each preference tier (of the candidates of the best tier left, the one with the
// most left off the span of those chosen so far, in the row-scaled Jacobian), so that the
// choice is the best-conditioned one at the point and does not depend on the order the
// elements are written in (a pendulum in Cartesian coordinates keeps as its state the
// coordinate whose constraint gradient is small).
std::vector<int> pivotedSelection(const DerivativeLevels& d, const DerivativeLevels::Level& level,
                                  const std::vector<int>& order, double t, const double* point) {
  std::vector<int> codes;
  const Eigen::MatrixXd jacobian = levelJacobian(level, t, point, codes);
  std::vector<Eigen::VectorXd> rest(order.size());
  std::vector<bool> open(order.size(), false);
  for (size_t c = 0; c < order.size(); ++c) {
    auto at = std::lower_bound(codes.begin(), codes.end(), order[c]);
    if (at == codes.end() || *at != order[c]) {
      rest[c] = Eigen::VectorXd::Zero(jacobian.rows());
      continue;
    }
    rest[c] = jacobian.col(at - codes.begin());
    const double length = rest[c].norm();
    open[c] = length > 0.0 && std::isfinite(length);
  }
  std::vector<int> selected;
  for (int tier = 0; tier <= 3; ++tier)
    while (selected.size() < level.rows.size()) {
      size_t best = order.size();
      double bestLeft = 1e-10;  // accepted only when more than this is left
      for (size_t c = 0; c < order.size(); ++c) {
        if (!open[c] || d.rank(order[c]) != tier) continue;
        const double left = rest[c].norm();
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
  return selected;
}

// The candidates of the first level: the highest derivative of every unknown that has one.
std::set<int> firstCandidates(const DerivativeLevels& d) {
  std::set<int> candidates;
  for (int j = 0; j < d.n; ++j)
    if (d.highest[static_cast<size_t>(j)] >= 1)
      candidates.insert(encode(j, d.highest[static_cast<size_t>(j)]));
  return candidates;
}

// Candidates in order of preference (tier, then the higher code first).
std::vector<int> preferenceOrder(const DerivativeLevels& d, const std::set<int>& candidates) {
  std::vector<int> order(candidates.begin(), candidates.end());
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    if (d.rank(a) != d.rank(b)) return d.rank(a) < d.rank(b);
    return a > b;
  });
  return order;
}

// The dummy derivatives chosen at `point` (encoded values of every x_j^(k)), level by level
// (Mattsson-Soederlind). Empty when a level's differentiated constraints are dependent at the
// point; `failedLevel` is then that level.
std::set<int> chooseDummies(const DerivativeLevels& d, double t, const double* point,
                            int& failedLevel) {
  std::set<int> dummies;
  std::set<int> candidates = firstCandidates(d);
  failedLevel = -1;
  for (size_t s = 0; s < d.levels.size(); ++s) {
    const DerivativeLevels::Level& level = d.levels[s];
    std::vector<int> selected =
        pivotedSelection(d, level, preferenceOrder(d, candidates), t, point);
    if (selected.size() < level.rows.size()) {
      failedLevel = static_cast<int>(s);
      return {};
    }
    candidates.clear();
    for (int code : selected) {
      dummies.insert(code);
      if (orderOf(code) >= 1) candidates.insert(code - 1);
    }
  }
  return dummies;
}

// The dummy derivatives chosen at t = 0 and `point`, or at a seeded random point (then in
// `point`) when they cannot be chosen there; `failedLevel` as chooseDummies gives it.
std::set<int> chooseDummiesAt(const DerivativeLevels& d, std::vector<double>& point,
                              int& failedLevel) {
  std::set<int> dummies = chooseDummies(d, 0.0, point.data(), failedLevel);
  if (failedLevel >= 0) {
    std::mt19937 random(12345);
    for (auto& v : point)
      v = std::uniform_real_distribution<double>(0.3, 1.7)(random);
    dummies = chooseDummies(d, 0.0, point.data(), failedLevel);
  }
  return dummies;
}

// Under a recipe trace: `d` with the recipes' values `recipeValues` in its levels' compiled
// partials (each tape copied, its constant slots with a recipe rewritten: Tape::
// withRecipeValues), what choosing the dummy derivatives for those values reads. With
// `rewrite` (a RecipeRewriter of the same values) the trees are rewritten too, so that the
// index-1 systems assembled from the copy are those a build with the values assembles.
std::shared_ptr<const DerivativeLevels> withRecipeValues(
    const DerivativeLevels& d, const std::vector<double>& recipeValues,
    const std::function<ex::ExprPtr(const ex::ExprPtr&)>& rewrite = nullptr) {
  auto tree = [&](const ex::ExprPtr& e) { return rewrite && e ? rewrite(e) : e; };
  auto out = std::make_shared<DerivativeLevels>();
  out->input.unknowns = d.input.unknowns;
  for (Unknown& u : out->input.unknowns)
    if (u.startRecipe >= 0) u.start = recipeValues[static_cast<size_t>(u.startRecipe)];
  out->input.tables = d.input.tables;
  out->input.names = d.input.names;
  out->n = d.n;
  out->m = d.m;
  out->nu = d.nu;
  out->highest = d.highest;
  out->integratorRate = d.integratorRate;
  if (rewrite) {
    out->input.equations = d.input.equations;
    for (auto& eq : out->input.equations)
      eq.residual = tree(eq.residual);
    out->derivatives = d.derivatives;
    for (auto& orders : out->derivatives)
      for (auto& e : orders)
        e = tree(e);
  }
  for (const auto& level : d.levels) {
    DerivativeLevels::Level copy;
    copy.rows = level.rows;
    copy.source = level.source;
    copy.partials = level.partials;
    if (rewrite) {
      for (auto& row : copy.rows)
        row = tree(row);
      for (auto& entry : copy.partials)
        for (auto& partial : entry.second)
          partial = tree(partial);
    }
    copy.entries = level.entries;
    copy.tape =
        std::make_unique<ex::Tape>(level.tape->withRecipeValues(recipeValues, &out->input.tables));
    out->levels.push_back(std::move(copy));
  }
  return out;
}

// The quality of `level`'s chosen candidates at (t, point): the smallest |R_kk| of the QR
// factorisation with column pivoting of the level's row-scaled Jacobian (levelJacobian's
// scaling) restricted to the candidates in `columns` (their column indices, as many as the
// level has rows); 0 when singular, at most 1 (pivoted_qr_quality.h).
double chosenColumnsQuality(const DerivativeLevels::Level& level, const std::vector<int>& columns,
                            double t, const double* point) {
  const size_t n = level.rows.size();
  std::vector<double> scratch(static_cast<size_t>(level.tape->registerCount()));
  std::vector<double> values(level.entries.size());
  level.tape->evaluate(t, point, nullptr, scratch.data(), values.data());

  // Each row's length over every candidate of the level, by which its entries are divided.
  std::vector<double> length(n, 0.0);
  for (size_t k = 0; k < values.size(); ++k)
    length[static_cast<size_t>(level.entries[k].first)] += values[k] * values[k];
  for (double& l : length)
    l = std::sqrt(l);

  // The chosen columns' scaled entries, row by row.
  std::vector<int> chosenIndex(level.partials.size(), -1);  // per level column: its place
  for (size_t c = 0; c < columns.size(); ++c)
    chosenIndex[static_cast<size_t>(columns[c])] = static_cast<int>(c);
  SparseRows chosen;
  chosen.size = n;
  chosen.rowStart.assign(n + 1, 0);
  for (const auto& [row, column] : level.entries)
    if (chosenIndex[static_cast<size_t>(column)] >= 0)
      ++chosen.rowStart[static_cast<size_t>(row) + 1];
  for (size_t r = 0; r < n; ++r)
    chosen.rowStart[r + 1] += chosen.rowStart[r];
  chosen.entries.resize(static_cast<size_t>(chosen.rowStart[n]));
  std::vector<int> fill(chosen.rowStart.begin(), chosen.rowStart.end() - 1);
  // (The level's entries are column by column, so each row's come in column order.)
  for (size_t k = 0; k < values.size(); ++k) {
    const auto [row, column] = level.entries[k];
    const int c = chosenIndex[static_cast<size_t>(column)];
    if (c < 0) continue;
    const double l = length[static_cast<size_t>(row)];
    const double v = l > 0.0 && std::isfinite(l) ? values[k] / l : values[k];
    if (!std::isfinite(v)) return 0.0;
    chosen.entries[static_cast<size_t>(fill[static_cast<size_t>(row)]++)] = {c, v};
  }
  return smallestPivotedQrDiagonal(chosen);
}

// The quality of the dummy derivatives `dummies` at (t, point): the smallest over the levels
// of chosenColumnsQuality, an estimate of the smallest singular value of the level's
// row-scaled Jacobian columns of its dummies (0 when singular; at most 1 for a level of one
// row).
double qualityOf(const DerivativeLevels& d, const std::vector<int>& dummies, double t,
                 const double* point) {
  double quality = 1.0;
  for (size_t s = 0; s < d.levels.size(); ++s) {
    const DerivativeLevels::Level& level = d.levels[s];
    // The level's column of each of its dummies (the columns are the partials' codes).
    std::vector<int> codes;
    codes.reserve(level.partials.size());
    for (const auto& entry : level.partials)
      codes.push_back(entry.first);
    std::vector<int> columns;
    for (int code : dummies) {
      if (d.highest[static_cast<size_t>(unknownOf(code))] - orderOf(code) != static_cast<int>(s))
        continue;
      auto at = std::lower_bound(codes.begin(), codes.end(), code);
      if (at == codes.end() || *at != code || columns.size() == level.rows.size()) return 0.0;
      columns.push_back(static_cast<int>(at - codes.begin()));
    }
    if (columns.size() != level.rows.size()) return 0.0;
    quality = std::min(quality, chosenColumnsQuality(level, columns, t, point));
  }
  return quality;
}

// The differentiated equations, the highest orders and the levels with their partial
// derivatives, for `sys` and the differentiations `structure` lists.
std::shared_ptr<DerivativeLevels> differentiate(const EquationSystem& sys,
                                                const StructureReport& structure) {
  auto d = std::make_shared<DerivativeLevels>();
  d->input = sys;
  d->n = static_cast<int>(sys.unknowns.size());
  d->m = static_cast<int>(sys.equations.size());
  const int n = d->n;
  const int m = d->m;

  // 1. The equations and their time derivatives F_i^(k), k = 0..nu_i.
  d->nu.assign(static_cast<size_t>(m), 0);
  for (const auto& [eq, times] : structure.differentiatedEquations)
    d->nu[static_cast<size_t>(eq)] = times;
  d->derivatives.resize(static_cast<size_t>(m));
  for (int i = 0; i < m; ++i) {
    auto& list = d->derivatives[static_cast<size_t>(i)];
    list.push_back(toEncoded(sys.equations[static_cast<size_t>(i)].residual));
    for (int k = 1; k <= d->nu[static_cast<size_t>(i)]; ++k)
      list.push_back(timeDerivative(list.back()));
  }

  // The rates of integrator states: equations c x' + k_1 u_1 + ... + k_r u_r = 0 over one
  // integrator state x and other unknowns u_i, all with constant coefficients (a joint's rate,
  // or the difference of two bodies' angular velocities about its axis).
  d->integratorRate.assign(static_cast<size_t>(n), false);
  for (const Equation& eq : sys.equations) {
    std::set<int> derivatives, variables;
    ex::forEachNode(eq.residual, [&](const ex::Node& node) {
      if (node.op == ex::Op::Derivative) derivatives.insert(node.index);
      if (node.op == ex::Op::Variable) variables.insert(node.index);
    });
    if (derivatives.size() != 1 || variables.empty()) continue;
    const int x = *derivatives.begin();
    const Unknown& state = sys.unknowns[static_cast<size_t>(x)];
    if (!state.fixedStart || state.storage || variables.count(x) != 0) continue;
    const ex::LinearDependence own = ex::linearDependence(eq.residual, x, true);
    bool linear = own.linear && own.coefficient != 0.0;
    for (int u : variables) {
      const ex::LinearDependence term = ex::linearDependence(eq.residual, u, false);
      linear = linear && term.linear && term.coefficient != 0.0;
    }
    if (!linear) continue;
    for (int u : variables)
      d->integratorRate[static_cast<size_t>(u)] = true;
  }

  // 2. Highest order of each unknown in the differentiated system.
  d->highest.assign(static_cast<size_t>(n), 0);
  for (const auto& list : d->derivatives)
    for (const auto& e : list)
      ex::forEachNode(e, [&](const ex::Node& node) {
        if (node.op == ex::Op::Variable)
          d->highest[static_cast<size_t>(unknownOf(node.index))] =
              std::max(d->highest[static_cast<size_t>(unknownOf(node.index))], orderOf(node.index));
      });

  // 3. The levels: level s holds the equations differentiated at least s + 1 times, each
  // at its (nu_i - s)-th derivative; its candidates are x_j^(highest_j - s).
  int maxNu = 0;
  for (int v : d->nu)
    maxNu = std::max(maxNu, v);
  for (int s = 0; s < maxNu; ++s) {
    DerivativeLevels::Level level;
    for (int i = 0; i < m; ++i)
      if (d->nu[static_cast<size_t>(i)] - s >= 1) {
        level.rows.push_back(d->derivatives[static_cast<size_t>(i)][static_cast<size_t>(
            d->nu[static_cast<size_t>(i)] - s)]);
        level.source.push_back(i);
      }
    if (level.rows.empty()) break;
    // Which candidates each row holds: partial derivatives only where they can be non-zero.
    std::vector<std::set<int>> holds(level.rows.size());
    for (size_t r = 0; r < level.rows.size(); ++r)
      ex::forEachNode(level.rows[r], [&](const ex::Node& node) {
        if (node.op == ex::Op::Variable) holds[r].insert(node.index);
      });
    for (int j = 0; j < n; ++j) {
      const int order = d->highest[static_cast<size_t>(j)] - s;
      if (d->highest[static_cast<size_t>(j)] < 1 || order < 0) continue;
      const int code = encode(j, order);
      std::vector<ex::ExprPtr> column(level.rows.size());
      bool any = false;
      for (size_t r = 0; r < level.rows.size(); ++r)
        if (holds[r].count(code)) {
          column[r] = ex::partial(level.rows[r], code, false);
          any = true;
        }
      if (any) level.partials.emplace(code, std::move(column));
    }
    std::vector<ex::ExprPtr> compiled;
    int columnIndex = 0;
    for (const auto& [code, column] : level.partials) {
      for (size_t r = 0; r < column.size(); ++r)
        if (column[r]) {
          compiled.push_back(column[r]);
          level.entries.emplace_back(static_cast<int>(r), columnIndex);
        }
      ++columnIndex;
    }
    level.tape = std::make_unique<ex::Tape>(compiled, &d->input.tables);
    d->levels.push_back(std::move(level));
  }
  return d;
}

// The index-1 system for the dummy derivatives `dummies` (encoded) over the differentiated
// equations of `d`.
IndexReduction assemble(const std::shared_ptr<const DerivativeLevels>& levels,
                        const std::set<int>& dummies) {
  const DerivativeLevels& d = *levels;
  const EquationSystem& sys = d.input;
  const int n = d.n;
  const int m = d.m;
  const auto& highest = d.highest;
  const auto& derivatives = d.derivatives;

  // 4. New unknowns: for unknown j with top non-dummy order r, orders 0..r-1 are states,
  // order r is the derivative of state r-1 (or algebraic when r = 0), orders above r
  // are algebraic dummy derivatives.
  IndexReduction out;
  out.levels = levels;
  out.dummies.assign(dummies.begin(), dummies.end());
  out.system.tables = sys.tables;
  out.system.names = sys.names;
  out.slots.resize(static_cast<size_t>(n));
  std::vector<ex::ExprPtr> leafOf(static_cast<size_t>(n * kOrders));
  auto addUnknown = [&](const Unknown& base, int order, UnknownRole role) {
    Unknown u = base;
    u.order = static_cast<std::uint8_t>(order);  // named der(...) on demand
    if (order > 0) {
      u.role = role;
      u.start = 0.0;
      u.startRecipe = -1;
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
    auto& slots = out.slots[static_cast<size_t>(j)];
    for (int k = 0; k <= c; ++k) {
      int code = encode(j, k);
      if (k < r) {
        int id = addUnknown(u, k, u.role);
        if (previousState >= 0) chains.push_back({previousState, id});
        leafOf[static_cast<size_t>(code)] = ex::variable(id);
        slots.push_back({id, false, true});
        previousState = id;
      } else if (k == r && r >= 1) {
        leafOf[static_cast<size_t>(code)] = ex::derivative(previousState);
        slots.push_back({previousState, true, false});
      } else {
        int id = addUnknown(u, k, u.role);
        leafOf[static_cast<size_t>(code)] = ex::variable(id);
        slots.push_back({id, false, false});
        if (k > r && k >= 1) out.dummyDerivatives.push_back(out.system.nameOf(id));
        if (k == 0 && u.fixedStart && c >= 1) out.statesMadeAlgebraic.push_back(sys.nameOf(j));
      }
    }
    if (c >= 1 && r == 0 && u.fixedStart) out.statesMadeAlgebraic.push_back(sys.nameOf(j));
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
      Equation e = eq;
      e.residual = decode(derivatives[static_cast<size_t>(i)][k]);
      if (k > 0)
        e.what = eq.what +
                 (k == 1 ? ", differentiated" : ", differentiated " + std::to_string(k) + " times");
      out.system.equations.push_back(std::move(e));
    }
  }
  for (const auto& [a, b] : chains)
    out.system.equations.push_back({ex::sub(ex::derivative(a), ex::variable(b)),
                                    std::string(out.system.unknownElement(a)), "state chain"});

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
    ex::ExprPtr der =
        highest[static_cast<size_t>(j)] >= 1 ? leafOf[static_cast<size_t>(encode(j, 1))] : nullptr;
    out.derivativeOf.push_back(der ? der : ex::constant(0.0));
  }
  return out;
}

}  // namespace

IndexReduction reduceIndex(const EquationSystem& sys, const StructureReport& structure) {
  const std::shared_ptr<const DerivativeLevels> levels = differentiate(sys, structure);
  const DerivativeLevels& d = *levels;

  // Numeric point for the selection: start values, derivatives 0; a seeded random point
  // when the start point happens to be degenerate.
  std::vector<double> point(static_cast<size_t>(d.n * kOrders), 0.0);
  for (int j = 0; j < d.n; ++j)
    point[static_cast<size_t>(encode(j, 0))] = sys.unknowns[static_cast<size_t>(j)].start;
  const std::vector<double> startPoint = point;
  int failedLevel = -1;
  std::set<int> dummies = chooseDummiesAt(d, point, failedLevel);
  // Under a recipe trace: the choice was taken on the partials' values; when they hold
  // varied parameters, a guard chooses again with a run's values (the levels' tapes copied
  // with their constant slots rewritten) and holds when the choice is the same.
  if (ex::RecipeTrace* trace = ex::activeTrace(); trace && failedLevel < 0) {
    // (Start values made from varied parameters are the choice's point: a run chooses at its
    // own start.)
    bool traced = false;
    for (const Unknown& u : sys.unknowns)
      traced = traced || u.startRecipe >= 0;
    for (const auto& level : d.levels)
      for (const auto& entry : level.partials)
        for (const auto& partial : entry.second)
          traced = traced || (partial && trace->holdsRecipe(partial));
    if (traced)
      trace->guardChoice(
          [levels, startPoint, dummies](const std::vector<double>& recipeValues) {
            const std::shared_ptr<const DerivativeLevels> run =
                withRecipeValues(*levels, recipeValues);
            std::vector<double> at = startPoint;
            for (int j = 0; j < run->n; ++j)
              at[static_cast<size_t>(encode(j, 0))] =
                  run->input.unknowns[static_cast<size_t>(j)].start;
            int failed = -1;
            return chooseDummiesAt(*run, at, failed) == dummies && failed < 0;
          },
          "the index reduction's choice of dummy derivatives");
  }
  if (failedLevel >= 0) {
    std::set<std::string> elements;
    for (int i : d.levels[static_cast<size_t>(failedLevel)].source)
      elements.insert(sys.equations[static_cast<size_t>(i)].element);
    std::string list;
    for (const auto& e : elements)
      list += (list.empty() ? "" : ", ") + e;
    throw InputError("index reduction failed: the differentiated constraints of " + list +
                     " are dependent (the model is singular or over-constrained)");
  }
  return assemble(levels, dummies);
}

ex::ExprPtr overIndexReduction(const IndexReduction& reduction, const ex::ExprPtr& e) {
  return ex::substitute(e, [&](const ex::Node& leaf) -> ex::ExprPtr {
    if (leaf.op == ex::Op::Variable) return reduction.valueOf[static_cast<size_t>(leaf.index)];
    if (leaf.op == ex::Op::Derivative)
      return reduction.derivativeOf[static_cast<size_t>(leaf.index)];
    return nullptr;
  });
}

namespace {

// Whether the choice `dummies` is regular at every point of `level` (level number `s`): its
// columns' matrix is, after permutations, triangular with a non-zero constant on the diagonal
// (each dummy derivative defined explicitly by its own equation from the states and the
// dummies before it; an entry no row holds is zero everywhere), found by peeling rows and
// columns with one entry left whose entry is such a constant. Its determinant is then the
// product of those constants at every point: the choice never becomes singular, and no other
// choice can be needed.
bool regularEverywhere(const DerivativeLevels& d, size_t s, const std::vector<int>& dummies) {
  const DerivativeLevels::Level& level = d.levels[s];
  const size_t n = level.rows.size();
  // The chosen columns' partials (row, column, partial).
  struct Entry {
    size_t row, column;
    const ex::ExprPtr* partial;
  };
  std::vector<Entry> entries;
  size_t columns = 0;
  for (int code : dummies) {
    if (d.highest[static_cast<size_t>(unknownOf(code))] - orderOf(code) != static_cast<int>(s))
      continue;
    auto at = level.partials.find(code);
    if (at == level.partials.end()) return false;
    for (size_t r = 0; r < at->second.size(); ++r)
      if (at->second[r]) entries.push_back({r, columns, &at->second[r]});
    ++columns;
  }
  if (columns != n) return false;
  std::vector<int> rowLeft(n, 0), columnLeft(n, 0);
  for (const Entry& e : entries) {
    ++rowLeft[e.row];
    ++columnLeft[e.column];
  }
  std::vector<bool> rowOut(n, false), columnOut(n, false);
  size_t peeled = 0;
  for (bool progress = true; progress && peeled < n;) {
    progress = false;
    for (const Entry& e : entries) {
      if (rowOut[e.row] || columnOut[e.column]) continue;
      if (rowLeft[e.row] != 1 && columnLeft[e.column] != 1) continue;
      const ex::ExprPtr& partial = *e.partial;
      if (!ex::isConstant(partial) || partial->value == 0.0) continue;
      rowOut[e.row] = columnOut[e.column] = true;
      ++peeled;
      progress = true;
      for (const Entry& other : entries) {
        if (other.row == e.row && !columnOut[other.column]) --columnLeft[other.column];
        if (other.column == e.column && !rowOut[other.row]) --rowLeft[other.row];
      }
    }
  }
  return peeled == n;
}

}  // namespace

bool hasStateChoice(const IndexReduction& reduction) {
  if (!reduction.levels) return false;
  const DerivativeLevels& d = *reduction.levels;
  bool alternatives = false;
  for (const auto& level : d.levels)
    alternatives = alternatives || level.partials.size() > level.rows.size();
  if (!alternatives) return false;
  for (size_t s = 0; s < d.levels.size(); ++s)
    if (!regularEverywhere(d, s, reduction.dummies)) return true;
  return false;
}

SelectionPoint selectionPoint(const IndexReduction& reduction, double t, const double* y,
                              const double* yp) {
  ERGON_ASSERT(reduction.levels);
  SelectionPoint point;
  point.t = t;
  point.values.assign(static_cast<size_t>(reduction.levels->n * kOrders), 0.0);
  for (size_t j = 0; j < reduction.slots.size(); ++j)
    for (size_t k = 0; k < reduction.slots[j].size(); ++k) {
      const IndexReduction::Slot& slot = reduction.slots[j][k];
      point.values[static_cast<size_t>(encode(static_cast<int>(j), static_cast<int>(k)))] =
          slot.derivative ? yp[slot.unknown] : y[slot.unknown];
    }
  return point;
}

void fillFromPoint(const IndexReduction& reduction, const SelectionPoint& point, double* y,
                   double* yp) {
  for (size_t j = 0; j < reduction.slots.size(); ++j) {
    const auto& slots = reduction.slots[j];
    for (size_t k = 0; k < slots.size(); ++k) {
      const double value =
          point.values[static_cast<size_t>(encode(static_cast<int>(j), static_cast<int>(k)))];
      if (slots[k].derivative) {
        yp[slots[k].unknown] = value;
      } else {
        y[slots[k].unknown] = value;
        // A state's derivative is the value of the next order.
        if (slots[k].state)
          yp[slots[k].unknown] = point.values[static_cast<size_t>(
              encode(static_cast<int>(j), static_cast<int>(k) + 1))];
      }
    }
  }
}

double selectionQuality(const IndexReduction& reduction, const SelectionPoint& point) {
  ERGON_ASSERT(reduction.levels);
  return qualityOf(*reduction.levels, reduction.dummies, point.t, point.values.data());
}

SelectionCheck checkSelection(const IndexReduction& reduction, const SelectionPoint& point) {
  ERGON_ASSERT(reduction.levels);
  const DerivativeLevels& d = *reduction.levels;
  SelectionCheck check;
  check.current = qualityOf(d, reduction.dummies, point.t, point.values.data());
  int failedLevel = -1;
  std::set<int> best = chooseDummies(d, point.t, point.values.data(), failedLevel);
  if (failedLevel >= 0) return check;
  check.bestDummies.assign(best.begin(), best.end());
  check.best = qualityOf(d, check.bestDummies, point.t, point.values.data());
  return check;
}

IndexReduction withRecipeValues(const IndexReduction& reduction,
                                const std::function<ex::ExprPtr(const ex::ExprPtr&)>& rewrite,
                                const std::vector<double>& recipeValues) {
  ERGON_ASSERT(reduction.levels && rewrite);
  IndexReduction out;
  out.statesMadeAlgebraic = reduction.statesMadeAlgebraic;
  out.slots = reduction.slots;
  out.dummies = reduction.dummies;
  out.levels = withRecipeValues(*reduction.levels, recipeValues, rewrite);
  return out;
}

IndexReduction reselect(const IndexReduction& reduction, const std::vector<int>& dummies) {
  ERGON_ASSERT(reduction.levels);
  return assemble(reduction.levels, std::set<int>(dummies.begin(), dummies.end()));
}

}  // namespace ergon::dae
