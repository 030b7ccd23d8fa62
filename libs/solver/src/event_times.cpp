// Time events in order.

#include "event_times.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ergon::solver {

EventTimes::EventTimes(const std::vector<SolverOptions::TimeEvent>& events, double tStart,
                       double tEnd)
    : span_(tEnd - tStart) {
  // Those of the run (at its start included), sorted; one entry per time.
  for (const auto& event : events)
    if (event.t >= tStart && event.t < tEnd) events_.push_back(event);
  std::sort(events_.begin(), events_.end(),
            [](const SolverOptions::TimeEvent& a, const SolverOptions::TimeEvent& b) {
              return a.t < b.t;
            });
  std::vector<SolverOptions::TimeEvent> merged;
  for (const auto& event : events_) {
    if (!merged.empty() && merged.back().t == event.t)
      merged.back().jump = merged.back().jump || event.jump;
    else
      merged.push_back(event);
  }
  events_ = std::move(merged);
}

double EventTimes::next() const {
  return next_ < events_.size() ? events_[next_].t : std::numeric_limits<double>::infinity();
}

double EventTimes::nextAfter(double t) const {
  for (std::size_t i = next_; i < events_.size(); ++i)
    if (events_[i].t > t) return events_[i].t;
  return std::numeric_limits<double>::infinity();
}

void EventTimes::skipDenseKinks(double step) {
  while (next_ + 1 < events_.size() && !events_[next_].jump &&
         events_[next_ + 1].t - events_[next_].t < step)
    ++next_;
}

bool EventTimes::jumpUntil(double t) const {
  for (std::size_t i = next_; i < events_.size() && events_[i].t <= t; ++i)
    if (events_[i].jump) return true;
  return false;
}

bool EventTimes::skipUntil(double t) {
  // Events this close behind a restart are passed with it (their jumps are in the restart's
  // consistent values).
  bool jump = false;
  for (; next_ < events_.size() && events_[next_].t <= t; ++next_)
    jump = jump || events_[next_].jump;
  return jump;
}

double EventTimes::offsetPast(double t) const {
  return t + offset(t);
}

double EventTimes::offset(double t) const {
  return 1e-12 * std::max(std::fabs(t), span_);
}

}  // namespace ergon::solver
