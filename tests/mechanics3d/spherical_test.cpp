// models/mechanics3d-examples/spherical-pendulum.bgm: a rigid body with an asymmetric inertia
// hanging from a world frame by the spherical joint (library:mechanics3d/spherical.bgm), tilted
// and started with an angular velocity that has components out of the plane of the tilt.
// spherical-loop.bgm: the same pendulum as a closed loop, the body on a free joint held at the
// pivot by the spherical cut joint (library:mechanics3d/spherical-cut.bgm, index 3).
// Against MuJoCo (the same body on a ball joint, integrated with RK4 at 0.1 ms): the centre of
// mass and the orientation along the motion; and its energy is conserved.

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "mechanics3d_helpers.h"
#include "mujoco_oracle.h"

namespace ergon::mechanics3d_test {
namespace {

// Parameters of the model file [SI units].
constexpr double kM = 1.5;                                 // mass [kg]
constexpr double kL = 0.4;                                 // pivot to centre of mass [m]
constexpr std::array<double, 3> kJ = {0.03, 0.04, 0.015};  // principal inertia about C [kg m^2]
constexpr double kG = 9.81;                                // gravity, along -z [m/s^2]
constexpr double kTheta0 = 0.6;                            // initial tilt about x [rad]
constexpr std::array<double, 3> kW0 = {0.5, 2.0,
                                       1.0};  // initial angular velocity, body axes [rad/s]

constexpr const char* kFile = "spherical-pendulum.bgm";
constexpr const char* kLoopFile = "spherical-loop.bgm";

// The same body in MJCF: a ball joint at the world origin, the centre of mass L below the
// body's origin along its -z, principal axes along the body axes; no damping, no armature.
std::string mjcf() {
  auto num = [](double v) { return std::to_string(v); };
  return "<mujoco><option gravity=\"0 0 " + num(-kG) +
         "\"/><worldbody><body name=\"bob\"><joint name=\"ball\" type=\"ball\" damping=\"0\" "
         "armature=\"0\"/><inertial pos=\"0 0 " +
         num(-kL) + "\" mass=\"" + num(kM) + "\" diaginertia=\"" + num(kJ[0]) + " " + num(kJ[1]) +
         " " + num(kJ[2]) + "\"/></body></worldbody></mujoco>";
}

TEST(SphericalPendulum, StartsInTheGivenPose) {
  const ModelRun run = runModel(kFile, {}, [](sim::RunRequest& r) { r.solver.tEnd = 0.01; });
  expectCleanRun(run);
  // Tilted by theta0 about x: C = -L (0, -sin theta0, cos theta0). The start is the consistent
  // one IDACalcIC solves for (the quaternion's entries among its unknowns), exact to a few
  // rounding units of L: 1e-14 m (1.8e-15 m off in x, measured).
  EXPECT_NEAR(run.column("x").front(), 0.0, 1e-14);
  EXPECT_NEAR(run.column("y").front(), kL * std::sin(kTheta0), 1e-14);
  EXPECT_NEAR(run.column("z").front(), -kL * std::cos(kTheta0), 1e-14);
  // Kinetic energy of the start: (1/2) w . J_pivot w, J_pivot = J + m L^2 diag(1, 1, 0).
  const double kinetic = 0.5 * ((kJ[0] + kM * kL * kL) * kW0[0] * kW0[0] +
                                (kJ[1] + kM * kL * kL) * kW0[1] * kW0[1] + kJ[2] * kW0[2] * kW0[2]);
  EXPECT_NEAR(run.column("kinetic").front(), kinetic, 1e-14);
}

// Runs `file` and compares its centre of mass and orientation entries with MuJoCo's ball joint.
void expectMujocosBallJoint(const std::string& file) {
  const ModelRun run = runModel(file);
  expectCleanRun(run);
  MjModelPtr m = loadMjcf(mjcf(), 1e-4);
  ASSERT_TRUE(m);
  MjDataPtr d(mj_makeData(m.get()), mj_deleteData);
  // qpos: the quaternion (w, x, y, z) of the tilt; qvel: the angular velocity in body axes.
  d->qpos[0] = std::cos(kTheta0 / 2);
  d->qpos[1] = std::sin(kTheta0 / 2);
  for (int k = 0; k < 3; ++k)
    d->qvel[k] = kW0[static_cast<size_t>(k)];
  const int bob = mj_name2id(m.get(), mjOBJ_BODY, "bob");
  ASSERT_GE(bob, 0);
  const auto t = run.column("t");
  const auto x = run.column("x"), y = run.column("y"), z = run.column("z");
  const auto r13 = run.column("R13"), r21 = run.column("R21"), r32 = run.column("R32");
  double positionError = 0.0, orientationError = 0.0, swing = 0.0;
  sampleMujoco(m.get(), d.get(), t, [&](size_t k, const mjData* data) {
    const double* c = data->xipos + 3 * bob;  // centre of mass, world
    const double* r = data->xmat + 9 * bob;   // body axes to world, row-major
    positionError = std::max(positionError, std::hypot(x[k] - c[0], y[k] - c[1], z[k] - c[2]));
    orientationError = std::max({orientationError, std::abs(r13[k] - r[2]), std::abs(r21[k] - r[3]),
                                 std::abs(r32[k] - r[7])});
    swing = std::max(swing, std::abs(c[0]));
  });
  // The motion leaves the plane of the tilt (x = 0) by a good part of L: it is 3D.
  EXPECT_GT(swing, 0.3 * kL);
  // Bounds: 100*rtol of L and of 1 (the accumulated local error of BDF, as for the double
  // pendulum's angles).
  expectErrorBelow(file + ": centre of mass vs MuJoCo ball joint, max [m]", positionError,
                   100.0 * run.rtol() * kL);
  expectErrorBelow(file + ": orientation entries vs MuJoCo, max", orientationError,
                   100.0 * run.rtol());
}

// Runs `file` and checks that its energy stays at the start's.
void expectEnergyConserved(const std::string& file) {
  const ModelRun run = runModel(file);
  expectCleanRun(run);
  const auto energy = run.column("energy");
  const auto kinetic = run.column("kinetic");
  const double e0 = energy.front();
  // Scale: the largest kinetic energy of the motion.
  const double scale = *std::max_element(kinetic.begin(), kinetic.end());
  double drift = 0.0;
  for (double e : energy)
    drift = std::max(drift, std::abs(e - e0) / scale);
  expectErrorBelow(file + ": relative energy drift over 10 s (scale: peak kinetic)", drift,
                   100.0 * run.rtol());
}

TEST(SphericalPendulum, FollowsMujocosBallJoint) {
  expectMujocosBallJoint(kFile);
}

TEST(SphericalPendulum, EnergyIsConserved) {
  expectEnergyConserved(kFile);
}

// The loop version: the same motion, the pivot held by the cut joint at position level.
TEST(SphericalLoop, FollowsMujocosBallJoint) {
  expectMujocosBallJoint(kLoopFile);
}

TEST(SphericalLoop, EnergyIsConserved) {
  expectEnergyConserved(kLoopFile);
}

TEST(SphericalLoop, PivotStaysClosed) {
  const ModelRun run = runModel(kLoopFile);
  expectCleanRun(run);
  const auto closure = run.column("closure");
  expectErrorBelow("spherical loop: pivot closure error over 10 s, max [m]",
                   *std::max_element(closure.begin(), closure.end()), 1e-9);
}

}  // namespace
}  // namespace ergon::mechanics3d_test
