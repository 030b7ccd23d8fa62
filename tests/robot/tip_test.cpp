// The tip of the kinematic robot (models/robot-rrp/robot.bgm, joints driven by flow sources
// along Eq. 3) against Eq. 2 evaluated at the Eq. 3 joint values, and the joint outputs
// against Eq. 3, with the model's run settings and with tightened tolerances.

#include <gtest/gtest.h>

#include "rnea.h"
#include "robot_helpers.h"

namespace ergon::robot_test {
namespace {

// Tolerances that reach the 1e-10 m tip accuracy (the model's own are rtol 1e-8, atol 1e-10).
// Measured tip errors [m]: rtol/atol 1e-10/1e-12: 1.3e-10, 1e-11/1e-11: 1.6e-10,
// 1e-11/3e-12: 1.04e-10, 1e-11/1e-12: 3.1e-11 (the setting used), 5e-12/1e-12: 4.2e-11.
constexpr double kTightRtol = 1e-11;
constexpr double kTightAtol = 1e-12;

/// Largest distance |p_model - p_Eq2(q_Eq3(t))| [m] over the samples of a run.
double tipError(const RobotRun& run) {
  const auto t = run.column("t"), px = run.column("px"), py = run.column("py"),
             pz = run.column("pz");
  double worst = 0.0;
  for (size_t i = 0; i < t.size(); ++i) {
    const Eigen::Vector3d exact = tipEq2(trajectory(t[i]).q);
    worst = std::max(worst, (Eigen::Vector3d(px[i], py[i], pz[i]) - exact).norm());
  }
  return worst;
}

/// Largest |q_model - q_Eq3| of the three joints, relative to the joint's Eq. 3 amplitude.
Eigen::Vector3d jointErrors(const RobotRun& run) {
  const auto t = run.column("t");
  const char* names[3] = {"theta1", "theta2", "d3"};
  Eigen::Vector3d worst;
  for (int j = 0; j < 3; ++j)
    worst(j) = maxAbsError(t, run.column(names[j]), [j](double s) { return trajectory(s).q(j); }) /
               std::abs(kAmplitude[j]);
  return worst;
}

TEST(RobotTip, FollowsEq2WithTheModelSettings) {
  // The model's run settings: 0..20 s, samples every 0.01 s.
  const RobotRun run = runModel(modelPath("robot-rrp/robot.bgm"));
  expectFullRobotRun(run);
  report("default rtol", run.request.solver.rtol);
  report("default atol", run.request.solver.atol);
  // Start at the home pose of the reference page.
  ASSERT_FALSE(run.result.table.rows.empty());
  EXPECT_NEAR(run.column("px").front(), 0.0, 1e-15);
  EXPECT_NEAR(run.column("py").front(), 0.2, 1e-15);
  EXPECT_NEAR(run.column("pz").front(), 0.138, 1e-15);
  // Tip against Eq. 2.
  const double tip = tipError(run);
  report("tip |p - p_Eq2| max, default tolerances [m]", tip);
  EXPECT_LE(tip, 1e-8);
  // Joint outputs against Eq. 3 (integrals of the prescribed rates): within twice the
  // relative tolerance of the joint's amplitude.
  const Eigen::Vector3d joints = jointErrors(run);
  report("theta1 - Eq3 max / amplitude, default tolerances", joints(0));
  report("theta2 - Eq3 max / amplitude, default tolerances", joints(1));
  report("d3 - Eq3 max / amplitude, default tolerances", joints(2));
  EXPECT_LE(joints.maxCoeff(), 2.0 * run.request.solver.rtol);
}

TEST(RobotTip, FollowsEq2WithinATenthOfANanometreWithTightTolerances) {
  // Tightened tolerances (see kTightRtol, kTightAtol).
  const RobotRun run = runModel(modelPath("robot-rrp/robot.bgm"), {}, [](sim::RunRequest& r) {
    r.solver.rtol = kTightRtol;
    r.solver.atol = kTightAtol;
  });
  expectFullRobotRun(run);
  report("tight rtol", kTightRtol);
  report("tight atol", kTightAtol);
  const double tip = tipError(run);
  report("tip |p - p_Eq2| max, tight tolerances [m]", tip);
  EXPECT_LE(tip, 1e-10);
  const Eigen::Vector3d joints = jointErrors(run);
  report("joints - Eq3 max / amplitude, tight tolerances", joints.maxCoeff());
  // The joints integrate their prescribed rates: a global error over the 20 s of a few
  // times the local tolerance IDA controls (about 2.6 times, measured) is expected.
  EXPECT_LE(joints.maxCoeff(), 10.0 * kTightRtol);
}

// Tightening only the absolute tolerance must not make the tip worse. It once did (with
// der(x) of the states left in the differentiated constraints, the dummy derivatives followed
// IDA's difference quotient and the run fell into tiny steps: rtol 1e-10 / atol 1e-12 gave a
// worse tip than the defaults); index reduction now writes the states' right-hand sides there
// (docs/architecture.md, "Index reduction"). Measured by these tests (tip
// error [m], rtol/atol): 1e-10/1e-11 (the model's) 5.2e-10; 1e-10/1e-12 1.0e-10;
// 1e-11/1e-12 5.3e-11. Still weak: at rtol 1e-8 with atol 1e-12 the unknowns that stay at zero
// along Eq. 3 (link 2's and link 3's rot_R31) held the error test to 1/atol and IDA fell back to
// order 1 (4e-7 m, 8 s); see the next test.
TEST(RobotTip, ASmallerAbsoluteToleranceDoesNotDegradeTheTip) {
  const RobotRun defaults = runModel(modelPath("robot-rrp/robot.bgm"));
  const RobotRun run = runModel(modelPath("robot-rrp/robot.bgm"), {},
                                [](sim::RunRequest& r) { r.solver.atol = 1e-12; });
  expectFullRobotRun(defaults);
  expectFullRobotRun(run);
  const double tip = tipError(run), tipDefaults = tipError(defaults);
  report("tip |p - p_Eq2| max, default rtol, atol 1e-12 [m]", tip);
  report("IDA steps, default rtol, atol 1e-12",
         static_cast<double>(run.result.run.statistics.steps));
  EXPECT_LE(tip, tipDefaults);
  EXPECT_LE(tip, 1e-8);
}

// At rtol 1e-8 an absolute tolerance 100 times smaller (1e-12 instead of 1e-10) must neither
// spoil the tip nor multiply the work: the error is rtol's, and the unknowns that stay near
// zero (the rotation entries) are tested against the error the states induce in them
// (docs/architecture.md, "Error weights"). Before, atol 1e-12 held IDA at order 1: 65 710
// steps, tip 4.2e-7 m. Bounds: the tip within rtol times the reach (about 1 m), the steps
// within twice those at atol 1e-10 (measured: 1007 and 1292 steps, tips 8.5e-10 and 1.7e-9 m).
TEST(RobotTip, ASmallerAbsoluteToleranceAtRtol1e8NeedsFewMoreSteps) {
  const auto withAtol = [](double atol) {
    return runModel(modelPath("robot-rrp/robot.bgm"), {}, [atol](sim::RunRequest& r) {
      r.solver.rtol = 1e-8;
      r.solver.atol = atol;
    });
  };
  const RobotRun loose = withAtol(1e-10);
  const RobotRun tight = withAtol(1e-12);
  expectFullRobotRun(loose);
  expectFullRobotRun(tight);
  report("tip |p - p_Eq2| max, rtol 1e-8, atol 1e-12 [m]", tipError(tight));
  report("IDA steps, rtol 1e-8, atol 1e-10",
         static_cast<double>(loose.result.run.statistics.steps));
  report("IDA steps, rtol 1e-8, atol 1e-12",
         static_cast<double>(tight.result.run.statistics.steps));
  EXPECT_LE(tipError(tight), 1e-8);
  EXPECT_LE(tight.result.run.statistics.steps, 2 * loose.result.run.statistics.steps);
}

// Far tighter tolerances still start and give a smaller error. IDACalcIC once failed at atol
// 1e-13 and below (its line search found no decrease below rounding); it now retries with full
// Newton steps and IDA's own convergence coefficient.
TEST(RobotTip, VeryTightTolerancesStartAndGiveASmallerError) {
  const RobotRun tight = runModel(modelPath("robot-rrp/robot.bgm"), {}, [](sim::RunRequest& r) {
    r.solver.rtol = kTightRtol;
    r.solver.atol = kTightAtol;
  });
  const RobotRun tighter = runModel(modelPath("robot-rrp/robot.bgm"), {}, [](sim::RunRequest& r) {
    r.solver.rtol = 1e-12;
    r.solver.atol = 1e-14;
  });
  expectFullRobotRun(tight);
  expectFullRobotRun(tighter);
  report("tip |p - p_Eq2| max, rtol 1e-12, atol 1e-14 [m]", tipError(tighter));
  EXPECT_LT(tipError(tighter), tipError(tight));
}

}  // namespace
}  // namespace ergon::robot_test
