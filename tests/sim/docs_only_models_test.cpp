// Models written from docs/file-format.md alone (the element table, vector bonds, `pulse`,
// `step`, `ramp`, a modulated transformer fed by a signal block, nested definitions), each against
// an independent solution written here: the equations of motion derived by hand and integrated by
// RK4 with steps that land on every switching time.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "model_run.h"
#include "rk4.h"
#include "temp_dir.h"

namespace ergon::sim {
namespace {

// How far inside each RK4 step its first and last stages are evaluated [s]: the forces switch
// at step boundaries (pulses, steps), and each step must see its own side of the switch.
constexpr double kStageInset = 1e-12;

// A run of the model at `path` at its default tolerances (rtol 0) or at `rtol` with atol 1e-12.
test::ModelRun runAt(const std::string& path, double rtol) {
  return test::runModelFile(path, {}, [&](RunRequest& r) {
    if (rtol > 0.0) {
      r.solver.rtol = rtol;
      r.solver.atol = 1e-12;
    }
  });
}

// Two masses coupled by a lever whose ratio n(t) = 1 + 0.5 sin 2t comes from an expression
// block into an MTF; a force pulse F0 on mass 1 for 0.5 <= t < 1.5 s and a damper b on it.
// The lever makes the masses' velocities dependent (v2 = n v1: mass 2 in derivative
// causality), so by hand, with p2 = m2 v2 and e1 = n e2:
//   (m1 + n^2 m2) v1' = F(t) - b v1 - n n' m2 v1.
TEST(DocsOnlyModels, TwoMassesOnATimeVaryingLeverFollowTheirEquationOfMotion) {
  const test::TempDir dir;
  const std::string path = dir.file("lever.bgm");
  std::ofstream(path) << R"m({
  "format": "ergon-bgm", "version": 1, "name": "lever",
  "parameters": [{"name": "m1", "value": 2.0, "unit": "kg"}, {"name": "m2", "value": 0.5, "unit": "kg"},
                 {"name": "F0", "value": 3.0, "unit": "N"}, {"name": "b", "value": 0.7, "unit": "N*s/m"}],
  "elements": [
    {"id": "push", "kind": "Se", "e": "F0*pulse(0.5, 1.0)", "position": [0, 0]},
    {"id": "j1", "kind": "1", "position": [100, 0]},
    {"id": "mass1", "kind": "I", "I": "m1", "position": [100, 100]},
    {"id": "damp", "kind": "R", "R": "b", "position": [100, -100]},
    {"id": "ratio", "kind": "expr", "expr": "1 + 0.5*sin(2*t)", "position": [200, -100]},
    {"id": "lever", "kind": "MTF", "inputs": ["n"], "m": "n", "position": [200, 0]},
    {"id": "j2", "kind": "1", "position": [300, 0]},
    {"id": "mass2", "kind": "I", "I": "m2", "position": [300, 100]}
  ],
  "bonds": [{"from": "push", "to": "j1"}, {"from": "j1", "to": "mass1"}, {"from": "j1", "to": "damp"},
            {"from": "j1", "to": "lever.p1"}, {"from": "lever.p2", "to": "j2"}, {"from": "j2", "to": "mass2"}],
  "signals": [{"from": "ratio", "to": "lever.n"}],
  "outputs": [{"name": "v1", "expr": "mass1.f", "unit": "m/s"}, {"name": "v2", "expr": "mass2.f", "unit": "m/s"}],
  "run": {"t_end": 4.0, "step": 0.01}
})m";
  constexpr double kM1 = 2.0, kM2 = 0.5, kF0 = 3.0, kB = 0.7;
  auto n = [](double t) { return 1 + 0.5 * std::sin(2 * t); };
  const auto reference = test::rk4<1>(
      [&](double t, const std::array<double, 1>& y) -> std::array<double, 1> {
        const double force = (t >= 0.5 && t < 1.5) ? kF0 : 0.0;
        const double dn = std::cos(2 * t);
        return {(force - kB * y[0] - n(t) * dn * kM2 * y[0]) / (kM1 + n(t) * n(t) * kM2)};
      },
      {0.0}, 4.0, 0.01, 100, kStageInset);

