// EventAccumulation: events whose intervals form a geometric series give the series' sum as
// their limit; evenly spaced events, slowly shrinking ones and a root's events interleaved with
// another's are not an accumulation.

#include "event_accumulation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ergon::solver {
namespace {

// Events at t0 + sum of gaps g r^k: the limit t0 + g / (1 - r) once the gaps are within the
// window (1e-6 of the span) and ten in a row have shrunk.
TEST(EventAccumulation, AGeometricSeriesGivesItsSum) {
  constexpr double kSpan = 10.0, kRatio = 0.8, kFirstGap = 0.9, kStart = 0.45;
  EventAccumulation accumulation(2, kSpan);
  double t = kStart, gap = kFirstGap;
  std::optional<Accumulation> found;
  int events = 0;
  ASSERT_FALSE(accumulation.record(1, t));
  while (!found && events < 200) {
    t += gap;
    gap *= kRatio;
    found = accumulation.record(1, t);
    ++events;
  }
  ASSERT_TRUE(found);
  const double limit = kStart + kFirstGap / (1.0 - kRatio);
  EXPECT_NEAR(found->limit, limit, 1e-12);
  EXPECT_LE(found->lastGap, EventAccumulation::kWindow * kSpan);
  EXPECT_GE(found->events, EventAccumulation::kEvents);
}

// Evenly spaced events (a relay switching at a fixed rate), however close, and intervals that
// shrink by less than 1 % each are not an accumulation.
TEST(EventAccumulation, EvenAndSlowlyShrinkingEventsAreNot) {
  for (double ratio : {1.0, 0.995}) {
    SCOPED_TRACE(ratio);
    EventAccumulation accumulation(1, 1.0);
    double t = 0.0, gap = 1e-7;
    for (int k = 0; k < 500; ++k) {
      EXPECT_FALSE(accumulation.record(0, t));
      t += gap;
      gap *= ratio;
    }
  }
}

// Each root is watched on its own: another root's events between the first ones do not break
// a series, and a root index out of range is ignored.
TEST(EventAccumulation, RootsAreWatchedApart) {
  EventAccumulation accumulation(2, 1.0);
  double t = 0.0, gap = 1e-5;
  std::optional<Accumulation> found;
  for (int k = 0; k < 60 && !found; ++k) {
    if (k < 5) {
      EXPECT_FALSE(accumulation.record(0, t + 0.3 * gap));
    }
    found = accumulation.record(1, t);
    t += gap;
    gap *= 0.5;
  }
  EXPECT_TRUE(found);
  EXPECT_FALSE(accumulation.record(7, 1.0));
  EXPECT_FALSE(accumulation.record(-1, 1.0));
}

}  // namespace
}  // namespace ergon::solver
