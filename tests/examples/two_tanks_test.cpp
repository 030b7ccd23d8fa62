// models/examples/two-tanks.bgm: steady-state levels from the valve law and the mass
// balance (inflow - outflow integrated = change of stored volume).

#include <cmath>

#include "example_helpers.h"

namespace ergon::examples_test {
namespace {

// Parameters of the model file [SI units].
constexpr double kQin = 0.01, kRho = 1000.0, kG = 9.81, kA1 = 1.0, kA2 = 0.5;
constexpr double kCv1 = 1.2e-4, kCv2 = 1e-4, kH10 = 0.5, kH20 = 0.2;

TEST(TwoTanks, EquationCounts) {
  const auto model = dae::buildModel(modelPath("examples/two-tanks.bgm"));
  // Before reduction: 9 bonds -> 18 port variables + 2 states (tank volumes) = 20 unknowns.
  // Equations: Sf 1, 0-junction p1 (3 bonds) 3, tank1 2, 1-junction v1 (3) 3, valve1 1,
  // 0-junction p2 (3) 3, tank2 2, 1-junction v2 (3) 3, valve2 1, drain Se 1 = 20.
  // After reduction (algebraic unknowns linear with a constant coefficient are substituted
  // when their definition has at most 24 nodes and no derivative): the valve laws are in
  // solved form f = g(e) and go, but tank2.f = valve1.f - valve2.f holds both square-root
  // laws (valve 1 about 20 nodes: Cv*sign(dp)*sqrt(abs(dp)) with dp = q1/C1 - q2/C2;
  // valve 2 about 12; over 24 together) and stays as an algebraic unknown with the
  // 0-junction p2 equation: 2 states + tank2.f = 3 x 3, index 1.
  expectCounts(model, {20, 20, 3, 3});
  std::vector<std::string> kept;
  for (size_t i = 0; i < model.reduced.system.unknowns.size(); ++i)
    kept.push_back(model.reduced.system.nameOf(static_cast<int>(i)));
  EXPECT_EQ(kept, (std::vector<std::string>{"tank2.f", "tank1.q", "tank2.q"}));
  expectIndex(model, 1, 1);
}

TEST(TwoTanks, SteadyLevelsAndMassBalance) {
  // Sampled every 0.5 s instead of the model's 2 s, so that the trapezoidal mass balance
  // below is limited by the solver's accuracy rather than by the quadrature.
  const ExampleRun run = runExample("examples/two-tanks.bgm", {},
                                    [](sim::RunRequest& r) { r.solver.outputStep = 0.5; });
  expectCleanRun(run);
  const auto t = run.column("t");
  const auto h1 = run.column("h1");
  const auto h2 = run.column("h2");
  const auto qOut = run.column("q_out");
  const auto volume = run.column("volume");

  // Steady state: both valves pass Qin. Drain: Qin = Cv2 sqrt(p2); between the tanks:
  // Qin = Cv1 sqrt(p1 - p2); levels h = p/(rho g).
  const double p2 = (kQin / kCv2) * (kQin / kCv2);
  const double p1 = p2 + (kQin / kCv1) * (kQin / kCv1);
  const double h1Steady = p1 / (kRho * kG), h2Steady = p2 / (kRho * kG);
  const double err1 = std::abs(h1.back() - h1Steady), err2 = std::abs(h2.back() - h2Steady);
  // Bound: 100*(rtol*h + atol). The slowest linearised mode has a time constant of about
  // 400 s, so after 10000 s the transient is e^{-25} ~ 1e-11 of the initial offset, below
  // the solver's error.
  const double b1 = 100.0 * (run.rtol() * h1Steady + run.atol());
  const double b2 = 100.0 * (run.rtol() * h2Steady + run.atol());
  expectErrorBelow("two-tanks final h1 error [m]", err1, b1);
  expectErrorBelow("two-tanks final h2 error [m]", err2, b2);

  // Mass balance: V(t) - V(0) = integral of (Qin - q_out) dt, by the trapezoidal rule
  // over the samples.
  std::vector<double> net(t.size());
  for (size_t i = 0; i < t.size(); ++i)
    net[i] = kQin - qOut[i];
  const auto integral = cumulativeTrapezoid(t, net);
  const double v0 = kA1 * kH10 + kA2 * kH20;
  EXPECT_NEAR(volume.front(), v0, 1e-12);
  double worst = 0.0;
  for (size_t i = 0; i < t.size(); ++i)
    worst = std::max(worst, std::abs(volume[i] - v0 - integral[i]));
  // Bound: trapezoid quadrature error (sum over the intervals of h^3/12 |g''|) plus
  // 100*rtol of the largest stored volume (solver error of the states).
  const double bound = trapezoidErrorBound(t, net) + 100.0 * run.rtol() * maxAbs(volume);
  reportError("two-tanks mass balance max abs error [m^3]", worst, bound);
  EXPECT_LT(worst, bound);

  // The levels rise monotonically from the initial levels to the steady state.
  for (size_t i = 1; i < t.size(); ++i) {
    ASSERT_GE(h1[i], h1[i - 1] - 1e-9) << "t = " << t[i];
    ASSERT_GE(h2[i], h2[i - 1] - 1e-9) << "t = " << t[i];
  }
}

}  // namespace
}  // namespace ergon::examples_test
