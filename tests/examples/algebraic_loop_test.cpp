// models/examples/algebraic-loop.bgm: an R-R algebraic loop charging a capacitor, against
// the Thevenin first-order lag.

#include <cmath>

#include "example_helpers.h"

namespace ergon::examples_test {
namespace {

// Parameters of the model file [SI units].
constexpr double kV = 10.0, kR1 = 1000.0, kR2 = 2000.0, kR3 = 500.0, kC = 1e-3;

TEST(AlgebraicLoop, EquationCountsAndLoop) {
  const auto model = dae::buildModel(modelPath("examples/algebraic-loop.bgm"));
  // Before reduction: 7 bonds -> 14 port variables + 1 state (capacitor.q) = 15 unknowns;
  // equations: Se 1, 1-junction s (3 bonds) 3, R1 1, 0-junction n (3) 3, R2 1,
  // 1-junction m (3) 3, R3 1, C 2 = 15.
  // After reduction (libs/dae/src/reduction.cpp substitutes algebraic unknowns that enter
  // an equation linearly with a constant coefficient, when their definition has at most
  // 24 nodes and no derivative): the loop
  // equation is linear in the node voltage with a constant coefficient, so substitution
  // solves it: 1 x 1 (the capacitor charge).
  expectCounts(model, {15, 15, 1, 1});
  // Full system: algebraic port variables, index 1; reduced: an ODE, index 0.
  expectIndex(model, 1, 0);
  // SCAP finds the loop: an R with arbitrary causality.
  EXPECT_FALSE(model.causality.algebraicLoops.empty());
}

TEST(AlgebraicLoop, CapacitorChargesAsFirstOrderLag) {
  const ExampleRun run = runExample("examples/algebraic-loop.bgm");
  expectCleanRun(run);
  const auto t = run.column("t");
  const auto vc = run.column("v_C");
  const auto vn = run.column("v_node");
  const auto is = run.column("i_source");

  // Thevenin equivalent seen by R3 + C: Vth = V R2/(R1+R2), Rth = R1 R2/(R1+R2).
  const double vth = kV * kR2 / (kR1 + kR2), rth = kR1 * kR2 / (kR1 + kR2);
  const double tau = (rth + kR3) * kC;
  auto vcExact = [&](double s) { return vth * (1.0 - std::exp(-s / tau)); };
  // Node voltage from KCL at n: (V - vn)/R1 = vn/R2 + (vn - vC)/R3.
  auto vnExact = [&](double s) {
    return (kV / kR1 + vcExact(s) / kR3) / (1.0 / kR1 + 1.0 / kR2 + 1.0 / kR3);
  };
  auto isExact = [&](double s) { return (kV - vnExact(s)) / kR1; };
  const double errC = maxAbsError(t, vc, vcExact);
  const double errN = maxAbsError(t, vn, vnExact);
  const double errI = maxAbsError(t, is, isExact);
  // Bound: 100*(rtol*scale + atol) per signal.
  const double bC = 100.0 * (run.rtol() * maxAbs(vc) + run.atol());
  const double bN = 100.0 * (run.rtol() * maxAbs(vn) + run.atol());
  const double bI = 100.0 * (run.rtol() * maxAbs(is) + run.atol());
  expectErrorBelow("algebraic-loop v_C max abs error [V]", errC, bC);
  expectErrorBelow("algebraic-loop v_node max abs error [V]", errN, bN);
  expectErrorBelow("algebraic-loop i_source max abs error [A]", errI, bI);
}

}  // namespace
}  // namespace ergon::examples_test
