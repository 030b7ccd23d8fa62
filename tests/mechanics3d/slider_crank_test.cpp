// models/mechanics3d-examples/slider-crank.bgm: a planar slider-crank in the y-z plane (crank
// pivot A at the origin, the slider on a prismatic joint along y on a line offset by e in z,
// gravity along -z), closed at the wrist pin C by the planar cut joint revolute-cut.bgm. The
// crank turns at a constant rate; the driving torque, the rod's angle, the slider's position
// and the loop closure are checked against the inverse dynamics written here (closure
// r u(psi1) + l u(psi2) = (s, e) solved in closed form, velocities and accelerations from its
// derivatives, the torque by virtual work). Angles are polar angles in the y-z plane from +y
// towards +z [rad] (positive about +x); the torque about +x [N m], positive in the crank's
// positive direction; lengths [m].

#include <array>
#include <cmath>

#include "mechanics3d_helpers.h"

namespace ergon::mechanics3d_test {
namespace {

// Parameters of the model file [SI units].
constexpr double kR = 0.1;                                  // crank AB [m]
constexpr double kL = 0.3;                                  // connecting rod BC [m]
constexpr double kE = 0.02;                                 // offset of the slider's line [m]
constexpr double kM1 = 0.2;                                 // crank mass [kg]
constexpr double kM2 = 0.5;                                 // rod mass [kg]
constexpr double kMs = 0.8;                                 // slider mass [kg]
constexpr double kRad = 0.01;                               // rod radius [m]
constexpr double kG = 9.81;                                 // gravity [m/s^2]
constexpr double kOmega = 2 * M_PI;                         // crank rate [rad/s]
constexpr double kTheta0 = 0.3;                             // start crank angle [rad]
const double kJ2 = kM2 * (3 * kRad * kRad + kL * kL) / 12;  // rod transverse inertia [kg m^2]

// The mechanism at a crank angle for the constant crank rate: rod angle, slider position and
// the driving torque.
struct Reference {
  double psi2, s, tau;
};

Reference reference(double psi1) {
  const double w1 = kOmega;
  // Closure, z: r sin(psi1) + l sin(psi2) = e (the slider on the +y side: cos psi2 > 0);
  // y: s = r cos(psi1) + l cos(psi2).
  const double psi2 = std::asin((kE - kR * std::sin(psi1)) / kL);
  const double s = kR * std::cos(psi1) + kL * std::cos(psi2);
  // Velocities per unit crank rate (the partial derivatives of the virtual work):
  // r cos1 + l cos2 k2 = 0, ks = -r sin1 - l sin2 k2.
  const double c1 = std::cos(psi1), s1 = std::sin(psi1), c2 = std::cos(psi2), s2 = std::sin(psi2);
  const double k2 = -kR * c1 / (kL * c2);
  const double w2 = k2 * w1;
  // Accelerations (crank at constant rate): differentiating the z closure,
  // -r s1 w1^2 + l (c2 a2 - s2 w2^2) = 0; the slider: a_s = -r c1 w1^2 - l (s2 a2 + c2 w2^2).
  const double a2 = (kR * s1 * w1 * w1 + kL * s2 * w2 * w2) / (kL * c2);
  const double as = -kR * c1 * w1 * w1 - kL * (s2 * a2 + c2 * w2 * w2);
  // Centres of mass, (y, z): crank (r/2) u1, rod r u1 + (l/2) u2; their accelerations and
  // their velocities per unit crank rate.
  const std::array<double, 2> acrank = {-kR / 2 * c1 * w1 * w1, -kR / 2 * s1 * w1 * w1};
  const std::array<double, 2> jcrank = {-kR / 2 * s1, kR / 2 * c1};
  const std::array<double, 2> arod = {-kR * c1 * w1 * w1 - kL / 2 * (s2 * a2 + c2 * w2 * w2),
                                      -kR * s1 * w1 * w1 + kL / 2 * (c2 * a2 - s2 * w2 * w2)};
  const std::array<double, 2> jrod = {-kR * s1 - kL / 2 * s2 * k2, kR * c1 + kL / 2 * c2 * k2};
  const double ks = -kR * s1 - kL * s2 * k2;
  // Virtual work: tau = sum m (a + g e_z) . dx/dpsi1 + J psi'' dpsi/dpsi1 (the crank has no
  // angular acceleration, so its inertia does not enter; the slider moves along y, where
  // gravity does no work).
  const double tau = kM1 * (acrank[0] * jcrank[0] + (acrank[1] + kG) * jcrank[1]) +
                     kM2 * (arod[0] * jrod[0] + (arod[1] + kG) * jrod[1]) + kJ2 * a2 * k2 +
                     kMs * as * ks;
  return {psi2, s, tau};
}

TEST(SliderCrank, StartsClosed) {
  const ModelRun run =
      runModel("slider-crank.bgm", {}, [](sim::RunRequest& r) { r.solver.tEnd = 0.01; });
  expectCleanRun(run);
  EXPECT_TRUE(run.result.notes.empty()) << run.result.notes.front();
  const Reference ref = reference(kTheta0);
  EXPECT_NEAR(run.column("psi2").front(), ref.psi2, 1e-12);
  EXPECT_NEAR(run.column("s").front(), ref.s, 1e-12);
  EXPECT_LT(run.column("closure").front(), 1e-12);
}

TEST(SliderCrank, DrivingTorqueRodAngleAndSliderMatchTheInverseDynamics) {
  const ModelRun run = runModel("slider-crank.bgm");
  expectCleanRun(run);
  const auto t = run.column("t");
  const auto theta = run.column("theta");
  const auto rate = run.column("theta_rate");
  const auto tau = run.column("tau");
  const auto psi2 = run.column("psi2");
  const auto s = run.column("s");
  const auto closure = run.column("closure");
  double errTheta = 0.0, errRate = 0.0, errTau = 0.0, errPsi = 0.0, errS = 0.0, peakTau = 0.0;
  double peakS = 0.0, worstClosure = 0.0;
  for (size_t i = 0; i < t.size(); ++i) {
    const double psi1 = kTheta0 + kOmega * t[i];
    const Reference ref = reference(psi1);
    errTheta = std::max(errTheta, std::abs(theta[i] - psi1));
    errRate = std::max(errRate, std::abs(rate[i] - kOmega));
    errTau = std::max(errTau, std::abs(tau[i] - ref.tau));
    // The model's rod angle is an unwrapped joint sum: compare modulo 2 pi.
    errPsi = std::max(errPsi, std::abs(std::remainder(psi2[i] - ref.psi2, 2 * M_PI)));
    errS = std::max(errS, std::abs(s[i] - ref.s));
    peakTau = std::max(peakTau, std::abs(ref.tau));
    peakS = std::max(peakS, std::abs(ref.s));
    worstClosure = std::max(worstClosure, closure[i]);
  }
  // Bounds: 1e-6 of each quantity's peak (issue 12; for the crank angle, which grows, and the
  // rod's angle 1e-6 rad); the loop closed to 1e-9 m at every sample and at 10 s.
  expectErrorBelow("slider-crank crank angle max abs error [rad]", errTheta, 1e-6);
  expectErrorBelow("slider-crank crank rate max abs error [rad/s]", errRate, 1e-6 * kOmega);
  expectErrorBelow("slider-crank driving torque max abs error vs inverse dynamics [N m]", errTau,
                   1e-6 * peakTau);
  expectErrorBelow("slider-crank rod angle max abs error [rad]", errPsi, 1e-6);
  expectErrorBelow("slider-crank slider position max abs error [m]", errS, 1e-6 * peakS);
  expectErrorBelow("slider-crank closure error max over the run [m]", worstClosure, 1e-9);
  expectErrorBelow("slider-crank closure error at 10 s [m]", closure.back(), 1e-9);
  std::cout << "[measured] slider-crank peak driving torque " << peakTau << " N m\n";
}

}  // namespace
}  // namespace ergon::mechanics3d_test
