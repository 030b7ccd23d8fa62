// The joint efforts of the kinematic robot (models/robot-rrp/robot.bgm) against the
// independent recursive Newton-Euler inverse dynamics (rnea.h) along Eq. 3, and against the
// orders of magnitude printed on the reference page.

#include <gtest/gtest.h>

#include "rnea.h"
#include "robot_helpers.h"

namespace ergon::robot_test {
namespace {

const char* const kEfforts[3] = {"tau1", "tau2", "F3"};

TEST(RobotEfforts, MatchTheNewtonEulerReferenceWithTheModelSettings) {
  // The model's own run settings.
  const RobotRun run = runModel(modelPath("robot-rrp/robot.bgm"));
  expectFullRobotRun(run);
  const auto t = run.column("t");
  for (int j = 0; j < 3; ++j) {
    SCOPED_TRACE(kEfforts[j]);
    const auto model = run.column(kEfforts[j]);
    const double error = maxAbsError(t, model, [j](double s) { return referenceEfforts(s)(j); });
    const double peak = maxAbs(model);
    report(std::string(kEfforts[j]) + " |model - RNEA| max [N or N m]", error);
    report(std::string(kEfforts[j]) + " |model - RNEA| max / peak", error / peak);
    EXPECT_LE(error, 1e-6 * peak);
  }
}

TEST(RobotEfforts, HaveTheOrdersOfMagnitudeOfTheReferencePage) {
  // |tau1| <~ 1.4e-3 N m, tau2 from about -0.083 to +0.22 N m, |F3| <~ 0.8 N, tau2(0) ~ +0.0806 N m.
  const RobotRun run = runModel(modelPath("robot-rrp/robot.bgm"));
  expectFullRobotRun(run);
  const auto tau1 = run.column("tau1"), tau2 = run.column("tau2"), F3 = run.column("F3");
  const double tau2Min = *std::min_element(tau2.begin(), tau2.end());
  const double tau2Max = *std::max_element(tau2.begin(), tau2.end());
  report("max |tau1| [N m]", maxAbs(tau1));
  report("min tau2 [N m]", tau2Min);
  report("max tau2 [N m]", tau2Max);
  report("max |F3| [N]", maxAbs(F3));
  report("tau2(0) [N m]", tau2.front());
  // "<~" bounds from above (and the peaks are of that order); "about" and "~" are the
  // page's figures rounded to their last printed digit.
  EXPECT_LE(maxAbs(tau1), 1.4e-3);
  EXPECT_GE(maxAbs(tau1), 1.0e-3);
  EXPECT_NEAR(tau2Min, -0.083, 0.0005);
  EXPECT_NEAR(tau2Max, 0.22, 0.005);
  EXPECT_LE(maxAbs(F3), 0.8);
  EXPECT_GE(maxAbs(F3), 0.7);
  EXPECT_NEAR(tau2.front(), 0.0806, 0.00005);
}

}  // namespace
}  // namespace ergon::robot_test
