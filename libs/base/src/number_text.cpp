#include "ergon/base/number_text.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "ergon/base/error.h"

namespace ergon {

double parseNumber(const std::string& option, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw InputError(option + ": \"" + text + "\" is not a number");
  return v;
}

}  // namespace ergon
