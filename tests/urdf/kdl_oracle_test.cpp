// Imported robots against orocos KDL built from the same numbers: the tip by forward kinematics
// (ChainFkSolverPos_recursive / TreeFkSolverPos_recursive) and the drive efforts along the motion
// by recursive Newton-Euler inverse dynamics (ChainIdSolver_RNE / TreeIdSolver_RNE), at the
// model's default settings: efforts within 1e-6 of each joint's peak, the tip within 1e-8 m.

#include <gtest/gtest.h>

#include <kdl/chain.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/tree.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "ergon/base/error.h"
#include "ergon/base/file_io.h"
#include "robot_spec.h"
#include "test_robots.h"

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
  // The start momenta are those of the start velocities: the run notes no inconsistent start
  // (its one note: the visual tip's outputs, left out of a run without ergon-visual).
  for (const auto& note : run.result.notes)
    if (note.find("need ipc block 'visual' connected") == std::string::npos) ADD_FAILURE() << note;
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

// Four joints on one link (a branch on a branch), an origin that is a pure rotation, a link
// with mass fixed to the root and a second frame on the root.
TEST(UrdfKdl, FourJointsOnOneHub) {
  test::TempDir dir;
  const RobotSpec spec = star();
  expectMatchesKdl(spec, importAndRun(spec, dir, "tool"), "tool", 1e-6, 1e-8);
}

}  // namespace
}  // namespace ergon::urdf_test

