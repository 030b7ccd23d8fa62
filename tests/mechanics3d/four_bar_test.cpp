// models/mechanics3d-examples/four-bar.bgm: a planar crank-rocker four-bar in the y-z plane
// (ground pivots A at the origin and D at d along +y, gravity along -z), built from world,
// body and revolute components and closed at C by the planar cut joint revolute-cut.bgm. The
// crank turns at a constant rate; the driving torque, the coupler's and rocker's angles and the
// loop closure are checked against the inverse dynamics of the four-bar written here (loop
// closure solved by Newton, velocities and accelerations from its derivatives, the torque by
// virtual work). four-bar-free.bgm is the same four-bar without a drive, swinging under
// gravity: its crank angle and rate are checked against the one-DOF equation of motion
// integrated by RK4 (the model's run settings are rtol 1e-10, atol 1e-12); at rtol 1e-8 it is
// checked against the same equation as a hand-written ODE under IDA (which itself misses 1e-6 of
// peak there: docs/architecture.md, "The free four-bar at rtol 1e-8"). Angles are
// polar angles in the y-z plane from +y towards +z [rad] (positive about +x); torques about +x [N
// m], positive in the crank's positive direction.

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "ergon/base/file_io.h"
#include "mechanics3d_helpers.h"
#include "temp_dir.h"

