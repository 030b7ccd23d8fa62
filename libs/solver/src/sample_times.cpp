// Computation of the sample times.

#include "sample_times.h"

#include <algorithm>
#include <cmath>

namespace ergon::solver {

SampleTimes::SampleTimes(double tStart, double tEnd, double outputStep)
    : tStart_(tStart), tEnd_(tEnd), outputStep_(outputStep) {
  const double span = tEnd - tStart;  // [s]
  regular_ = static_cast<long>(std::floor(span / outputStep + 1e-9));
  // The final sample is tEnd exactly: the last regular one when it is that close, else one more.
  const double last = std::min(tStart + static_cast<double>(regular_) * outputStep, tEnd);
  const double closeEnough = 1e-12 * std::max({std::abs(tEnd), std::abs(span), 1e-300});
  lastIsEnd_ = std::abs(last - tEnd) <= closeEnough;
  size_ = static_cast<std::size_t>(regular_) + (lastIsEnd_ ? 1 : 2);
}

double SampleTimes::operator[](std::size_t k) const {
  // Regular samples by multiplication, so that no rounding accumulates; then tEnd.
  const auto index = static_cast<long>(k);
  if (index > regular_ || (index == regular_ && lastIsEnd_)) return tEnd_;
  return std::min(tStart_ + static_cast<double>(index) * outputStep_, tEnd_);
}

std::vector<double> sampleTimes(double tStart, double tEnd, double outputStep) {
  const SampleTimes times(tStart, tEnd, outputStep);
  std::vector<double> out(times.size());
  for (std::size_t k = 0; k < times.size(); ++k)
    out[k] = times[k];
  return out;
}

}  // namespace ergon::solver
