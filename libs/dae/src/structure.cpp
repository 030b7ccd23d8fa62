#include "ergon/dae/structure.h"

#include <algorithm>
#include <iterator>
#include <map>
#include <set>

#include "ergon/expr/graph_rewrite.h"
#include "ergon/expr/resolve.h"

namespace ergon::dae {

namespace ex = ergon::expr;

namespace {

// Lists of integers, one per row, stored end to end (one allocation for all rows); rows are
// appended in order. Hold positions, not pointers, across appends.
struct RowLists {
  std::vector<int> start{0};
  std::vector<int> items;

  int rows() const { return static_cast<int>(start.size()) - 1; }
  int first(int r) const { return start[static_cast<size_t>(r)]; }
  int last(int r) const { return start[static_cast<size_t>(r) + 1]; }
  int item(int k) const { return items[static_cast<size_t>(k)]; }
  /// Ends the row made of the items pushed since the previous one.
  void closeRow() { start.push_back(static_cast<int>(items.size())); }
};

// Maximum bipartite matching of the rows of `adjacency` to `columns` columns.
std::vector<int> matchRows(const RowLists& adjacency, int columns) {
  int rows = adjacency.rows();
  std::vector<int> rowMatch(static_cast<size_t>(rows), -1),
      colMatch(static_cast<size_t>(columns), -1);

  // Cheap greedy start.
  for (int r = 0; r < rows; ++r)
    for (int k = adjacency.first(r); k < adjacency.last(r); ++k) {
      int c = adjacency.item(k);
      if (colMatch[static_cast<size_t>(c)] < 0) {
        rowMatch[static_cast<size_t>(r)] = c;
        colMatch[static_cast<size_t>(c)] = r;
        break;
      }
    }

  // Augmenting paths by iterative depth-first search from each free row.
  std::vector<int> visitedStamp(static_cast<size_t>(columns), -1);
  std::vector<std::pair<int, int>> stack;  // (row, next adjacency position)
  std::vector<int> pathColumn;
  for (int start = 0; start < rows; ++start) {
    if (rowMatch[static_cast<size_t>(start)] >= 0) continue;
    stack.clear();
    pathColumn.clear();
    stack.push_back({start, adjacency.first(start)});
    bool found = false;
    while (!stack.empty() && !found) {
      auto& [r, pos] = stack.back();
      if (pos >= adjacency.last(r)) {
        stack.pop_back();
        if (!pathColumn.empty()) pathColumn.pop_back();
        continue;
      }
      int c = adjacency.item(pos++);
      if (visitedStamp[static_cast<size_t>(c)] == start) continue;
      visitedStamp[static_cast<size_t>(c)] = start;
      pathColumn.push_back(c);
      if (colMatch[static_cast<size_t>(c)] < 0) {
        found = true;
        break;
      }
      int next = colMatch[static_cast<size_t>(c)];
      stack.push_back({next, adjacency.first(next)});
    }
    if (!found) continue;
    // Flip the path: stack[k].row takes pathColumn[k].
    for (size_t k = 0; k < stack.size(); ++k) {
      int r = stack[k].first;
      int c = pathColumn[k];
      rowMatch[static_cast<size_t>(r)] = c;
      colMatch[static_cast<size_t>(c)] = r;
    }
  }
  return rowMatch;
}

// Sorts `v` and drops repeated entries.
void sortUnique(std::vector<int>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

// The variables of Pantelides' algorithm: (unknown, derivative order) pairs numbered in the
// order they are first asked for; asking for a derivative also makes the lower orders.
struct PantelidesVariables {
  std::vector<int> base, order,
      derivOf;  ///< per variable id: unknown, order, next derivative (-1: none)
  std::vector<int> undifferentiated;  ///< per unknown: id of order 0 (-1: none yet)

  explicit PantelidesVariables(int unknowns)
      : undifferentiated(static_cast<size_t>(unknowns), -1) {}

  int id(int b, int o) {
    if (int found = find(b, o); found >= 0) return found;
    int made = static_cast<int>(base.size());
    base.push_back(b);
    order.push_back(o);
    derivOf.push_back(-1);
    if (o == 0) {
      undifferentiated[static_cast<size_t>(b)] = made;
    } else {
      const int lower = id(b, o - 1);  // made after this one when new, as it always was
      derivOf[static_cast<size_t>(lower)] = made;
    }
    return made;
  }

 private:
  // The id of (b, o), or -1.
  int find(int b, int o) const {
    int v = undifferentiated[static_cast<size_t>(b)];
    for (int k = 0; k < o && v >= 0; ++k)
      v = derivOf[static_cast<size_t>(v)];
    return v;
  }
};

}  // namespace

std::vector<int> maximumMatching(const std::vector<std::vector<int>>& adjacency, int columns) {
  RowLists rows;
  for (const auto& row : adjacency) {
    rows.items.insert(rows.items.end(), row.begin(), row.end());
    rows.closeRow();
  }
  return matchRows(rows, columns);
}

namespace {

// The element of equation k, for messages.
const std::string& equationElement(const EquationSystem& system, int k) {
  return system.equations[static_cast<size_t>(k)].element;
}
const std::string& equationElement(const FlatSystem& system, int k) {
  return system.elementOf(system.equations[static_cast<size_t>(k)]);
}

// The analysis of a system whose equation i's leaves collectLeaves(i, vars, ders) appends (equation
// i's Variable and Derivative indices, one per use): the same for the trees of an EquationSystem
// and the arena of a FlatSystem.
template <class System, class CollectLeaves>
StructureReport analyse(const System& system, const CollectLeaves& collectLeaves) {
  StructureReport rep;
  int n = static_cast<int>(system.unknowns.size());
  int m = static_cast<int>(system.equations.size());
  rep.equationCount = m;
  rep.unknownCount = n;

  // Incidence of each equation: the unknowns it uses as themselves (vars) and as
  // derivatives (ders), each sorted without repeats; `any` is their union.
  RowLists vars, ders, any;
  std::vector<bool> differential(static_cast<size_t>(n), false);
  std::vector<int> usedVars, usedDers;
  for (int i = 0; i < m; ++i) {
    usedVars.clear();
    usedDers.clear();
    collectLeaves(i, usedVars, usedDers);
    sortUnique(usedVars);
    sortUnique(usedDers);
    for (int u : usedDers)
      differential[static_cast<size_t>(u)] = true;
    vars.items.insert(vars.items.end(), usedVars.begin(), usedVars.end());
    vars.closeRow();
    ders.items.insert(ders.items.end(), usedDers.begin(), usedDers.end());
    ders.closeRow();
    std::set_union(usedVars.begin(), usedVars.end(), usedDers.begin(), usedDers.end(),
                   std::back_inserter(any.items));
    any.closeRow();
  }
  rep.differentialCount =
      static_cast<int>(std::count(differential.begin(), differential.end(), true));

  // Structural regularity: match equations to unknowns, any occurrence counting.
  std::vector<int> match = matchRows(any, n);
  std::vector<bool> colUsed(static_cast<size_t>(n), false);
  for (int i = 0; i < m; ++i) {
    if (match[static_cast<size_t>(i)] >= 0)
      colUsed[static_cast<size_t>(match[static_cast<size_t>(i)])] = true;
    else
      rep.surplusEquations.push_back(i);
  }
  for (int j = 0; j < n; ++j)
    if (!colUsed[static_cast<size_t>(j)]) rep.undeterminedUnknowns.push_back(j);
  if (!rep.surplusEquations.empty() || !rep.undeterminedUnknowns.empty()) {
    std::string text;
    if (m != n) text += std::to_string(m) + " equations for " + std::to_string(n) + " unknowns. ";
    auto listElements = [&](const std::vector<int>& items, bool equations) {
      std::set<std::string> names;
      std::string out;
      for (int k : items) {
        std::string name = equations ? equationElement(system, k) : system.nameOf(k);
        if (names.insert(name).second && names.size() <= 8) out += (out.empty() ? "" : ", ") + name;
      }
      if (names.size() > 8) out += ", ...";
      return out;
    };
    if (!rep.undeterminedUnknowns.empty())
      text += "Under-determined: nothing determines " +
              listElements(rep.undeterminedUnknowns, false) + ". ";
    if (!rep.surplusEquations.empty())
      text += "Over-determined: surplus equations from " +
              listElements(rep.surplusEquations, true) + ".";
    rep.problem = text;
    return rep;
  }
  rep.wellDetermined = true;

  // Pantelides' algorithm. Variables are (unknown, derivative order); an equation's
  // derivative uses each of its variables and their next derivatives. Only variables whose
  // derivative does not exist yet take part in the matching.
  PantelidesVariables variables(n);
  std::vector<int>& base = variables.base;
  std::vector<int>& order = variables.order;
  std::vector<int>& derivOf = variables.derivOf;
  auto variableId = [&](int b, int o) { return variables.id(b, o); };
  RowLists eqVars;  // per equation id: variable ids
  std::vector<int> eqSource, eqTimes, eqDeriv;
  for (int i = 0; i < m; ++i) {
    for (int k = vars.first(i); k < vars.last(i); ++k)
      eqVars.items.push_back(variableId(vars.item(k), 0));
    for (int k = ders.first(i); k < ders.last(i); ++k)
      eqVars.items.push_back(variableId(ders.item(k), 1));
    eqVars.closeRow();
    eqSource.push_back(i);
    eqTimes.push_back(0);
    eqDeriv.push_back(-1);
  }
  std::vector<int> assign(base.size(), -1);  // variable -> equation

  // One augmenting-path search from equation `root` (iterative depth-first).
  // Marks hold the number of the search that set them, so no clearing is needed.
  std::vector<int> eqMark, varMark;
  std::vector<int> visitedEqs, visitedVars;
  int search = 0;
  std::vector<int> vv, ve, dv;  // scratch of the differentiation below
  struct Frame {
    int eq;
    int pos;
    int via;
  };
  std::vector<Frame> frames;
  auto augment = [&](int root) {
    ++search;
    eqMark.resize(static_cast<size_t>(eqVars.rows()), 0);
    varMark.resize(base.size(), 0);
    visitedEqs.clear();
    visitedVars.clear();
    std::vector<Frame>& stack = frames;
    stack.assign(1, Frame{root, eqVars.first(root), -1});
    eqMark[static_cast<size_t>(root)] = search;
    visitedEqs.push_back(root);
    // First pass at each level: a free active variable ends the path.
    while (!stack.empty()) {
      Frame& f = stack.back();
      const int end = eqVars.last(f.eq);
      int freeVar = -1;
      for (int k = eqVars.first(f.eq); k < end; ++k) {
        int v = eqVars.item(k);
        if (derivOf[static_cast<size_t>(v)] < 0 && assign[static_cast<size_t>(v)] < 0) {
          freeVar = v;
          break;
        }
      }
      if (freeVar >= 0) {
        varMark[static_cast<size_t>(freeVar)] = search;
        visitedVars.push_back(freeVar);
        // Flip the path back to the root.
        int v = freeVar;
        for (size_t k = stack.size(); k-- > 0;) {
          int e = stack[k].eq;
          assign[static_cast<size_t>(v)] = e;
          v = stack[k].via;
        }
        return true;
      }
      bool descended = false;
      while (f.pos < end) {
        int v = eqVars.item(f.pos++);
        if (derivOf[static_cast<size_t>(v)] >= 0 || varMark[static_cast<size_t>(v)] == search)
          continue;
        varMark[static_cast<size_t>(v)] = search;
        visitedVars.push_back(v);
        int next = assign[static_cast<size_t>(v)];
        if (next < 0 || eqMark[static_cast<size_t>(next)] == search) continue;
        eqMark[static_cast<size_t>(next)] = search;
        visitedEqs.push_back(next);
        stack.push_back({next, eqVars.first(next), v});
        descended = true;
        break;
      }
      if (!descended && !stack.empty() && &stack.back() == &f) stack.pop_back();
    }
    return false;
  };

  const int maxDifferentiations = 8;
  int maxTimes = 0;
  int originalEquations = m;
  for (int i0 = 0; i0 < originalEquations; ++i0) {
    int i = i0;
    while (!augment(i)) {
      // Differentiate the visited equations and variables.
      vv = visitedVars;
      ve = visitedEqs;
      for (int v : vv)
        variableId(base[static_cast<size_t>(v)], order[static_cast<size_t>(v)] + 1);
      assign.resize(base.size(), -1);
      for (int l : ve) {
        if (eqTimes[static_cast<size_t>(l)] + 1 > maxDifferentiations) {
          rep.index = -1;
          rep.wellDetermined = false;
          rep.problem = "the structural index could not be found: equations of '" +
                        equationElement(system, eqSource[static_cast<size_t>(l)]) +
                        "' would need more than " + std::to_string(maxDifferentiations) +
                        " differentiations";
          return rep;
        }
        dv.clear();
        for (int k = eqVars.first(l); k < eqVars.last(l); ++k) {
          int v = eqVars.item(k);
          dv.push_back(v);
          dv.push_back(variableId(base[static_cast<size_t>(v)], order[static_cast<size_t>(v)] + 1));
        }
        sortUnique(dv);
        int id = eqVars.rows();
        eqVars.items.insert(eqVars.items.end(), dv.begin(), dv.end());
        eqVars.closeRow();
        eqSource.push_back(eqSource[static_cast<size_t>(l)]);
        eqTimes.push_back(eqTimes[static_cast<size_t>(l)] + 1);
        eqDeriv.push_back(-1);
        eqDeriv[static_cast<size_t>(l)] = id;
        maxTimes = std::max(maxTimes, eqTimes.back());
      }
      assign.resize(base.size(), -1);
      for (int v : vv) {
        int d = derivOf[static_cast<size_t>(v)];
        int a = assign[static_cast<size_t>(v)];
        if (a >= 0) assign[static_cast<size_t>(d)] = eqDeriv[static_cast<size_t>(a)];
      }
      i = eqDeriv[static_cast<size_t>(i)];
    }
  }

  // Index: differentiations needed, plus one when algebraic unknowns remain.
  bool algebraicRemains = false;
  for (size_t v = 0; v < base.size(); ++v)
    if (derivOf[v] < 0 && order[v] == 0) algebraicRemains = true;
  rep.index = maxTimes + (algebraicRemains ? 1 : 0);
  std::map<int, int> times;
  for (size_t e = 0; e < eqTimes.size(); ++e)
    if (eqTimes[e] > 0) times[eqSource[e]] = std::max(times[eqSource[e]], eqTimes[e]);
  for (const auto& [eq, t] : times)
    rep.differentiatedEquations.push_back({eq, t});
  return rep;
}

}  // namespace

StructureReport analyseStructure(const EquationSystem& system) {
  return analyse(system, [&](int i, std::vector<int>& vars, std::vector<int>& ders) {
    ex::forEachNode(system.equations[static_cast<size_t>(i)].residual, [&](const ex::Node& node) {
      if (node.op == ex::Op::Variable) vars.push_back(node.index);
      if (node.op == ex::Op::Derivative) ders.push_back(node.index);
    });
  });
}

StructureReport analyseStructure(const FlatSystem& system) {
  const ex::Graph& g = *system.graph;
  return analyse(system, [&](int i, std::vector<int>& vars, std::vector<int>& ders) {
    ex::forEachUse(g, system.equations[static_cast<size_t>(i)].residual, [&](ex::NodeId id) {
      if (g.op(id) == ex::Op::Variable) vars.push_back(g.index(id));
      if (g.op(id) == ex::Op::Derivative) ders.push_back(g.index(id));
    });
  });
}

}  // namespace ergon::dae
