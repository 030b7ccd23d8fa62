// The law of a rigid C (libs/dae/src/element_laws.cpp): a position-level constraint
// q(inputs) = 0 whose effort is the constraint force, and the errors for a rigid C written
// with properties that contradict it.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "error_checks.h"
#include "test_models.h"

namespace ergon::dae::test {
namespace {

using ergon::test::contains;
using ergon::test::inputErrorOf;

// A mass m = 2 kg pushed by F = 3 N, its position x (an integrator of its velocity) held at
// x = 0.5 m by a rigid C on the mass's 1-junction ("rod" properties spliced in).
std::string heldMass(const std::string& rod) {
  return R"J("name": "held",
    "elements": [
      {"id": "v", "kind": "1"},
      {"id": "mass", "kind": "I", "I": 2.0},
      {"id": "force", "kind": "Se", "e": 3.0},
      {"id": "x", "kind": "integrator", "x0": 0.5},
      {"id": "rod", "kind": "C", )J" +
         rod + R"J(}
    ],
    "bonds": [{"from": "v", "to": "mass"}, {"from": "force", "to": "v"}, {"from": "v", "to": "rod"}],
    "signals": [{"from": "v.f", "to": "x"}, {"from": "x", "to": "rod.x"}],
    "outputs": [{"name": "x", "expr": "x"}, {"name": "v", "expr": "mass.f"},
                {"name": "hold", "expr": "rod.e"}])J";
}

TEST(RigidStorage, HoldsThePositionWithTheForceThatBalancesTheLoad) {
  const BuiltModel model = buildInline(heldMass(R"J("inputs": ["x"], "C": 0, "q": "x - 0.5")J"));
  EXPECT_EQ(model.structure.index, 3);
  const sim::SimulationResult result = runModel(model, 1.0, 0.1);
  expectCleanRun(result);
  // At rest at x = 0.5 m: the rod takes the whole load, e = F (power into the rod, whose
  // bond points into it from the junction: F - e = p' = 0).
  for (double x : column(result.table, "x"))
    EXPECT_NEAR(x, 0.5, 1e-14);
  for (double v : column(result.table, "v"))
    EXPECT_NEAR(v, 0.0, 1e-12);
  for (double e : column(result.table, "hold"))
    EXPECT_NEAR(e, 3.0, 1e-9);
}

TEST(RigidStorage, ComplianceOtherThanZeroIsRefused) {
  const std::string message =
      inputErrorOf([] { buildInline(heldMass(R"J("inputs": ["x"], "C": 0.1, "q": "x - 0.5")J")); });
  EXPECT_TRUE(contains(message, "rod"));
  EXPECT_TRUE(contains(message, "\"C\" must be 0 or left out"));
}

TEST(RigidStorage, ARelationOrAStartValueIsRefused) {
  EXPECT_TRUE(contains(
      inputErrorOf([] { buildInline(heldMass(R"J("inputs": ["x"], "e": "q", "q": "x - 0.5")J")); }),
      "has no relation \"e\""));
  EXPECT_TRUE(contains(
      inputErrorOf([] { buildInline(heldMass(R"J("inputs": ["x"], "q0": 1, "q": "x - 0.5")J")); }),
      "\"q0\" does not apply"));
}

TEST(RigidStorage, NeedsSignalInputs) {
  // Without inputs the displacement could be no function of the positions.
  const std::string body = R"J("name": "free",
    "elements": [{"id": "v", "kind": "1"}, {"id": "mass", "kind": "I", "I": 2.0},
                 {"id": "rod", "kind": "C", "q": "0.5"}],
    "bonds": [{"from": "v", "to": "mass"}, {"from": "v", "to": "rod"}])J";
  const std::string message = inputErrorOf([&] { buildInline(body); });
  EXPECT_TRUE(contains(message, "rod"));
  EXPECT_TRUE(contains(message, "needs signal \"inputs\""));
}

}  // namespace
}  // namespace ergon::dae::test
