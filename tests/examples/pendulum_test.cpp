// models/examples/pendulum.bgm: energy conservation without damping, the large-amplitude
// period 4 sqrt(L/g) K(sin(theta0/2)), and the energy balance with damping.

#include <cmath>

#include "example_helpers.h"

namespace ergon::examples_test {
namespace {

// Parameters of the model file [SI units].
constexpr double kM = 1.0, kL = 1.0, kG = 9.81, kTheta0 = 1.0;

TEST(Pendulum, EquationCounts) {
  const auto model = dae::buildModel(modelPath("examples/pendulum.bgm"));
  // Before reduction: 3 bonds (inertia, gravity C, damper on one 1-junction) -> 6 port
  // variables + 2 states (inertia.p, gravity.q) = 8 unknowns; equations: junction 2 equal
  // flows + 1 effort sum, I 2, C 2 (q' = f, e = m g L sin q), R 1 = 8.
  // After reduction (algebraic unknowns linear with a constant coefficient and with a
  // definition of at most 24 nodes, without derivatives, are substituted): the nonlinear
  // sin(q) only appears in the definition of gravity.e, which is small; every algebraic
  // unknown goes, 2 x 2.
  expectCounts(model, {8, 8, 2, 2});
  // Full system: algebraic port variables, index 1; reduced: an ODE, index 0.
  expectIndex(model, 1, 0);
}

TEST(Pendulum, UndampedEnergyAndPeriod) {
  const ExampleRun run = runExample("examples/pendulum.bgm");
  expectCleanRun(run);
  const auto t = run.column("t");
  const auto theta = run.column("angle");
  const auto omega = run.column("angular_velocity");
  const auto energy = run.column("energy");

  // Energy: released at rest from theta0, E = m g L (1 - cos theta0) for all t.
  const double e0 = kM * kG * kL * (1.0 - std::cos(kTheta0));
  EXPECT_NEAR(energy.front(), e0, 1e-12);
  double drift = 0.0;
  for (double e : energy)
    drift = std::max(drift, std::abs(e - e0) / e0);
  // Bound: relative 100*rtol. BDF does not conserve energy exactly; its drift is the
  // accumulated local error, controlled to rtol per step.
  const double boundE = 100.0 * run.rtol();
  expectErrorBelow("pendulum relative energy drift", drift, boundE);

  // Period from the downward zero crossings of the angle (cubic Hermite of (theta, omega)
  // between samples, ~1e-10 s).
  const std::vector<double> crossings = downwardCrossings(t, theta, omega);
  ASSERT_GE(crossings.size(), 5u);
  const double period =
      (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  const double exact = 4.0 * std::sqrt(kL / kG) * ellipticK(std::sin(kTheta0 / 2.0));
  // The first crossing is a quarter period after the release.
  const double quarterError = std::abs(crossings.front() - exact / 4.0) / exact;
  const double periodError = std::abs(period - exact) / exact;
  // Bound: relative 100*rtol, as for the energy (the phase error accumulates like it).
  const double boundT = 100.0 * run.rtol();
  expectErrorBelow("pendulum relative period error", periodError, boundT);
  reportError("pendulum relative quarter-period error", quarterError, boundT);
  EXPECT_LT(quarterError, boundT);
}

TEST(Pendulum, DampedEnergyBalance) {
  // With damping b the energy falls by exactly the work of the damper, int b omega^2 dt.
  const double b = 0.3;
  const ExampleRun run = runExample("examples/pendulum.bgm", {{"b", b}});
  expectCleanRun(run);
  const auto t = run.column("t");
  const auto omega = run.column("angular_velocity");
  const auto energy = run.column("energy");
  std::vector<double> power(t.size());
  for (size_t i = 0; i < t.size(); ++i)
    power[i] = b * omega[i] * omega[i];
  const auto dissipated = cumulativeTrapezoid(t, power);
  double worst = 0.0;
  for (size_t i = 0; i < t.size(); ++i) {
    worst = std::max(worst, std::abs(energy.front() - energy[i] - dissipated[i]));
    if (i > 0) {
      ASSERT_LE(energy[i], energy[i - 1] + 1e-12) << "energy rises at t = " << t[i];
    }
  }
  // Bound: trapezoid quadrature error plus 100*rtol of the initial energy.
  const double bound = trapezoidErrorBound(t, power) + 100.0 * run.rtol() * energy.front();
  reportError("pendulum damped energy balance max abs error [J]", worst, bound);
  EXPECT_LT(worst, bound);
  EXPECT_LT(energy.back(), 0.01 * energy.front());  // e^{-b t/(m L^2)} = e^{-6} at 20 s
}

}  // namespace
}  // namespace ergon::examples_test
