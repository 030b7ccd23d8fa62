// Accumulating events of one root (see event_accumulation.h).

#include "event_accumulation.h"

#include "accuracy_warnings.h"

namespace ergon::solver {

EventAccumulation::EventAccumulation(int rootCount, double span)
    : roots_(static_cast<std::size_t>(rootCount > 0 ? rootCount : 0)), span_(span) {}

std::optional<Accumulation> EventAccumulation::record(int k, double t) {
  if (k < 0 || static_cast<std::size_t>(k) >= roots_.size()) return std::nullopt;
  Root& root = roots_[static_cast<std::size_t>(k)];
  if (!root.seen) {
    root = Root{t, 0.0, 0, true};
    return std::nullopt;
  }
  // The interval since its last event, against the one before.
  const double gap = t - root.last;
  const bool shorter = root.gap > 0.0 && gap > 0.0 && gap <= kRatio * root.gap;
  root.shrinking = shorter ? root.shrinking + 1 : 0;
  const double ratio = shorter ? gap / root.gap : 0.0;
  root.last = t;
  root.gap = gap;
  if (root.shrinking < kEvents || gap > kWindow * span_) return std::nullopt;
  // The remaining intervals as a geometric series of the last ratio.
  return Accumulation{t + gap * ratio / (1.0 - ratio), root.shrinking, gap};
}

// The advice both messages end with.
constexpr const char* kRestAdvice =
    ": the run cannot pass it (the reinitialisations would have to happen infinitely often, and "
    "without them the model goes where its condition says it must not). A model that comes to "
    "rest there says so with a state of its own (docs/file-format.md, \"A bouncing ball\")";

std::string accumulationMessage(const std::string& what, double t, const Accumulation& at) {
  return "solver stopped at t = " + timeText(t) + " s: the events of " + what +
         " accumulate toward t = " + timeText(at.limit) + " s (" + std::to_string(at.events) +
         " in a row, each sooner after the one before, the last " + durationText(at.lastGap) +
         " s after the one before it), a Zeno point" + kRestAdvice;
}

std::string chatteringMessage(const std::string& what, double t, long events, double window) {
  return "solver stopped at t = " + timeText(t) + " s: the events of " + what + " chattered (" +
         std::to_string(events) + " in a row, each within " + durationText(window) +
         " s of the one before)" + kRestAdvice;
}

}  // namespace ergon::solver
