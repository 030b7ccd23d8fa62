#include "ergon/base/display.h"

#include <cstdlib>

namespace ergon {

bool displayAvailable() {
  const char* display = std::getenv("DISPLAY");
  return display != nullptr && display[0] != '\0';
}

}  // namespace ergon
