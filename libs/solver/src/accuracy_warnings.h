#pragma once
// Warnings of a run where accuracy is at risk: events closer together than the run resolves,
// conditions that chattered, restarts whose consistent values needed a retry. Each
// kind is one line of the run's warnings, added where it first occurs (the count of the
// others is appended at the end of the run), and a counter of its statistics.

#include <cstddef>
#include <string>
#include <vector>

#include "ergon/solver/ida_solver.h"

namespace ergon::solver {

class AccuracyWarnings {
 public:
  /// Warnings go to `warnings` (the run's, in the order they occur).
  explicit AccuracyWarnings(std::vector<std::string>& warnings) : warnings_(warnings) {}

  /// An event at `t` [s] (`what`: "a time event", "the state event of ...") that came within
  /// `minimumStep` [s] (the restart offset) of the event before, at `before` [s].
  void eventWithinMinimumStep(const std::string& what, double t, double before, double minimumStep);
  /// The condition `what` chattered near `t` [s]: `events` state events in a row, each within
  /// `window` [s] of the one before; root finding is off from there on.
  void chattered(const std::string& what, double t, long events, double window);
  /// The restart after the event at `t` [s] needed a retry (IDACalcIC after Newton's method).
  void restartRetried(double t);

  /// Adds the counters to `statistics`; in `warnings` (a copy of the run's), appends to each
  /// kind's line how many more there were.
  void report(SolverStatistics& statistics, std::vector<std::string>& warnings) const;

 private:
  // One kind: where its line is in the warnings, and how many there were.
  struct Kind {
    std::size_t line = 0;
    long count = 0;
  };
  // Counts one of `kind`; the first adds `text` as its line.
  void add(Kind& kind, const std::string& text);

  std::vector<std::string>& warnings_;
  Kind withinMinimumStep_, chattered_, restartRetried_;
};

/// The text of a time [s] in warnings: shortest exact form ("1.0000000000001").
std::string timeText(double t);
/// The text of a duration [s] in warnings: three significant digits ("4.2e-08").
std::string durationText(double seconds);

}  // namespace ergon::solver
