// SCAP on small flat graphs: integral causality, derivative causality, algebraic loops
// and causal conflicts.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ergon/dae/causality.h"
#include "test_models.h"

namespace ergon::dae::test {
namespace {

// Index of a flat element by path.
int elementIndex(const FlatGraph& g, const std::string& path) {
  for (size_t i = 0; i < g.elements.size(); ++i)
    if (g.elements[i].path == path) return static_cast<int>(i);
  return -1;
}

// The causality of the bond of one-port element `path`.
const BondCausality& bondOf(const FlatGraph& g, const CausalityReport& rep, const std::string& path) {
  int e = elementIndex(g, path);
  EXPECT_GE(e, 0) << path;
  return rep.bonds[static_cast<size_t>(g.elements[static_cast<size_t>(e)].bonds.at(0))];
}

// Mass-spring-damper: everything in integral causality, no loops, no conflicts. The mass
// receives the effort (it gives the common flow), the spring gives its effort to the
// junction, the damper receives the flow and gives its effort, the source gives its effort.
TEST(Causality, MassSpringDamperIsInIntegralCausality) {
  FlatModel flat = flattenModel(kMassSpringDamper);
  const FlatGraph& g = flat.graph;
  CausalityReport rep = assignCausality(g);
  EXPECT_TRUE(rep.derivativeStorage.empty());
  EXPECT_TRUE(rep.algebraicLoops.empty());
  EXPECT_TRUE(rep.conflicts.empty());
  for (const auto& b : rep.bonds) {
    EXPECT_NE(b.origin, CausalOrigin::Unassigned);
    EXPECT_FALSE(b.conflict);
  }
  const int v = elementIndex(g, "v");
  EXPECT_EQ(bondOf(g, rep, "force").effortInto, v);
  EXPECT_EQ(bondOf(g, rep, "force").origin, CausalOrigin::Source);
  EXPECT_EQ(bondOf(g, rep, "mass").effortInto, elementIndex(g, "mass"));
  EXPECT_EQ(bondOf(g, rep, "mass").origin, CausalOrigin::Storage);
  EXPECT_EQ(bondOf(g, rep, "spring").effortInto, v);
  EXPECT_EQ(bondOf(g, rep, "damper").effortInto, v);
  EXPECT_EQ(bondOf(g, rep, "damper").origin, CausalOrigin::Propagated);
  EXPECT_EQ(rep.summary(), "all storage elements in integral causality\nno algebraic loops\n");
}

// Two inertias on one 1-junction: exactly one of them ends up in derivative causality.
TEST(Causality, OneOfTwoRigidlyCoupledInertiasIsInDerivativeCausality) {
  FlatModel flat = flattenModel(R"J(
    "elements": [{"id": "torque", "kind": "Se", "e": 1.0}, {"id": "w", "kind": "1"},
                 {"id": "inertia1", "kind": "I", "I": 0.5}, {"id": "inertia2", "kind": "I", "I": 1.5},
                 {"id": "friction", "kind": "R", "R": 0.2}],
    "bonds": [{"from": "torque", "to": "w"}, {"from": "w", "to": "inertia1"}, {"from": "w", "to": "inertia2"},
              {"from": "w", "to": "friction"}])J");
  CausalityReport rep = assignCausality(flat.graph);
  ASSERT_EQ(rep.derivativeStorage.size(), 1u);
  const std::string& d = rep.derivativeStorage[0];
  EXPECT_TRUE(d == "inertia1" || d == "inertia2") << d;
  // The other inertia keeps its preferred causality: it receives the effort.
  const std::string other = d == "inertia1" ? "inertia2" : "inertia1";
  EXPECT_EQ(bondOf(flat.graph, rep, other).effortInto, elementIndex(flat.graph, other));
  EXPECT_EQ(bondOf(flat.graph, rep, d).effortInto, elementIndex(flat.graph, "w"));
  EXPECT_TRUE(rep.algebraicLoops.empty());
  EXPECT_TRUE(rep.conflicts.empty());
  EXPECT_NE(rep.summary().find("storage in derivative causality: " + d), std::string::npos) << rep.summary();
}

// A C discharging through two resistors in series (all on one 1-junction): the C fixes
// the junction's effort balance only, so SCAP must pick one resistor's causality
// arbitrarily: an algebraic loop. Simulated, the charge decays with tau = (R1 + R2) C.
const char* kRrc = R"J(
  "elements": [{"id": "cap", "kind": "C", "C": 0.5, "q0": 2.0}, {"id": "s", "kind": "1"},
               {"id": "r1", "kind": "R", "R": 1.0}, {"id": "r2", "kind": "R", "R": 3.0}],
  "bonds": [{"from": "s", "to": "cap"}, {"from": "s", "to": "r1"}, {"from": "s", "to": "r2"}],
  "outputs": [{"name": "q", "expr": "cap.q"}, {"name": "i", "expr": "r1.f"}])J";

TEST(Causality, AlgebraicLoopIsReportedForAnRRCNetwork) {
  FlatModel flat = flattenModel(kRrc);
  CausalityReport rep = assignCausality(flat.graph);
  ASSERT_EQ(rep.algebraicLoops.size(), 1u);
  EXPECT_TRUE(rep.algebraicLoops[0] == "r1" || rep.algebraicLoops[0] == "r2") << rep.algebraicLoops[0];
  EXPECT_EQ(bondOf(flat.graph, rep, rep.algebraicLoops[0]).origin, CausalOrigin::Arbitrary);
  EXPECT_TRUE(rep.derivativeStorage.empty());
  EXPECT_TRUE(rep.conflicts.empty());
  EXPECT_NE(rep.summary().find("algebraic loops (arbitrary causality at): "), std::string::npos);

  // The loop is solved: q = q0 exp(-t / ((R1 + R2) C)), current i = q / (C (R1 + R2)).
  BuiltModel model = buildInline(kRrc);
  sim::SimulationResult r = runModel(model, 4.0, 0.1);
  expectCleanRun(r);
  auto t = column(r.table, "t"), q = column(r.table, "q"), i = column(r.table, "i");
  for (size_t k = 0; k < t.size(); ++k) {
    double exact = 2.0 * std::exp(-t[k] / 2.0);
    EXPECT_NEAR(q[k], exact, 1e-8) << t[k];
    EXPECT_NEAR(std::fabs(i[k]), exact / 2.0, 1e-8) << t[k];
  }
}

// Two effort sources on one 0-junction: both impose the junction's effort, a causal
// conflict reported at the junction. dae::flatten builds the graph (it does not check
// structure).
TEST(Causality, TwoEffortSourcesOnAZeroJunctionConflict) {
  FlatModel flat = flattenModel(R"J(
    "elements": [{"id": "src1", "kind": "Se", "e": 1.0}, {"id": "src2", "kind": "Se", "e": 2.0},
                 {"id": "j", "kind": "0"}],
    "bonds": [{"from": "src1", "to": "j"}, {"from": "src2", "to": "j"}])J");
  CausalityReport rep = assignCausality(flat.graph);
  ASSERT_FALSE(rep.conflicts.empty());
  EXPECT_NE(std::find(rep.conflicts.begin(), rep.conflicts.end(), "j"), rep.conflicts.end());
  int conflicting = 0;
  for (const auto& b : rep.bonds) {
    conflicting += b.conflict;
    EXPECT_EQ(b.origin, CausalOrigin::Source);  // each bond's causality comes from its source
  }
  EXPECT_GE(conflicting, 1);
  EXPECT_NE(rep.summary().find("causal conflicts at: j"), std::string::npos) << rep.summary();
}

// Two flow sources on one 1-junction: the dual conflict.
TEST(Causality, TwoFlowSourcesOnAOneJunctionConflict) {
  FlatModel flat = flattenModel(R"J(
    "elements": [{"id": "src1", "kind": "Sf", "f": 1.0}, {"id": "src2", "kind": "Sf", "f": 2.0},
                 {"id": "s", "kind": "1"}],
    "bonds": [{"from": "src1", "to": "s"}, {"from": "src2", "to": "s"}])J");
  CausalityReport rep = assignCausality(flat.graph);
  EXPECT_NE(std::find(rep.conflicts.begin(), rep.conflicts.end(), "s"), rep.conflicts.end())
      << rep.summary();
}

}  // namespace
}  // namespace ergon::dae::test
