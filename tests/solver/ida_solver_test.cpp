// Accuracy of integrate() on ODEs with analytic solutions, statistics, and exceptions.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <stdexcept>

#include "ergon/solver/ida_solver.h"
#include "test_systems.h"

namespace ergon::solver::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Exponential decay: the error against exp(-k t) stays within a few times the tolerance.
TEST(IdaSolver, ExponentialDecayMatchesExp) {
  const double k = 2.0;  // [1/s]
  const LambdaSystem system = decaySystem(k);
  SolverOptions options;
  options.tEnd = 2.0;
  options.outputStep = 0.05;
  options.rtol = 1e-8;
  options.atol = 1e-12;
  Samples samples;
  const RunResult result = integrate(system, {1.0}, {-k}, options, samples.sink(1));
  ASSERT_EQ(result.status, RunStatus::Finished) << result.message;
  EXPECT_TRUE(result.warnings.empty());
  ASSERT_EQ(samples.t.size(), 41u);
  double maxRelativeError = 0.0;
  for (std::size_t i = 0; i < samples.t.size(); ++i) {
    const double exact = std::exp(-k * samples.t[i]);
    maxRelativeError = std::max(maxRelativeError, std::abs(samples.y[i][0] - exact) / exact);
  }
  std::cout << "decay: max relative error " << maxRelativeError << " (rtol 1e-8)\n";
  RecordProperty("maxRelativeError", std::to_string(maxRelativeError));
  // Global error over four time constants: a few tens of rtol.
  EXPECT_LT(maxRelativeError, 30 * options.rtol);
  EXPECT_GT(result.statistics.steps, 0);
  EXPECT_GT(result.statistics.residualEvaluations, 0);
  EXPECT_GT(result.statistics.jacobianEvaluations, 0);
  EXPECT_GT(result.statistics.nonlinearIterations, 0);
  EXPECT_GT(result.statistics.lastOrder, 0);
  EXPECT_GT(result.statistics.lastStep, 0.0);
  EXPECT_EQ(result.statistics.linearSolver, "dense");
}

// Harmonic oscillator x' = v, v' = -w^2 x over 10 periods: energy and phase.
TEST(IdaSolver, HarmonicOscillatorKeepsEnergyAndPhase) {
  const double w = 2.0 * kPi;  // [rad/s], period 1 s
  const LambdaSystem system(
      densePattern(2), {1.0, 1.0},
      [w](double, const double* y, const double* yp, double* r) {
        r[0] = yp[0] - y[1];
        r[1] = yp[1] + w * w * y[0];
      },
      [w](double, const double*, const double*, double cj, double* v) {
        v[0] = cj;     // dr0/dx
        v[1] = w * w;  // dr1/dx
        v[2] = -1.0;   // dr0/dv
        v[3] = cj;     // dr1/dv
      });
  SolverOptions options;
  options.tEnd = 10.0;
  options.outputStep = 0.01;
  options.rtol = 1e-9;
  options.atol = 1e-11;
  Samples samples;
  const RunResult result = integrate(system, {1.0, 0.0}, {0.0, -w * w}, options, samples.sink(2));
  ASSERT_EQ(result.status, RunStatus::Finished) << result.message;
  EXPECT_TRUE(result.warnings.empty());
  ASSERT_EQ(samples.t.size(), 1001u);
  double maxEnergyError = 0.0;  // relative to the initial energy
  double maxStateError = 0.0;   // |x - cos(w t)| and |v/w + sin(w t)|
  for (std::size_t i = 0; i < samples.t.size(); ++i) {
    const double x = samples.y[i][0];
    const double v = samples.y[i][1];
    const double energy = x * x + v * v / (w * w);
    maxEnergyError = std::max(maxEnergyError, std::abs(energy - 1.0));
    maxStateError = std::max({maxStateError, std::abs(x - std::cos(w * samples.t[i])),
                              std::abs(v / w + std::sin(w * samples.t[i]))});
  }
  // Phase at the end from atan2 of the final state against w*tEnd.
  const double phase = std::atan2(-samples.y.back()[1] / w, samples.y.back()[0]);
  const double phaseError = std::abs(std::remainder(phase - w * options.tEnd, 2.0 * kPi));
  std::cout << "oscillator: max energy error " << maxEnergyError << ", max state error "
            << maxStateError << ", final phase error " << phaseError << " rad\n";
  RecordProperty("maxEnergyError", std::to_string(maxEnergyError));
  RecordProperty("maxStateError", std::to_string(maxStateError));
  EXPECT_LT(maxEnergyError, 1e-5);
  EXPECT_LT(maxStateError, 1e-5);
  EXPECT_LT(phaseError, 1e-5);
}

// An exception thrown by the sink leaves integrate() (after freeing everything).
TEST(IdaSolver, SinkExceptionPropagates) {
  const LambdaSystem system = decaySystem(1.0);
  SolverOptions options;
  int delivered = 0;
  auto sink = [&delivered](double t, const double*, const double*) {
    ++delivered;
    if (t > 0.5) throw std::runtime_error("sink is full");
  };
  EXPECT_THROW(integrate(system, {1.0}, {-1.0}, options, sink), std::runtime_error);
  EXPECT_EQ(delivered, 52);
}

// An exception thrown by the system inside the residual callback reaches the caller.
TEST(IdaSolver, SystemExceptionPropagates) {
  const LambdaSystem system(
      SparsePattern{1, {0, 1}, {0}}, {1.0},
      [](double t, const double* y, const double* yp, double* r) {
        if (t > 0.25) throw std::logic_error("model broke");
        r[0] = yp[0] + y[0];
      },
      [](double, const double*, const double*, double cj, double* v) { v[0] = 1.0 + cj; });
  SolverOptions options;
  Samples samples;
  EXPECT_THROW(integrate(system, {1.0}, {-1.0}, options, samples.sink(1)), std::logic_error);
  EXPECT_FALSE(samples.t.empty());
}

}  // namespace
}  // namespace ergon::solver::test
