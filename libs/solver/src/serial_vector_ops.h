#pragma once
// Optimised operations for SUNDIALS serial vectors.
//
// Debian 12 builds libsundials_nvecserial without optimisation (-O0): its loops load and
// store every operand through the stack, and they are most of a large run's time. These
// operations do the same arithmetic in the same order (so results are bit-identical to
// SUNDIALS' own), compiled with the project's flags. The vectors stay SUNDIALS serial
// vectors (same content, same id), so KLU and IDA use them as before.

#include <sundials/sundials_nvector.h>

namespace ergon::solver {

/// Replaces the standard operations of serial vector `vector` with the optimised ones.
/// Clones (IDA's work vectors) copy the operations table, so they use them too.
void useOptimisedSerialOperations(N_Vector vector);

}  // namespace ergon::solver
