// Dense and KLU linear solvers: same answers, and the automatic choice.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "ergon/solver/ida_solver.h"
#include "test_systems.h"

namespace ergon::solver::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

Samples runIndex1(LinearSolverKind kind, RunResult& result) {
  const LambdaSystem system = index1System();
  SolverOptions options;
  options.tEnd = 1.0;
  options.outputStep = 0.1;
  options.rtol = 1e-8;
  options.atol = 1e-10;
  options.linearSolver = kind;
  Samples samples;
  result = integrate(system, {1.0, 0.0}, {0.0, 0.0}, options, samples.sink(2));
  return samples;
}

// The index-1 DAE forced through KLU and through dense LU.
TEST(LinearSolver, KluAndDenseAgreeOnIndex1Dae) {
  RunResult dense;
  RunResult klu;
  const Samples denseSamples = runIndex1(LinearSolverKind::Dense, dense);
  const Samples kluSamples = runIndex1(LinearSolverKind::Klu, klu);
  ASSERT_EQ(dense.status, RunStatus::Finished) << dense.message;
  ASSERT_EQ(klu.status, RunStatus::Finished) << klu.message;
  EXPECT_TRUE(dense.warnings.empty());
  EXPECT_TRUE(klu.warnings.empty());
  EXPECT_EQ(dense.statistics.linearSolver, "dense");
  EXPECT_EQ(klu.statistics.linearSolver, "klu");
  ASSERT_EQ(denseSamples.t.size(), kluSamples.t.size());
  double maxDifference = 0.0;
  double maxError = 0.0;
  for (std::size_t i = 0; i < denseSamples.t.size(); ++i) {
    const double x = std::exp(kluSamples.t[i]);
    for (int j = 0; j < 2; ++j)
      maxDifference = std::max(maxDifference, std::abs(denseSamples.y[i][j] - kluSamples.y[i][j]) /
                                                  (std::abs(denseSamples.y[i][j]) + 1e-10));
    maxError = std::max(maxError, std::abs(kluSamples.y[i][0] - x) / x);
  }
  std::cout << "index-1 dense vs klu: max relative difference " << maxDifference
            << ", klu max relative error " << maxError << "\n";
  RecordProperty("maxRelativeDifference", std::to_string(maxDifference));
  EXPECT_LT(maxDifference, 1e-7);
  EXPECT_LT(maxError, 1e-6);
}

// Tridiagonal chain y' = c (y[j-1] - 2 y[j] + y[j+1]) (zero ends), n = 200, started on a
// mix of the first two eigenvectors sin(j k pi / (n+1)).
class Chain {
 public:
  static constexpr int n = 200;
  Chain() : c_((n + 1.0) * (n + 1.0) / (kPi * kPi)) {}

  double eigenvalue(int k) const { return c_ * (2.0 * std::cos(k * kPi / (n + 1)) - 2.0); }
  static double mode(int k, int j) { return std::sin((j + 1) * k * kPi / (n + 1)); }
  // Exact solution: y_j(t) = e^{l1 t} v1_j + 0.5 e^{l2 t} v2_j.
  double exact(double t, int j) const {
    return std::exp(eigenvalue(1) * t) * mode(1, j) +
           0.5 * std::exp(eigenvalue(2) * t) * mode(2, j);
  }

  LambdaSystem system() const {
    // Pattern: column j holds rows j-1, j, j+1.
    SparsePattern pattern;
    pattern.n = n;
    for (int j = 0; j < n; ++j) {
      pattern.columnStart.push_back(pattern.nonZeros());
      for (int row = j - 1; row <= j + 1; ++row)
        if (row >= 0 && row < n) pattern.rowIndex.push_back(row);
    }
    pattern.columnStart.push_back(pattern.nonZeros());
    const double c = c_;
    return LambdaSystem(
        pattern, std::vector<double>(n, 1.0),
        [c](double, const double* y, const double* yp, double* r) {
          for (int j = 0; j < n; ++j) {
            const double left = j > 0 ? y[j - 1] : 0.0;
            const double right = j + 1 < n ? y[j + 1] : 0.0;
            r[j] = yp[j] - c * (left - 2.0 * y[j] + right);
          }
        },
        [c](double, const double*, const double*, double cj, double* v) {
          int k = 0;
          for (int j = 0; j < n; ++j)
            for (int row = j - 1; row <= j + 1; ++row)
              if (row >= 0 && row < n) v[k++] = row == j ? cj + 2.0 * c : -c;
        });
  }

  double maxError(const Samples& samples) const {
    double worst = 0.0;
    for (std::size_t i = 0; i < samples.t.size(); ++i)
      for (int j = 0; j < n; ++j)
        worst = std::max(worst, std::abs(samples.y[i][j] - exact(samples.t[i], j)));
    return worst;
  }

 private:
  double c_;  ///< [1/s] coupling, scaled so that the slowest eigenvalue is about -1
};

TEST(LinearSolver, AutomaticChoosesKluForLargeChain) {
  const Chain chain;
  const LambdaSystem system = chain.system();
  std::vector<double> y0(Chain::n);
  std::vector<double> yp0(Chain::n);
  for (int j = 0; j < Chain::n; ++j) {
    y0[j] = chain.exact(0.0, j);
    yp0[j] =
        chain.eigenvalue(1) * Chain::mode(1, j) + 0.5 * chain.eigenvalue(2) * Chain::mode(2, j);
  }
  SolverOptions options;
  options.tEnd = 1.0;
  options.outputStep = 0.1;
  options.rtol = 1e-8;
  options.atol = 1e-10;
  Samples automatic;
  const RunResult kluResult = integrate(system, y0, yp0, options, automatic.sink(Chain::n));
  ASSERT_EQ(kluResult.status, RunStatus::Finished) << kluResult.message;
  EXPECT_TRUE(kluResult.warnings.empty());
  EXPECT_EQ(kluResult.statistics.linearSolver, "klu");

  options.linearSolver = LinearSolverKind::Dense;
  Samples dense;
  const RunResult denseResult = integrate(system, y0, yp0, options, dense.sink(Chain::n));
  ASSERT_EQ(denseResult.status, RunStatus::Finished) << denseResult.message;
  EXPECT_TRUE(denseResult.warnings.empty());
  EXPECT_EQ(denseResult.statistics.linearSolver, "dense");

  double maxDifference = 0.0;
  ASSERT_EQ(automatic.t.size(), dense.t.size());
  for (std::size_t i = 0; i < dense.t.size(); ++i)
    for (int j = 0; j < Chain::n; ++j)
      maxDifference = std::max(maxDifference, std::abs(automatic.y[i][j] - dense.y[i][j]));
  const double kluError = chain.maxError(automatic);
  const double denseError = chain.maxError(dense);
  std::cout << "chain n=200: klu max abs error " << kluError << ", dense max abs error "
            << denseError << ", max difference " << maxDifference << "\n";
  RecordProperty("kluMaxError", std::to_string(kluError));
  EXPECT_LT(kluError, 1e-6);
  EXPECT_LT(denseError, 1e-6);
  EXPECT_LT(maxDifference, 1e-8);
}

}  // namespace
}  // namespace ergon::solver::test
