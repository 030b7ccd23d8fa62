// models/mechanics3d-examples/universal-pendulum.bgm: a rigid body with an asymmetric inertia
// hanging from a world frame by the universal joint (library:mechanics3d/universal.bgm, axes x
// then the cross's y), both drives free. Against MuJoCo (the same body on two hinges, x then y,
// which MuJoCo composes as R = Rot(x, q1) Rot(y, q2), integrated with RK4 at 0.1 ms): the joint
// angles and the centre of mass along the motion; and its energy is conserved.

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
constexpr double kQ10 = 0.5;                               // initial angle about x [rad]
constexpr double kQ20 = 0.3;   // initial angle about the cross's y [rad]
constexpr double kQ1d0 = 1.0;  // initial rate about x [rad/s]

constexpr const char* kFile = "universal-pendulum.bgm";

// The same body in MJCF: two hinges at the world origin, x then y, the centre of mass L below
// the body's origin along its -z; no damping, no armature.
std::string mjcf() {
  auto num = [](double v) { return std::to_string(v); };
  return "<mujoco><option gravity=\"0 0 " + num(-kG) +
         "\"/><worldbody><body name=\"bob\">"
         "<joint name=\"q1\" type=\"hinge\" axis=\"1 0 0\" damping=\"0\" armature=\"0\"/>"
         "<joint name=\"q2\" type=\"hinge\" axis=\"0 1 0\" damping=\"0\" armature=\"0\"/>"
         "<inertial pos=\"0 0 " +
         num(-kL) + "\" mass=\"" + num(kM) + "\" diaginertia=\"" + num(kJ[0]) + " " + num(kJ[1]) +
         " " + num(kJ[2]) + "\"/></body></worldbody></mujoco>";
}

TEST(UniversalPendulum, StartsInTheGivenPose) {
  const ModelRun run = runModel(kFile, {}, [](sim::RunRequest& r) { r.solver.tEnd = 0.01; });
  expectCleanRun(run);
  EXPECT_NEAR(run.column("q1").front(), kQ10, 1e-15);
  EXPECT_NEAR(run.column("q2").front(), kQ20, 1e-15);
  // C = Rot(x, q1) Rot(y, q2) (0, 0, -L).
  EXPECT_NEAR(run.column("x").front(), -kL * std::sin(kQ20), 1e-15);
  EXPECT_NEAR(run.column("y").front(), kL * std::sin(kQ10) * std::cos(kQ20), 1e-15);
  EXPECT_NEAR(run.column("z").front(), -kL * std::cos(kQ10) * std::cos(kQ20), 1e-15);
}

TEST(UniversalPendulum, FollowsMujocosTwoHinges) {
  const ModelRun run = runModel(kFile);
  expectCleanRun(run);
  MjModelPtr m = loadMjcf(mjcf(), 1e-4);
  ASSERT_TRUE(m);
  MjDataPtr d(mj_makeData(m.get()), mj_deleteData);
  d->qpos[0] = kQ10;
  d->qpos[1] = kQ20;
  d->qvel[0] = kQ1d0;
  const int bob = mj_name2id(m.get(), mjOBJ_BODY, "bob");
  ASSERT_GE(bob, 0);
  const auto t = run.column("t");
  const auto q1 = run.column("q1"), q2 = run.column("q2");
  const auto x = run.column("x"), y = run.column("y"), z = run.column("z");
  double angleError = 0.0, positionError = 0.0, peak1 = 0.0, peak2 = 0.0;
  sampleMujoco(m.get(), d.get(), t, [&](size_t k, const mjData* data) {
    const double* c = data->xipos + 3 * bob;
    angleError =
        std::max({angleError, std::abs(q1[k] - data->qpos[0]), std::abs(q2[k] - data->qpos[1])});
    positionError = std::max(positionError, std::hypot(x[k] - c[0], y[k] - c[1], z[k] - c[2]));
    peak1 = std::max(peak1, std::abs(data->qpos[0]));
    peak2 = std::max(peak2, std::abs(data->qpos[1]));
  });
  // Both axes swing.
  EXPECT_GT(std::min(peak1, peak2), 0.2);
  // Bounds: 100*rtol of 1 rad and of L.
  expectErrorBelow("universal pendulum joint angles vs MuJoCo two hinges, max [rad]", angleError,
                   100.0 * run.rtol());
  expectErrorBelow("universal pendulum centre of mass vs MuJoCo, max [m]", positionError,
                   100.0 * run.rtol() * kL);
}

TEST(UniversalPendulum, EnergyIsConserved) {
  const ModelRun run = runModel(kFile);
  expectCleanRun(run);
  const auto energy = run.column("energy");
  const auto z = run.column("z");
  const double e0 = energy.front();
  // Scale: the energy above the lowest point the centre of mass reaches (the kinetic energy
  // there is at least this).
  const double scale = e0 - kM * kG * *std::min_element(z.begin(), z.end());
  ASSERT_GT(scale, 0.1);
  double drift = 0.0;
  for (double e : energy)
    drift = std::max(drift, std::abs(e - e0) / scale);
  expectErrorBelow("universal pendulum relative energy drift over 10 s", drift, 100.0 * run.rtol());
}

}  // namespace
}  // namespace ergon::mechanics3d_test
