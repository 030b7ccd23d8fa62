// models/examples/dc-motor.bgm against an independent RK4 integration of the same 4-state
// linear ODE, and its analytic steady state.

#include <cmath>

#include "example_helpers.h"

namespace ergon::examples_test {
namespace {

// Parameters of the model file [SI units].
constexpr double kV = 12.0, kRa = 1.0, kLa = 0.01, kKm = 0.5, kJm = 0.01, kBm = 0.001;
constexpr double kN = 0.1, kKs = 100.0, kJL = 0.5, kBL = 0.05;

TEST(DcMotor, EquationCounts) {
  const auto model = dae::buildModel(modelPath("examples/dc-motor.bgm"));
  // Before reduction: 13 bonds -> 26 port variables + 4 states (armatureL.p, rotor.p,
  // shaftSpring.q, load.p) = 30 unknowns. Equations: junction i (4 bonds) 4, Se 1, Ra 1,
  // La 2, GY 2, junction wm (4 bonds) 4, rotor 2, rotor friction 1, TF 2, 0-junction
  // shaft (3 bonds) 3, spring 2, junction wl (3 bonds) 3, load 2, load friction 1 = 30.
  // After reduction (libs/dae/src/reduction.cpp substitutes algebraic unknowns that enter
  // an equation linearly with a constant coefficient, when their definition has at most
  // 24 nodes and no derivative): linear model, one equation per state, 4 x 4.
  expectCounts(model, {30, 30, 4, 4});
  // Full system: algebraic port variables, index 1; reduced: an ODE, index 0.
  expectIndex(model, 1, 0);
}

TEST(DcMotor, MatchesRk4) {
  const ExampleRun run = runExample("examples/dc-motor.bgm");
  expectCleanRun(run);
  const auto t = run.column("t");
  const auto wm = run.column("motor_speed");
  const auto wl = run.column("load_speed");
  const auto cur = run.column("current");

  // Reference ODE, states x = (La i, Jm wm, shaft deflection, JL wl):
  //   (La i)' = V - Ra i - Km wm             (armature loop, back-EMF Km wm)
  //   (Jm wm)' = Km i - bm wm - N tau_s      (rotor, gear reflects the shaft torque)
  //   q' = N wm - wl                         (shaft twist rate)
  //   (JL wl)' = tau_s - bL wl, tau_s = ks q (load)
  using X = std::array<double, 4>;
  std::function<X(double, const X&)> f = [](double, const X& x) {
    const double i = x[0] / kLa, w1 = x[1] / kJm, tau = kKs * x[2], w2 = x[3] / kJL;
    return X{kV - kRa * i - kKm * w1, kKm * i - kBm * w1 - kN * tau, kN * w1 - w2, tau - kBL * w2};
  };
  // h = 1e-4 s: the eigenvalues of this ODE (computed offline) are -58, -38.4 and
  // -1.91 +- 14.9i 1/s, so |lambda h| < 0.006 and the RK4 global error ~ (lambda h)^4
  // ~ 1e-9 relative is far below the bound used below.
  const double step = run.request.solver.outputStep;
  const auto ref = rk4<4>(f, X{0, 0, 0, 0}, run.request.solver.tEnd, step, 10);
  ASSERT_EQ(ref.size(), t.size());
  double errWm = 0, errWl = 0, errI = 0;
  for (size_t k = 0; k < t.size(); ++k) {
    errWm = std::max(errWm, std::abs(wm[k] - ref[k][1] / kJm));
    errWl = std::max(errWl, std::abs(wl[k] - ref[k][3] / kJL));
    errI = std::max(errI, std::abs(cur[k] - ref[k][0] / kLa));
  }
  // Bound: 100*(rtol*scale + atol) per signal (see mass_spring_damper_test.cpp), scale the
  // largest |signal|; the RK4 reference error is negligible against it.
  const double bWm = 100.0 * (run.rtol() * maxAbs(wm) + run.atol());
  const double bWl = 100.0 * (run.rtol() * maxAbs(wl) + run.atol());
  const double bI = 100.0 * (run.rtol() * maxAbs(cur) + run.atol());
  expectErrorBelow("dc-motor motor speed vs RK4 [rad/s]", errWm, bWm);
  expectErrorBelow("dc-motor load speed vs RK4 [rad/s]", errWl, bWl);
  expectErrorBelow("dc-motor current vs RK4 [A]", errI, bI);

}

TEST(DcMotor, SteadyState) {
  // The lightly damped shaft mode (-1.91 +- 14.9i 1/s) rings for a few seconds: run to
  // 40 s, where it has decayed by e^{-76}, far below the solver error.
  const ExampleRun run = runExample("examples/dc-motor.bgm", {}, [](sim::RunRequest& r) {
    r.solver.tEnd = 40.0;
    r.solver.outputStep = 0.01;
  });
  expectCleanRun(run);
  // Steady state: V = Ra i + Km wm, Km i = (bm + N^2 bL) wm, wl = N wm, tau_s = bL wl.
  const double wSteady = kV / (kKm + kRa * (kBm + kN * kN * kBL) / kKm);
  const double iSteady = (kBm + kN * kN * kBL) * wSteady / kKm;
  const double errW = std::abs(run.final("motor_speed") - wSteady) / wSteady;
  const double errWl = std::abs(run.final("load_speed") - kN * wSteady) / (kN * wSteady);
  const double errI = std::abs(run.final("current") - iSteady) / iSteady;
  const double errTau = std::abs(run.final("shaft_torque") - kBL * kN * wSteady) / (kBL * kN * wSteady);
  // Bound: relative 100*rtol (solver error at a settled state) on each quantity.
  const double bound = 100.0 * run.rtol();
  expectErrorBelow("dc-motor steady motor speed rel error", errW, bound);
  expectErrorBelow("dc-motor steady load speed rel error", errWl, bound);
  expectErrorBelow("dc-motor steady current rel error", errI, bound);
  reportError("dc-motor steady shaft torque rel error", errTau, bound);
  EXPECT_LT(errTau, bound);
}

}  // namespace
}  // namespace ergon::examples_test
