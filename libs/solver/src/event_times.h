#pragma once
// The time events of a run, in order, and how far past an event the integration restarts.

#include <cstddef>
#include <vector>

#include "ergon/solver/ida_solver.h"

namespace ergon::solver {

class EventTimes {
 public:
  /// The events from tStart on and before tEnd [s], sorted, one per time (a jump when any of
  /// that time is one).
  EventTimes(const std::vector<SolverOptions::TimeEvent>& events, double tStart, double tEnd);
  /// The next event's time [s], +infinity when there is none.
  double next() const;
  /// The time [s] of the first event not yet dropped that is later than t, +infinity when
  /// there is none.
  double nextAfter(double t) const;
  /// Drops the next events while they are kinks followed by another event within `step` [s].
  void skipDenseKinks(double step);
  /// Whether values may jump at one of the events up to t [s] not yet dropped.
  bool jumpUntil(double t) const;
  /// Drops the events at or before t [s]; returns whether values may jump at one of them.
  bool skipUntil(double t);
  /// Where IDA restarts after an event at t [s]: a little past it (1e-12 of the larger of
  /// |t| and the run's span), so that the conditions that switch at t have switched.
  double offsetPast(double t) const;
  /// The size of that offset [s]: the smallest step the run resolves between events.
  double offset(double t) const;

 private:
  std::vector<SolverOptions::TimeEvent> events_;
  std::size_t next_ = 0;
  double span_ = 0.0;  ///< [s]
};

}  // namespace ergon::solver
