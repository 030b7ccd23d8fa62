// models/mechanics3d-examples/thrown-box.bgm: a box on the free joint
// (library:mechanics3d/free.bgm) thrown from a world frame under gravity, spinning near its
// intermediate principal axis. Nothing but gravity acts on it: its centre of mass flies on
// the parabola x0 + v0 t + g t^2/2 (analytic), its body-axes angular velocity follows Euler's
// torque-free equations J w' = -w x (J w) (RK4 here) through the flip, and its energy is
// conserved.

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>

#include "mechanics3d_helpers.h"

namespace ergon::mechanics3d_test {
namespace {

// Parameters of the model file [SI units]: a solid box a x b x c of mass m.
constexpr double kM = 2.0, kA = 0.3, kB = 0.2, kC = 0.1;  // [kg], [m]
constexpr double kG = 9.81;                               // gravity, along -z [m/s^2]
constexpr std::array<double, 3> kX0 = {0.0, 0.0, 1.0};    // start of the centre of mass [m]
constexpr std::array<double, 3> kV0 = {1.0, 0.5, 6.0};    // start velocity [m/s]
constexpr double kOmega = 5.0;                            // spin about y [rad/s]
constexpr double kEps = 0.01;                             // perturbation about x, z [rad/s]
const std::array<double, 3> kJ = {kM * (kB * kB + kC * kC) / 12, kM*(kA* kA + kC * kC) / 12,
                                  kM*(kA* kA + kB * kB) / 12};  // principal inertias [kg m^2]

constexpr const char* kFile = "thrown-box.bgm";

// Euler's equations of the torque-free body in body axes: J w' = -w x (J w).
std::array<double, 3> euler(const std::array<double, 3>& w) {
  const std::array<double, 3> h = {kJ[0] * w[0], kJ[1] * w[1], kJ[2] * w[2]};
  return {-(w[1] * h[2] - w[2] * h[1]) / kJ[0], -(w[2] * h[0] - w[0] * h[2]) / kJ[1],
          -(w[0] * h[1] - w[1] * h[0]) / kJ[2]};
}

TEST(ThrownBox, CentreOfMassFliesOnTheParabola) {
  const ModelRun run = runModel(kFile);
  expectCleanRun(run);
  const auto t = run.column("t");
  const auto x = run.column("x"), y = run.column("y"), z = run.column("z");
  double error = 0.0, span = 0.0;
  for (size_t k = 0; k < t.size(); ++k) {
    const double ex = kX0[0] + kV0[0] * t[k], ey = kX0[1] + kV0[1] * t[k];
    const double ez = kX0[2] + kV0[2] * t[k] - kG * t[k] * t[k] / 2;
    error = std::max(error, std::hypot(x[k] - ex, y[k] - ey, z[k] - ez));
    span = std::max(span, std::hypot(ex - kX0[0], ey - kX0[1], ez - kX0[2]));
  }
  // Bound: 100*rtol of the distance flown.
  expectErrorBelow("thrown box centre of mass vs parabola, max [m]", error,
                   100.0 * run.rtol() * span);
}

TEST(ThrownBox, SpinFollowsEulersEquationsThroughTheFlip) {
  const ModelRun run = runModel(kFile);
  expectCleanRun(run);
  const auto t = run.column("t");
  const auto wx = run.column("wx"), wy = run.column("wy"), wz = run.column("wz");
  // The flip: the spin about the intermediate axis reverses.
  EXPECT_LT(*std::min_element(wy.begin(), wy.end()), -0.99 * kOmega);
  const std::array<double, 3> w0 = {kEps, kOmega, kEps};
  const double step = t[1] - t[0];  // [s]
  const auto ref = rk4<3>(euler, w0, t.back(), step, 100);
  ASSERT_EQ(ref.size(), t.size());
  double error = 0.0;
  for (size_t k = 0; k < t.size(); ++k)
    error = std::max({error, std::abs(wx[k] - ref[k][0]), std::abs(wy[k] - ref[k][1]),
                      std::abs(wz[k] - ref[k][2])});
  // Near the separatrix the flip's time is sensitive to the state: the amplification S of a
  // perturbation of w(0) over the run, from the reference with each component of w(0) moved by
  // dw (finite differences), as in the tumbling body's test.
  const double dw = 1e-7;  // [rad/s]
  double amplification = 0.0;
  for (size_t i = 0; i < 3; ++i) {
    auto moved = w0;
    moved[i] += dw;
    const auto other = rk4<3>(euler, moved, t.back(), step, 100);
    for (size_t k = 0; k < t.size(); ++k)
      for (size_t j = 0; j < 3; ++j)
        amplification = std::max(amplification, std::abs(other[k][j] - ref[k][j]) / dw);
  }
  std::cout << "[measured] thrown box: amplification of a perturbation of w(0) over the run: "
            << amplification << "\n";
  // Bound: 100*rtol of the spin rate, amplified by S.
  expectErrorBelow("thrown box body angular velocity vs Euler's equations (RK4), max [rad/s]",
                   error, 100.0 * run.rtol() * kOmega * amplification);
}

TEST(ThrownBox, EnergyIsConserved) {
  const ModelRun run = runModel(kFile);
  expectCleanRun(run);
  const auto energy = run.column("energy");
  const double e0 = energy.front();
  // Start: (1/2) m |v0|^2 + (1/2) sum J_k w_k^2 + m g z0.
  const double kinetic0 =
      0.5 * kM * (kV0[0] * kV0[0] + kV0[1] * kV0[1] + kV0[2] * kV0[2]) +
      0.5 * (kJ[0] * kEps * kEps + kJ[1] * kOmega * kOmega + kJ[2] * kEps * kEps);
  EXPECT_NEAR(e0, kinetic0 + kM * kG * kX0[2], 1e-12 * e0);
  double drift = 0.0;
  for (double e : energy)
    drift = std::max(drift, std::abs(e - e0) / kinetic0);
  expectErrorBelow("thrown box relative energy drift over 10 s", drift, 100.0 * run.rtol());
}

}  // namespace
}  // namespace ergon::mechanics3d_test