  // At the model's default tolerances, and at tight ones (the error follows them down).
  for (const double rtol : {0.0, 1e-10}) {
    SCOPED_TRACE(rtol == 0.0 ? "default tolerances" : "rtol 1e-10, atol 1e-12");
    const test::ModelRun run = runAt(path, rtol);
    test::expectCleanRun(run);
    const auto t = run.column("t"), v1 = run.column("v1"), v2 = run.column("v2");
    ASSERT_EQ(t.size(), reference.size());
    double worst = 0.0, peak = 0.0;
    for (size_t k = 0; k < t.size(); ++k) {
      worst = std::max({worst, std::fabs(v1[k] - reference[k][0]),
                        std::fabs(v2[k] - n(t[k]) * reference[k][0])});
      peak = std::max(peak, std::fabs(reference[k][0]));
    }
    EXPECT_GT(peak, 0.9);  // the pulse moved the masses (0.967 m/s at its end)
    EXPECT_LT(worst, rtol == 0.0 ? 1e-6 : 1e-9) << "peak " << peak;
  }
}

// Two degrees of freedom on 2-vector bonds: a mass matrix M (an I with a matrix "I"), a spring
// written as a relation e = K q of a C, a scalar damper B on both components, and a force
// [step(1), -0.5 ramp(2)]: M x'' = F(t) - K x - B x'.
TEST(DocsOnlyModels, AVectorMassSpringDamperFollowsItsEquationOfMotion) {
  const test::TempDir dir;
  const std::string path = dir.file("vector.bgm");
  std::ofstream(path) << R"m({
  "format": "ergon-bgm", "version": 1, "name": "vector-msd",
  "parameters": [{"name": "M", "value": [[2.0, 0.3], [0.3, 1.0]], "unit": "kg"},
                 {"name": "K", "value": [[5.0, -1.0], [-1.0, 3.0]], "unit": "N/m"},
                 {"name": "B", "value": 0.2, "unit": "N*s/m"}],
  "elements": [
    {"id": "force", "kind": "Se", "dim": 2, "e": ["step(1)", "-0.5*ramp(2)"], "position": [0, 0]},
    {"id": "v", "kind": "1", "dim": 2, "position": [100, 0]},
    {"id": "mass", "kind": "I", "dim": 2, "I": "M", "position": [100, 100]},
    {"id": "spring", "kind": "C", "dim": 2, "e": "K*q", "position": [200, 0]},
    {"id": "damper", "kind": "R", "dim": 2, "R": "B", "position": [100, -100]}
  ],
  "bonds": [{"from": "force", "to": "v"}, {"from": "v", "to": "mass"}, {"from": "v", "to": "spring"},
            {"from": "v", "to": "damper"}],
  "outputs": [{"name": "x", "expr": "spring.q", "unit": "m"}, {"name": "p", "expr": "mass.p", "unit": "N*s"}],
  "run": {"t_end": 5.0, "step": 0.05}
})m";
  const double m[2][2] = {{2.0, 0.3}, {0.3, 1.0}}, k[2][2] = {{5.0, -1.0}, {-1.0, 3.0}};
  constexpr double kB = 0.2;
  const double det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
  const double inv[2][2] = {{m[1][1] / det, -m[0][1] / det}, {-m[1][0] / det, m[0][0] / det}};
  // State (x1, x2, p1, p2) with p = M x'.
  const auto reference = test::rk4<4>(
      [&](double t, const std::array<double, 4>& y) -> std::array<double, 4> {
        const double v[2] = {inv[0][0] * y[2] + inv[0][1] * y[3],
                             inv[1][0] * y[2] + inv[1][1] * y[3]};
        const double f[2] = {t >= 1 ? 1.0 : 0.0, -0.5 * std::max(t - 2, 0.0)};
        std::array<double, 4> dy{v[0], v[1], 0.0, 0.0};
        for (int i = 0; i < 2; ++i)
          dy[2 + i] = f[i] - k[i][0] * y[0] - k[i][1] * y[1] - kB * v[i];
        return dy;
      },
      {0.0, 0.0, 0.0, 0.0}, 5.0, 0.05, 500, kStageInset);

  for (const double rtol : {0.0, 1e-10}) {
    SCOPED_TRACE(rtol == 0.0 ? "default tolerances" : "rtol 1e-10, atol 1e-12");
    const test::ModelRun run = runAt(path, rtol);
    test::expectCleanRun(run);
    const std::vector<std::vector<double>> got = {run.column("x[1]"), run.column("x[2]"),
                                                  run.column("p[1]"), run.column("p[2]")};
    ASSERT_EQ(got[0].size(), reference.size());
    double worst = 0.0;
    for (size_t s = 0; s < reference.size(); ++s)
      for (size_t i = 0; i < 4; ++i)
        worst = std::max(worst, std::fabs(got[i][s] - reference[s][i]));
    EXPECT_GT(std::fabs(reference.back()[1]), 0.5);  // the ramp pushed x2 (-0.569 m at 5 s)
    EXPECT_LT(worst, rtol == 0.0 ? 1e-5 : 1e-8);
  }
}

