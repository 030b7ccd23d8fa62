// models/mechanics3d-examples/hinge-loop.bgm: a compound pendulum on a hinge whose axis is
// tilted by beta out of the vertical, closed as a loop: the body on a free joint, its pivot
// held on the hinge frame by the 3D revolute cut joint (library:mechanics3d/revolute-cut-3d.bgm:
// three position and two alignment constraints, index 3). The body's inertia has products, so
// the cut supplies a torque perpendicular to the axis. Against the one-degree-of-freedom
// equation of the pendulum (written here, RK4): its angle about the axis; the loop stays closed
// and aligned; its energy is conserved. The same with the anchor (the hinge frame the cut holds
// the pivot on) moved 1 mm along x, so that the start given by the free joint leaves a gap:
// assembled, then the same motion about the moved axis.

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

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

// The largest error of the run's angle against the pendulum equation by RK4 [rad], and the
// reference's largest |phi| (its amplitude) [rad].
std::array<double, 2> angleErrorAgainstRk4(const ModelRun& run) {
  const auto t = run.column("t");
  const auto phi = run.column("phi");
  // Reference: RK4 at 1e-4 s (local error ~1e-16 per step: negligible beside the solver's).
  const auto ref = rk4<2>(hinge, {kPhi0, 0.0}, t.back(), t[1] - t[0], 100);
  EXPECT_EQ(ref.size(), t.size());
  double err = 0.0, amplitude = 0.0;
  for (size_t i = 0; i < t.size() && i < ref.size(); ++i) {
    err = std::max(err, std::abs(angleBetween(phi[i], ref[i][0])));
    amplitude = std::max(amplitude, std::abs(ref[i][0]));
  }
  return {err, amplitude};
}

// The largest distance of the centre of mass from its circle [m]: radius L about the hinge
// axis n = Rx(beta) z through the anchor `origin` [m], in the plane through the anchor
// perpendicular to n. `samples` limits the check to the first samples (0: all).
double offCircle(const ModelRun& run, const std::array<double, 3>& origin, size_t samples = 0) {
  const auto x = run.column("x"), y = run.column("y"), z = run.column("z");
  const std::array<double, 3> axis = {0.0, -std::sin(kBeta), std::cos(kBeta)};
  const size_t count = samples == 0 ? x.size() : std::min(samples, x.size());
  double off = 0.0;
  for (size_t i = 0; i < count; ++i) {
    const std::array<double, 3> r = {x[i] - origin[0], y[i] - origin[1], z[i] - origin[2]};
    off = std::max(off, std::abs(std::hypot(r[0], r[1], r[2]) - kL));
    off = std::max(off, std::abs(axis[0] * r[0] + axis[1] * r[1] + axis[2] * r[2]));
  }
  return off;
}

// The largest drift of the energy from its start, relative to the peak kinetic energy.
double energyDrift(const ModelRun& run) {
  const auto energy = run.column("energy");
  const auto kinetic = run.column("kinetic");
  const double scale = *std::max_element(kinetic.begin(), kinetic.end());  // [J]
  double drift = 0.0;
  for (double e : energy)
    drift = std::max(drift, std::abs(e - energy.front()) / scale);
  return drift;
}

TEST(HingeLoop, AngleFollowsThePendulumAboutTheTiltedAxis) {
  const ModelRun run = runModel(kFile);
  expectCleanRunWithStateSwitches(run);
  const auto [err, amplitude] = angleErrorAgainstRk4(run);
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
  expectErrorBelow("hinge loop centre of mass off its circle, max [m]",
                   offCircle(run, {0.0, 0.0, 0.0}), 1e-9);
}

TEST(HingeLoop, EnergyIsConserved) {
  const ModelRun run = runModel(kFile);
  expectCleanRunWithStateSwitches(run);
  expectErrorBelow("hinge loop relative energy drift over 10 s (scale: peak kinetic)",
                   energyDrift(run), 100.0 * run.rtol());
}

// The anchor moved 1 mm along x while the free joint starts the pivot at the origin: the
// start leaves the cut 1 mm open. The assembly moves the free joint's position onto the
// anchor (noted), the states are chosen at the assembled start (the choice the build made,
// at start values whose rotation entries were not yet guessed, has the free joint's
// quaternion components u1, u2 as states, which are 0 there and leave the rotation about the
// axis undetermined: IDACalcIC failed on it), and the run is the pendulum's about the moved
// axis: gravity is along -z, so a shift along x changes nothing of the motion.
TEST(HingeLoop, StartWithTheAnchorMovedAlongXIsAssembled) {
  const std::array<double, 3> anchor = {0.001, 0.0, 0.0};  // [m]
  ModelRun run;
  dae::BuildOptions options;
  options.arrayOverrides["anchor.x0"] =
      dae::ArrayParameter{3, 1, {anchor[0], anchor[1], anchor[2]}};
  run.model = dae::buildModel(examplePath(kFile), options);
  run.request = sim::defaultRequest(run.model);
  run.result = sim::simulate(run.model, run.request);
  expectCleanRunWithStateSwitches(run);
  std::string notes;
  for (const auto& note : run.result.notes)
    notes += note + "\n";
  std::cout << "[measured] hinge loop, anchor 1 mm along x: notes\n" << notes;
  EXPECT_NE(notes.find("flight.position.out[1] is 0.001 off"), std::string::npos) << notes;
  EXPECT_NE(notes.find("flight.position.out[1] (given 0, consistent 0.001)"), std::string::npos)
      << notes;
  // Closed at the start (the cut's own distance, and the centre of mass on the circle about
  // the moved axis, from the outputs) and over the run.
  ASSERT_FALSE(run.result.table.rows.empty());
  expectErrorBelow("hinge loop, anchor 1 mm along x: closure at t0 [m]",
                   run.column("closure").front(), 1e-9);
  expectErrorBelow("hinge loop, anchor 1 mm along x: centre of mass off its circle at t0 [m]",
                   offCircle(run, anchor, 1), 1e-9);
  expectErrorBelow("hinge loop, anchor 1 mm along x: centre of mass off its circle, max [m]",
                   offCircle(run, anchor), 1e-9);
  // The motion: the pendulum equation by RK4 and energy conservation, at the bounds of the
  // closed start (100 rtol of the swing; 100 rtol of the peak kinetic energy).
  const auto [err, amplitude] = angleErrorAgainstRk4(run);
  EXPECT_GT(amplitude, 3.0);
  expectErrorBelow("hinge loop, anchor 1 mm along x: angle vs RK4, max [rad]", err,
                   100.0 * run.rtol() * amplitude);
  expectErrorBelow("hinge loop, anchor 1 mm along x: relative energy drift", energyDrift(run),
                   100.0 * run.rtol());
}

}  // namespace
}  // namespace ergon::mechanics3d_test
