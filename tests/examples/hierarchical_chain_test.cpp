// models/examples/hierarchical-chain.bgm: three instances of the library component
// mechanics1d/mass-spring-cell, against an independent RK4 integration of the same 3-mass
// ODE and the static equilibrium deflections F/k_i.

#include <cmath>

#include "example_helpers.h"

namespace ergon::examples_test {
namespace {

// The force and the per-instance overrides ("set") of the model file [SI units].
constexpr double kF = 1.0;
constexpr std::array<double, 3> kMass = {1.0, 2.0, 1.5};
constexpr std::array<double, 3> kStiff = {10.0, 20.0, 15.0};
constexpr std::array<double, 3> kDamp = {4.0, 6.0, 5.0};

TEST(HierarchicalChain, EquationCountsAndOverrides) {
  const auto model = dae::buildModel(modelPath("examples/hierarchical-chain.bgm"));
  // Before reduction: each cell has 7 bonds (left->vm, vm->mass, vm->force, force->rel,
  // rel->spring, rel->damper, force->right) and the top 4 (force->cell1, cell1->cell2,
  // cell2->cell3, cell3->wall): 25 bonds -> 50 port variables + 6 states (3 masses,
  // 3 springs) = 56 unknowns. Equations per cell: 2 ports x 2 (equal effort, flow sum),
  // three 3-bond junctions x 3, I 2, C 2, R 1 = 18; 3 x 18 + Se 1 + Sf 1 = 56.
  // After reduction (algebraic unknowns linear with a constant coefficient are substituted
  // when their definition has at most 24 nodes and no derivative; the linear combinations
  // that substitution makes are folded, so the force variables along the chain stay small
  // enough to be substituted too): the 6 states alone, 6 x 6, an ODE (reduced index 0).
  expectCounts(model, {56, 56, 6, 6});
  int algebraic = 0;
  for (const auto& u : model.reduced.system.unknowns)
    algebraic += u.role != dae::UnknownRole::State;
  EXPECT_EQ(algebraic, 0);
  expectIndex(model, 1, 0);
  // The overrides reach each instance.
  for (int i = 0; i < 3; ++i) {
    const std::string cell = "cell" + std::to_string(i + 1) + ".";
    EXPECT_EQ(model.flat.parameters.at(cell + "m"), kMass[static_cast<size_t>(i)]);
    EXPECT_EQ(model.flat.parameters.at(cell + "k"), kStiff[static_cast<size_t>(i)]);
    EXPECT_EQ(model.flat.parameters.at(cell + "b"), kDamp[static_cast<size_t>(i)]);
  }
}

TEST(HierarchicalChain, MatchesRk4AndStaticDeflection) {
  const ExampleRun run = runExample("examples/hierarchical-chain.bgm");
  expectCleanRun(run);
  const auto t = run.column("t");
  const std::array<std::vector<double>, 3> x = {run.column("x1"), run.column("x2"),
                                                run.column("x3")};
  const std::array<std::vector<double>, 3> v = {run.column("v1"), run.column("v2"),
                                                run.column("v3")};

  // Reference ODE, states (p1, p2, p3, q1, q2, q3), q_i the compression of spring i:
  //   v_i = p_i/m_i, v_4 = 0 (wall); F_i = k_i q_i + b_i (v_i - v_{i+1});
  //   p1' = F - F_1, p2' = F_1 - F_2, p3' = F_2 - F_3, q_i' = v_i - v_{i+1}.
  using X = std::array<double, 6>;
  std::function<X(double, const X&)> f = [](double, const X& s) {
    std::array<double, 4> vel{s[0] / kMass[0], s[1] / kMass[1], s[2] / kMass[2], 0.0};
    std::array<double, 3> force{};
    for (size_t i = 0; i < 3; ++i)
      force[i] = kStiff[i] * s[3 + i] + kDamp[i] * (vel[i] - vel[i + 1]);
    return X{kF - force[0],   force[0] - force[1], force[1] - force[2],
             vel[0] - vel[1], vel[1] - vel[2],     vel[2] - vel[3]};
  };
  // RK4 with h = 1 ms: the eigenvalues of this ODE (computed offline) are -5.10 +- 2.31i,
  // -2.69 +- 2.64i and -0.37 +- 1.45i 1/s, so |lambda h| < 0.006 and the RK4 global error
  // ~ (lambda h)^4 ~ 1e-9 relative is negligible against the bound below.
  const auto ref = rk4<6>(f, X{}, run.request.solver.tEnd, run.request.solver.outputStep, 10);
  ASSERT_EQ(ref.size(), t.size());
  double errX = 0.0, errV = 0.0, scaleX = 0.0, scaleV = 0.0;
  for (size_t k = 0; k < t.size(); ++k) {
    const double x3 = ref[k][5], x2 = ref[k][4] + x3, x1 = ref[k][3] + x2;
    const std::array<double, 3> xr = {x1, x2, x3};
    for (size_t i = 0; i < 3; ++i) {
      errX = std::max(errX, std::abs(x[i][k] - xr[i]));
      errV = std::max(errV, std::abs(v[i][k] - ref[k][i] / kMass[i]));
      scaleX = std::max(scaleX, std::abs(xr[i]));
      scaleV = std::max(scaleV, std::abs(ref[k][i] / kMass[i]));
    }
  }
  // Bound: 100*(rtol*scale + atol), scale the largest displacement (velocity).
  const double bX = 100.0 * (run.rtol() * scaleX + run.atol());
  const double bV = 100.0 * (run.rtol() * scaleV + run.atol());
  expectErrorBelow("hierarchical-chain positions vs RK4 [m]", errX, bX);
  expectErrorBelow("hierarchical-chain velocities vs RK4 [m/s]", errV, bV);

  // Static equilibrium at the end of the damped run: every spring carries F, so spring i
  // is compressed by F/k_i; x3 = F/k3, x2 = x3 + F/k2, x1 = x2 + F/k1; the wall takes F.
  const double d3 = kF / kStiff[2], d2 = kF / kStiff[1], d1 = kF / kStiff[0];
  const std::array<double, 3> xs = {d1 + d2 + d3, d2 + d3, d3};
  double errStatic = 0.0;
  for (size_t i = 0; i < 3; ++i)
    errStatic = std::max(errStatic, std::abs(x[i].back() - xs[i]));
  // Bound: 100*(rtol*x1 + atol); the slowest mode decays as e^{-0.37 t}, so after 60 s
  // the transient is e^{-22} ~ 3e-10 of the initial offset (~1e-10 m), far below it.
  const double bStatic = 100.0 * (run.rtol() * xs[0] + run.atol());
  reportError("hierarchical-chain static deflection error [m]", errStatic, bStatic);
  EXPECT_LT(errStatic, bStatic);
  EXPECT_NEAR(run.final("wall_force"), kF, 100.0 * run.rtol() * kF);
}

}  // namespace
}  // namespace ergon::examples_test
