#pragma once
// Error measures on sampled signals, shared by the tests that compare runs with exact
// solutions.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace ergon::test {

/// Largest |computed_i - exact(t_i)| over the samples.
inline double maxAbsError(const std::vector<double>& t, const std::vector<double>& computed,
                          const std::function<double(double)>& exact) {
  double worst = 0.0;
  for (size_t i = 0; i < t.size(); ++i) worst = std::max(worst, std::abs(computed[i] - exact(t[i])));
  return worst;
}

/// Largest |x| of a sampled signal (the scale of error bounds).
inline double maxAbs(const std::vector<double>& x) {
  double m = 0.0;
  for (double v : x) m = std::max(m, std::abs(v));
  return m;
}

/// Prints and records a measured error beside its bound.
inline void reportError(const std::string& what, double error, double bound) {
  std::cout << "[measured] " << what << ": " << error << " (bound " << bound << ")\n";
  ::testing::Test::RecordProperty(what, std::to_string(error));
}

/// Reports a measured error (see reportError) and expects it below its bound.
inline void expectErrorBelow(const std::string& what, double error, double bound) {
  reportError(what, error, bound);
  EXPECT_LT(error, bound) << what;
}

}  // namespace ergon::test
