#include "ergon/dae/structure.h"

#include <algorithm>
#include <functional>
#include <map>
#include <set>

#include "ergon/expr/resolve.h"

namespace ergon::dae {

namespace ex = ergon::expr;

std::vector<int> maximumMatching(const std::vector<std::vector<int>>& adjacency, int columns) {
  int rows = static_cast<int>(adjacency.size());
  std::vector<int> rowMatch(static_cast<size_t>(rows), -1), colMatch(static_cast<size_t>(columns), -1);

  // Cheap greedy start.
  for (int r = 0; r < rows; ++r)
    for (int c : adjacency[static_cast<size_t>(r)])
      if (colMatch[static_cast<size_t>(c)] < 0) {
        rowMatch[static_cast<size_t>(r)] = c;
        colMatch[static_cast<size_t>(c)] = r;
        break;
      }

  // Augmenting paths by iterative depth-first search from each free row.
  std::vector<int> visitedStamp(static_cast<size_t>(columns), -1);
  std::vector<std::pair<int, size_t>> stack;  // (row, next adjacency position)
  std::vector<int> pathColumn;
  for (int start = 0; start < rows; ++start) {
    if (rowMatch[static_cast<size_t>(start)] >= 0) continue;
    stack.clear();
    pathColumn.clear();
    stack.push_back({start, 0});
    bool found = false;
    while (!stack.empty() && !found) {
      auto& [r, pos] = stack.back();
      const auto& adj = adjacency[static_cast<size_t>(r)];
      if (pos >= adj.size()) {
        stack.pop_back();
        if (!pathColumn.empty()) pathColumn.pop_back();
        continue;
      }
      int c = adj[pos++];
      if (visitedStamp[static_cast<size_t>(c)] == start) continue;
      visitedStamp[static_cast<size_t>(c)] = start;
      pathColumn.push_back(c);
      if (colMatch[static_cast<size_t>(c)] < 0) {
        found = true;
        break;
      }
      stack.push_back({colMatch[static_cast<size_t>(c)], 0});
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

namespace {

// Incidence of one equation: unknowns appearing as themselves and as derivatives.
struct Incidence {
  std::set<int> vars;
  std::set<int> ders;
};

}  // namespace

StructureReport analyseStructure(const EquationSystem& system) {
  StructureReport rep;
  int n = static_cast<int>(system.unknowns.size());
  int m = static_cast<int>(system.equations.size());
  rep.equationCount = m;
  rep.unknownCount = n;

  std::vector<Incidence> inc(static_cast<size_t>(m));
  std::vector<bool> differential(static_cast<size_t>(n), false);
  for (int i = 0; i < m; ++i) {
    ex::forEachNode(system.equations[static_cast<size_t>(i)].residual, [&](const ex::Node& node) {
      if (node.op == ex::Op::Variable) inc[static_cast<size_t>(i)].vars.insert(node.index);
      if (node.op == ex::Op::Derivative) {
        inc[static_cast<size_t>(i)].ders.insert(node.index);
        differential[static_cast<size_t>(node.index)] = true;
      }
    });
  }
  rep.differentialCount = static_cast<int>(std::count(differential.begin(), differential.end(), true));

  // Structural regularity: match equations to unknowns, any occurrence counting.
  std::vector<std::vector<int>> any(static_cast<size_t>(m));
  for (int i = 0; i < m; ++i) {
    std::set<int> all = inc[static_cast<size_t>(i)].vars;
    all.insert(inc[static_cast<size_t>(i)].ders.begin(), inc[static_cast<size_t>(i)].ders.end());
    any[static_cast<size_t>(i)].assign(all.begin(), all.end());
  }
  std::vector<int> match = maximumMatching(any, n);
  std::vector<bool> colUsed(static_cast<size_t>(n), false);
  for (int i = 0; i < m; ++i) {
    if (match[static_cast<size_t>(i)] >= 0) colUsed[static_cast<size_t>(match[static_cast<size_t>(i)])] = true;
    else rep.surplusEquations.push_back(i);
  }
  for (int j = 0; j < n; ++j)
    if (!colUsed[static_cast<size_t>(j)]) rep.undeterminedUnknowns.push_back(j);
  if (!rep.surplusEquations.empty() || !rep.undeterminedUnknowns.empty()) {
    std::string text;
    if (m != n)
      text += std::to_string(m) + " equations for " + std::to_string(n) + " unknowns. ";
    auto listElements = [&](const std::vector<int>& items, bool equations) {
      std::set<std::string> names;
      std::string out;
      for (int k : items) {
        std::string name = equations ? system.equations[static_cast<size_t>(k)].element
                                     : system.unknowns[static_cast<size_t>(k)].name;
        if (names.insert(name).second && names.size() <= 8) out += (out.empty() ? "" : ", ") + name;
      }
      if (names.size() > 8) out += ", ...";
      return out;
    };
    if (!rep.undeterminedUnknowns.empty())
      text += "Under-determined: nothing determines " + listElements(rep.undeterminedUnknowns, false) + ". ";
    if (!rep.surplusEquations.empty())
      text += "Over-determined: surplus equations from " + listElements(rep.surplusEquations, true) + ".";
    rep.problem = text;
    return rep;
  }
  rep.wellDetermined = true;

  // Pantelides' algorithm. Variables are (unknown, derivative order); an equation's
  // derivative uses each of its variables and their next derivatives. Only variables whose
  // derivative does not exist yet take part in the matching.
  std::vector<int> base, order, derivOf;          // per variable id
  std::map<std::pair<int, int>, int> varId;
  std::function<int(int, int)> variableId = [&](int b, int o) {
    auto key = std::make_pair(b, o);
    auto it = varId.find(key);
    if (it != varId.end()) return it->second;
    int id = static_cast<int>(base.size());
    base.push_back(b);
    order.push_back(o);
    derivOf.push_back(-1);
    varId[key] = id;
    if (o > 0) derivOf[static_cast<size_t>(variableId(b, o - 1))] = id;
    return id;
  };
  std::vector<std::vector<int>> eqVars;           // per equation id: variable ids
  std::vector<int> eqSource, eqTimes, eqDeriv;
  for (int i = 0; i < m; ++i) {
    std::vector<int> vs;
    for (int v : inc[static_cast<size_t>(i)].vars) vs.push_back(variableId(v, 0));
    for (int v : inc[static_cast<size_t>(i)].ders) vs.push_back(variableId(v, 1));
    eqVars.push_back(vs);
    eqSource.push_back(i);
    eqTimes.push_back(0);
    eqDeriv.push_back(-1);
  }
  std::vector<int> assign(base.size(), -1);       // variable -> equation

  // One augmenting-path search from equation `root` (iterative depth-first).
  // Marks hold the number of the search that set them, so no clearing is needed.
  std::vector<int> eqMark, varMark;
  std::vector<int> visitedEqs, visitedVars;
  int search = 0;
  auto augment = [&](int root) {
    ++search;
    eqMark.resize(eqVars.size(), 0);
    varMark.resize(base.size(), 0);
    visitedEqs.clear();
    visitedVars.clear();
    struct Frame { int eq; size_t pos; int via; };
    std::vector<Frame> stack{{root, 0, -1}};
    eqMark[static_cast<size_t>(root)] = search;
    visitedEqs.push_back(root);
    // First pass at each level: a free active variable ends the path.
    while (!stack.empty()) {
      Frame& f = stack.back();
      const auto& vs = eqVars[static_cast<size_t>(f.eq)];
      int freeVar = -1;
      for (int v : vs)
        if (derivOf[static_cast<size_t>(v)] < 0 && assign[static_cast<size_t>(v)] < 0) { freeVar = v; break; }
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
      while (f.pos < vs.size()) {
        int v = vs[f.pos++];
        if (derivOf[static_cast<size_t>(v)] >= 0 || varMark[static_cast<size_t>(v)] == search) continue;
        varMark[static_cast<size_t>(v)] = search;
        visitedVars.push_back(v);
        int next = assign[static_cast<size_t>(v)];
        if (next < 0 || eqMark[static_cast<size_t>(next)] == search) continue;
        eqMark[static_cast<size_t>(next)] = search;
        visitedEqs.push_back(next);
        stack.push_back({next, 0, v});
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
      std::vector<int> vv = visitedVars, ve = visitedEqs;
      for (int v : vv) variableId(base[static_cast<size_t>(v)], order[static_cast<size_t>(v)] + 1);
      assign.resize(base.size(), -1);
      for (int l : ve) {
        if (eqTimes[static_cast<size_t>(l)] + 1 > maxDifferentiations) {
          rep.index = -1;
          rep.wellDetermined = false;
          rep.problem = "the structural index could not be found: equations of '" +
                        system.equations[static_cast<size_t>(eqSource[static_cast<size_t>(l)])].element +
                        "' would need more than " + std::to_string(maxDifferentiations) + " differentiations";
          return rep;
        }
        std::vector<int> dv;
        for (int v : eqVars[static_cast<size_t>(l)]) {
          dv.push_back(v);
          dv.push_back(variableId(base[static_cast<size_t>(v)], order[static_cast<size_t>(v)] + 1));
        }
        std::sort(dv.begin(), dv.end());
        dv.erase(std::unique(dv.begin(), dv.end()), dv.end());
        int id = static_cast<int>(eqVars.size());
        eqVars.push_back(dv);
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
  for (const auto& [eq, t] : times) rep.differentiatedEquations.push_back({eq, t});
  return rep;
}

}  // namespace ergon::dae
