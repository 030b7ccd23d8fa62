// models/mechanics3d-examples/arm-force.bgm and arm-torque.bgm: a rod on a revolute joint
// about z driven by the force source (library:mechanics3d/force.bgm) at its tip or the torque
// source (torque.bgm). J_A = Jt + m (L/2)^2 is the rod's inertia about the joint axis [kg m^2].
// - A force F0 (1 + sin t) in the tip frame's own axes (local = 1), F0 = (0, F, 0): a
//   tangential push, J_A theta'' = L F (1 + sin t), so theta = (L F / J_A)(t^2/2 + t - sin t).
// - The same force in the base frame's axes (local = 0): J_A theta'' = L F (1 + sin t)
//   cos(theta), integrated here by RK4.
// - A torque T0 sin(w t) in base or tip axes: the joint takes the components across z, and
//   theta = (T0z / (J_A w))(t - sin(w t) / w) either way (the tip frame turns about z).

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

#include "mechanics3d_helpers.h"

namespace ergon::mechanics3d_test {
namespace {

// Parameters of the model files [SI units].
constexpr double kM = 0.5;                                // mass of the rod [kg]
constexpr double kL = 0.6;                                // length of the rod [m]
constexpr double kF = 0.2;                                // force amplitude along y [N]
constexpr double kT0z = 0.05;                             // torque amplitude about z [N m]
constexpr double kW = 2.0;                                // angular frequency of the torque [rad/s]
const double kJa = kM * kL * kL / 12 + kM * kL * kL / 4;  // about the joint axis [kg m^2]

// The largest difference between a run's theta and `reference(t)` [rad], and theta's peak.
std::array<double, 2> compare(const ModelRun& run,
                              const std::function<double(size_t, double)>& reference) {
  const auto t = run.column("t");
  const auto theta = run.column("theta");
  double error = 0.0, peak = 0.0;
  for (size_t k = 0; k < t.size(); ++k) {
    const double ref = reference(k, t[k]);
    error = std::max(error, std::abs(theta[k] - ref));
    peak = std::max(peak, std::abs(ref));
  }
  return {error, peak};
}

TEST(ArmForce, PushInTheFramesAxesIsTangential) {
  const ModelRun run = runModel("arm-force.bgm", {{"local", 1.0}});
  expectCleanRun(run);
  const double c = kL * kF / kJa;  // [rad/s^2]
  const auto [error, peak] =
      compare(run, [&](size_t, double t) { return c * (t * t / 2 + t - std::sin(t)); });
  EXPECT_GT(peak, 1.0);
  expectErrorBelow("arm pushed in its own axes: theta vs analytic, max [rad]", error,
                   100.0 * run.rtol() * peak);
}

TEST(ArmForce, PushInTheBaseAxesTurnsByCosTheta) {
  const ModelRun run = runModel("arm-force.bgm", {{"local", 0.0}});
  expectCleanRun(run);
  const auto t = run.column("t");
  const double c = kL * kF / kJa;  // [rad/s^2]
  // x = (theta, theta', time): the force's time enters as a third state of rate 1.
  const auto ref = rk4<3>(
      [&](const std::array<double, 3>& x) {
        return std::array<double, 3>{x[1], c * (1 + std::sin(x[2])) * std::cos(x[0]), 1.0};
      },
      {0.0, 0.0, 0.0}, t.back(), t[1] - t[0], 100);
  ASSERT_EQ(ref.size(), t.size());
  const auto [error, peak] = compare(run, [&](size_t k, double) { return ref[k][0]; });
  // The push in fixed axes stops turning the rod past pi/2: it swings back, unlike local = 1.
  EXPECT_GT(peak, 0.5);
  EXPECT_LT(peak, M_PI);
  expectErrorBelow("arm pushed in base axes: theta vs RK4, max [rad]", error,
                   100.0 * run.rtol() * peak);
}

TEST(ArmTorque, TurnsAsTheAnalyticMotionInBaseAndFrameAxes) {
  for (double local : {0.0, 1.0}) {
    SCOPED_TRACE(local);
    const ModelRun run = runModel("arm-torque.bgm", {{"local", local}});
    expectCleanRun(run);
    const double c = kT0z / (kJa * kW);  // [rad/s]
    const auto [error, peak] =
        compare(run, [&](size_t, double t) { return c * (t - std::sin(kW * t) / kW); });
    EXPECT_GT(peak, 0.5);
    expectErrorBelow("arm twisted (local = " + std::to_string(static_cast<int>(local)) +
                         "): theta vs analytic, max [rad]",
                     error, 100.0 * run.rtol() * peak);
  }
}

}  // namespace
}  // namespace ergon::mechanics3d_test
