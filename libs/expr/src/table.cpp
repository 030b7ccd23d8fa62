// Piecewise-linear tables.

#include "ergon/expr/table.h"

#include <algorithm>
#include <cmath>

#include "ergon/base/error.h"

namespace ergon::expr {

namespace {

// Index i of the segment [x[i], x[i+1]) containing `at`, for x[0] <= at < x.back().
size_t segmentOf(const std::vector<double>& x, double at) {
  const auto upper = std::upper_bound(x.begin(), x.end(), at);
  return static_cast<size_t>(upper - x.begin()) - 1;
}

}  // namespace

// Interpolated value, held at the end values outside [x0, xn].
double Table::value(double at) const {
  ERGON_ASSERT(!x.empty() && x.size() == y.size());
  if (std::isnan(at)) return at;
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const size_t i = segmentOf(x, at);
  const double fraction = (at - x[i]) / (x[i + 1] - x[i]);
  return y[i] + fraction * (y[i + 1] - y[i]);
}

// Slope of the segment on the right of `at` (the right derivative): 0 outside [x0, xn).
double Table::slope(double at) const {
  ERGON_ASSERT(!x.empty() && x.size() == y.size());
  if (std::isnan(at)) return at;
  if (at < x.front() || at >= x.back()) return 0.0;
  const size_t i = segmentOf(x, at);
  return (y[i + 1] - y[i]) / (x[i + 1] - x[i]);
}

}  // namespace ergon::expr
