// Index-1 DAE x' = -x + z, 0 = z - 2x: consistent start by IDACalcIC, or given.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "ergon/solver/ida_solver.h"
#include "test_systems.h"

namespace ergon::solver::test {
namespace {

// Largest relative error of x and z against x = e^t, z = 2 e^t.
double maxIndex1Error(const Samples& samples) {
  double worst = 0.0;
  for (std::size_t i = 0; i < samples.t.size(); ++i) {
    const double x = std::exp(samples.t[i]);
    worst = std::max({worst, std::abs(samples.y[i][0] - x) / x,
                      std::abs(samples.y[i][1] - 2.0 * x) / (2.0 * x)});
  }
  return worst;
}

SolverOptions index1Options() {
  SolverOptions options;
  options.tEnd = 1.0;
  options.outputStep = 0.1;
  options.rtol = 1e-8;
  options.atol = 1e-10;
  return options;
}

// IDACalcIC corrects an inconsistent z0 = 0 to 2 and x'0 to 1.
TEST(Index1Dae, CalcIcFixesInconsistentStart) {
  const LambdaSystem system = index1System();
  Samples samples;
  const RunResult result =
      integrate(system, {1.0, 0.0}, {0.0, 0.0}, index1Options(), samples.sink(2));
  ASSERT_EQ(result.status, RunStatus::Finished) << result.message;
  EXPECT_TRUE(result.warnings.empty());
  ASSERT_EQ(samples.t.size(), 11u);
  EXPECT_EQ(samples.t.front(), 0.0);
  EXPECT_NEAR(samples.y.front()[0], 1.0, 1e-12);  // differential y kept
  EXPECT_NEAR(samples.y.front()[1], 2.0, 1e-8);   // algebraic y corrected
  EXPECT_NEAR(samples.yp.front()[0], 1.0, 1e-8);  // differential y' corrected
  const double error = maxIndex1Error(samples);
  std::cout << "index-1 DAE with IDACalcIC: max relative error " << error << "\n";
  RecordProperty("maxRelativeError", std::to_string(error));
  EXPECT_LT(error, 1e-6);
}

// Without IDACalcIC, consistent inputs are integrated as given.
TEST(Index1Dae, ConsistentInputsWithoutCalcIc) {
  const LambdaSystem system = index1System();
  SolverOptions options = index1Options();
  options.computeConsistentStart = false;
  Samples samples;
  const RunResult result = integrate(system, {1.0, 2.0}, {1.0, 2.0}, options, samples.sink(2));
  ASSERT_EQ(result.status, RunStatus::Finished) << result.message;
  EXPECT_TRUE(result.warnings.empty());
  ASSERT_EQ(samples.t.size(), 11u);
  EXPECT_EQ(samples.y.front()[1], 2.0);
  EXPECT_EQ(samples.yp.front()[0], 1.0);
  const double error = maxIndex1Error(samples);
  std::cout << "index-1 DAE without IDACalcIC: max relative error " << error << "\n";
  RecordProperty("maxRelativeError", std::to_string(error));
  EXPECT_LT(error, 1e-6);
}

// Without IDACalcIC the inconsistent start is delivered untouched.
TEST(Index1Dae, SkipsCalcIcWhenAsked) {
  const LambdaSystem system = index1System();
  SolverOptions options = index1Options();
  options.computeConsistentStart = false;
  options.tEnd = 0.0;
  Samples samples;
  const RunResult result = integrate(system, {1.0, 0.0}, {0.0, 0.0}, options, samples.sink(2));
  ASSERT_EQ(result.status, RunStatus::Finished) << result.message;
  ASSERT_EQ(samples.t.size(), 1u);
  EXPECT_EQ(samples.y.front()[1], 0.0);
}

// Suppressing the algebraic unknowns and per-variable tolerances still give the answer.
TEST(Index1Dae, SuppressAlgebraicWithPerVariableTolerances) {
  const LambdaSystem system = index1System();
  SolverOptions options = index1Options();
  options.suppressAlgebraic = true;
  options.atolPerVariable = {1e-10, 1e-10};
  options.maxStep = 0.05;
  options.initialStep = 1e-4;
  Samples samples;
  const RunResult result = integrate(system, {1.0, 0.0}, {0.0, 0.0}, options, samples.sink(2));
  ASSERT_EQ(result.status, RunStatus::Finished) << result.message;
  EXPECT_TRUE(result.warnings.empty());
  EXPECT_LE(std::abs(result.statistics.lastStep), 0.05 + 1e-15);
  EXPECT_LT(maxIndex1Error(samples), 1e-6);
}

}  // namespace
}  // namespace ergon::solver::test
