#pragma once
// The times [s] at which integrate() delivers samples, computed one at a time (a run of many
// samples holds none of them in memory).

#include <cstddef>
#include <vector>

namespace ergon::solver {

/// tStart + k*outputStep for k = 0..N, N = floor((tEnd - tStart)/outputStep + 1e-9), each
/// computed by multiplication, none past tEnd, plus tEnd when it is not already the last
/// (within 1e-12 relative; a last sample that close is replaced by tEnd exactly).
class SampleTimes {
 public:
  SampleTimes(double tStart, double tEnd, double outputStep);
  /// How many samples there are.
  std::size_t size() const { return size_; }
  /// Sample k [s], 0 <= k < size().
  double operator[](std::size_t k) const;

 private:
  double tStart_, tEnd_, outputStep_;  ///< [s]
  long regular_ = 0;                   ///< N: the regular samples are k = 0..N
  bool lastIsEnd_ = false;             ///< sample N is replaced by tEnd
  std::size_t size_ = 0;
};

/// Every sample time, as a vector (for tests and short runs).
std::vector<double> sampleTimes(double tStart, double tEnd, double outputStep);

}  // namespace ergon::solver
