// models/examples/signal-blocks.bgm: table, expression, gain, sum and integrator blocks
// around a mass-damper, against the closed-form response to a ramp-and-hold plus a sine.

#include <cmath>

#include "example_helpers.h"

namespace ergon::examples_test {
namespace {

// Parameters of the model file [SI units]; the table ramps at kS N/s until kT1, then holds.
constexpr double kM = 2.0, kB = 1.0, kA = 1.0, kW = 3.0, kS = 2.0, kT1 = 2.0;

// m v' = u - b v with u = ramp(t) + A sin(w t), v(0) = 0, x(0) = 0; a = b/m.
constexpr double kRate = kB / kM;

// Response to the unbounded ramp s t (v and its integral x).
double vRamp(double t) {
  if (t <= 0.0) return 0.0;
  return kS / kM * (t / kRate - (1.0 - std::exp(-kRate * t)) / (kRate * kRate));
}
double xRamp(double t) {
  if (t <= 0.0) return 0.0;
  return kS / kM *
         (t * t / (2 * kRate) - t / (kRate * kRate) + (1.0 - std::exp(-kRate * t)) / (kRate * kRate * kRate));
}
// Response to A sin(w t).
double vSine(double t) {
  const double c = kA / kM / (kRate * kRate + kW * kW);
  return c * (kRate * std::sin(kW * t) - kW * std::cos(kW * t) + kW * std::exp(-kRate * t));
}
double xSine(double t) {
  const double c = kA / kM / (kRate * kRate + kW * kW);
  return c * (kRate * (1.0 - std::cos(kW * t)) / kW - std::sin(kW * t) + kW * (1.0 - std::exp(-kRate * t)) / kRate);
}
// Ramp-and-hold = ramp(t) - ramp(t - T1), by superposition.
double vExact(double t) { return vRamp(t) - vRamp(t - kT1) + vSine(t); }
double xExact(double t) { return xRamp(t) - xRamp(t - kT1) + xSine(t); }
double uExact(double t) { return kS * std::min(t, kT1) + kA * std::sin(kW * t); }

TEST(SignalBlocks, EquationCounts) {
  const auto model = dae::buildModel(modelPath("examples/signal-blocks.bgm"));
  // Before reduction: 3 bonds -> 6 port variables, 1 state (mass.p), 4 block outputs
  // (ramp, wave, drag, net) and the integrator state (position) = 12 unknowns;
  // equations: Se 1, 1-junction (3 bonds) 3, I 2, R 1, one per block (table, expr, gain,
  // sum, integrator) 5 = 12.
  // After reduction (libs/dae/src/reduction.cpp substitutes algebraic unknowns that enter
  // an equation linearly with a constant coefficient, when their definition has at most
  // 24 nodes and no derivative): block
  // outputs are explicit and substituted; left are the two states mass.p and position.out,
  // 2 x 2.
  expectCounts(model, {12, 12, 2, 2});
  // Full system: algebraic port variables, index 1; reduced: an ODE, index 0.
  expectIndex(model, 1, 0);
}

TEST(SignalBlocks, MatchesClosedForm) {
  const ExampleRun run = runExample("examples/signal-blocks.bgm");
  expectCleanRun(run);
  const auto t = run.column("t");
  const auto v = run.column("velocity");
  const auto x = run.column("position");
  const auto u = run.column("drive");
  const auto drag = run.column("damper_force");
  const auto net = run.column("net_force");
  const auto effort = run.column("mass_effort");

  const double errV = maxAbsError(t, v, vExact);
  const double errX = maxAbsError(t, x, xExact);
  // The drive is evaluated from the table and the expression: exact up to rounding.
  const double errU = maxAbsError(t, u, uExact);
  // Net force from the blocks, u - b v = m v'.
  const double errNet = maxAbsError(t, net, [](double s) { return uExact(s) - kB * vExact(s); });
  double errDrag = 0.0, errEffort = 0.0;
  for (size_t i = 0; i < t.size(); ++i) {
    errDrag = std::max(errDrag, std::abs(drag[i] - kB * v[i]));
    errEffort = std::max(errEffort, std::abs(net[i] - effort[i]));
  }
  // Bounds: 100*(rtol*scale + atol) for the solved signals (the table's kink at t = 2 s is
  // passed under error control); rounding level for the signals computed from them.
  const double bV = 100.0 * (run.rtol() * maxAbs(v) + run.atol());
  const double bX = 100.0 * (run.rtol() * maxAbs(x) + run.atol());
  const double bNet = kB * bV + 1e-12;
  expectErrorBelow("signal-blocks velocity max abs error [m/s]", errV, bV);
  expectErrorBelow("signal-blocks position (integrator) max abs error [m]", errX, bX);
  expectErrorBelow("signal-blocks drive (table + expr) max abs error [N]", errU, 1e-12);
  expectErrorBelow("signal-blocks net force (sum) max abs error [N]", errNet, bNet);
  EXPECT_LT(errDrag, 1e-12);    // gain block: b * mass.f
  EXPECT_LT(errEffort, 1e-9);   // sum block = effort into the mass (m v'), same quantity
}

}  // namespace
}  // namespace ergon::examples_test
