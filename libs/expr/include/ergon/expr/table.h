#pragma once
// Sampled data for the Table node: piecewise-linear interpolation, held constant outside.

#include <vector>

namespace ergon::expr {

struct Table {
  std::vector<double> x;  ///< strictly increasing abscissae (at least 1)
  std::vector<double> y;  ///< ordinates, same size as x
  double value(double at) const;  ///< interpolated, clamped at the ends
  double slope(double at) const;  ///< slope of the segment containing `at` (0 outside)
};

using Tables = std::vector<Table>;

}  // namespace ergon::expr
