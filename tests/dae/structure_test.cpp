// Structural analysis: maximum matching against an independent implementation, the
// structural index of small systems (0 to 3), and the naming of singular parts.

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <random>
#include <set>

#include "ergon/base/error.h"
#include "ergon/dae/structure.h"
#include "ergon/expr/builders.h"
#include "test_models.h"

namespace ergon::dae::test {
namespace {

namespace ex = ergon::expr;

// Kuhn's algorithm (recursive augmenting paths), written independently: the size of a
// maximum matching.
int kuhnMatchingSize(const std::vector<std::vector<int>>& adj, int columns) {
  std::vector<int> colMatch(static_cast<size_t>(columns), -1);
  std::vector<char> seen;
  std::function<bool(int)> tryRow = [&](int r) {
    for (int c : adj[static_cast<size_t>(r)]) {
      if (seen[static_cast<size_t>(c)]) continue;
      seen[static_cast<size_t>(c)] = 1;
      if (colMatch[static_cast<size_t>(c)] < 0 || tryRow(colMatch[static_cast<size_t>(c)])) {
        colMatch[static_cast<size_t>(c)] = r;
        return true;
      }
    }
    return false;
  };
  int size = 0;
  for (size_t r = 0; r < adj.size(); ++r) {
    seen.assign(static_cast<size_t>(columns), 0);
    if (tryRow(static_cast<int>(r))) ++size;
  }
  return size;
}

// Brute force over all assignments (tiny graphs only): the size of a maximum matching.
int bruteForceMatchingSize(const std::vector<std::vector<int>>& adj, int columns) {
  std::vector<char> used(static_cast<size_t>(columns), 0);
  std::function<int(size_t)> best = [&](size_t r) -> int {
    if (r == adj.size()) return 0;
    int b = best(r + 1);  // row r unmatched
    for (int c : adj[r])
      if (!used[static_cast<size_t>(c)]) {
        used[static_cast<size_t>(c)] = 1;
        b = std::max(b, 1 + best(r + 1));
        used[static_cast<size_t>(c)] = 0;
      }
    return b;
  };
  return best(0);
}

// Checks that `match` is a matching of `adj` and returns its size.
int checkedMatchingSize(const std::vector<std::vector<int>>& adj, int columns,
                        const std::vector<int>& match) {
  EXPECT_EQ(match.size(), adj.size());
  std::set<int> usedColumns;
  int size = 0;
  for (size_t r = 0; r < match.size(); ++r) {
    int c = match[r];
    if (c < 0) continue;
    EXPECT_LT(c, columns);
    EXPECT_NE(std::find(adj[r].begin(), adj[r].end(), c), adj[r].end())
        << "row " << r << " has no column " << c;
    EXPECT_TRUE(usedColumns.insert(c).second) << "column " << c << " matched twice";
    ++size;
  }
  return size;
}

std::vector<std::vector<int>> randomGraph(std::mt19937& random, int rows, int columns,
                                          double density) {
  std::bernoulli_distribution edge(density);
  std::vector<std::vector<int>> adj(static_cast<size_t>(rows));
  for (auto& row : adj) {
    for (int c = 0; c < columns; ++c)
      if (edge(random)) row.push_back(c);
    std::shuffle(row.begin(), row.end(), random);
  }
  return adj;
}

// Random bipartite graphs, small enough for brute force: the matching is valid and maximum.
TEST(MaximumMatching, RandomSmallGraphsMatchBruteForce) {
  std::mt19937 random(42);
  for (int trial = 0; trial < 400; ++trial) {
    int rows = std::uniform_int_distribution<int>(0, 7)(random);
    int columns = std::uniform_int_distribution<int>(0, 7)(random);
    double density = std::uniform_real_distribution<double>(0.05, 0.6)(random);
    auto adj = randomGraph(random, rows, columns, density);
    auto match = maximumMatching(adj, columns);
    ASSERT_EQ(checkedMatchingSize(adj, columns, match), bruteForceMatchingSize(adj, columns))
        << "trial " << trial;
  }
}

// Larger random graphs: the size equals that of Kuhn's algorithm.
TEST(MaximumMatching, RandomLargerGraphsMatchKuhn) {
  std::mt19937 random(4242);
  for (int trial = 0; trial < 100; ++trial) {
    int rows = std::uniform_int_distribution<int>(10, 120)(random);
    int columns = std::uniform_int_distribution<int>(10, 120)(random);
    double density = std::uniform_real_distribution<double>(0.005, 0.08)(random);
    auto adj = randomGraph(random, rows, columns, density);
    auto match = maximumMatching(adj, columns);
    ASSERT_EQ(checkedMatchingSize(adj, columns, match), kuhnMatchingSize(adj, columns))
        << "trial " << trial;
  }
}

// A staircase whose greedy start leaves the last row with an augmenting path through every
// row: 200000 rows need the iterative search (a recursive one would overflow the stack).
TEST(MaximumMatching, LongAugmentingPathIsFound) {
  const int n = 200000;
  std::vector<std::vector<int>> adj(static_cast<size_t>(n));
  for (int r = 0; r + 1 < n; ++r)
    adj[static_cast<size_t>(r)] = {r + 1, r};
  adj[static_cast<size_t>(n - 1)] = {n - 1};
  auto match = maximumMatching(adj, n);
  for (int r = 0; r < n; ++r)
    ASSERT_EQ(match[static_cast<size_t>(r)], r) << "row " << r;
}

// a' = -a, b' = a - b: an ODE, index 0, nothing differentiated.
TEST(AnalyseStructure, OdeHasIndexZero) {
  EquationSystem s;
  s.addUnknown("A", "a", UnknownRole::State, 1.0, true);
  s.addUnknown("B", "b", UnknownRole::State, 0.0, true);
  s.equations = {
      {ex::add(ex::derivative(0), ex::variable(0)), "A", "a' = -a"},
      {ex::add(ex::sub(ex::derivative(1), ex::variable(0)), ex::variable(1)), "B", "b' = a - b"}};
  StructureReport rep = analyseStructure(s);
  EXPECT_TRUE(rep.wellDetermined);
  EXPECT_EQ(rep.index, 0);
  EXPECT_EQ(rep.differentialCount, 2);
  EXPECT_TRUE(rep.differentiatedEquations.empty());
  EXPECT_TRUE(rep.problem.empty());
}

// The full acausal system of the mass-spring-damper has algebraic unknowns: index 1.
// After reduction it is the ODE in q and p: index 0.
TEST(AnalyseStructure, MassSpringDamperFullSystemHasIndexOne) {
  FlatModel flat = flattenModel(kMassSpringDamper);
  StructureReport rep = analyseStructure(flat.system);
  EXPECT_TRUE(rep.wellDetermined);
  EXPECT_EQ(rep.index, 1);
  EXPECT_EQ(rep.equationCount, 10);
  EXPECT_EQ(rep.unknownCount, 10);
  EXPECT_EQ(rep.differentialCount, 2);
  EXPECT_TRUE(rep.differentiatedEquations.empty());
  StructureReport reduced = analyseStructure(reduce(flat.system).system);
  EXPECT_EQ(reduced.index, 0);
}

// Two inertias on one 1-junction: their momenta are tied (p1/J1 = p2/J2), one
// differentiation: index 2.
TEST(AnalyseStructure, TwoInertiasOnOneJunctionHaveIndexTwo) {
  FlatModel flat = flattenModel(R"J(
    "elements": [{"id": "torque", "kind": "Se", "e": 1.0}, {"id": "w", "kind": "1"},
                 {"id": "inertia1", "kind": "I", "I": 0.5}, {"id": "inertia2", "kind": "I", "I": 1.5}],
    "bonds": [{"from": "torque", "to": "w"}, {"from": "w", "to": "inertia1"}, {"from": "w", "to": "inertia2"}])J");
  StructureReport rep = analyseStructure(flat.system);
  EXPECT_TRUE(rep.wellDetermined);
  EXPECT_EQ(rep.index, 2);
  ASSERT_FALSE(rep.differentiatedEquations.empty());
  for (const auto& [eq, times] : rep.differentiatedEquations)
    EXPECT_EQ(times, 1);
}

// A flow source driving an inertia fixes its momentum (p = m f(t)): index 2.
TEST(AnalyseStructure, FlowSourceDrivingAnInertiaHasIndexTwo) {
  FlatModel flat = flattenModel(R"J(
    "elements": [{"id": "src", "kind": "Sf", "f": "sin(t)"}, {"id": "mass", "kind": "I", "I": 2.0}],
    "bonds": [{"from": "src", "to": "mass"}])J");
  StructureReport rep = analyseStructure(flat.system);
  EXPECT_TRUE(rep.wellDetermined);
  EXPECT_EQ(rep.index, 2);
}

// The Cartesian pendulum: Pantelides differentiates the length constraint twice and the
// velocity equations x' = u, y' = v once: index 3.
TEST(AnalyseStructure, CartesianPendulumHasIndexThree) {
  EquationSystem s = cartesianPendulum(1.0, 9.81, 0.5);
  StructureReport rep = analyseStructure(s);
  EXPECT_TRUE(rep.wellDetermined);
  EXPECT_EQ(rep.index, 3);
  EXPECT_EQ(rep.differentialCount, 4);
  std::map<int, int> times(rep.differentiatedEquations.begin(), rep.differentiatedEquations.end());
  EXPECT_EQ(times, (std::map<int, int>{{2, 1}, {3, 1}, {4, 2}}));
}

// One equation for two unknowns: under-determined, the free unknown named.
TEST(AnalyseStructure, UnderDeterminedNamesTheFreeUnknown) {
  EquationSystem s;
  s.addUnknown("left", "x", UnknownRole::Signal);
  s.addUnknown("right", "y", UnknownRole::Signal);
  s.equations = {{ex::sub(ex::variable(0), ex::constant(1.0)), "left", "x = 1"}};
  StructureReport rep = analyseStructure(s);
  EXPECT_FALSE(rep.wellDetermined);
  EXPECT_EQ(rep.index, -1);
  EXPECT_EQ(rep.undeterminedUnknowns, std::vector<int>{1});
  EXPECT_TRUE(rep.surplusEquations.empty());
  EXPECT_NE(rep.problem.find("1 equations for 2 unknowns"), std::string::npos) << rep.problem;
  EXPECT_NE(rep.problem.find("Under-determined"), std::string::npos) << rep.problem;
  EXPECT_NE(rep.problem.find("right.y"), std::string::npos) << rep.problem;
}

// Two equations for one unknown: over-determined, the surplus equation's element named.
TEST(AnalyseStructure, OverDeterminedNamesTheSurplusElement) {
  EquationSystem s;
  s.addUnknown("holder", "x", UnknownRole::Signal);
  s.equations = {
      {ex::sub(ex::variable(0), ex::constant(1.0)), "holder", "x = 1"},
      {ex::sub(ex::mul(ex::variable(0), ex::variable(0)), ex::timeNode()), "extra", "x^2 = t"}};
  StructureReport rep = analyseStructure(s);
  EXPECT_FALSE(rep.wellDetermined);
  EXPECT_EQ(rep.index, -1);
  ASSERT_EQ(rep.surplusEquations.size(), 1u);
  EXPECT_NE(rep.problem.find("2 equations for 1 unknowns"), std::string::npos) << rep.problem;
  EXPECT_NE(rep.problem.find("Over-determined"), std::string::npos) << rep.problem;
  const std::string surplus = s.equations[static_cast<size_t>(rep.surplusEquations[0])].element;
  EXPECT_NE(rep.problem.find(surplus), std::string::npos) << rep.problem;
}

// Two effort sources on one 0-junction: as many equations as unknowns, but the efforts are
// over-determined and the flows under-determined; both parts are named.
TEST(AnalyseStructure, TwoEffortSourcesOnAZeroJunctionAreSingular) {
  FlatModel flat = flattenModel(R"J(
    "elements": [{"id": "src1", "kind": "Se", "e": 1.0}, {"id": "src2", "kind": "Se", "e": 2.0},
                 {"id": "j", "kind": "0"}],
    "bonds": [{"from": "src1", "to": "j"}, {"from": "src2", "to": "j"}])J");
  StructureReport rep = analyseStructure(flat.system);
  std::cout << "singular: " << rep.problem << "\n";
  EXPECT_FALSE(rep.wellDetermined);
  EXPECT_EQ(rep.index, -1);
  EXPECT_EQ(rep.surplusEquations.size(), 1u);
  EXPECT_EQ(rep.undeterminedUnknowns.size(), 1u);
  EXPECT_NE(rep.problem.find("Over-determined"), std::string::npos) << rep.problem;
  EXPECT_NE(rep.problem.find("Under-determined"), std::string::npos) << rep.problem;
  EXPECT_TRUE(rep.problem.find("src1.f") != std::string::npos ||
              rep.problem.find("src2.f") != std::string::npos)
      << rep.problem;
}

// Time-varying sources on one 0-junction survive reduction (no constant contradiction):
// buildModel refuses the model as structurally singular, naming elements.
TEST(AnalyseStructure, BuildRefusesStructurallySingularModel) {
  try {
    buildInline(R"J(
      "elements": [{"id": "src1", "kind": "Se", "e": "sin(t)"}, {"id": "src2", "kind": "Se", "e": "cos(t)"},
                   {"id": "j", "kind": "0"}],
      "bonds": [{"from": "src1", "to": "j"}, {"from": "src2", "to": "j"}])J");
    FAIL() << "no error";
  } catch (const InputError& e) {
    std::string m = e.what();
    std::cout << "build: " << m << "\n";
    EXPECT_NE(m.find("structurally singular"), std::string::npos) << m;
    EXPECT_TRUE(m.find("src1") != std::string::npos || m.find("src2") != std::string::npos) << m;
    EXPECT_NE(m.find("/tmp/x.bgm"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace ergon::dae::test
