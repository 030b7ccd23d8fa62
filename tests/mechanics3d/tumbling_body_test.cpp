// models/mechanics3d-examples/tumbling-body.bgm: a free box spinning near its intermediate
// principal axis flips over and back (the Dzhanibekov effect). Without external torque its
// kinetic energy and base-frame angular momentum R (J w) are constant, the quaternion stays
// unit, and the body-axes angular velocity follows Euler's equations (RK4 reference).

#include <array>
#include <cmath>

#include "mechanics3d_helpers.h"

namespace ergon::mechanics3d_test {
namespace {

// Parameters of the model file [SI units]: a solid box a x b x c of mass m.
constexpr double kM = 2.0, kA = 0.3, kB = 0.2, kC = 0.1;  // [kg], [m]
constexpr double kOmega = 5.0;                            // spin about y [rad/s]
constexpr double kEps = 0.01;                             // perturbation about x, z [rad/s]
const std::array<double, 3> kJ = {kM * (kB * kB + kC * kC) / 12, kM*(kA* kA + kC * kC) / 12,
                                  kM*(kA* kA + kB * kB) / 12};  // principal inertias [kg m^2]

constexpr const char* kFile = "tumbling-body.bgm";

// Euler's equations of the torque-free body in body axes: J w' = -w x (J w).
std::array<double, 3> euler(const std::array<double, 3>& w) {
  const std::array<double, 3> h = {kJ[0] * w[0], kJ[1] * w[1], kJ[2] * w[2]};
  return {-(w[1] * h[2] - w[2] * h[1]) / kJ[0], -(w[2] * h[0] - w[0] * h[2]) / kJ[1],
          -(w[0] * h[1] - w[1] * h[0]) / kJ[2]};
}

TEST(TumblingBody, ConservesEnergyAndAngularMomentumWhileItFlips) {
  const ModelRun run = runModel(kFile);
  expectCleanRun(run);
  const auto t = run.column("t");
  const auto wy = run.column("wy");
  const auto kinetic = run.column("kinetic");
  const auto hx = run.column("Hx"), hy = run.column("Hy"), hz = run.column("Hz");
  const auto q0 = run.column("q0"), q1 = run.column("q1"), q2 = run.column("q2"),
             q3 = run.column("q3");

  // Start: body axes = base axes, w = (eps, Omega, eps): E = 1/2 sum J_k w_k^2, H = J w.
  const double e0 = 0.5 * (kJ[0] * kEps * kEps + kJ[1] * kOmega * kOmega + kJ[2] * kEps * kEps);
  const std::array<double, 3> h0 = {kJ[0] * kEps, kJ[1] * kOmega, kJ[2] * kEps};
  const double h0norm = std::sqrt(h0[0] * h0[0] + h0[1] * h0[1] + h0[2] * h0[2]);
  EXPECT_NEAR(kinetic.front(), e0, 1e-14 * e0);
  EXPECT_NEAR(hx.front(), h0[0], 1e-14 * h0norm);
  EXPECT_NEAR(hy.front(), h0[1], 1e-14 * h0norm);
  EXPECT_NEAR(hz.front(), h0[2], 1e-14 * h0norm);

  // The flip: the spin about the intermediate axis reverses (to about -Omega) and back.
  std::vector<double> flips;
  for (size_t i = 1; i < wy.size(); ++i)
    if ((wy[i] > 0.0) != (wy[i - 1] > 0.0)) flips.push_back(t[i]);
  ASSERT_GE(flips.size(), 2u) << "no flip and flip back within the run";
  EXPECT_LT(*std::min_element(wy.begin(), wy.end()), -0.99 * kOmega);
  std::cout << "[measured] tumbling body: w_y changes sign " << flips.size()
            << " times, first at t = " << flips.front() << " s, then " << flips[1] << " s\n";

  // Invariants over the run: energy, |H|, direction of H (angle to H(0)), |q| - 1.
  double driftE = 0.0, driftH = 0.0, angleH = 0.0, normQ = 0.0;
  for (size_t i = 0; i < t.size(); ++i) {
    const double h = std::sqrt(hx[i] * hx[i] + hy[i] * hy[i] + hz[i] * hz[i]);
    driftE = std::max(driftE, std::abs(kinetic[i] - e0) / e0);
    driftH = std::max(driftH, std::abs(h - h0norm) / h0norm);
    // Angle from |H(0) x H| / (|H(0)| |H|), accurate for small angles.
    const double cx = h0[1] * hz[i] - h0[2] * hy[i], cy = h0[2] * hx[i] - h0[0] * hz[i],
                 cz = h0[0] * hy[i] - h0[1] * hx[i];
    angleH = std::max(
        angleH, std::asin(std::min(1.0, std::sqrt(cx * cx + cy * cy + cz * cz) / (h0norm * h))));
    const double q = std::sqrt(q0[i] * q0[i] + q1[i] * q1[i] + q2[i] * q2[i] + q3[i] * q3[i]);
    normQ = std::max(normQ, std::abs(q - 1.0));
  }
  // Bounds: 1e-6 relative for E and |H|, 1e-6 rad for the direction of H, and 1e-8 for
  // |q| - 1 (the free joint's quaternion (s, u) is integrated without a pull back to the unit
  // norm, whose drift is the integration error alone: 1.5e-9 at the model's rtol 1e-10; the
  // orientation R(s, u) divides by |q|^2, so a drift would not turn the body).
  const double bound = 1e-6, boundQ = 1e-8;
  expectErrorBelow("tumbling body relative kinetic energy drift", driftE, bound);
  expectErrorBelow("tumbling body relative |H| drift (base frame)", driftH, bound);
  expectErrorBelow("tumbling body direction of H max angle [rad]", angleH, bound);
  expectErrorBelow("tumbling body max ||q| - 1|", normQ, boundQ);
}

TEST(TumblingBody, AngularVelocityFollowsEulersEquations) {
  const ModelRun run = runModel(kFile);
  expectCleanRun(run);
  const auto t = run.column("t");
  const auto wx = run.column("wx"), wy = run.column("wy"), wz = run.column("wz");
  const double step = t[1] - t[0];  // [s]
  // Reference: RK4 of Euler's equations at 1e-4 s (local error ~1e-15 per step).
  const std::array<double, 3> w0 = {kEps, kOmega, kEps};
  const auto ref = rk4<3>(euler, w0, t.back(), step, 100);
  ASSERT_EQ(ref.size(), t.size());
  double err = 0.0;
  for (size_t i = 0; i < t.size(); ++i)
    err = std::max({err, std::abs(wx[i] - ref[i][0]), std::abs(wy[i] - ref[i][1]),
                    std::abs(wz[i] - ref[i][2])});
  // Near the separatrix the flip times are sensitive to the state: the amplification S of
  // a perturbation of w(0) over the run, from the reference with each component of w(0)
  // moved by dw (finite differences), is about 1e4 here.
  const double dw = 1e-7;  // [rad/s]
  double amplification = 0.0;
  for (size_t k = 0; k < 3; ++k) {
    auto moved = w0;
    moved[k] += dw;
    const auto other = rk4<3>(euler, moved, t.back(), step, 100);
    for (size_t i = 0; i < t.size(); ++i)
      for (size_t j = 0; j < 3; ++j)
        amplification = std::max(amplification, std::abs(other[i][j] - ref[i][j]) / dw);
  }
  std::cout << "[measured] tumbling body: amplification of a perturbation of w(0) over the run: "
            << amplification << "\n";
  // Bound: 100*rtol of the spin rate, amplified by S. It catches wrong dynamics (errors of
  // the order of Omega), not the solver's accuracy, which the invariants above test sharply.
  const double bound = 100.0 * run.rtol() * kOmega * amplification;
  reportError("tumbling body angular velocity max abs error vs Euler RK4 [rad/s]", err, bound);
  EXPECT_LT(err, bound);
}

}  // namespace
}  // namespace ergon::mechanics3d_test