namespace ergon::mechanics3d_test {
namespace {

// Parameters of the model files [SI units].
constexpr double kA = 0.1;                                // crank AB [m]
constexpr double kB = 0.35;                               // coupler BC [m]
constexpr double kC = 0.3;                                // rocker DC [m]
constexpr double kD = 0.4;                                // ground AD [m]
constexpr double kRad = 0.01;                             // rod radius [m]
constexpr double kG = 9.81;                               // gravity [m/s^2]
constexpr double kOmega = 2 * M_PI;                       // crank rate of the driven model [rad/s]
constexpr double kTheta0 = 0.3;                           // start crank angle, driven model [rad]
constexpr double kTheta0Free = -0.9;                      // start crank angle, free model [rad]
constexpr std::array<double, 3> kMass = {0.2, 0.7, 0.6};  // crank, coupler, rocker [kg]
constexpr std::array<double, 3> kLength = {kA, kB, kC};   // [m]

// Transverse inertia of rod i about its centre (the joint axes are transverse) [kg m^2].
double inertia(size_t i) {
  return kMass[i] * (3 * kRad * kRad + kLength[i] * kLength[i]) / 12;
}

struct Vec2 {
  double y, z;
};
Vec2 operator+(Vec2 p, Vec2 q) {
  return {p.y + q.y, p.z + q.z};
}
Vec2 operator*(double s, Vec2 p) {
  return {s * p.y, s * p.z};
}
double dot(Vec2 p, Vec2 q) {
  return p.y * q.y + p.z * q.z;
}
Vec2 unit(double psi) {
  return {std::cos(psi), std::sin(psi)};
}
Vec2 perp(double psi) {
  return {-std::sin(psi), std::cos(psi)};
}

// Positions, velocities and accelerations of the four-bar for a crank motion (psi1, its rate
// and acceleration): the link angles psi[i], their rates and accelerations, and the centres of
// mass of the three rods with their velocities and accelerations.
struct Kinematics {
  std::array<double, 3> psi{}, rate{}, acc{};
  std::array<Vec2, 3> x{}, v{}, a{};
};

// Loop closure a u(psi1) + b u(psi2) - c u(psi3) - (d, 0) = 0, solved for psi2, psi3 by
// Newton from the guess (updated in place to the solution: the open branch is followed).
void closeLoop(double psi1, double& psi2, double& psi3) {
  for (int it = 0; it < 50; ++it) {
    const Vec2 f = kA * unit(psi1) + kB * unit(psi2) + (-kC) * unit(psi3) + Vec2{-kD, 0.0};
    // Jacobian columns: d/dpsi2 = b perp(psi2), d/dpsi3 = -c perp(psi3).
    const Vec2 j2 = kB * perp(psi2), j3 = (-kC) * perp(psi3);
    const double det = j2.y * j3.z - j3.y * j2.z;
    const double d2 = (f.y * j3.z - j3.y * f.z) / det, d3 = (j2.y * f.z - f.y * j2.z) / det;
    psi2 -= d2;
    psi3 -= d3;
    if (std::abs(d2) + std::abs(d3) < 1e-15) return;
  }
}

// Solves b p2 x2 - c p3 x3 = r for (x2, x3) (the velocity and acceleration equations).
std::array<double, 2> solveLinks(double psi2, double psi3, Vec2 r) {
  const Vec2 j2 = kB * perp(psi2), j3 = (-kC) * perp(psi3);
  const double det = j2.y * j3.z - j3.y * j2.z;
  return {(r.y * j3.z - j3.y * r.z) / det, (j2.y * r.z - r.y * j2.z) / det};
}

Kinematics kinematics(double psi1, double rate1, double acc1, double& psi2, double& psi3) {
  closeLoop(psi1, psi2, psi3);
  Kinematics k;
  k.psi = {psi1, psi2, psi3};
  // Velocities: a w1 p1 + b w2 p2 - c w3 p3 = 0.
  const auto w = solveLinks(psi2, psi3, (-kA * rate1) * perp(psi1));
  k.rate = {rate1, w[0], w[1]};
  // Accelerations: the same with the centripetal terms a w1^2 u1 + b w2^2 u2 - c w3^2 u3.
  const Vec2 centripetal = (kA * rate1 * rate1) * unit(psi1) + (kB * w[0] * w[0]) * unit(psi2) +
                           (-kC * w[1] * w[1]) * unit(psi3);
  const auto al = solveLinks(psi2, psi3, centripetal + (-kA * acc1) * perp(psi1));
  k.acc = {acc1, al[0], al[1]};
  // A point at distance s along a link from its base: s u, s w p, s (al p - w^2 u).
  auto along = [&](size_t i, double s, Vec2& x, Vec2& v, Vec2& a) {
    x = x + s * unit(k.psi[i]);
    v = v + (s * k.rate[i]) * perp(k.psi[i]);
    a = a + (s * k.acc[i]) * perp(k.psi[i]) + (-s * k.rate[i] * k.rate[i]) * unit(k.psi[i]);
  };
  // Crank centre: A + a/2 u1; coupler centre: B + b/2 u2; rocker centre: D + c/2 u3.
  along(0, kA / 2, k.x[0], k.v[0], k.a[0]);
  along(0, kA, k.x[1], k.v[1], k.a[1]);
  along(1, kB / 2, k.x[1], k.v[1], k.a[1]);
  k.x[2] = {kD, 0.0};
  along(2, kC / 2, k.x[2], k.v[2], k.a[2]);
  return k;
}

// Generalised force of the inertia and gravity on the crank coordinate (virtual work):
// sum_i m_i (a_i + g e_z) . dx_i/dpsi1 + J_i psi_i'' dpsi_i/dpsi1 [N m]; the partial
// derivatives are the velocities of a unit crank rate.
double crankLoad(const Kinematics& k, const Kinematics& unitRate) {
  double q = 0.0;
  for (size_t i = 0; i < 3; ++i)
    q += kMass[i] * dot(k.a[i] + Vec2{0.0, kG}, unitRate.v[i]) +
         inertia(i) * k.acc[i] * unitRate.rate[i];
  return q;
}

// The start of the open branch (C above AD) for a crank angle: the circle intersection, as
// the model's parameters compute it, written independently as Newton from a rough guess.
void openBranch(double psi1, double& psi2, double& psi3) {
  psi2 = 0.5;
  psi3 = 1.5;
  closeLoop(psi1, psi2, psi3);
}

// Driving torque of the driven four-bar at crank angle psi1 (constant rate, no acceleration):
// the motor's torque balances the load, tau = crankLoad [N m].
double drivingTorque(double psi1, double& psi2, double& psi3, Kinematics& out) {
  out = kinematics(psi1, kOmega, 0.0, psi2, psi3);
  const Kinematics unitRate = kinematics(psi1, 1.0, 0.0, psi2, psi3);
  return crankLoad(out, unitRate);
}

TEST(FourBar, StartsClosedInTheOpenBranch) {
  const ModelRun run =
      runModel("four-bar.bgm", {}, [](sim::RunRequest& r) { r.solver.tEnd = 0.01; });
  expectCleanRun(run);
  EXPECT_TRUE(run.result.notes.empty()) << run.result.notes.front();
  double psi2 = 0.0, psi3 = 0.0;
  openBranch(kTheta0, psi2, psi3);
  EXPECT_NEAR(run.column("theta").front(), kTheta0, 1e-14);
  EXPECT_NEAR(run.column("psi2").front(), psi2, 1e-12);
  EXPECT_NEAR(run.column("psi3").front(), psi3, 1e-12);
  EXPECT_LT(run.column("closure").front(), 1e-12);
}

TEST(FourBar, DrivingTorqueAndLinkAnglesMatchTheInverseDynamics) {
  const ModelRun run = runModel("four-bar.bgm");
  expectCleanRun(run);
  const auto t = run.column("t");
  const auto theta = run.column("theta");
  const auto rate = run.column("theta_rate");
  const auto tau = run.column("tau");
  const auto psi2m = run.column("psi2");
  const auto psi3m = run.column("psi3");
  const auto closure = run.column("closure");
  double psi2 = 0.0, psi3 = 0.0;
  openBranch(kTheta0, psi2, psi3);
  // Reference at every sample; the model's link angles are unwrapped joint sums, so compare
  // the differences modulo 2 pi.
  double errTheta = 0.0, errRate = 0.0, errTau = 0.0, errPsi = 0.0, peakTheta = 0.0, peakTau = 0.0;
  double worstClosure = 0.0;
  auto wrapped = [](double x) { return std::remainder(x, 2 * M_PI); };
  for (size_t i = 0; i < t.size(); ++i) {
    const double psi1 = kTheta0 + kOmega * t[i];
    Kinematics k;
    const double ref = drivingTorque(psi1, psi2, psi3, k);
    errTheta = std::max(errTheta, std::abs(theta[i] - psi1));
    errRate = std::max(errRate, std::abs(rate[i] - kOmega));
    errTau = std::max(errTau, std::abs(tau[i] - ref));
    errPsi =
        std::max({errPsi, std::abs(wrapped(psi2m[i] - psi2)), std::abs(wrapped(psi3m[i] - psi3))});
    peakTheta = std::max(peakTheta, std::abs(psi1));
    peakTau = std::max(peakTau, std::abs(ref));
    worstClosure = std::max(worstClosure, closure[i]);
  }
  // Bounds: 1e-6 of each quantity's peak (issue 12; for the angles, which grow, 1e-6 rad); the
  // coupler's and rocker's angles to 1e-6 rad; the loop
  // stays closed to 1e-9 m at every sample and at 10 s.
  expectErrorBelow("four-bar crank angle max abs error [rad]", errTheta,
                   1e-6 * std::min(peakTheta, 1.0));
  expectErrorBelow("four-bar crank rate max abs error [rad/s]", errRate, 1e-6 * kOmega);
  expectErrorBelow("four-bar driving torque max abs error vs inverse dynamics [N m]", errTau,
                   1e-6 * peakTau);
  expectErrorBelow("four-bar coupler and rocker angle max abs error [rad]", errPsi, 1e-6);
  expectErrorBelow("four-bar closure error max over the run [m]", worstClosure, 1e-9);
  expectErrorBelow("four-bar closure error at 10 s [m]", closure.back(), 1e-9);
  std::cout << "[measured] four-bar peak driving torque " << peakTau << " N m\n";
}

TEST(FourBar, StartWithAGapIsAssembled) {
  // The rocker's start angle off by dphi3: the cut joint's two origins are 15 mm apart,
  // 2 c sin(dphi3/2) = 0.015 m. The crank angle is the driven state; the rocker's angle is
  // solved from the closure, and the run notes the state that moved.
  const double dphi3 = 2 * std::asin(0.015 / (2 * kC));
  const ModelRun run =
      runModel("four-bar.bgm", {{"dphi3", dphi3}}, [](sim::RunRequest& r) { r.solver.tEnd = 0.1; });
  expectCleanRun(run);
  double psi2 = 0.0, psi3 = 0.0;
  openBranch(kTheta0, psi2, psi3);
  ASSERT_FALSE(run.result.notes.empty());
  std::string notes;
  for (const auto& n : run.result.notes)
    notes += n + "\n";
  std::cout << "[measured] four-bar 15 mm start gap notes: " << notes;
  EXPECT_NE(notes.find("the constraints fix the start of"), std::string::npos) << notes;
  EXPECT_NE(notes.find("jointD.angle"), std::string::npos) << notes;
  // The rocker joint's angle is measured from -z: psi3 + pi/2 (6 significant digits).
  auto g6 = [](double x) {
    std::array<char, 32> text{};
    std::snprintf(text.data(), text.size(), "%g", x);
    return std::string(text.data());
  };
  const std::string moved = "jointD.angle.out (given " + g6(psi3 + M_PI / 2 + dphi3) +
                            ", consistent " + g6(psi3 + M_PI / 2) + ")";
  EXPECT_NE(notes.find(moved), std::string::npos) << moved << "\n" << notes;
  EXPECT_NE(notes.find("jointD.angle.out is " + g6(dphi3) + " off"), std::string::npos) << notes;
  EXPECT_NEAR(run.column("psi3").front(), psi3, 1e-9);
  EXPECT_NEAR(run.column("psi2").front(), psi2, 1e-9);
  EXPECT_LT(run.column("closure").front(), 1e-9);
}

// The number that follows `label` in `text` (NaN when there is none).
double numberAfter(const std::string& text, const std::string& label) {
  const std::size_t at = text.find(label);
  if (at == std::string::npos) return std::nan("");
  return std::strtod(text.c_str() + at + label.size(), nullptr);
}

// The ground pivot D moved 0.5 m along the ground line: a + b + c = 0.75 m < 0.9 m, so no
// position of the links closes the loop. The run is refused before any sample, with a message
// naming the cut joint's closure and the size of its gap |q| (the in-plane distance of the
// cut's two frames [m]) after assembly and at the given start.
TEST(FourBar, StartNoAssemblyCanCloseIsRefused) {
  ::setenv("ERGON_LIBRARY_PATH", ERGON_MODELS_DIR "/library", 1);
  const test::TempDir dir;
  std::string text = readFile(examplePath("four-bar.bgm"));
  const std::string pivot = "\"x0\": \"[0, d, 0]\"";
  const std::size_t at = text.find(pivot);
  ASSERT_NE(at, std::string::npos);
  const double shift = 0.5;  // [m]
  text.replace(at, pivot.size(), "\"x0\": \"[0, d + 0.5, 0]\"");
  const std::string path = dir.file("four-bar-far.bgm");
  writeFileAtomically(path, text);
  const ModelRun run = test::runModelFile(path);
  ASSERT_EQ(run.result.run.status, solver::RunStatus::Failed);
  const std::string& message = run.result.run.message;
  std::cout << "[measured] four-bar with D 0.5 m out of reach: " << message << "\n";
  EXPECT_NE(message.find("the start positions cannot meet the position constraint of element "
                         "cut.closure: its residual q is "),
            std::string::npos)
      << message;
  EXPECT_TRUE(run.result.table.rows.empty());
  // At the given start the links are in the closed pose of the original four-bar, with C at
  // the crank's side and D's side shifted by exactly the pivot's move: a gap of 0.5 m
  // (printed to 6 significant digits).
  const double given = numberAfter(message, " after assembly and ");
  EXPECT_NEAR(given, shift, 5e-7) << message;
  // After assembly the coupler's joint angle (the state) keeps its given value, so crank and
  // coupler are one rigid piece turning about A, with C at |AC| from A, and C's other side
  // is on the rocker's circle of radius c about D: no position is closer than
  // |AD| - |AC| - c. The reported gap cannot be below that, and is finite.
  double psi2 = 0.0, psi3 = 0.0;
  openBranch(kTheta0, psi2, psi3);
  const Vec2 c = kA * unit(kTheta0) + kB * unit(psi2);            // C at the given start [m]
  const double nearest = kD + shift - std::sqrt(dot(c, c)) - kC;  // [m]
  const double assembled = numberAfter(message, "its residual q is ");
  ASSERT_TRUE(std::isfinite(assembled)) << message;
  EXPECT_GE(assembled, nearest * (1 - 1e-6)) << message;
  std::cout << "[measured] four-bar with D out of reach: gap after assembly " << assembled
            << " m, the nearest any position comes " << nearest << " m\n";
}

// One-DOF equation of motion of the free four-bar in the crank angle: the generalised force
// crankLoad is affine in the crank acceleration, M(psi1) psi1'' + h(psi1, psi1') = 0, so
// psi1'' = -h/M with h the load at zero acceleration and M the load of a unit acceleration
// at rest minus the gravity load. x = (psi1, psi1'); the closure guesses follow the motion.
std::array<double, 2> freeFourBar(const std::array<double, 2>& x, double& psi2, double& psi3) {
  const Kinematics unitRate = kinematics(x[0], 1.0, 0.0, psi2, psi3);
  const double h = crankLoad(kinematics(x[0], x[1], 0.0, psi2, psi3), unitRate);
  const double gravity = crankLoad(kinematics(x[0], 0.0, 0.0, psi2, psi3), unitRate);
  const double mass = crankLoad(kinematics(x[0], 0.0, 1.0, psi2, psi3), unitRate) - gravity;
  return {x[1], -h / mass};
}

// Runs the free four-bar (at rtol `rtol` when given, else at the model's settings) and checks
// its crank angle and rate against the one-DOF equation by RK4, its closure and its energy.
// Returns the crank angle's largest error [rad] and its peak [rad].
std::array<double, 2> expectFreeFourBarFollowsTheOneDofEquation(double rtol,
                                                                const std::string& label,
                                                                bool bounded = true) {
  const ModelRun run = runModel("four-bar-free.bgm", {}, [&](sim::RunRequest& r) {
    if (rtol > 0.0) r.solver.rtol = rtol;
  });
  expectCleanRun(run);
  EXPECT_TRUE(run.result.notes.empty()) << run.result.notes.front();
  const auto t = run.column("t");
  const auto theta = run.column("theta");
  const auto rate = run.column("theta_rate");
  const auto closure = run.column("closure");
  const auto energy = run.column("energy");
  double psi2 = 0.0, psi3 = 0.0;
  openBranch(kTheta0Free, psi2, psi3);
  const double step = t[1] - t[0];  // [s]
  // Reference: RK4 at 1e-4 s (local error ~1e-16 per step, negligible beside the solver's).
  const auto ref =
      rk4<2>([&](const std::array<double, 2>& x) { return freeFourBar(x, psi2, psi3); },
             {kTheta0Free, 0.0}, t.back(), step, 100);
  EXPECT_EQ(ref.size(), t.size());
  if (ref.size() != t.size()) return {INFINITY, 0.0};
  double errTheta = 0.0, errRate = 0.0, peakTheta = 0.0, peakRate = 0.0, worstClosure = 0.0,
         drift = 0.0;
  for (size_t i = 0; i < t.size(); ++i) {
    errTheta = std::max(errTheta, std::abs(theta[i] - ref[i][0]));
    errRate = std::max(errRate, std::abs(rate[i] - ref[i][1]));
    peakTheta = std::max(peakTheta, std::abs(ref[i][0]));
    peakRate = std::max(peakRate, std::abs(ref[i][1]));
    worstClosure = std::max(worstClosure, closure[i]);
    drift = std::max(drift, std::abs(energy[i] - energy.front()));
  }
  // Bounds: 1e-6 of each quantity's peak (issues 12 and 17); closure 1e-9 m.
  if (bounded) {
    expectErrorBelow(label + " crank angle max abs error vs RK4 [rad]", errTheta, 1e-6 * peakTheta);
    expectErrorBelow(label + " crank rate max abs error vs RK4 [rad/s]", errRate, 1e-6 * peakRate);
  } else {
    std::cout << "[measured] " << label << " crank angle max abs error vs RK4 [rad]: " << errTheta
              << " (" << errTheta / peakTheta << " of peak)\n";
    std::cout << "[measured] " << label << " crank rate max abs error vs RK4 [rad/s]: " << errRate
              << "\n";
  }
  expectErrorBelow(label + " closure error max over the run [m]", worstClosure, 1e-9);
  expectErrorBelow(label + " closure error at 10 s [m]", closure.back(), 1e-9);
  // Energy: drift below 100*rtol of the energy above the rest pose (the largest kinetic
  // energy; the rest pose's potential from the test's own kinematics, minimised over a grid).
  double rest = 1e300;
  for (int k = 0; k < 3600; ++k) {
    const Kinematics pose = kinematics(-M_PI + 2 * M_PI * k / 3600, 0.0, 0.0, psi2, psi3);
    double potential = 0.0;
    for (size_t i = 0; i < 3; ++i)
      potential += kMass[i] * kG * pose.x[i].z;
    rest = std::min(rest, potential);
  }
  expectErrorBelow(label + " energy drift over 10 s [J]", drift,
                   100 * run.rtol() * (energy.front() - rest));
  std::cout << "[measured] " << label << " peak crank rate " << peakRate << " rad/s, "
            << run.result.run.statistics.steps << " steps\n";
  return {errTheta, peakTheta};
}

TEST(FourBarFree, CrankAngleAndRateFollowTheOneDofEquation) {
  expectFreeFourBarFollowsTheOneDofEquation(0.0, "free four-bar");
}

// The one-DOF equation of motion x = (psi1, psi1') written as a DAE for the solver,
// F = x' - f(x) (f: freeFourBar above), with a forward-difference Jacobian: what a hand-written
// ODE of the four-bar in its crank angle gives under the same integrator (IDA) and tolerances.
class OneDofFourBar : public solver::DaeSystem {
 public:
  OneDofFourBar() { openBranch(kTheta0Free, psi2_, psi3_); }
  int size() const override { return 2; }
  std::unique_ptr<solver::DaeWorkspace> makeWorkspace() const override {
    return std::make_unique<solver::DaeWorkspace>();
  }
  void residual(solver::DaeWorkspace& /*ws*/, double /*t*/, const double* y, const double* yp,
                double* r) const override {
    const auto f = freeFourBar({y[0], y[1]}, psi2_, psi3_);
    r[0] = yp[0] - f[0];
    r[1] = yp[1] - f[1];
  }
  const solver::SparsePattern& jacobianPattern() const override { return pattern_; }
  void jacobian(solver::DaeWorkspace& ws, double t, const double* y, const double* yp, double cj,
                double* values) const override {
    std::array<double, 2> base{}, moved{};
    residual(ws, t, y, yp, base.data());
    for (int c = 0; c < 2; ++c) {
      std::array<double, 2> shifted = {y[0], y[1]};
      const double h = 1e-7 * std::max(1.0, std::abs(y[c]));
      shifted[static_cast<size_t>(c)] += h;
      residual(ws, t, shifted.data(), yp, moved.data());
      for (int r = 0; r < 2; ++r)
        values[2 * c + r] = (moved[static_cast<size_t>(r)] - base[static_cast<size_t>(r)]) / h +
                            (r == c ? cj : 0.0);
    }
  }
  const std::vector<double>& differentialIds() const override { return ids_; }
  std::string variableName(int i) const override { return i == 0 ? "psi1" : "psi1_rate"; }
  std::string variableElement(int /*i*/) const override { return "crank"; }
  std::string equationElement(int /*i*/) const override { return "crank"; }

