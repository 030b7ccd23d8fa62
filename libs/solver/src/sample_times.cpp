// Computation of the sample times.

#include "sample_times.h"

#include <algorithm>
#include <cmath>

namespace ergon::solver {

std::vector<double> sampleTimes(double tStart, double tEnd, double outputStep) {
  const double span = tEnd - tStart;  // [s]
  const auto count = static_cast<long>(std::floor(span / outputStep + 1e-9));
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(count) + 2);
  // Regular samples, by multiplication so that no rounding accumulates.
  for (long k = 0; k <= count; ++k)
    times.push_back(std::min(tStart + static_cast<double>(k) * outputStep, tEnd));
  // The final sample is tEnd exactly.
  const double closeEnough = 1e-12 * std::max({std::abs(tEnd), std::abs(span), 1e-300});
  if (std::abs(times.back() - tEnd) <= closeEnough)
    times.back() = tEnd;
  else
    times.push_back(tEnd);
  return times;
}

}  // namespace ergon::solver
