// models/examples/rigid-inertias.bgm: two inertias on one 1-junction (one in derivative
// causality) against the first-order lag of the combined inertia.

#include <cmath>

#include "example_helpers.h"

namespace ergon::examples_test {
namespace {

// Parameters of the model file [SI units].
constexpr double kTau0 = 1.0, kJ1 = 0.5, kJ2 = 1.5, kB = 0.2;

TEST(RigidInertias, EquationCountsAndIndex) {
  const auto model = dae::buildModel(modelPath("examples/rigid-inertias.bgm"));
  // Before reduction: 4 bonds -> 8 port variables + 2 states (inertia1.p, inertia2.p) =
  // 10 unknowns; equations: junction 3 equal flows + 1 effort sum, Se 1, two I 2 each,
  // R 1 = 10.
  // After reduction: definitions holding derivatives are not substituted, so inertia1.e
  // (= p1') stays beside the two momenta; equations: p1' = e1, the torque balance
  // p2' = tau - e1 - b p1/J1, and the rigid constraint p1/J1 = p2/J2. 3 x 3.
  expectCounts(model, {10, 10, 3, 3});
  // Index 2: the constraint between the two states is differentiated once.
  expectIndex(model, 2, 2);
  EXPECT_FALSE(model.reducedStructure.differentiatedEquations.empty());
  // Index reduction adds the differentiated constraint p1'/J1 = p2'/J2 and makes one
  // momentum's derivative a dummy (an algebraic unknown): that with the larger coefficient in
  // the row, 1/J1 = 2 against 1/J2 = 0.67, so the smaller inertia's momentum follows from the
  // larger one's: der(inertia1.p). 4 x 4, index 1.
  ASSERT_TRUE(model.indexReduced);
  EXPECT_EQ(model.solvedSystem.unknowns.size(), 4u);
  EXPECT_EQ(model.solvedSystem.equations.size(), 4u);
  ASSERT_EQ(model.indexReduction.dummyDerivatives.size(), 1u);
  EXPECT_EQ(model.indexReduction.dummyDerivatives[0], "der(inertia1.p)");
  // SCAP puts the second inertia in derivative causality.
  ASSERT_EQ(model.causality.derivativeStorage.size(), 1u);
  EXPECT_EQ(model.causality.derivativeStorage[0], "inertia2");
  std::cout << "[measured] rigid-inertias structural index " << model.structure.index << "\n";
}

TEST(RigidInertias, SpeedAndCouplingTorque) {
  // Runs the index-reduced (index-1) system; the coupling torque is the dummy derivative.
  const ExampleRun run = runExample("examples/rigid-inertias.bgm");
  expectCleanRun(run);
  const auto t = run.column("t");
  const auto w = run.column("speed");
  const auto tau = run.column("coupling_torque");

  // (J1 + J2) w' = tau0 - b w: w = tau0/b (1 - e^{-t/T}), T = (J1+J2)/b = 10 s.
  // The torque accelerating J2 is J2 w' = J2 tau0/(J1+J2) e^{-t/T}.
  const double j = kJ1 + kJ2, tc = j / kB;
  auto wExact = [&](double s) { return kTau0 / kB * (1.0 - std::exp(-s / tc)); };
  auto tauExact = [&](double s) { return kJ2 * kTau0 / j * std::exp(-s / tc); };
  const double errW = maxAbsError(t, w, wExact);
  const double errTau = maxAbsError(t, tau, tauExact);
  // Bound: 100*(rtol*scale + atol). The coupling torque is a derivative (y') of a state:
  // IDA's y' is one order less accurate than y, but for this smooth exponential it is still
  // within the same bound.
  const double bW = 100.0 * (run.rtol() * maxAbs(w) + run.atol());
  const double bTau = 100.0 * (run.rtol() * maxAbs(tau) + run.atol());
  expectErrorBelow("rigid-inertias speed max abs error [rad/s]", errW, bW);
  expectErrorBelow("rigid-inertias coupling torque max abs error [N*m]", errTau, bTau);
}

}  // namespace
}  // namespace ergon::examples_test
