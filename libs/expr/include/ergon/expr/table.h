#pragma once
// Sampled data for the Table node: interpolated between its rows, piecewise linearly (the
// default) or by a cubic spline, held constant outside.

#include <vector>

namespace ergon::expr {

/// How a table interpolates between its rows.
enum class Interpolation {
  Linear,  ///< piecewise linear: a kink at every row
  /// The not-a-knot cubic spline through the rows: twice continuously differentiable
  /// between the first and last row (no kink inside), exact for cubic polynomials, error
  /// O(h^4) for smooth data sampled at spacing h.
  Cubic,
};

struct Table {
  std::vector<double> x;  ///< strictly increasing abscissae (at least 1)
  std::vector<double> y;  ///< ordinates, same size as x
  Interpolation interpolation = Interpolation::Linear;
  /// Cubic: the spline's second derivatives at the rows (from makeCubic); empty for linear.
  std::vector<double> curvature;

  double value(double at) const;  ///< interpolated, clamped at the ends
  /// dy/dx at `at`: linear, the slope of the segment containing it (the right derivative);
  /// cubic, the spline's derivative; 0 outside [x0, xn).
  double slope(double at) const;
  /// Makes the table interpolate by the not-a-knot cubic spline through its rows (computes
  /// `curvature`). With two rows that is the line through them, with three the parabola.
  void makeCubic();
};

using Tables = std::vector<Table>;

}  // namespace ergon::expr
