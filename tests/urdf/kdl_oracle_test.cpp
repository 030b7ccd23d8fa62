// Imported robots against orocos KDL built from the same numbers: the tip by forward kinematics
// (ChainFkSolverPos_recursive / TreeFkSolverPos_recursive) and the drive efforts along the motion
// by recursive Newton-Euler inverse dynamics (ChainIdSolver_RNE / TreeIdSolver_RNE), at the
// model's default settings: efforts within 1e-6 of each joint's peak, the tip within 1e-8 m.

#include <gtest/gtest.h>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/tree.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include "robot_spec.h"

namespace ergon::urdf_test {
namespace {

// The KDL segment of a joint and its child link, from the spec's numbers: the joint at its
// origin with the axis in the parent's frame, the child's inertia rotated by KDL from its
// <inertial> frame into the link's axes.
KDL::Segment segmentOf(const JointSpec& j, const LinkSpec& child) {
  const KDL::Frame origin(KDL::Rotation::RPY(j.rpy.x, j.rpy.y, j.rpy.z),
                          KDL::Vector(j.xyz.x, j.xyz.y, j.xyz.z));
  KDL::Vector axis(j.axis.x, j.axis.y, j.axis.z);
  axis.Normalize();
  const KDL::Joint joint =
      !j.moving() ? KDL::Joint(j.name, KDL::Joint::Fixed)
                  : KDL::Joint(j.name, origin.p, origin.M * axis,
                               j.type == "prismatic" ? KDL::Joint::TransAxis : KDL::Joint::RotAxis);
  KDL::RigidBodyInertia inertia;
  if (child.mass > 0) {
    const KDL::Rotation inertialFrame = KDL::Rotation::RPY(child.rpy.x, child.rpy.y, child.rpy.z);
    const KDL::RotationalInertia principal(child.ixx, child.iyy, child.izz, child.ixy, child.ixz,
                                           child.iyz);
    const KDL::RotationalInertia inLinkAxes =
        (inertialFrame * KDL::RigidBodyInertia(0.0, KDL::Vector::Zero(), principal))
            .getRotationalInertia();
    inertia = KDL::RigidBodyInertia(child.mass, KDL::Vector(child.com.x, child.com.y, child.com.z),
                                    inLinkAxes);
  }
  return KDL::Segment(child.name, joint, origin, inertia);
}

const LinkSpec& linkOf(const RobotSpec& spec, const std::string& name) {
  for (const auto& l : spec.links)
    if (l.name == name) return l;
  throw std::runtime_error("no link " + name);
}

// The KDL tree of a spec (joints in the order given, each parent before its children).
KDL::Tree treeOf(const RobotSpec& spec) {
  KDL::Tree tree(spec.links.front().name);
  for (const JointSpec& j : spec.joints)
    EXPECT_TRUE(tree.addSegment(segmentOf(j, linkOf(spec, j.child)), j.parent));
  return tree;
}

constexpr double kGravity = -9.81;  // [m/s^2] along the world z

// Compares a run with KDL: the tip (origin of `tip`) by forward kinematics and each moving
// joint's effort by inverse dynamics, at every sample. Chains go through KDL::Chain, trees
// through KDL::Tree.
void expectMatchesKdl(const RobotSpec& spec, const test::ModelRun& run, const std::string& tip,
                      double effortTolerance, double tipTolerance) {
  test::expectCleanRun(run);
  const KDL::Tree tree = treeOf(spec);
  KDL::Chain chain;
  ASSERT_TRUE(tree.getChain(spec.links.front().name, tip, chain));
  const bool isChain = tree.getNrOfJoints() == chain.getNrOfJoints();
  std::vector<const JointSpec*> moving;  // in the tree's q order
  moving.resize(tree.getNrOfJoints());
  for (const JointSpec& j : spec.joints)
    if (j.moving()) moving[tree.getSegment(j.child)->second.q_nr] = &j;

  const auto t = run.column("t");
  std::map<std::string, std::vector<double>> efforts;
  for (const auto* j : moving)
    efforts[j->name] = run.column(j->name + "_effort");
  const auto x = run.column("tip_x"), y = run.column("tip_y"), z = run.column("tip_z");

  KDL::ChainFkSolverPos_recursive chainFk(chain);
  KDL::ChainIdSolver_RNE chainId(chain, KDL::Vector(0, 0, kGravity));
  KDL::TreeFkSolverPos_recursive treeFk(tree);
  KDL::TreeIdSolver_RNE treeId(tree, KDL::Vector(0, 0, kGravity));
  std::map<std::string, double> peak, worst;
  double tipError = 0.0;
  for (size_t k = 0; k < t.size(); ++k) {
    const unsigned n = tree.getNrOfJoints();
    KDL::JntArray q(n), qd(n), qdd(n), tau(n);
    for (unsigned i = 0; i < n; ++i) {
      q(i) = moving[i]->q(t[k]);
      qd(i) = moving[i]->qd(t[k]);
      qdd(i) = moving[i]->qdd(t[k]);
    }
    KDL::Frame tipFrame;
    if (isChain) {
      ASSERT_GE(chainFk.JntToCart(q, tipFrame), 0);
      KDL::Wrenches none(chain.getNrOfSegments(), KDL::Wrench::Zero());
      ASSERT_GE(chainId.CartToJnt(q, qd, qdd, none, tau), 0);
    } else {
      ASSERT_GE(treeFk.JntToCart(q, tipFrame, tip), 0);
      ASSERT_GE(treeId.CartToJnt(q, qd, qdd, KDL::WrenchMap(), tau), 0);
    }
    tipError = std::max(
        tipError, std::hypot(x[k] - tipFrame.p.x(), y[k] - tipFrame.p.y(), z[k] - tipFrame.p.z()));
    for (unsigned i = 0; i < n; ++i) {
      const std::string& name = moving[i]->name;
      peak[name] = std::max(peak[name], std::abs(tau(i)));
      worst[name] = std::max(worst[name], std::abs(efforts[name][k] - tau(i)));
    }
  }
  report(spec.name + " tip error [m]", tipError);
  EXPECT_LT(tipError, tipTolerance);
  for (const auto& [name, error] : worst) {
    report(spec.name + " " + name + " effort error / peak (peak " + num(peak[name]) + ")",
           error / peak[name]);
    EXPECT_LT(error, effortTolerance * peak[name]) << name;
  }
}

// Two links swinging in the x-z plane about y, hanging from a point 1 m up; a massless tool
// frame on the lower link.
RobotSpec pendulum() {
  RobotSpec s;
  s.name = "pendulum";
  s.links = {massless("base"),
             {"upper", 1.5, {0, 0, -0.25}, {}, 0.03, 0, 0, 0.03, 0, 0.002},
             {"lower", 1.0, {0, 0, -0.2}, {}, 0.015, 0, 0, 0.015, 0, 0.001},
             massless("tool")};
  s.joints = {
      {"shoulder", "revolute", "base", "upper", {0, 0, 1}, {}, {0, 1, 0}, 0.2, 0.8, 1.1, 0.0},
      {"elbow", "continuous", "upper", "lower", {0, 0, -0.5}, {}, {0, 1, 0}, -0.3, 1.2, 0.7, 0.5},
      {"tool_joint", "fixed", "lower", "tool", {0, 0, -0.4}, {}, {0, 0, 1}}};
  return s;
}

// Six revolute joints with offset and rotated joint frames, oblique axes, links with offset and
// rotated inertial frames and full inertia tensors, and a massless tool frame.
RobotSpec arm6() {
  RobotSpec s;
  s.name = "arm6";
  s.links = {
      massless("base"),
      {"l1", 4.0, {0.01, -0.02, 0.08}, {0.1, -0.2, 0.3}, 0.05, 0.004, -0.003, 0.04, 0.002, 0.03},
      {"l2", 3.5, {0.2, 0.01, 0.02}, {-0.4, 0.1, 0.25}, 0.02, -0.002, 0.001, 0.09, 0.003, 0.085},
      {"l3", 2.5, {0.15, -0.01, -0.03}, {0.3, 0.5, -0.1}, 0.015, 0.001, 0.002, 0.05, -0.001, 0.045},
      {"l4",
       1.2,
       {0.02, 0.03, 0.01},
       {1.2, -0.3, 0.7},
       0.004,
       0.0005,
       -0.0003,
       0.005,
       0.0004,
       0.003},
      {"l5",
       0.9,
       {-0.01, 0.04, 0.0},
       {-0.6, 0.9, 0.2},
       0.002,
       -0.0002,
       0.0001,
       0.0025,
       0.0003,
       0.0018},
      {"l6",
       0.4,
       {0.03, 0.0, 0.01},
       {0.2, 0.2, -1.0},
       0.0006,
       0.00005,
       -0.00004,
       0.0008,
       0.00003,
       0.0007},
      massless("tool0")};
  s.joints = {
      {"j1", "revolute", "base", "l1", {0, 0, 0.15}, {0, 0, 0}, {0, 0, 1}, 0.2, 0.9, 0.8, 0.0},
      {"j2",
       "revolute",
       "l1",
       "l2",
       {0, 0.12, 0.05},
       {1.5707963267948966, 0, 0},
       {0, 0, 1},
       -0.4,
       0.6,
       1.1,
       0.3},
      {"j3", "revolute", "l2", "l3", {0.4, 0, 0}, {0, 0, 0.3}, {0, 0, 1}, 0.5, 0.7, 0.9, -0.2},
      {"j4",
       "revolute",
       "l3",
       "l4",
       {0.35, 0, -0.1},
       {0, 0.2, 0},
       {0, 0.6, 0.8},
       0.0,
       1.0,
       1.3,
       0.1},
      {"j5",
       "revolute",
       "l4",
       "l5",
       {0.05, 0.1, 0},
       {-1.5707963267948966, 0, 0.1},
       {0, 0, 1},
       0.3,
       0.8,
       0.7,
       0.9},
      {"j6",
       "revolute",
       "l5",
       "l6",
       {0, 0.08, 0.02},
       {0.3, -0.2, 0.5},
       {1, 0, 0},
       -0.1,
       1.5,
       1.6,
       0.0},
      {"tool", "fixed", "l6", "tool0", {0.05, 0.01, 0.03}, {0.1, 0.2, 0.3}, {0, 0, 1}}};
  return s;
}

// A revolute, a prismatic (oblique axis, rotated frame) and a continuous joint, then a flange
// with mass on a fixed joint (a locked joint in the model) and a massless tool frame.
RobotSpec prismaticContinuousFlange() {
  RobotSpec s;
  s.name = "slider";
  s.links = {
      massless("base"),
      {"column", 3.0, {0.0, 0.02, 0.3}, {0.2, 0.0, -0.1}, 0.08, 0.002, 0.0, 0.08, -0.001, 0.01},
      {"carriage",
       2.0,
       {0.05, 0.0, 0.01},
       {0.0, 0.4, 0.3},
       0.01,
       0.001,
       0.0005,
       0.02,
       -0.0004,
       0.015},
      {"wheel",
       1.0,
       {0.0, 0.01, 0.05},
       {0.5, -0.2, 0.1},
       0.004,
       0.0003,
       -0.0002,
       0.005,
       0.0001,
       0.006},
      {"flange",
       0.5,
       {0.01, -0.02, 0.03},
       {-0.3, 0.6, 0.2},
       0.001,
       0.0001,
       0.00005,
       0.0012,
       -0.00008,
       0.0009},
      massless("tool0")};
  s.joints = {
      {"turn", "revolute", "base", "column", {0, 0, 0.1}, {}, {0, 0, 1}, 0.3, 1.0, 0.6, 0.2},
      {"slide",
       "prismatic",
       "column",
       "carriage",
       {0.1, 0.0, 0.5},
       {0.0, 0.3, 0.2},
       {1, 0, 1},
       0.05,
       0.15,
       0.9,
       0.4},
      {"spin",
       "continuous",
       "carriage",
       "wheel",
       {0.2, 0.05, 0.0},
       {1.5707963267948966, 0, 0},
       {0, 0, 1},
       0.0,
       0.0,
       0.0,
       0.0},
      {"mount", "fixed", "wheel", "flange", {0.0, 0.0, 0.1}, {0.1, -0.2, 0.3}, {0, 0, 1}},
      {"tool", "fixed", "flange", "tool0", {0.02, 0.0, 0.05}, {0, 0, 0.5}, {0, 0, 1}}};
  // The continuous joint turns on and on (about 2.5 turns in 10 s), with a wobble.
  s.joints[2].speed = 1.5;
  s.joints[2].amplitude = 0.4;
  s.joints[2].omega = 2.0;
  return s;
}

// Two arms on one torso: the torso turns, each arm has a shoulder and an elbow (the right one
// prismatic), each ends in a massless hand frame.
RobotSpec twoArms() {
  RobotSpec s;
  s.name = "twoarms";
  s.links = {
      massless("base"),
      {"torso", 10.0, {0.0, 0.0, 0.3}, {0.0, 0.0, 0.2}, 0.4, 0.01, 0.0, 0.35, 0.02, 0.2},
      {"left_upper", 2.0, {0.0, 0.15, 0.0}, {0.3, 0, 0}, 0.02, 0.001, 0.0, 0.005, 0.0, 0.02},
      {"left_lower", 1.0, {0.0, 0.12, 0.01}, {0, 0.2, 0}, 0.01, 0.0, 0.0005, 0.002, 0.0, 0.01},
      massless("left_hand"),
      {"right_upper", 2.2, {0.0, -0.15, 0.02}, {0, 0, 0.4}, 0.022, -0.001, 0.0, 0.006, 0.0, 0.021},
      {"right_lower", 0.8, {0.0, -0.1, 0.0}, {0.1, 0.1, 0.1}, 0.008, 0.0, 0.0, 0.0015, 0.0, 0.008},
      massless("right_hand")};
  s.joints = {
      {"waist", "revolute", "base", "torso", {0, 0, 0.8}, {}, {0, 0, 1}, 0.1, 0.7, 0.5, 0.0},
      {"left_shoulder",
       "revolute",
       "torso",
       "left_upper",
       {0.0, 0.2, 0.5},
       {0.2, 0, 0},
       {1, 0, 0},
       0.3,
       0.6,
       0.9,
       0.1},
      {"left_elbow",
       "revolute",
       "left_upper",
       "left_lower",
       {0.0, 0.3, 0.0},
       {},
       {1, 0, 0},
       -0.5,
       0.8,
       1.2,
       0.3},
      {"left_wrist", "fixed", "left_lower", "left_hand", {0.0, 0.25, 0.0}, {}, {0, 0, 1}},
      {"right_shoulder",
       "revolute",
       "torso",
       "right_upper",
       {0.0, -0.2, 0.5},
       {-0.2, 0, 0},
       {1, 0, 0},
       -0.2,
       0.5,
       0.8,
       0.7},
      {"right_elbow",
       "prismatic",
       "right_upper",
       "right_lower",
       {0.0, -0.3, 0.0},
       {},
       {0, -1, 0},
       0.05,
       0.08,
       1.1,
       0.2},
      {"right_wrist", "fixed", "right_lower", "right_hand", {0.0, -0.2, 0.0}, {}, {0, 0, 1}}};
  return s;
}

TEST(UrdfKdl, PlanarPendulum) {
  test::TempDir dir;
  const RobotSpec spec = pendulum();
  const test::ModelRun run = importAndRun(spec, dir, "tool");
  expectMatchesKdl(spec, run, "tool", 1e-6, 1e-8);
  // The joints follow their motions (the integrated rates from the start pose).
  const auto t = run.column("t"), elbow = run.column("elbow");
  double worst = 0.0;
  for (size_t k = 0; k < t.size(); ++k)
    worst = std::max(worst, std::abs(elbow[k] - spec.joints[1].q(t[k])));
  EXPECT_LT(worst, 1e-8);
}

TEST(UrdfKdl, SixJointArm) {
  test::TempDir dir;
  const RobotSpec spec = arm6();
  expectMatchesKdl(spec, importAndRun(spec, dir, "tool0"), "tool0", 1e-6, 1e-8);
}

}  // namespace
}  // namespace ergon::urdf_test

namespace ergon::urdf_test {
namespace {

TEST(UrdfKdl, PrismaticContinuousAndFixedFlange) {
  test::TempDir dir;
  const RobotSpec spec = prismaticContinuousFlange();
  const test::ModelRun run = importAndRun(spec, dir, "tool0");
  expectMatchesKdl(spec, run, "tool0", 1e-6, 1e-8);
  // The continuous joint is reported unwrapped: no jump at +-pi, past 4 pi at the end.
  const auto t = run.column("t"), spin = run.column("spin");
  double worst = 0.0;
  for (size_t k = 0; k < t.size(); ++k)
    worst = std::max(worst, std::abs(spin[k] - spec.joints[2].q(t[k])));
  EXPECT_LT(worst, 1e-8);
  EXPECT_GT(spin.back(), 4 * M_PI);
}

TEST(UrdfKdl, TwoArmsOnOneTorso) {
  test::TempDir dir;
  const RobotSpec spec = twoArms();
  expectMatchesKdl(spec, importAndRun(spec, dir, "left_hand"), "left_hand", 1e-6, 1e-8);
}

}  // namespace
}  // namespace ergon::urdf_test
