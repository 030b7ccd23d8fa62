// State events whose crossing makes an algebraic unknown jump (libs/solver/src/
// blocked_crossing.cpp and the event loop of ida_solver.cpp): IDA's steps cannot cross them,
// the run finds the crossing within the step IDA failed on and restarts there. Against closed
// forms.

#include "blocked_crossing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "test_systems.h"

namespace ergon::solver::test {
namespace {

// g = y0 - 0.5 along y0 = 0.4 + s: the crossing at s = 0.1, to rounding; a probe that ends
// before it finds none, and a direction that excludes it neither.
TEST(BlockedCrossing, LocatesTheCrossingOnTheTangent) {
  const SwitchingFunctions g = [](double, const double* y, const double*, double* out) {
    out[0] = 1.0;  // never crosses
    out[1] = y[0] - 0.5;
  };
  const std::vector<double> y{0.4, 7.0}, yp{1.0, 0.0};
  const auto found = findBlockedCrossing(g, 2, {}, 2.0, y, yp, {0.05, 0.3});
  ASSERT_TRUE(found);
  EXPECT_NEAR(found->t, 2.1, 1e-14);
  EXPECT_NEAR(found->y[0], 0.5, 1e-14);
  EXPECT_EQ(found->y[1], 7.0);
  EXPECT_EQ(found->crossed, (std::vector<int>{0, 1}));
  EXPECT_FALSE(findBlockedCrossing(g, 2, {}, 2.0, y, yp, {0.05}));
  EXPECT_FALSE(findBlockedCrossing(g, 2, {0, -1}, 2.0, y, yp, {0.3}));
}

// x' = 1, w' = z, 0 = z - [x > 0.5] (z algebraic): z jumps from 0 to 1 where x crosses 0.5,
// at t = 0.5 from x = 0; w = max(0, t - 0.5). Without the blocked crossing the run ended with
// IDA_ERR_FAIL at t = 0.5.
TEST(BlockedCrossing, AlgebraicJumpAtAStateEventRestartsThere) {
  const LambdaSystem system(
      densePattern(3), {1.0, 1.0, 0.0},
      [](double, const double* y, const double* yp, double* r) {
        r[0] = yp[0] - 1.0;
        r[1] = yp[1] - y[2];
        r[2] = y[2] - (y[0] > 0.5 ? 1.0 : 0.0);
      },
      [](double, const double*, const double*, double cj, double* v) {
        std::fill(v, v + 9, 0.0);
        v[0] = cj;    // dr0/dx'
        v[4] = cj;    // dr1/dw'
        v[7] = -1.0;  // dr1/dz
        v[8] = 1.0;   // dr2/dz
      });
  for (const double rtol : {1e-6, 1e-10}) {
    SCOPED_TRACE(rtol);
    SolverOptions options;
    options.tEnd = 1.0;
    options.outputStep = 0.1;
    options.rtol = rtol;
    options.atol = rtol * 1e-2;
    options.rootCount = 1;
    options.roots = [](double, const double* y, const double*, double* g) { g[0] = y[0] - 0.5; };
    Samples samples;
    const RunResult result =
        integrate(system, {0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, options, samples.sink(3));
    ASSERT_EQ(result.status, RunStatus::Finished) << result.message;
    EXPECT_TRUE(result.warnings.empty()) << result.warnings.front();
    EXPECT_EQ(result.statistics.stateEvents, 1);
    EXPECT_EQ(result.statistics.eventReinitialisations, 1);
    ASSERT_EQ(samples.t.size(), 11u);
    for (size_t k = 0; k < samples.t.size(); ++k) {
      const double t = samples.t[k];
      EXPECT_NEAR(samples.y[k][0], t, 100 * rtol) << "t = " << t;
      EXPECT_NEAR(samples.y[k][1], std::max(0.0, t - 0.5), 100 * rtol) << "t = " << t;
      if (std::fabs(t - 0.5) > 1e-9) {
        EXPECT_EQ(samples.y[k][2], t > 0.5 ? 1.0 : 0.0);
      }
    }
  }
}

}  // namespace
}  // namespace ergon::solver::test
