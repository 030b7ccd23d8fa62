// models/mechanics3d-examples/double-pendulum.bgm: two rods on revolute joints about x under
// gravity, released at rest, built from the frame components (world, revolute, body). Total
// energy is conserved; the joint angles follow the planar double-pendulum equations
// (Lagrange), integrated independently here with RK4; the joint angles agree with the rods'
// orientations and the joint points stay together. The states are chosen among the rods'
// momenta and chosen again during the run when another choice becomes better conditioned
// (dynamic state selection): the runs may warn of those switches, and of nothing else.

#include <array>
#include <cmath>

#include "mechanics3d_helpers.h"

namespace ergon::mechanics3d_test {
namespace {

// Parameters of the model file [SI units].
constexpr double kM = 0.5;       // mass of each rod [kg]
constexpr double kL = 0.3;       // length of each rod [m]
constexpr double kRad = 0.01;    // radius of the rods [m]
constexpr double kG = 9.81;      // gravity [m/s^2]
constexpr double kTheta1 = 0.5;  // initial joint 1 angle [rad]
constexpr double kTheta2 = 0.3;  // initial joint 2 angle, relative to rod 1 [rad]
const double kJt = kM * (3 * kRad * kRad + kL * kL) / 12;  // transverse inertia [kg m^2]

constexpr const char* kFile = "double-pendulum.bgm";

// Planar double pendulum of two rods (COM at L/2, inertia Jt about the COM) in the absolute
// angles phi1 = theta1, phi2 = theta1 + theta2 from -z: x = (phi1, phi2, phi1', phi2').
// Lagrange: M(phi) phi'' = rhs with
//   M11 = m (L/2)^2 + Jt + m L^2, M22 = m (L/2)^2 + Jt, M12 = m L (L/2) cos(phi1 - phi2),
//   rhs1 = -m L (L/2) sin(phi1 - phi2) phi2'^2 - (m L/2 + m L) g sin phi1,
//   rhs2 = +m L (L/2) sin(phi1 - phi2) phi1'^2 - m (L/2) g sin phi2.
std::array<double, 4> planarDoublePendulum(const std::array<double, 4>& x) {
  const double l = kL / 2;  // joint to COM [m]
  const double c = std::cos(x[0] - x[1]), s = std::sin(x[0] - x[1]);
  const double m11 = kM * l * l + kJt + kM * kL * kL, m22 = kM * l * l + kJt, m12 = kM * kL * l * c;
  const double r1 = -kM * kL * l * s * x[3] * x[3] - (kM * l + kM * kL) * kG * std::sin(x[0]);
  const double r2 = kM * kL * l * s * x[2] * x[2] - kM * l * kG * std::sin(x[1]);
  const double det = m11 * m22 - m12 * m12;
  return {x[2], x[3], (m22 * r1 - m12 * r2) / det, (m11 * r2 - m12 * r1) / det};
}

// Potential energy m g z of both COMs at joint angles (theta1, theta2) [J].
double potential(double theta1, double theta2) {
  return -kM * kG * (kL / 2 * std::cos(theta1)) -
         kM * kG * (kL * std::cos(theta1) + kL / 2 * std::cos(theta1 + theta2));
}

TEST(DoublePendulum, StartsInTheJointPose) {
  // At t = 0 the joint angles are the parameters and the rods' orientations, COMs and joint
  // points (computed by the frames from the joint angles) agree with them.
  const ModelRun run = runModel(kFile, {}, [](sim::RunRequest& r) { r.solver.tEnd = 0.01; });
  expectCleanRunWithStateSwitches(run);
  EXPECT_NEAR(run.column("theta1").front(), kTheta1, 1e-14);
  EXPECT_NEAR(run.column("theta2").front(), kTheta2, 1e-14);
  EXPECT_NEAR(run.column("phi1").front(), kTheta1, 1e-14);
  EXPECT_NEAR(run.column("phi2").front(), kTheta1 + kTheta2, 1e-14);
  EXPECT_NEAR(run.column("z1").front(), -kL / 2 * std::cos(kTheta1), 1e-14);
  EXPECT_NEAR(run.column("z2").front(),
              -kL * std::cos(kTheta1) - kL / 2 * std::cos(kTheta1 + kTheta2), 1e-14);
  EXPECT_NEAR(run.column("gap1").front(), 0.0, 1e-14);
  EXPECT_NEAR(run.column("gap2").front(), 0.0, 1e-14);
  // Released at rest: no kinetic energy, the potential of the pose.
  EXPECT_NEAR(run.column("kinetic").front(), 0.0, 1e-14);
  EXPECT_NEAR(run.column("potential").front(), potential(kTheta1, kTheta2), 1e-14);
}

TEST(DoublePendulum, EnergyIsConserved) {
  const ModelRun run = runModel(kFile);
  expectCleanRunWithStateSwitches(run);
  const auto energy = run.column("energy");
  const auto kinetic = run.column("kinetic");
  // The scale: the energy above the hanging rest pose (-2 m g L), i.e. the largest kinetic
  // energy the motion can reach; stricter than |E0|.
  const double e0 = potential(kTheta1, kTheta2);
  const double scale = e0 - potential(0.0, 0.0);
  EXPECT_NEAR(energy.front(), e0, 1e-14);
  double drift = 0.0;
  for (double e : energy)
    drift = std::max(drift, std::abs(e - e0) / scale);
  // The motion exchanges a good part of the energy: it is no trivial constant.
  EXPECT_GT(*std::max_element(kinetic.begin(), kinetic.end()), 0.5 * scale);
  // Bound: 1e-6 relative over 10 s (100*rtol: BDF's drift is the accumulated local error).
  const double bound = 1e-6;
  expectErrorBelow("double pendulum relative energy drift over 10 s (scale E0 - E_rest)", drift,
                   bound);
  std::cout << "[measured] double pendulum energy drift relative to |E0|: "
            << drift * scale / std::abs(e0) << "\n";
}

TEST(DoublePendulum, JointAnglesFollowThePlanarLagrangeEquations) {
  const ModelRun run = runModel(kFile);
  expectCleanRunWithStateSwitches(run);
  const auto t = run.column("t");
  const auto theta1 = run.column("theta1");
  const auto theta2 = run.column("theta2");
  const double step = t[1] - t[0];  // [s]
  // Reference: RK4 at 1e-4 s (local error ~1e-16 per step: negligible beside the solver's).
  const auto ref =
      rk4<4>(planarDoublePendulum, {kTheta1, kTheta1 + kTheta2, 0.0, 0.0}, t.back(), step, 100);
  ASSERT_EQ(ref.size(), t.size());
  double err1 = 0.0, err2 = 0.0, amplitude = 0.0;
  for (size_t i = 0; i < t.size(); ++i) {
    err1 = std::max(err1, std::abs(theta1[i] - ref[i][0]));
    err2 = std::max(err2, std::abs(theta2[i] - (ref[i][1] - ref[i][0])));
    amplitude = std::max({amplitude, std::abs(ref[i][0]), std::abs(ref[i][1] - ref[i][0])});
  }
  // Bound: 100*rtol of the angles' amplitude, as for the energy (the phase error accumulates
  // like it; this motion is regular, its sensitivity to the start is of order 1 over 10 s).
  const double bound = 100.0 * run.rtol() * amplitude;
  expectErrorBelow("double pendulum theta1 max abs error vs planar RK4 [rad]", err1, bound);
  reportError("double pendulum theta2 max abs error vs planar RK4 [rad]", err2, bound);
  EXPECT_LT(err2, bound);
}

TEST(DoublePendulum, JointAnglesAgreeWithTheRodsAndTheJointsHold) {
  const ModelRun run = runModel(kFile);
  expectCleanRunWithStateSwitches(run);
  const auto theta1 = run.column("theta1");
  const auto theta2 = run.column("theta2");
  const auto phi1 = run.column("phi1");
  const auto phi2 = run.column("phi2");
  const auto gap1 = run.column("gap1");
  const auto gap2 = run.column("gap2");
  // The angles about x read from the rods' R (which the frames compute from the joint
  // angles) must be theta1 and theta1 + theta2 (the angles stay within (-pi, pi), atan2's
  // range); each joint's frames share their origin, so the joint points stay together.
  double angleErr = 0.0, gap = 0.0;
  for (size_t i = 0; i < theta1.size(); ++i) {
    angleErr = std::max(
        {angleErr, std::abs(phi1[i] - theta1[i]), std::abs(phi2[i] - theta1[i] - theta2[i])});
    gap = std::max({gap, gap1[i], gap2[i]});
  }
  // Bounds: 100*rtol of 1 rad, and of the rod length.
  const double boundAngle = 100.0 * run.rtol(), boundGap = 100.0 * run.rtol() * kL;
  expectErrorBelow("double pendulum joint angle vs rod orientation max abs difference [rad]",
                   angleErr, boundAngle);
  reportError("double pendulum joint point separation max [m]", gap, boundGap);
  EXPECT_LT(gap, boundGap);
}

}  // namespace
}  // namespace ergon::mechanics3d_test
