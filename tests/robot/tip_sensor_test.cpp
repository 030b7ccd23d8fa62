// The mechanics3d sensors on the RRP robot: models/robot-rrp/robot.bgm with a branch on the
// tip (link3.b) carrying a frame sensor (library:mechanics3d/frame-sensor.bgm) and a relative
// sensor (relative-sensor.bgm) whose frame a is a second world frame, turned by 30 degrees
// about z and shifted. Against the paper's Eq. 2 at the Eq. 3 joint values: the tip position,
// its velocity (the time derivative of Eq. 2, written here by hand), the angular velocity of
// the last link (q1' z0 + q2' Rz(q1) x0: joint 1 turns about z0, joint 2 about the turned x0,
// the prismatic joint 3 keeps the orientation), and the same in the second frame's axes.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "ergon/base/file_io.h"
#include "ergon/model/bgm_file.h"
#include "rnea.h"
#include "robot_helpers.h"
#include "temp_dir.h"

namespace ergon::robot_test {
namespace {

// The second world frame: its origin [m] and its turn about z [rad].
const Eigen::Vector3d kOrigin(0.1, -0.05, 0.02);
constexpr double kTurn = kPi / 6;

// Component instance `id` of a mechanics3d library file.
model::Element instance(const std::string& id, const std::string& file, double x) {
  model::Element e;
  e.id = id;
  e.kind = model::ElementKind::Component;
  e.properties["ref"] = "library:mechanics3d/" + file;
  e.position = {x, 600.0};
  return e;
}

// The robot with the sensors, written to `dir` (the library is found through libraryDirs).
std::string sensedRobot(const test::TempDir& dir) {
  model::Component robot = model::loadComponentFile(modelPath("robot-rrp/robot.bgm"));
  robot.elements.push_back(instance("end", "branch.bgm", 0.0));
  robot.elements.push_back(instance("tip", "frame-sensor.bgm", 150.0));
  robot.elements.push_back(instance("rel", "relative-sensor.bgm", 300.0));
  model::Element frame2 = instance("frame2", "world.bgm", 450.0);
  frame2.overrides["x0"] = model::Value::array({kOrigin(0), kOrigin(1), kOrigin(2)});
  const std::string c = "cos(pi/6)", s = "sin(pi/6)";  // kTurn, exactly
  frame2.overrides["R0"] =
      model::Value::array({model::Value::array({c, "-" + s, 0.0}), model::Value::array({s, c, 0.0}),
                           model::Value::array({0.0, 0.0, 1.0})});
  robot.elements.push_back(frame2);
  robot.connections.push_back({{"link3", "b"}, {"end", "a"}, {}});
  robot.connections.push_back({{"end", "b1"}, {"tip", "frame"}, {}});
  robot.connections.push_back({{"end", "b2"}, {"rel", "b"}, {}});
  robot.connections.push_back({{"frame2", "frame"}, {"rel", "a"}, {}});
  for (const char* q : {"x", "v", "w"})
    for (int k = 1; k <= 3; ++k)
      robot.outputs.push_back({std::string("tip_") + q + std::to_string(k),
                               std::string("tip.") + q + "[" + std::to_string(k) + "]", ""});
  for (const char* q : {"r", "v_local"})
    for (int k = 1; k <= 3; ++k)
      robot.outputs.push_back({std::string("rel_") + q + std::to_string(k),
                               std::string("rel.") + q + "[" + std::to_string(k) + "]", ""});
  const std::string file = dir.file("robot-sensed.bgm");
  writeFileAtomically(file, model::serializeComponent(robot));
  return file;
}

// d/dt of Eq. 2 along the joint motion (q, qd) [m/s].
Eigen::Vector3d tipVelocityEq2(const Eigen::Vector3d& q, const Eigen::Vector3d& qd) {
  const double s1 = std::sin(q(0)), c1 = std::cos(q(0)), s2 = std::sin(q(1)), c2 = std::cos(q(1));
  const double d = kL3 + q(2), dd = qd(2);  // [m], [m/s]
  const double a = kL2 * s2 - d * c2;       // Eq. 2: P = (a s1, -a c1, L1 + L2 c2 + d s2)
  const double ad = kL2 * c2 * qd(1) - dd * c2 + d * s2 * qd(1);
  return {ad * s1 + a * c1 * qd(0), -ad * c1 + a * s1 * qd(0),
          -kL2 * s2 * qd(1) + dd * s2 + d * c2 * qd(1)};
}

TEST(RobotSensors, TipSensorsFollowEq2) {
  test::TempDir dir;
  dae::BuildOptions options;
  options.libraryDirs = {modelPath("library")};
  const RobotRun run = runModel(sensedRobot(dir), options);
  expectFullRobotRun(run);
  const auto t = run.column("t");
  Eigen::Matrix3d turn;
  turn << std::cos(kTurn), -std::sin(kTurn), 0, std::sin(kTurn), std::cos(kTurn), 0, 0, 0, 1;
  double position = 0.0, velocity = 0.0, spin = 0.0, relative = 0.0, relativeVelocity = 0.0,
         peakV = 0.0;
  auto column3 = [&](const std::string& prefix, size_t k) {
    return Eigen::Vector3d(run.column(prefix + "1")[k], run.column(prefix + "2")[k],
                           run.column(prefix + "3")[k]);
  };
  for (size_t k = 0; k < t.size(); ++k) {
    const JointState s = trajectory(t[k]);
    const Eigen::Vector3d p = tipEq2(s.q), v = tipVelocityEq2(s.q, s.qd);
    const Eigen::Vector3d w(s.qd(1) * std::cos(s.q(0)), s.qd(1) * std::sin(s.q(0)), s.qd(0));
    position = std::max(position, (column3("tip_x", k) - p).norm());
    velocity = std::max(velocity, (column3("tip_v", k) - v).norm());
    spin = std::max(spin, (column3("tip_w", k) - w).norm());
    relative = std::max(relative, (column3("rel_r", k) - turn.transpose() * (p - kOrigin)).norm());
    relativeVelocity =
        std::max(relativeVelocity, (column3("rel_v_local", k) - turn.transpose() * v).norm());
    peakV = std::max(peakV, v.norm());
  }
  // Bounds: the tip test's (1e-8 m, the model's rtol of the reach) for positions, and 100 rtol
  // of the peak speed (peakV [m/s]) or rate for the velocities.
  report("sensor tip position vs Eq. 2 [m]", position);
  EXPECT_LT(position, 1e-8);
  report("sensor tip velocity vs d/dt Eq. 2 [m/s]", velocity);
  EXPECT_LT(velocity, 100.0 * run.rtol() * peakV);
  report("sensor tip angular velocity [rad/s]", spin);
  EXPECT_LT(spin, 100.0 * run.rtol());
  report("relative sensor r in the turned frame [m]", relative);
  EXPECT_LT(relative, 1e-8);
  report("relative sensor v_local in the turned frame [m/s]", relativeVelocity);
  EXPECT_LT(relativeVelocity, 100.0 * run.rtol() * peakV);
}

}  // namespace
}  // namespace ergon::robot_test
