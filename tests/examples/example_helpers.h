#pragma once
// Shared helpers of the example-model tests: load and run a model through the C++ API,
// pick result columns by name, integrate sampled data, and a reference RK4 integrator.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "model_run.h"
#include "rk4.h"
#include "signal_checks.h"

namespace ergon::examples_test {

using test::expectCleanRun;
using test::maxAbs;
using test::maxAbsError;
using test::modelPath;
using ExampleRun = test::ModelRun;

/// Builds `relative` (under models/) and runs it with the model's run settings, optionally
/// with parameter overrides and changes to the request (a longer t_end, every variable).
inline ExampleRun runExample(const std::string& relative,
                             const std::map<std::string, double>& overrides = {},
                             const std::function<void(sim::RunRequest&)>& adjust = {}) {
  dae::BuildOptions options;
  options.overrides = overrides;
  return test::runModelFile(modelPath(relative), options, adjust);
}

/// Equation/unknown counts before (flat) and after (reduced) reduction.
struct Counts {
  size_t flatUnknowns, flatEquations, reducedUnknowns, reducedEquations;
};

inline void expectCounts(const dae::BuiltModel& model, const Counts& expected) {
  EXPECT_EQ(model.flat.system.unknowns.size(), expected.flatUnknowns);
  EXPECT_EQ(model.flat.system.equations.size(), expected.flatEquations);
  EXPECT_EQ(model.reduced.system.unknowns.size(), expected.reducedUnknowns);
  EXPECT_EQ(model.reduced.system.equations.size(), expected.reducedEquations);
}

/// Structural indices: `model.structure` is that of the full acausal system (the model's
/// index: 1 as soon as it has algebraic port variables), `model.reducedStructure` that of
/// the reduced system (0 when reduction leaves an ODE in disguise).
inline void expectIndex(const dae::BuiltModel& model, int full, int reduced) {
  EXPECT_EQ(model.structure.index, full);
  EXPECT_EQ(model.reducedStructure.index, reduced);
}

/// Running trapezoidal integral of samples g(t_i): result[i] = int_{t_0}^{t_i} g dt.
inline std::vector<double> cumulativeTrapezoid(const std::vector<double>& t,
                                               const std::vector<double>& g) {
  std::vector<double> out(t.size(), 0.0);
  for (size_t i = 1; i < t.size(); ++i)
    out[i] = out[i - 1] + 0.5 * (t[i] - t[i - 1]) * (g[i] + g[i - 1]);
  return out;
}

/// Bound of the composite trapezoidal rule's error over the samples: the sum over the
/// intervals of the local error bound h^3/12 |g''|, with |g''| on each interval estimated
/// by the larger of the second differences at its two ends (uniform spacing h). Kept
/// separate from the solver error in the tests' bounds.
inline double trapezoidErrorBound(const std::vector<double>& t, const std::vector<double>& g) {
  const size_t n = t.size();
  if (n < 3) return 0.0;
  const double h = t[1] - t[0];
  std::vector<double> d2(n, 0.0);
  for (size_t i = 1; i + 1 < n; ++i)
    d2[i] = std::abs(g[i + 1] - 2.0 * g[i] + g[i - 1]) / (h * h);
  d2[0] = d2[1];
  d2[n - 1] = d2[n - 2];
  double sum = 0.0;
  for (size_t i = 0; i + 1 < n; ++i)
    sum += h * h * h / 12.0 * std::max(d2[i], d2[i + 1]);
  return sum;
}

using test::expectErrorBelow;
using test::reportError;

/// Complete elliptic integral of the first kind K(k) by the arithmetic-geometric mean: the
/// exact period of a pendulum released at rest from theta0 is 4 sqrt(L/g) K(sin(theta0/2)).
inline double ellipticK(double k) {
  double a = 1.0, b = std::sqrt(1.0 - k * k);
  for (int i = 0; i < 50 && std::abs(a - b) > 1e-16 * a; ++i) {
    const double an = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = an;
  }
  return M_PI / (2.0 * a);
}

/// The times where the sampled x(t) crosses zero downwards, located by cubic Hermite
/// interpolation of (x, v = x') between samples (interpolation error O(h^4)) and bisection.
inline std::vector<double> downwardCrossings(const std::vector<double>& t,
                                             const std::vector<double>& x,
                                             const std::vector<double>& v) {
  std::vector<double> crossings;
  for (size_t i = 0; i + 1 < t.size(); ++i) {
    if (!(x[i] > 0.0 && x[i + 1] <= 0.0)) continue;
    const double h = t[i + 1] - t[i];
    auto hermite = [&](double s) {  // s in [0, 1]
      const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
      const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
      return h00 * x[i] + h10 * h * v[i] + h01 * x[i + 1] + h11 * h * v[i + 1];
    };
    double lo = 0.0, hi = 1.0;  // bisection: hermite(lo) > 0 >= hermite(hi)
    for (int k = 0; k < 60; ++k) {
      const double mid = 0.5 * (lo + hi);
      (hermite(mid) > 0.0 ? lo : hi) = mid;
    }
    crossings.push_back(t[i] + 0.5 * (lo + hi) * h);
  }
  return crossings;
}

using test::rk4;

}  // namespace ergon::examples_test
