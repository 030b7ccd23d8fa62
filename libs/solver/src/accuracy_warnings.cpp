// Warnings of a run where accuracy is at risk.

#include "accuracy_warnings.h"

#include <charconv>
#include <cstdio>

namespace ergon::solver {

std::string timeText(double t) {
  char buffer[40];
  const auto written = std::to_chars(buffer, buffer + sizeof buffer, t);
  return std::string(buffer, written.ptr);
}

std::string durationText(double seconds) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.3g", seconds);
  return buffer;
}

void AccuracyWarnings::add(Kind& kind, const std::string& text) {
  if (kind.count++ > 0) return;
  kind.line = warnings_.size();
  warnings_.push_back(text);
}

void AccuracyWarnings::eventWithinMinimumStep(const std::string& what, double t, double before,
                                              double minimumStep) {
  if (withinMinimumStep_.count > 0) {
    ++withinMinimumStep_.count;
    return;
  }
  add(withinMinimumStep_, "events: " + what + " at t = " + timeText(t) +
                              " s is within the minimum step (" + durationText(minimumStep) +
                              " s) after the event at t = " + timeText(before) +
                              " s, closer than the run resolves: the two are taken as one "
                              "switch, and what happens between them is lost");
}

void AccuracyWarnings::chattered(const std::string& what, double t, long events, double window) {
  add(chattered_, "events: " + what + " chattered near t = " + timeText(t) + " s (" +
                      std::to_string(events) + " events in a row, each within " +
                      durationText(window) +
                      " s of the one before); state events are off from there on");
}

void AccuracyWarnings::restartRetried(double t) {
  add(restartRetried_,
      "events: the restart after the event at t = " + timeText(t) +
          " s needed a retry (Newton's method from the states did not converge; IDACalcIC "
          "computed the consistent values): the algebraic unknowns and derivatives there may "
          "be less accurate");
}

void AccuracyWarnings::report(SolverStatistics& statistics,
                              std::vector<std::string>& warnings) const {
  statistics.eventsWithinMinimumStep += withinMinimumStep_.count;
  statistics.chatteringConditions += chattered_.count;
  for (const Kind* kind : {&withinMinimumStep_, &chattered_, &restartRetried_})
    if (kind->count > 1 && kind->line < warnings.size())
      warnings[kind->line] +=
          " (and " + std::to_string(kind->count - 1) + " more like it later in the run)";
}

}  // namespace ergon::solver