namespace ergon::urdf_test {
namespace {

// Effort mode, every effort 0: the chain falls from its start pose at rest. The oracle integrates
// KDL's forward dynamics (ChainFdSolver_RNE) with classical RK4 at 0.1 ms; the joint positions
// agree over `horizon` [s] within `tolerance` [rad or m].
void expectForwardMotionMatchesKdl(RobotSpec spec, const std::string& tip, double horizon,
                                   double tolerance) {
  for (JointSpec& j : spec.joints)
    j.amplitude = j.speed = 0.0;  // constant: the start pose
  test::TempDir dir;
  const test::ModelRun run = importAndRun(spec, dir, "", urdf::Drive::Effort,
                                          [&](sim::RunRequest& r) { r.solver.tEnd = horizon; });
  test::expectCleanRun(run);
  const KDL::Tree tree = treeOf(spec);
  KDL::Chain chain;
  ASSERT_TRUE(tree.getChain(spec.links.front().name, tip, chain));
  KDL::ChainFdSolver_RNE fd(chain, KDL::Vector(0, 0, kGravity));
  const unsigned n = chain.getNrOfJoints();
  std::vector<const JointSpec*> moving;
  for (const JointSpec& j : spec.joints)
    if (j.moving()) moving.push_back(&j);
  ASSERT_EQ(moving.size(), n);
  // x = (q, qd); x' = (qd, FD(q, qd)).
  auto rate = [&](const std::vector<double>& x) {
    KDL::JntArray q(n), qd(n), tau(n), qdd(n);
    for (unsigned i = 0; i < n; ++i) {
      q(i) = x[i];
      qd(i) = x[n + i];
    }
    KDL::Wrenches none(chain.getNrOfSegments(), KDL::Wrench::Zero());
    EXPECT_GE(fd.CartToJnt(q, qd, tau, none, qdd), 0);
    std::vector<double> dx(2 * n);
    for (unsigned i = 0; i < n; ++i) {
      dx[i] = x[n + i];
      dx[n + i] = qdd(i);
    }
    return dx;
  };
  std::vector<double> x(2 * n, 0.0);
  for (unsigned i = 0; i < n; ++i)
    x[i] = moving[i]->offset;
  const double h = 1e-4;
  double time = 0.0;
  std::vector<std::vector<double>> ours;
  for (const auto* j : moving)
    ours.push_back(run.column(j->name));
  const auto t = run.column("t");
  double worst = 0.0;
  for (size_t k = 0; k < t.size(); ++k) {
    while (time < t[k] - 0.5 * h) {
      auto axpy = [&](const std::vector<double>& a, double s, const std::vector<double>& b) {
        std::vector<double> r(a.size());
        for (size_t i = 0; i < a.size(); ++i)
          r[i] = a[i] + s * b[i];
        return r;
      };
      const auto k1 = rate(x), k2 = rate(axpy(x, h / 2, k1)), k3 = rate(axpy(x, h / 2, k2)),
                 k4 = rate(axpy(x, h, k3));
      for (size_t i = 0; i < x.size(); ++i)
        x[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
      time += h;
    }
    for (unsigned i = 0; i < n; ++i)
      worst = std::max(worst, std::abs(ours[i][k] - x[i]));
  }
  report(spec.name + " effort mode: joint positions vs KDL over " + num(horizon) + " s", worst);
  EXPECT_LT(worst, tolerance);
}

TEST(UrdfKdl, FallingArmInEffortMode) {
  expectForwardMotionMatchesKdl(arm6(), "tool0", 0.5, 1e-7);
}

}  // namespace
}  // namespace ergon::urdf_test

namespace ergon::urdf_test {
namespace {

// Writes `spec`'s URDF to `path` with the elbow mimicking the shoulder: 2 q_shoulder + 0.1.
void writeElbowMimic(const RobotSpec& spec, const std::string& path) {
  std::string text = urdfText(spec);
  const size_t at = text.find("<axis", text.find("<joint name=\"elbow\""));
  text.insert(at, "<mimic joint=\"shoulder\" multiplier=\"2\" offset=\"0.1\"/>");
  writeFileAtomically(path, text);
}

// A <mimic> joint without a motion of its own follows multiplier * its joint's motion + offset:
// the pendulum's elbow mimics the shoulder (2 q + 0.1), and KDL gets the elbow's motion so.
TEST(UrdfKdl, MimicJointFollowsItsJoint) {
  RobotSpec spec = pendulum();
  JointSpec& shoulder = spec.joints[0];
  JointSpec& elbow = spec.joints[1];
  elbow.offset = 2 * shoulder.offset + 0.1;
  elbow.amplitude = 2 * shoulder.amplitude;
  elbow.omega = shoulder.omega;
  elbow.phase = shoulder.phase;
  test::TempDir dir;
  writeElbowMimic(spec, dir.file("p.urdf"));
  urdf::ImportSettings settings;
  settings.tipLink = "tool";
  settings.motions["shoulder"] = motions(spec)["shoulder"];
  ::setenv("ERGON_LIBRARY_PATH", (std::string(ERGON_MODELS_DIR) + "/library").c_str(), 1);
  urdf::writeImport(urdf::importUrdf(dir.file("p.urdf"), {}, settings), dir.file("out"));
  const test::ModelRun run = test::runModelFile(dir.file("out/pendulum.bgm"));
  expectMatchesKdl(spec, run, "tool", 1e-6, 1e-8);
}

// Joint names that differ only in characters an identifier cannot hold are refused.
TEST(UrdfKdl, JointNamesThatCollideAsOutputsAreRefused) {
  RobotSpec spec = pendulum();
  spec.joints[0].name = "arm-joint";
  spec.joints[1].name = "arm_joint";
  test::TempDir dir;
  try {
    importAndRun(spec, dir, "tool");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_TRUE(std::string(e.what()).find("<joint name=\"arm_joint\">: its output name "
                                           "'arm_joint' is joint 'arm-joint''s too") !=
                std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("out")));
}

}  // namespace
}  // namespace ergon::urdf_test

namespace ergon::urdf_test {
namespace {

// Effort mode: a <mimic> joint is driven through its joint's effort source (a 1-junction at
// the leader's drive, a TF of the multiplier to the follower's). The pendulum's elbow mimics
// the shoulder (2 q + 0.1), every effort 0: the pair falls from rest as one degree of freedom
// s = q_shoulder, q = (s, 2 s + 0.1). The oracle: KDL's inverse dynamics (ChainIdSolver_RNE)
// reduced to s by virtual work, s'' = -J·b(q, q') / (J·M J), J = (1, 2), M J and the bias b
// from RNE calls, integrated by classical RK4 at 0.1 ms; the elbow's effort is RNE's elbow
// torque along that motion (the shoulder's is then -2 times it, the source's 0).
TEST(UrdfKdl, MimicJointInEffortModeIsDrivenThroughItsJoint) {
  RobotSpec spec = pendulum();
  for (JointSpec& j : spec.joints)
    j.amplitude = j.speed = 0.0;
  test::TempDir dir;
  writeElbowMimic(spec, dir.file("p.urdf"));
  urdf::ImportSettings settings;
  settings.drive = urdf::Drive::Effort;
  settings.motions["shoulder"] = motions(spec)["shoulder"];
  ::setenv("ERGON_LIBRARY_PATH", (std::string(ERGON_MODELS_DIR) + "/library").c_str(), 1);
  urdf::writeImport(urdf::importUrdf(dir.file("p.urdf"), {}, settings), dir.file("out"));
  const double horizon = 2.0;  // [s]
  const test::ModelRun run = test::runModelFile(
      dir.file("out/pendulum.bgm"), {}, [&](sim::RunRequest& r) { r.solver.tEnd = horizon; });
  test::expectCleanRun(run);

  const KDL::Tree tree = treeOf(spec);
  KDL::Chain chain;
  ASSERT_TRUE(tree.getChain("base", "tool", chain));
  ASSERT_EQ(chain.getNrOfJoints(), 2u);
  KDL::ChainIdSolver_RNE rne(chain, KDL::Vector(0, 0, kGravity));
  const double k = 2.0, offset = 0.1;
  // The joint torques for s, s', s'' (no external wrenches).
  auto torques = [&](double s, double sd, double sdd) {
    KDL::JntArray q(2), qd(2), qdd(2), tau(2);
    q(0) = s;
    q(1) = k * s + offset;
    qd(0) = sd;
    qd(1) = k * sd;
    qdd(0) = sdd;
    qdd(1) = k * sdd;
    KDL::Wrenches none(chain.getNrOfSegments(), KDL::Wrench::Zero());
    EXPECT_GE(rne.CartToJnt(q, qd, qdd, none, tau), 0);
    return Eigen::Vector2d(tau(0), tau(1));
  };
  const Eigen::Vector2d J(1.0, k);
  auto acceleration = [&](double s, double sd) {
    const Eigen::Vector2d bias = torques(s, sd, 0.0);
    const Eigen::Vector2d MJ = torques(s, 0.0, 1.0) - torques(s, 0.0, 0.0);
    return -J.dot(bias) / J.dot(MJ);
  };
  Eigen::Vector2d x(spec.joints[0].offset, 0.0);  // (s, s'), from rest
  auto rate = [&](const Eigen::Vector2d& y) {
    return Eigen::Vector2d(y[1], acceleration(y[0], y[1]));
  };
  const double h = 1e-4;
  double time = 0.0, worstAngle = 0.0, worstEffort = 0.0, peak = 0.0, worstSource = 0.0;
  const auto t = run.column("t");
  const auto shoulder = run.column("shoulder"), elbow = run.column("elbow");
  const auto elbowEffort = run.column("elbow_effort"),
             shoulderEffort = run.column("shoulder_effort");
  for (size_t n = 0; n < t.size(); ++n) {
    while (time < t[n] - 0.5 * h) {
      const Eigen::Vector2d k1 = rate(x), k2 = rate(x + h / 2 * k1), k3 = rate(x + h / 2 * k2),
                            k4 = rate(x + h * k3);
      x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      time += h;
    }
    worstAngle = std::max(worstAngle, std::abs(shoulder[n] - x[0]));
    worstAngle = std::max(worstAngle, std::abs(elbow[n] - (k * x[0] + offset)));
    const Eigen::Vector2d tau = torques(x[0], x[1], acceleration(x[0], x[1]));
    worstEffort = std::max(worstEffort, std::abs(elbowEffort[n] - tau[1]));
    peak = std::max(peak, std::abs(tau[1]));
    worstSource = std::max(worstSource, std::abs(shoulderEffort[n]));
  }
  report("pendulum mimic effort mode: joint positions vs KDL over 2 s", worstAngle);
  report("pendulum mimic effort mode: elbow effort error / peak (peak " + num(peak) + ")",
         worstEffort / peak);
  EXPECT_LT(worstAngle, 1e-7);
  EXPECT_LT(worstEffort, 1e-6 * peak);
  EXPECT_GT(peak, 0.1);  // [N m] the coupling carries a real torque
  EXPECT_EQ(worstSource, 0.0);
}

}  // namespace
}  // namespace ergon::urdf_test
