// Events of one condition accumulating toward a time (a Zeno point): a bouncing ball whose
// restitution is below one bounces infinitely often before a finite time, each flight shorter
// than the one before by the same ratio. Past that point a run whose events reinitialise
// states cannot go on: the events would have to fire infinitely often, and root finding loses
// them (the ball then falls through its floor).

#ifndef ERGON_SOLVER_EVENT_ACCUMULATION_H
#define ERGON_SOLVER_EVENT_ACCUMULATION_H

#include <optional>
#include <string>
#include <vector>

namespace ergon::solver {

/// Where the events of one root accumulate.
struct Accumulation {
  double limit = 0.0;    ///< [s] the time the intervals' geometric series sums to
  long events = 0;       ///< the events in a row, each sooner after the one before
  double lastGap = 0.0;  ///< [s] the last interval between two of them
};

/// The state events of each root, watched for accumulation.
class EventAccumulation {
 public:
  /// `rootCount` roots; `span` [s] the run's span, to which intervals are compared.
  EventAccumulation(int rootCount, double span);

  /// An event of root k at t [s]: the accumulation it completes, if any: kEvents intervals in
  /// a row, each at most kRatio of the one before, the last within kWindow of the span.
  std::optional<Accumulation> record(int k, double t);

  static constexpr long kEvents = 10;
  static constexpr double kRatio = 0.99;
  static constexpr double kWindow = 1e-6;

 private:
  struct Root {
    double last = 0.0;  ///< [s] the time of its last event
    double gap = 0.0;   ///< [s] the interval before it (0: fewer than two events yet)
    long shrinking = 0;
    bool seen = false;
  };
  std::vector<Root> roots_;
  double span_;
};

/// Why a run whose events reinitialise states stops where the events of `what` ("the
/// condition \"height < 0\"") accumulate (a Zeno point), at the event at t [s].
std::string accumulationMessage(const std::string& what, double t, const Accumulation& at);
/// The same where they chattered: `events` in a row, each within `window` [s] of the one
/// before, near t [s].
std::string chatteringMessage(const std::string& what, double t, long events, double window);

}  // namespace ergon::solver

#endif  // ERGON_SOLVER_EVENT_ACCUMULATION_H