 private:
  solver::SparsePattern pattern_{2, {0, 2, 4}, {0, 1, 0, 1}};
  std::vector<double> ids_{1.0, 1.0};
  mutable double psi2_ = 0.0, psi3_ = 0.0;  ///< closure guesses, following the motion [rad]
};

// Issue 17 asks for 1e-6 of peak at rtol 1e-8. IDA's BDF does not give that even on the exact
// one-DOF ODE in the crank angle (4.1e-5 rad, 1.4e-5 of peak, measured): the bound is beyond
// the integrator at that tolerance, not a loss of the DAE (docs/architecture.md, "The free
// four-bar at rtol 1e-8"). Checked instead: at rtol 1e-8 (atol 1e-12, the model's) the model
// built from the library is at least as accurate as that hand-written ODE under the same
// integrator, both against RK4.
TEST(FourBarFree, AtRtol1e8AsAccurateAsTheOneDofOdeUnderIda) {
  const double rtol = 1e-8;
  const auto model =
      expectFreeFourBarFollowsTheOneDofEquation(rtol, "free four-bar at rtol 1e-8", false);
  OneDofFourBar ode;
  solver::SolverOptions options;
  options.tEnd = 10.0;
  options.outputStep = 0.01;
  options.rtol = rtol;
  options.atol = 1e-12;
  double psi2 = 0.0, psi3 = 0.0;
  openBranch(kTheta0Free, psi2, psi3);
  const auto start = freeFourBar({kTheta0Free, 0.0}, psi2, psi3);
  std::vector<double> theta;
  const solver::RunResult result = solver::integrate(
      ode, {kTheta0Free, 0.0}, {start[0], start[1]}, options,
      [&](double /*t*/, const double* y, const double* /*yp*/) { theta.push_back(y[0]); });
  ASSERT_EQ(result.status, solver::RunStatus::Finished) << result.message;
  openBranch(kTheta0Free, psi2, psi3);
  const auto ref =
      rk4<2>([&](const std::array<double, 2>& x) { return freeFourBar(x, psi2, psi3); },
             {kTheta0Free, 0.0}, options.tEnd, options.outputStep, 100);
  ASSERT_EQ(ref.size(), theta.size());
  double odeError = 0.0;
  for (size_t i = 0; i < theta.size(); ++i)
    odeError = std::max(odeError, std::abs(theta[i] - ref[i][0]));
  std::cout << "[measured] one-DOF ODE under IDA at rtol 1e-8: crank angle " << odeError << " rad ("
            << odeError / model[1] << " of peak) in " << result.statistics.steps << " steps\n";
  expectErrorBelow("free four-bar at rtol 1e-8 crank angle error, against the ODE's [rad]",
                   model[0], odeError);
}

TEST(FourBarFree, TolerancesAtRoundingFailWithAdvice) {
  // At atol 1e-15 the unknowns near zero (the cut's separation) have an error tolerance
  // within rounding of the model's values: the first step's corrector cannot converge
  // (IDA_CONV_FAIL at t = 2.5e-15 s), and the message says to loosen the tolerances. Ten
  // times looser, the same start runs.
  for (const double atol : {1e-15, 1e-14}) {
    const ModelRun run = runModel("four-bar-free.bgm", {}, [&](sim::RunRequest& r) {
      r.solver.rtol = 1e-13;
      r.solver.atol = atol;
      r.solver.tEnd = 0.02;
    });
    if (atol == 1e-15) {
      ASSERT_EQ(run.result.run.status, solver::RunStatus::Failed);
      const std::string& message = run.result.run.message;
      EXPECT_NE(message.find("IDA_CONV_FAIL"), std::string::npos) << message;
      EXPECT_NE(message.find("close to the rounding of the model's values"), std::string::npos)
          << message;
      EXPECT_NE(message.find("loosen the tolerances"), std::string::npos) << message;
    } else {
      EXPECT_EQ(run.result.run.status, solver::RunStatus::Finished) << run.result.run.message;
    }
  }
}

}  // namespace
}  // namespace ergon::mechanics3d_test
