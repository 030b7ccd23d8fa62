// Sample times delivered by integrate(), and cancellation through the progress callback.

#include <gtest/gtest.h>

#include "ergon/solver/ida_solver.h"
#include "test_systems.h"

namespace ergon::solver::test {
namespace {

std::vector<double> deliveredTimes(double tStart, double tEnd, double step) {
  const LambdaSystem system = decaySystem(1.0);
  SolverOptions options;
  options.tStart = tStart;
  options.tEnd = tEnd;
  options.outputStep = step;
  Samples samples;
  const RunResult result = integrate(system, {1.0}, {-1.0}, options, samples.sink(1));
  EXPECT_EQ(result.status, RunStatus::Finished) << result.message;
  EXPECT_TRUE(result.warnings.empty());
  return samples.t;
}

// 0..1 step 0.1: 11 samples at exactly k*0.1, the last exactly 1.
TEST(SampleTimes, MultipleOfStep) {
  const std::vector<double> t = deliveredTimes(0.0, 1.0, 0.1);
  ASSERT_EQ(t.size(), 11u);
  for (std::size_t k = 0; k + 1 < t.size(); ++k)
    EXPECT_EQ(t[k], static_cast<double>(k) * 0.1);
  EXPECT_EQ(t.back(), 1.0);
}

// 0..1.05 step 0.1: 11 regular samples and tEnd itself.
TEST(SampleTimes, ExtraFinalSample) {
  const std::vector<double> t = deliveredTimes(0.0, 1.05, 0.1);
  ASSERT_EQ(t.size(), 12u);
  EXPECT_EQ(t[10], 10 * 0.1);
  EXPECT_EQ(t.back(), 1.05);
}

// A non-zero start: tStart + k*step, computed by multiplication.
TEST(SampleTimes, NonZeroStart) {
  const std::vector<double> t = deliveredTimes(0.3, 1.3, 0.01);
  ASSERT_EQ(t.size(), 101u);
  for (std::size_t k = 0; k + 1 < t.size(); ++k)
    EXPECT_EQ(t[k], 0.3 + static_cast<double>(k) * 0.01);
  EXPECT_EQ(t.back(), 1.3);
}

// tEnd == tStart: only the start sample.
TEST(SampleTimes, EmptyInterval) {
  const std::vector<double> t = deliveredTimes(2.0, 2.0, 0.1);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0], 2.0);
}

// progress returning false stops the run; the samples so far stay delivered.
TEST(Cancellation, ProgressFalseCancels) {
  const LambdaSystem system = decaySystem(1.0);
  SolverOptions options;
  options.outputStep = 0.1;
  Samples samples;
  std::vector<double> progressTimes;
  const RunResult result =
      integrate(system, {1.0}, {-1.0}, options, samples.sink(1), [&](double t, double tEnd) {
        EXPECT_EQ(tEnd, 1.0);
        progressTimes.push_back(t);
        return t < 0.25;
      });
  EXPECT_EQ(result.status, RunStatus::Cancelled);
  EXPECT_TRUE(result.warnings.empty());
  ASSERT_EQ(samples.t.size(), 4u);  // 0, 0.1, 0.2, 0.3
  EXPECT_EQ(samples.t.back(), 3 * 0.1);
  EXPECT_EQ(progressTimes, samples.t);
  EXPECT_GT(result.statistics.steps, 0);
}

}  // namespace
}  // namespace ergon::solver::test