// A network without states (docs: "Models without states run"): a sine source behind R1, and
// R2 beside a nonlinear conductance f = e/R3 + 1e-3 e^3; the node voltage u solves
// (U sin t - u)/R1 = u/R2 + u/R3 + 1e-3 u^3, found here by bisection.
TEST(DocsOnlyModels, AResistorNetworkWithoutStatesSolvesItsNodeEquation) {
  const test::TempDir dir;
  const std::string path = dir.file("divider.bgm");
  std::ofstream(path) << R"m({
  "format": "ergon-bgm", "version": 1, "name": "divider",
  "parameters": [{"name": "U", "value": 10.0, "unit": "V"}, {"name": "R1", "value": 100.0},
                 {"name": "R2", "value": 300.0}, {"name": "R3", "value": 600.0}],
  "elements": [
    {"id": "src", "kind": "Se", "e": "U*sin(t)", "position": [0, 0]},
    {"id": "s", "kind": "1", "position": [100, 0]},
    {"id": "r1", "kind": "R", "R": "R1", "position": [100, 100]},
    {"id": "p", "kind": "0", "position": [200, 0]},
    {"id": "r2", "kind": "R", "R": "R2", "position": [200, 100]},
    {"id": "r3", "kind": "R", "f": "e/R3 + 1e-3*e^3", "position": [300, 0]}
  ],
  "bonds": [{"from": "src", "to": "s"}, {"from": "s", "to": "r1"}, {"from": "s", "to": "p"},
            {"from": "p", "to": "r2"}, {"from": "p", "to": "r3"}],
  "outputs": [{"name": "u", "expr": "p.e", "unit": "V"}, {"name": "i", "expr": "r1.f", "unit": "A"}],
  "run": {"t_end": 6.0, "step": 0.1}
})m";
  const test::ModelRun run = test::runModelFile(path);
  test::expectCleanRun(run);
  constexpr double kU = 10.0, kR1 = 100.0, kR2 = 300.0, kR3 = 600.0;
  const auto t = run.column("t"), u = run.column("u"), i = run.column("i");
  ASSERT_EQ(t.size(), 61u);
  double worst = 0.0;
  for (size_t s = 0; s < t.size(); ++s) {
    const double source = kU * std::sin(t[s]);
    auto g = [&](double x) { return (source - x) / kR1 - x / kR2 - x / kR3 - 1e-3 * x * x * x; };
    double lo = -std::fabs(source) - 1, hi = std::fabs(source) + 1;  // g(lo) > 0 > g(hi)
    for (int it = 0; it < 200; ++it) {
      const double mid = (lo + hi) / 2;
      (g(mid) > 0 ? lo : hi) = mid;
    }
    const double node = (lo + hi) / 2;
    worst = std::max({worst, std::fabs(u[s] - node), std::fabs(i[s] - (source - node) / kR1)});
  }
  EXPECT_LT(worst, 1e-12);
}

