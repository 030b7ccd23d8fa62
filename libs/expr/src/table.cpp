// Tables: piecewise-linear interpolation, or the not-a-knot cubic spline through the rows.

#include "ergon/expr/table.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "ergon/base/error.h"

namespace ergon::expr {

namespace {

// Index i of the segment [x[i], x[i+1]) containing `at`, for x[0] <= at < x.back().
size_t segmentOf(const std::vector<double>& x, double at) {
  const auto upper = std::upper_bound(x.begin(), x.end(), at);
  return static_cast<size_t>(upper - x.begin()) - 1;
}

// Solves the tridiagonal system sub[k] u[k-1] + diag[k] u[k] + sup[k] u[k+1] = rhs[k]
// (Thomas algorithm; the spline's system is diagonally dominant, so no pivoting is needed).
std::vector<double> solveTridiagonal(std::vector<double> sub, std::vector<double> diag,
                                     std::vector<double> sup, std::vector<double> rhs) {
  const size_t m = diag.size();
  for (size_t k = 1; k < m; ++k) {
    const double factor = sub[k] / diag[k - 1];
    diag[k] -= factor * sup[k - 1];
    rhs[k] -= factor * rhs[k - 1];
  }
  std::vector<double> u(m);
  u[m - 1] = rhs[m - 1] / diag[m - 1];
  for (size_t k = m - 1; k-- > 0;)
    u[k] = (rhs[k] - sup[k] * u[k + 1]) / diag[k];
  return u;
}

}  // namespace

// Interpolated value, held at the end values outside [x0, xn].
double Table::value(double at) const {
  ERGON_ASSERT(!x.empty() && x.size() == y.size());
  if (std::isnan(at)) return at;
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const size_t i = segmentOf(x, at);
  const double h = x[i + 1] - x[i];
  const double b = (at - x[i]) / h, a = 1.0 - b;  // the weights of the rows i+1 and i
  // The line, written as it always was (the same rounding: a run of a linear table gives the
  // bits it gave before cubic tables existed).
  const double line = y[i] + b * (y[i + 1] - y[i]);
  if (interpolation == Interpolation::Linear || curvature.empty()) return line;
  // The cubic between the rows: the line plus the curvature terms (the spline's moments).
  return line + ((a * a * a - a) * curvature[i] + (b * b * b - b) * curvature[i + 1]) * h * h / 6.0;
}

// The derivative (linear: of the segment on the right of `at`): 0 outside [x0, xn).
double Table::slope(double at) const {
  ERGON_ASSERT(!x.empty() && x.size() == y.size());
  if (std::isnan(at)) return at;
  if (at < x.front() || at >= x.back()) return 0.0;
  const size_t i = segmentOf(x, at);
  const double h = x[i + 1] - x[i];
  const double chord = (y[i + 1] - y[i]) / h;
  if (interpolation == Interpolation::Linear || curvature.empty()) return chord;
  const double b = (at - x[i]) / h, a = 1.0 - b;
  return chord +
         ((1.0 - 3.0 * a * a) * curvature[i] + (3.0 * b * b - 1.0) * curvature[i + 1]) * h / 6.0;
}

// The not-a-knot spline's second derivatives M at the rows: continuity of the first
// derivative at every inner row, h[i-1] M[i-1] + 2 (h[i-1] + h[i]) M[i] + h[i] M[i+1] =
// 6 (d[i] - d[i-1]) with the chords d, and a continuous third derivative at the second and
// the last but one row (the first and last two segments are one cubic each). Those two end
// conditions are eliminated into the first and last inner rows, leaving a tridiagonal
// system for M[1..n-2].
void Table::makeCubic() {
  ERGON_ASSERT(!x.empty() && x.size() == y.size());
  interpolation = Interpolation::Cubic;
  const size_t n = x.size();
  curvature.assign(n, 0.0);
  if (n < 3) return;  // a constant or the line through two rows
  std::vector<double> h(n - 1), d(n - 1);
  for (size_t i = 0; i + 1 < n; ++i) {
    h[i] = x[i + 1] - x[i];
    d[i] = (y[i + 1] - y[i]) / h[i];
  }
  if (n == 3) {
    // The parabola through the three rows: one curvature, twice the second divided difference.
    curvature.assign(n, 2.0 * (d[1] - d[0]) / (x[2] - x[0]));
    return;
  }
  const size_t m = n - 2;  // unknowns M[1..n-2]
  std::vector<double> sub(m, 0.0), diag(m), sup(m, 0.0), rhs(m);
  for (size_t k = 0; k < m; ++k) {
    const size_t i = k + 1;
    sub[k] = h[i - 1];
    diag[k] = 2.0 * (h[i - 1] + h[i]);
    sup[k] = h[i];
    rhs[k] = 6.0 * (d[i] - d[i - 1]);
  }
  // Left end: M[0] = ((h0 + h1) M[1] - h0 M[2]) / h1, into the row of M[1].
  diag[0] += h[0] * (h[0] + h[1]) / h[1];
  sup[0] -= h[0] * h[0] / h[1];
  // Right end: M[n-1] = ((h[n-3] + h[n-2]) M[n-2] - h[n-2] M[n-3]) / h[n-3], into the last row.
  const double hl = h[n - 3], hr = h[n - 2];
  diag[m - 1] += hr * (hl + hr) / hl;
  sub[m - 1] -= hr * hr / hl;
  const std::vector<double> inner = solveTridiagonal(sub, diag, sup, rhs);
  for (size_t k = 0; k < m; ++k)
    curvature[k + 1] = inner[k];
  curvature[0] = ((h[0] + h[1]) * curvature[1] - h[0] * curvature[2]) / h[1];
  curvature[n - 1] = ((hl + hr) * curvature[n - 2] - hr * curvature[n - 3]) / hl;
}

}  // namespace ergon::expr
