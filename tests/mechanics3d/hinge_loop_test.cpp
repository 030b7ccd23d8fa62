// models/mechanics3d-examples/hinge-loop.bgm: a compound pendulum on a hinge whose axis is
// tilted by beta out of the vertical, closed as a loop: the body on a free joint, its pivot
// held on the hinge frame by the 3D revolute cut joint (library:mechanics3d/revolute-cut-3d.bgm:
// three position and two alignment constraints, index 3). The body's inertia has products, so
// the cut supplies a torque perpendicular to the axis. Against the one-degree-of-freedom
// equation of the pendulum (written here, RK4): its angle about the axis; the loop stays closed
// and aligned; its energy is conserved.

#include <algorithm>
#include <array>
#include <cmath>

#include "mechanics3d_helpers.h"

namespace ergon::mechanics3d_test {
namespace {

// Parameters of the model file [SI units].
constexpr double kM = 2.0;     // mass [kg]
constexpr double kL = 0.3;     // axis to centre of mass, along the body's x [m]
constexpr double kJzz = 0.04;  // inertia about the centre of mass about the body's z [kg m^2]
constexpr double kG = 9.81;    // gravity, along -z [m/s^2]
constexpr double kBeta = 0.7;  // tilt of the hinge axis from the vertical [rad]
constexpr double kPhi0 = 0.4;  // start angle about the axis, at rest [rad]
constexpr const char* kFile = "hinge-loop.bgm";

// The pendulum about the hinge axis n = Rx(beta) z: the centre of mass at
// L Rx(beta) (cos phi, sin phi, 0), so its height is L sin(beta) sin(phi) and
// (J_zz + m L^2) phi'' = -m g L sin(beta) cos(phi). State (phi [rad], phi' [rad/s]).
std::array<double, 2> hinge(const std::array<double, 2>& s) {
  const double inertia = kJzz + kM * kL * kL;  // about the axis [kg m^2]
  return {s[1], -kM * kG * kL * std::sin(kBeta) * std::cos(s[0]) / inertia};
}

// The difference of two angles, in (-pi, pi] (the cut's angle is an atan2).
double angleBetween(double a, double b) {
  return std::remainder(a - b, 2.0 * M_PI);
}

TEST(HingeLoop, AngleFollowsThePendulumAboutTheTiltedAxis) {
  const ModelRun run = runModel(kFile);
  expectCleanRunWithStateSwitches(run);
  const auto t = run.column("t");
  const auto phi = run.column("phi");
  // Reference: RK4 at 1e-4 s (local error ~1e-16 per step: negligible beside the solver's).
  const auto ref = rk4<2>(hinge, {kPhi0, 0.0}, t.back(), t[1] - t[0], 100);
  ASSERT_EQ(ref.size(), t.size());
  double err = 0.0, amplitude = 0.0;
  for (size_t i = 0; i < t.size(); ++i) {
    err = std::max(err, std::abs(angleBetween(phi[i], ref[i][0])));
    amplitude = std::max(amplitude, std::abs(ref[i][0]));
  }
  // It swings through the bottom (phi = -pi/2) to beyond -pi: a large motion.
  EXPECT_GT(amplitude, 3.0);
  // Bound: 100*rtol of the amplitude, as for the double pendulum.
  expectErrorBelow("hinge loop angle vs the pendulum equation by RK4, max [rad]", err,
                   100.0 * run.rtol() * amplitude);
}

TEST(HingeLoop, StaysClosedAndAligned) {
  const ModelRun run = runModel(kFile);
  expectCleanRunWithStateSwitches(run);
  const auto closure = run.column("closure");
  const auto misalignment = run.column("misalignment");
  expectErrorBelow("hinge loop pivot closure over 10 s, max [m]",
                   *std::max_element(closure.begin(), closure.end()), 1e-9);
  expectErrorBelow("hinge loop axis misalignment over 10 s, max [-]",
                   *std::max_element(misalignment.begin(), misalignment.end()), 1e-9);
  // The centre of mass stays on the circle of radius L about the axis through the origin:
  // its distance from the origin is L and it has no component along the axis.
  const auto x = run.column("x"), y = run.column("y"), z = run.column("z");
  const std::array<double, 3> axis = {0.0, -std::sin(kBeta), std::cos(kBeta)};
  double offCircle = 0.0;
  for (size_t i = 0; i < x.size(); ++i) {
    offCircle = std::max(offCircle, std::abs(std::hypot(x[i], y[i], z[i]) - kL));
    offCircle = std::max(offCircle, std::abs(axis[0] * x[i] + axis[1] * y[i] + axis[2] * z[i]));
  }
  expectErrorBelow("hinge loop centre of mass off its circle, max [m]", offCircle, 1e-9);
}

TEST(HingeLoop, EnergyIsConserved) {
  const ModelRun run = runModel(kFile);
  expectCleanRunWithStateSwitches(run);
  const auto energy = run.column("energy");
  const auto kinetic = run.column("kinetic");
  const double scale = *std::max_element(kinetic.begin(), kinetic.end());  // [J]
  double drift = 0.0;
  for (double e : energy)
    drift = std::max(drift, std::abs(e - energy.front()) / scale);
  expectErrorBelow("hinge loop relative energy drift over 10 s (scale: peak kinetic)", drift,
                   100.0 * run.rtol());
}

}  // namespace
}  // namespace ergon::mechanics3d_test
