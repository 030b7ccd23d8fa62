#pragma once
// A chain of N mass-spring-damper cells as a model document, for benchmarks and tests.

#include <string>

#include "ergon/model/document.h"

namespace ergon::bench {

/// N masses in a row: mass i and mass i+1 joined by a spring and a damper in parallel, the
/// last mass tied to a wall the same way, a force step on the first mass. Per cell: six
/// elements (1-junction, I, 0-junction, 1-junction, C, R) and six bonds.
model::Component makeChainModel(int cells);

}  // namespace ergon::bench
