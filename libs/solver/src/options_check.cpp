// Validation of the options and initial values given to integrate().

#include "options_check.h"

#include <cmath>
#include <sstream>
#include <string>

#include "ergon/base/error.h"

namespace ergon::solver {

namespace {

// Formats a value with enough digits to be recognised.
template <typename T>
std::string show(T value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

[[noreturn]] void reject(const std::string& option, const std::string& value,
                         const std::string& rule) {
  throw InputError("invalid solver option " + option + " = " + value + ": " + rule);
}

// Size of a vector against the number of unknowns.
void checkSize(const char* option, std::size_t size, int n) {
  if (size != static_cast<std::size_t>(n))
    reject(option, "vector of size " + show(size),
           "must have one entry per unknown (" + show(n) + ")");
}

}  // namespace

void validateInputs(const DaeSystem& system, const std::vector<double>& y0,
                    const std::vector<double>& yp0, const SolverOptions& options) {
  const int n = system.size();
  // Time window and sampling.
  if (!std::isfinite(options.tStart)) reject("tStart", show(options.tStart), "must be finite");
  if (!std::isfinite(options.tEnd)) reject("tEnd", show(options.tEnd), "must be finite");
  if (options.tEnd < options.tStart)
    reject("tEnd", show(options.tEnd), "must not be before tStart = " + show(options.tStart));
  if (!(options.outputStep > 0.0) || !std::isfinite(options.outputStep))
    reject("outputStep", show(options.outputStep), "must be positive");
  // Samples stream to their sinks, so the number of them costs no memory; the cap guards the
  // disk (1e8 rows of a few columns are gigabytes of CSV).
  constexpr double kMaxSamples = 1e8;
  if ((options.tEnd - options.tStart) / options.outputStep > kMaxSamples)
    reject("outputStep", show(options.outputStep),
           "gives more than 1e8 samples between tStart and tEnd (gigabytes of results); "
           "choose a larger output step or a shorter run");
  // Tolerances.
  if (!(options.rtol >= 0.0) || !std::isfinite(options.rtol))
    reject("rtol", show(options.rtol), "must be non-negative");
  if (options.atolPerVariable.empty()) {
    if (!(options.atol >= 0.0) || !std::isfinite(options.atol))
      reject("atol", show(options.atol), "must be non-negative");
  } else {
    checkSize("atolPerVariable", options.atolPerVariable.size(), n);
    for (std::size_t i = 0; i < options.atolPerVariable.size(); ++i) {
      const double a = options.atolPerVariable[i];
      if (!(a >= 0.0) || !std::isfinite(a))
        reject("atolPerVariable[" + show(i) + "]", show(a), "must be non-negative");
    }
  }
  // Step control.
  if (!(options.maxStep >= 0.0)) reject("maxStep", show(options.maxStep), "must be >= 0");
  if (!(options.initialStep >= 0.0))
    reject("initialStep", show(options.initialStep), "must be >= 0");
  if (options.maxSteps <= 0) reject("maxSteps", show(options.maxSteps), "must be positive");
  if (options.denseLimit < 0)
    reject("denseLimit", show(options.denseLimit), "must be non-negative");
  // The system and the initial values.
  if (n < 0) reject("system size", show(n), "must not be negative");
  checkSize("y0", y0.size(), n);
  checkSize("yp0", yp0.size(), n);
  if (system.differentialIds().size() != static_cast<std::size_t>(n))
    reject("differentialIds", "vector of size " + show(system.differentialIds().size()),
           "must have one entry per unknown (" + show(n) + ")");
  const SparsePattern& pattern = system.jacobianPattern();
  if (pattern.n != n || pattern.columnStart.size() != static_cast<std::size_t>(n) + 1 ||
      pattern.columnStart.back() != pattern.nonZeros())
    reject("jacobianPattern", "of size " + show(pattern.n),
           "must be a CSC pattern of the " + show(n) + " unknowns");
}

}  // namespace ergon::solver