// Components from docs/file-format.md ("Component instances"): a definition #Cell (a mass
// with a drag to the ground, and a spring to whatever its port "out" meets) used by a second
// definition #Pair of the same file, twice, with `set` values evaluated in #Pair's scope, and
// once more at the top; the wall is an Sf of 0 whose bond points against the inner one (both
// towards the port). By hand, with F_i = k_i q_i and v_i = p_i / m_i:
//   p_i' = F_(i-1) - F_i - b_i v_i (F_0 the force), q_i' = v_i - v_(i+1) (v_4 = 0).
TEST(DocsOnlyModels, NestedDefinitionsWithOverridesFollowTheChainsEquations) {
  const test::TempDir dir;
  const std::string path = dir.file("nested.bgm");
  std::ofstream(path) << R"m({
  "format": "ergon-bgm", "version": 1, "name": "nested-chain",
  "parameters": [{"name": "k0", "value": 3.0, "unit": "N/m"}, {"name": "F0", "value": 1.5, "unit": "N"}],
  "definitions": {
    "Cell": {
      "parameters": [{"name": "m", "value": 1.0, "unit": "kg"}, {"name": "k", "value": 2.0, "unit": "N/m"},
                     {"name": "b", "value": 0.3, "unit": "N*s/m"}],
      "elements": [
        {"id": "in", "kind": "port", "position": [0, 0]},
        {"id": "mj", "kind": "1", "position": [100, 0]},
        {"id": "mass", "kind": "I", "I": "m", "position": [100, 100]},
        {"id": "drag", "kind": "R", "R": "b", "position": [100, -100]},
        {"id": "s", "kind": "0", "position": [200, 0]},
        {"id": "spring", "kind": "C", "C": "1/k", "position": [200, 100]},
        {"id": "out", "kind": "port", "position": [300, 0]}
      ],
      "bonds": [{"from": "in", "to": "mj"}, {"from": "mj", "to": "mass"}, {"from": "mj", "to": "drag"},
                {"from": "mj", "to": "s"}, {"from": "s", "to": "spring"}, {"from": "s", "to": "out"}]
    },
    "Pair": {
      "parameters": [{"name": "kp", "value": 1.0, "unit": "N/m"}],
      "elements": [
        {"id": "in", "kind": "port", "position": [0, 0]},
        {"id": "a", "kind": "component", "ref": "#Cell", "set": {"m": 1.0, "k": "kp"}, "position": [100, 0]},
        {"id": "b", "kind": "component", "ref": "#Cell", "set": {"m": 2.0, "k": "kp/2", "b": 0.1}, "position": [200, 0]},
        {"id": "out", "kind": "port", "position": [300, 0]}
      ],
      "bonds": [{"from": "in", "to": "a.in"}, {"from": "a.out", "to": "b.in"}, {"from": "b.out", "to": "out"}]
    }
  },
  "elements": [
    {"id": "force", "kind": "Se", "e": "F0*step(0.2)", "position": [0, 0]},
    {"id": "pair", "kind": "component", "ref": "#Pair", "set": {"kp": "k0"}, "position": [100, 0]},
    {"id": "last", "kind": "component", "ref": "#Cell", "set": {"m": 0.5, "k": "2*k0"}, "position": [200, 0]},
    {"id": "wall", "kind": "Sf", "f": 0, "position": [300, 0]}
  ],
  "bonds": [{"from": "force", "to": "pair.in"}, {"from": "pair.out", "to": "last.in"}, {"from": "wall", "to": "last.out"}],
  "outputs": [{"name": "v1", "expr": "pair.a.mass.f"}, {"name": "v2", "expr": "pair.b.mass.f"}, {"name": "v3", "expr": "last.mass.f"},
              {"name": "x3", "expr": "last.spring.q"}],
  "run": {"t_end": 10.0, "step": 0.05}
})m";
  constexpr double kK0 = 3.0, kF0 = 1.5;
  const double m[3] = {1.0, 2.0, 0.5}, k[3] = {kK0, kK0 / 2, 2 * kK0}, b[3] = {0.3, 0.1, 0.3};
  // State (p1, p2, p3, q1, q2, q3).
  const auto reference = test::rk4<6>(
      [&](double t, const std::array<double, 6>& y) -> std::array<double, 6> {
        const double v[4] = {y[0] / m[0], y[1] / m[1], y[2] / m[2], 0.0};
        const double force[4] = {t >= 0.2 ? kF0 : 0.0, k[0] * y[3], k[1] * y[4], k[2] * y[5]};
        std::array<double, 6> dy{};
        for (int i = 0; i < 3; ++i) {
          dy[i] = force[i] - force[i + 1] - b[i] * v[i];
          dy[3 + i] = v[i] - v[i + 1];
        }
        return dy;
      },
      {0, 0, 0, 0, 0, 0}, 10.0, 0.05, 50, kStageInset);

  const test::ModelRun run = runAt(path, 1e-10);
  test::expectCleanRun(run);
  const std::vector<std::vector<double>> got = {run.column("v1"), run.column("v2"),
                                                run.column("v3"), run.column("x3")};
  ASSERT_EQ(got[0].size(), reference.size());
  double worst = 0.0;
  for (size_t s = 0; s < reference.size(); ++s) {
    const double expected[4] = {reference[s][0] / m[0], reference[s][1] / m[1],
                                reference[s][2] / m[2], reference[s][5]};
    for (size_t i = 0; i < 4; ++i)
      worst = std::max(worst, std::fabs(got[i][s] - expected[i]));
  }
  EXPECT_GT(reference.back()[5], 0.1);  // the last spring is stretched (0.122 m at 10 s)
  EXPECT_LT(worst, 1e-8);
}

}  // namespace
}  // namespace ergon::sim
