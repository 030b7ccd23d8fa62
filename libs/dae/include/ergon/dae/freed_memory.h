#pragma once
// Memory a build has freed, given back to the system between its stages.
//
// glibc keeps what is freed in the middle of its heap resident (only the top of the heap is
// trimmed), so a stage that frees much (the document after flattening, the flat system and
// the reduction before compiling) leaves its pages counted in the process's resident set
// while the next stage allocates afresh. Giving the free pages back there makes the peak
// resident set the largest that one stage holds, not the sum of what the stages once held.
// This is no heap policy: nothing about later allocations changes.

namespace ergon::dae {

/// Returns the whole free pages of the heap to the system (glibc's malloc_trim; elsewhere
/// nothing). Costs a walk over the heap's free chunks and, later, the page faults of the
/// pages that are used again.
void returnFreedMemory();

}  // namespace ergon::dae
