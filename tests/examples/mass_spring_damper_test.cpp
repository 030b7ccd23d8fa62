// models/examples/mass-spring-damper.bgm against its closed-form step response and the
// energy balance (work of the force = stored + dissipated energy).

#include <cmath>

#include "example_helpers.h"

namespace ergon::examples_test {
namespace {

// Parameters of the model file [SI units].
constexpr double kM = 1.0, kK = 4.0, kB = 0.4, kF0 = 2.0;

TEST(MassSpringDamper, EquationCounts) {
  const auto model = dae::buildModel(modelPath("examples/mass-spring-damper.bgm"));
  // Before reduction: 4 bonds -> 8 port variables (e, f each) + 2 states (mass.p,
  // spring.q) = 10 unknowns; equations: 1-junction with 4 bonds 3 equal flows + 1 effort
  // sum = 4, Se 1, I 2 (p' = e, f = p/m), C 2 (q' = f, e = q/C), R 1 = 10.
  // After reduction (libs/dae/src/reduction.cpp substitutes algebraic unknowns that enter
  // an equation linearly with a constant coefficient, when their definition has at most
  // 24 nodes and no derivative): every
  // algebraic unknown of this linear model goes: one equation per state, 2 x 2.
  expectCounts(model, {10, 10, 2, 2});
  // Full system: algebraic port variables, index 1; reduced: an ODE, index 0.
  expectIndex(model, 1, 0);
}

TEST(MassSpringDamper, StepResponseMatchesClosedForm) {
  const ExampleRun run = runExample("examples/mass-spring-damper.bgm");
  expectCleanRun(run);
  const auto t = run.column("t");
  const auto x = run.column("x");
  const auto v = run.column("velocity");

  // Under-damped step response: w0 = sqrt(k/m) = 2 rad/s, zeta = b/(2 sqrt(k m)) = 0.1.
  const double w0 = std::sqrt(kK / kM), zeta = kB / (2.0 * std::sqrt(kK * kM));
  const double wd = w0 * std::sqrt(1.0 - zeta * zeta);
  auto xExact = [&](double s) {
    return kF0 / kK *
           (1.0 - std::exp(-zeta * w0 * s) * (std::cos(wd * s) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * s)));
  };
  // Its derivative: F0/k * w0/sqrt(1 - zeta^2) e^{-zeta w0 t} sin(wd t).
  auto vExact = [&](double s) {
    return kF0 / kK * w0 / std::sqrt(1 - zeta * zeta) * std::exp(-zeta * w0 * s) * std::sin(wd * s);
  };
  const double errX = maxAbsError(t, x, xExact);
  const double errV = maxAbsError(t, v, vExact);
  // Bound: IDA controls the local error to rtol*|y| + atol per step; over the ~6 periods of
  // the run the global error stays within a few hundred local errors. 100*(rtol*scale +
  // atol), scale = largest |x| (|v|), leaves headroom without hiding an O(1e-4) defect.
  const double boundX = 100.0 * (run.rtol() * maxAbs(x) + run.atol());
  const double boundV = 100.0 * (run.rtol() * maxAbs(v) + run.atol());
  expectErrorBelow("mass-spring-damper x max abs error [m]", errX, boundX);
  expectErrorBelow("mass-spring-damper v max abs error [m/s]", errV, boundV);
}

TEST(MassSpringDamper, EnergyBalance) {
  const ExampleRun run = runExample("examples/mass-spring-damper.bgm");
  expectCleanRun(run);
  const auto t = run.column("t");
  const auto x = run.column("x");
  const auto v = run.column("velocity");
  const auto stored = run.column("energy");

  // Dissipated energy: trapezoidal integral of b v^2 over the samples. The force is F0 for
  // every t >= t0 = 0, so its work is exactly F0 * x(t).
  std::vector<double> power(v.size());
  for (size_t i = 0; i < v.size(); ++i) power[i] = kB * v[i] * v[i];
  const auto dissipated = cumulativeTrapezoid(t, power);
  double worst = 0.0;
  for (size_t i = 0; i < t.size(); ++i)
    worst = std::max(worst, std::abs(kF0 * x[i] - stored[i] - dissipated[i]));
  // Bound: the quadrature error of the trapezoid rule (sum over the intervals of
  // h^3/12 |g''|) plus the solver error propagated into the energies, 100*rtol times the
  // largest work F0*max|x|.
  const double quadrature = trapezoidErrorBound(t, power);
  const double bound = quadrature + 100.0 * run.rtol() * kF0 * maxAbs(x);
  reportError("mass-spring-damper energy balance max abs error [J]", worst, bound);
  EXPECT_LT(worst, bound);
}

}  // namespace
}  // namespace ergon::examples_test
