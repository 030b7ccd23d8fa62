// Numerical failures end the run with Failed and a message, never an exception.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>

#include "ergon/solver/ida_solver.h"
#include "test_systems.h"

namespace ergon::solver::test {
namespace {

// Equation 1 turns NaN for t > 0.5.
TEST(Failure, NanResidualAfterHalfASecond) {
  const LambdaSystem system(
      SparsePattern{2, {0, 1, 2}, {0, 1}}, {1.0, 1.0},
      [](double t, const double* y, const double* yp, double* r) {
        r[0] = yp[0] + y[0];
        r[1] = t > 0.5 ? std::numeric_limits<double>::quiet_NaN() : yp[1] + 2.0 * y[1];
      },
      [](double, const double*, const double*, double cj, double* v) {
        v[0] = 1.0 + cj;
        v[1] = 2.0 + cj;
      });
  SolverOptions options;
  options.outputStep = 0.1;
  Samples samples;
  const RunResult result = integrate(system, {1.0, 1.0}, {-1.0, -2.0}, options, samples.sink(2));
  std::cout << "NaN failure: " << result.message << "\n";
  ASSERT_EQ(result.status, RunStatus::Failed);
  EXPECT_NEAR(result.failureTime, 0.5, 1e-3);
  EXPECT_NE(result.message.find("equation1"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("IDA_"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("not finite"), std::string::npos) << result.message;
  EXPECT_EQ(result.worstVariable, 1);
  EXPECT_NE(result.message.find("'x1' of element 'element1'"), std::string::npos) << result.message;
  // Samples up to 0.4 (0.5 itself only if IDA landed on it) stay delivered.
  ASSERT_GE(samples.t.size(), 5u);
  EXPECT_LE(samples.t.back(), 0.5);
  EXPECT_NEAR(samples.y[4][0], std::exp(-0.4), 1e-4);
}

// A NaN in an unknown itself names that unknown.
TEST(Failure, NanUnknownIsNamed) {
  const LambdaSystem system = decaySystem(1.0);
  SolverOptions options;
  options.computeConsistentStart = false;
  Samples samples;
  const RunResult result = integrate(system, {std::numeric_limits<double>::quiet_NaN()}, {0.0},
                                     options, samples.sink(1));
  std::cout << "NaN unknown: " << result.message << "\n";
  ASSERT_EQ(result.status, RunStatus::Failed);
  EXPECT_NE(result.message.find("x0"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("element0"), std::string::npos) << result.message;
}

// An algebraic unknown that appears in no equation: structurally singular matrix.
LambdaSystem singularSystem() {
  return LambdaSystem(
      SparsePattern{2, {0, 1, 1}, {0}}, {1.0, 0.0},
      [](double, const double* y, const double* yp, double* r) {
        r[0] = yp[0] + y[0];
        r[1] = 0.0;
      },
      [](double, const double*, const double*, double cj, double* v) { v[0] = 1.0 + cj; });
}

TEST(Failure, SingularIterationMatrixDense) {
  const LambdaSystem system = singularSystem();
  SolverOptions options;
  options.linearSolver = LinearSolverKind::Dense;
  Samples samples;
  const RunResult result = integrate(system, {1.0, 0.0}, {-1.0, 0.0}, options, samples.sink(2));
  std::cout << "singular (dense): " << result.message << "\n";
  ASSERT_EQ(result.status, RunStatus::Failed);
  EXPECT_NE(result.message.find("IDA_"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("'x1' of element 'element1' appears in no equation"),
            std::string::npos)
      << result.message;
  EXPECT_EQ(result.worstVariable, 1);
  EXPECT_EQ(result.statistics.linearSolver, "dense");
}

TEST(Failure, SingularIterationMatrixKlu) {
  const LambdaSystem system = singularSystem();
  SolverOptions options;
  options.linearSolver = LinearSolverKind::Klu;
  options.computeConsistentStart = false;
  Samples samples;
  const RunResult result = integrate(system, {1.0, 0.0}, {-1.0, 0.0}, options, samples.sink(2));
  std::cout << "singular (klu, no IDACalcIC): " << result.message << "\n";
  ASSERT_EQ(result.status, RunStatus::Failed);
  EXPECT_NE(result.message.find("IDA_"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("'x1' of element 'element1' appears in no equation"),
            std::string::npos)
      << result.message;
  EXPECT_EQ(samples.t.size(), 1u);  // the start sample only
}

// Too few internal steps between samples: IDA_TOO_MUCH_WORK, named in the message.
TEST(Failure, TooMuchWork) {
  const LambdaSystem system = decaySystem(1.0);
  SolverOptions options;
  options.outputStep = 1.0;
  options.maxSteps = 3;
  options.rtol = 1e-10;
  options.atol = 1e-12;
  Samples samples;
  const RunResult result = integrate(system, {1.0}, {-1.0}, options, samples.sink(1));
  std::cout << "too much work: " << result.message << "\n";
  ASSERT_EQ(result.status, RunStatus::Failed);
  EXPECT_NE(result.message.find("IDA_TOO_MUCH_WORK"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("x0"), std::string::npos) << result.message;
  EXPECT_GT(result.failureTime, 0.0);
  EXPECT_EQ(result.worstVariable, 0);
}

}  // namespace
}  // namespace ergon::solver::test

namespace ergon::solver::test {
namespace {

// IDA's messages (its error text; warnings likewise) are collected, never printed on
// stderr. IDA 6.4 with a direct linear solver issues no warnings of its own, so a failing run
// is used to see the handler at work.
TEST(Messages, CollectedInsteadOfPrinted) {
  const LambdaSystem system = decaySystem(1.0);
  SolverOptions options;
  options.maxSteps = 2;
  Samples samples;
  testing::internal::CaptureStderr();
  const RunResult result = integrate(system, {1.0}, {-1.0}, options, samples.sink(1));
  const std::string printed = testing::internal::GetCapturedStderr();
  EXPECT_EQ(printed, "");
  ASSERT_EQ(result.status, RunStatus::Failed);
  EXPECT_NE(result.message.find("mxstep steps taken before reaching tout"), std::string::npos)
      << result.message;
  EXPECT_TRUE(result.warnings.empty());
}

// A very short interval still gets a consistent start (IDACalcIC's tout1 is not too close).
TEST(Messages, TinyIntervalConsistentStart) {
  const LambdaSystem system = index1System();
  SolverOptions options;
  options.tEnd = 1e-12;  // [s]
  Samples samples;
  const RunResult result = integrate(system, {1.0, 0.0}, {0.0, 0.0}, options, samples.sink(2));
  ASSERT_EQ(result.status, RunStatus::Finished) << result.message;
  EXPECT_TRUE(result.warnings.empty());
  ASSERT_EQ(samples.t.size(), 2u);
  EXPECT_NEAR(samples.y.front()[1], 2.0, 1e-8);
  EXPECT_EQ(samples.t.back(), 1e-12);
}

}  // namespace
}  // namespace ergon::solver::test
