// Memory a build has freed, given back to the system (see freed_memory.h).

#include "ergon/dae/freed_memory.h"

#include <cstdlib>  // (defines __GLIBC__ with glibc)

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace ergon::dae {

void returnFreedMemory() {
#if defined(__GLIBC__)
  // Every arena, keeping no extra room at the top (0).
  malloc_trim(0);
#endif
}

}  // namespace ergon::dae
