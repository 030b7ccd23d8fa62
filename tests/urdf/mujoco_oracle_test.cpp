// Imported robots against MuJoCo, which reads the same URDF file itself: first that MuJoCo kept
// the masses, centres of mass and principal inertias as written (balanceinertia and fusestatic
// off, armature and damping zero), then the tip (the tip body's position) and the drive efforts
// along the motion (mj_inverse) at the model's default settings: efforts within 1e-6 of each
// joint's peak, the tip within 1e-8 m; and in effort mode the pendulum's fall against MuJoCo's
// RK4.

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include "ergon/urdf/robot.h"
#include "robot_spec.h"
#include "test_robots.h"

namespace ergon::urdf_test {
namespace {

constexpr const char* kCompiler =
    "  <mujoco><compiler balanceinertia=\"false\" fusestatic=\"false\" discardvisual=\"true\" "
    "angle=\"radian\"/></mujoco>\n";

using ModelPtr = std::unique_ptr<mjModel, void (*)(mjModel*)>;
using DataPtr = std::unique_ptr<mjData, void (*)(mjData*)>;

// MuJoCo's model of the URDF file at `path`.
ModelPtr loadUrdf(const std::string& path) {
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  EXPECT_NE(m, nullptr) << error;
  return ModelPtr(m, mj_deleteModel);
}

// MuJoCo kept every link's mass, centre of mass (in the link's frame) and principal moments.
void expectInertiasKept(const RobotSpec& spec, const mjModel* m) {
  double tensorError = 0.0;
  for (const LinkSpec& l : spec.links) {
    if (l.mass <= 0) continue;
    const int b = mj_name2id(m, mjOBJ_BODY, l.name.c_str());
    ASSERT_GE(b, 0) << l.name;
    EXPECT_DOUBLE_EQ(m->body_mass[b], l.mass) << l.name;
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(m->body_ipos[3 * b + k],
                  (k == 0   ? l.com.x
                   : k == 1 ? l.com.y
                            : l.com.z),
                  1e-15)
          << l.name;
    Eigen::Matrix3d I;
    I << l.ixx, l.ixy, l.ixz, l.ixy, l.iyy, l.iyz, l.ixz, l.iyz, l.izz;
    Eigen::Vector3d principal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
    Eigen::Vector3d theirs(m->body_inertia[3 * b], m->body_inertia[3 * b + 1],
                           m->body_inertia[3 * b + 2]);
    std::sort(theirs.data(), theirs.data() + 3);
    EXPECT_LT((principal - theirs).norm(), 1e-12 * principal.norm()) << l.name;
    // The whole tensor in link axes: MuJoCo's principal axes (body_iquat) against the URDF's
    // tensor turned by its rpy (computed here with Eigen, independently of the importer).
    const Eigen::Quaterniond iq(m->body_iquat[4 * b], m->body_iquat[4 * b + 1],
                                m->body_iquat[4 * b + 2], m->body_iquat[4 * b + 3]);
    const Eigen::Matrix3d mine =
        Eigen::Matrix3d(Eigen::AngleAxisd(l.rpy.z, Eigen::Vector3d::UnitZ()) *
                        Eigen::AngleAxisd(l.rpy.y, Eigen::Vector3d::UnitY()) *
                        Eigen::AngleAxisd(l.rpy.x, Eigen::Vector3d::UnitX()));
    const Eigen::Matrix3d urdfTensor = mine * I * mine.transpose();
    const Eigen::Matrix3d mujocoTensor =
        iq.toRotationMatrix() *
        Eigen::Vector3d(m->body_inertia[3 * b], m->body_inertia[3 * b + 1],
                        m->body_inertia[3 * b + 2])
            .asDiagonal() *
        iq.toRotationMatrix().transpose();
    tensorError = std::max(tensorError, (urdfTensor - mujocoTensor).norm() / urdfTensor.norm());
  }
  // MuJoCo keeps a full tensor as principal moments and axes; the axes it finds are off by up to
  // about 1e-6 (relative, measured 9e-7), enough to part its forward motion of the 6-joint arm
  // from KDL's and ours by 6e-7 rad in 0.5 s (the arm's forward motion is checked against KDL).
  report(spec.name + " MuJoCo's inertia tensors (principal axes) vs the URDF's, relative",
         tensorError);
  EXPECT_LT(tensorError, 1e-6);
  for (int d = 0; d < m->nv; ++d) {
    EXPECT_EQ(m->dof_armature[d], 0.0);
    EXPECT_EQ(m->dof_damping[d], 0.0);
  }
}

// Compares a run with MuJoCo at every sample: the tip body's position and each moving joint's
// effort from mj_inverse at the motion's position, velocity and acceleration.
void expectMatchesMujoco(const RobotSpec& spec, const std::string& urdfFile,
                         const test::ModelRun& run, const std::string& tip) {
  test::expectCleanRun(run);
  ModelPtr m = loadUrdf(urdfFile);
  ASSERT_TRUE(m);
  expectInertiasKept(spec, m.get());
  DataPtr d(mj_makeData(m.get()), mj_deleteData);
  const int tipBody = mj_name2id(m.get(), mjOBJ_BODY, tip.c_str());
  ASSERT_GE(tipBody, 0);
  const auto t = run.column("t");
  const auto x = run.column("tip_x"), y = run.column("tip_y"), z = run.column("tip_z");
  std::map<std::string, std::vector<double>> efforts;
  for (const JointSpec& j : spec.joints)
    if (j.moving()) efforts[j.name] = run.column(j.name + "_effort");
  std::map<std::string, double> peak, worst;
  double tipError = 0.0;
  for (size_t k = 0; k < t.size(); ++k) {
    // The motion at t.
    for (const JointSpec& j : spec.joints) {
      if (!j.moving()) continue;
      const int id = mj_name2id(m.get(), mjOBJ_JOINT, j.name.c_str());
      ASSERT_GE(id, 0) << j.name;
      d->qpos[m->jnt_qposadr[id]] = j.q(t[k]);
      d->qvel[m->jnt_dofadr[id]] = j.qd(t[k]);
      d->qacc[m->jnt_dofadr[id]] = j.qdd(t[k]);
    }
    mj_inverse(m.get(), d.get());
    const double* p = d->xpos + 3 * tipBody;
    tipError = std::max(tipError, std::hypot(x[k] - p[0], y[k] - p[1], z[k] - p[2]));
    for (const JointSpec& j : spec.joints) {
      if (!j.moving()) continue;
      const int id = mj_name2id(m.get(), mjOBJ_JOINT, j.name.c_str());
      const double tau = d->qfrc_inverse[m->jnt_dofadr[id]];
      peak[j.name] = std::max(peak[j.name], std::abs(tau));
      worst[j.name] = std::max(worst[j.name], std::abs(efforts[j.name][k] - tau));
    }
  }
  report(spec.name + " tip error vs MuJoCo [m]", tipError);
  EXPECT_LT(tipError, 1e-8);
  for (const auto& [name, error] : worst) {
    report(spec.name + " " + name + " effort error / peak vs MuJoCo (peak " + num(peak[name]) + ")",
           error / peak[name]);
    EXPECT_LT(error, 1e-6 * peak[name]) << name;
  }
}

// Imports and runs the spec with MuJoCo's compiler settings in its URDF, and compares.
void checkAgainstMujoco(RobotSpec spec, const std::string& tip) {
  spec.extra = kCompiler;
  test::TempDir dir;
  const test::ModelRun run = importAndRun(spec, dir, tip);
  expectMatchesMujoco(spec, dir.file(spec.name + ".urdf"), run, tip);
}

TEST(UrdfMujoco, PlanarPendulum) {
  checkAgainstMujoco(pendulum(), "tool");
}

TEST(UrdfMujoco, SixJointArm) {
  checkAgainstMujoco(arm6(), "tool0");
}

TEST(UrdfMujoco, PrismaticContinuousAndFixedFlange) {
  checkAgainstMujoco(prismaticContinuousFlange(), "tool0");
}

TEST(UrdfMujoco, TwoArmsOnOneTorso) {
  checkAgainstMujoco(twoArms(), "right_hand");
}

TEST(UrdfMujoco, FourJointsOnOneHub) {
  checkAgainstMujoco(star(), "tool");
}

// Effort mode, every effort 0: the robot falls from its start pose (each joint at its motion's
// value at t = 0, at rest). MuJoCo integrates the same URDF with RK4 at 0.1 ms; the joint
// positions agree over `horizon` [s] within `tolerance` [rad or m].
void expectForwardMotionMatches(RobotSpec spec, double horizon, double tolerance) {
  spec.extra = kCompiler;
  for (JointSpec& j : spec.joints)
    j.amplitude = j.speed = 0.0;  // constant: the start pose
  test::TempDir dir;
  const test::ModelRun run = importAndRun(spec, dir, "", urdf::Drive::Effort,
                                          [&](sim::RunRequest& r) { r.solver.tEnd = horizon; });
  test::expectCleanRun(run);
  ModelPtr m = loadUrdf(dir.file(spec.name + ".urdf"));
  ASSERT_TRUE(m);
  m->opt.integrator = mjINT_RK4;
  m->opt.timestep = 1e-4;
  DataPtr d(mj_makeData(m.get()), mj_deleteData);
  std::vector<std::pair<const JointSpec*, int>> joints;
  for (const JointSpec& j : spec.joints) {
    if (!j.moving()) continue;
    const int id = mj_name2id(m.get(), mjOBJ_JOINT, j.name.c_str());
    ASSERT_GE(id, 0);
    d->qpos[m->jnt_qposadr[id]] = j.offset;
    joints.emplace_back(&j, id);
  }
  std::map<std::string, std::vector<double>> ours;
  for (const auto& [j, id] : joints)
    ours[j->name] = run.column(j->name);
  const auto t = run.column("t");
  double worst = 0.0;
  for (size_t k = 0; k < t.size(); ++k) {
    while (d->time < t[k] - 0.5 * m->opt.timestep)
      mj_step(m.get(), d.get());
    for (const auto& [j, id] : joints)
      worst = std::max(worst, std::abs(ours[j->name][k] - d->qpos[m->jnt_qposadr[id]]));
  }
  report(spec.name + " effort mode: joint positions vs MuJoCo over " + num(horizon) + " s", worst);
  EXPECT_LT(worst, tolerance);
}

TEST(UrdfMujoco, FallingPendulumInEffortMode) {
  RobotSpec spec = pendulum();
  spec.joints[0].offset = 0.9;
  spec.joints[1].offset = -0.6;
  expectForwardMotionMatches(spec, 3.0, 1e-7);
}

}  // namespace
}  // namespace ergon::urdf_test
