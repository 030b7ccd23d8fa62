#pragma once
// The times [s] at which integrate() delivers samples.

#include <vector>

namespace ergon::solver {

/// tStart + k*outputStep for k = 0..N, N = floor((tEnd - tStart)/outputStep + 1e-9), each
/// computed by multiplication, none past tEnd, plus tEnd when it is not already the last
/// (within 1e-12 relative; a last sample that close is replaced by tEnd exactly).
std::vector<double> sampleTimes(double tStart, double tEnd, double outputStep);

}  // namespace ergon::solver
