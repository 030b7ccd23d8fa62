// Crossings of switching functions within a step IDA could not complete (see
// blocked_crossing.h).

#include "blocked_crossing.h"

#include <cmath>
#include <cstddef>

namespace ergon::solver {

namespace {

// Bisection steps at most (each halves the bracket; 200 reach rounding from any probe).
constexpr int kMaxBisections = 200;

// Whether g went from `before` to `after` through zero in the allowed direction (0: either);
// +1 rising, -1 falling, 0 not. A function that is zero at the start of the step and leaves
// zero crosses (IDA may stop exactly on the zero: `x > 0.5` is false there, true after).
int crossing(double before, double after, int direction) {
  if (!std::isfinite(before) || !std::isfinite(after) || (before == 0.0 && after == 0.0)) return 0;
  const int sense = before == 0.0 ? (after > 0.0 ? 1 : -1)
                                  : (before < 0.0 && after >= 0.0   ? 1
                                     : before > 0.0 && after <= 0.0 ? -1
                                                                    : 0);
  return direction == 0 || sense == direction ? sense : 0;
}

}  // namespace

std::optional<BlockedCrossing> findBlockedCrossing(const SwitchingFunctions& g, int count,
                                                   const std::vector<int>& directions, double tn,
                                                   const std::vector<double>& y,
                                                   const std::vector<double>& yp,
                                                   const std::vector<double>& probes) {
  if (!g || count <= 0) return std::nullopt;
  const auto rows = static_cast<std::size_t>(count);
  std::vector<double> g0(rows), gt(rows), point(y.size());
  // The functions at tn + s along the tangent, into gt; `point` holds the unknowns there.
  auto at = [&](double s) {
    for (std::size_t i = 0; i < y.size(); ++i)
      point[i] = y[i] + s * yp[i];
    g(tn + s, point.data(), yp.data(), gt.data());
  };
  auto direction = [&](std::size_t k) { return k < directions.size() ? directions[k] : 0; };
  // Whether some function crossed between 0 and s (gt at s).
  auto anyCrossed = [&]() {
    for (std::size_t k = 0; k < rows; ++k)
      if (crossing(g0[k], gt[k], direction(k)) != 0) return true;
    return false;
  };
  at(0.0);
  g0 = gt;
  for (double probe : probes) {
    if (!(probe > 0.0) || !std::isfinite(probe)) continue;
    at(probe);
    if (!anyCrossed()) continue;
    // The first crossing within (0, probe]: the bracket [lo, hi] keeps no crossing at lo and
    // one at hi.
    double lo = 0.0, hi = probe;
    for (int i = 0; i < kMaxBisections; ++i) {
      const double mid = lo + 0.5 * (hi - lo);
      if (!(mid > lo && mid < hi)) break;  // rounding of tn + s reached
      if (tn + mid == tn + lo || tn + mid == tn + hi) break;
      at(mid);
      (anyCrossed() ? hi : lo) = mid;
    }
    BlockedCrossing result;
    at(hi);
    result.t = tn + hi;
    result.y = point;
    result.crossed.assign(rows, 0);
    for (std::size_t k = 0; k < rows; ++k)
      result.crossed[k] = crossing(g0[k], gt[k], direction(k));
    return result;
  }
  return std::nullopt;
}

}  // namespace ergon::solver
