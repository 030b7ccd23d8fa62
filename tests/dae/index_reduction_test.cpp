// Index reduction by dummy derivatives: the Cartesian pendulum (index 3) against an
// independent RK4 integration, two rigidly coupled inertias and a flow source driving a
// mass with a damper (index 2) against their analytic solutions.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <map>

#include "ergon/base/error.h"
#include "ergon/dae/compiled_dae.h"
#include "ergon/dae/index_reduction.h"
#include "ergon/dae/structure.h"
#include "ergon/expr/evaluate.h"
#include "ergon/solver/ida_solver.h"
#include "test_models.h"

namespace ergon::dae::test {
namespace {

namespace ex = ergon::expr;

// The variable an unknown of `system` is a derivative of ("x" of der2(rod.x)) and the order
// (2), from the unknown's own parts.
std::pair<std::string, int> variableAndOrder(const EquationSystem& system, size_t i) {
  const Unknown& u = system.unknowns[i];
  return {std::string(system.names->variable(u.variable)), u.order};
}

// Crossing times of zero by a sampled signal s with derivative ds, each located by the root
// of the cubic Hermite interpolant on its interval (bisection).
std::vector<double> zeroCrossings(const std::vector<double>& t, const std::vector<double>& s,
                                  const std::vector<double>& ds) {
  std::vector<double> out;
  for (size_t i = 0; i + 1 < t.size(); ++i) {
    if ((s[i] < 0.0) == (s[i + 1] < 0.0)) continue;
    const double h = t[i + 1] - t[i];
    auto hermite = [&](double tau) {
      double h00 = 2 * tau * tau * tau - 3 * tau * tau + 1,
             h10 = tau * tau * tau - 2 * tau * tau + tau;
      double h01 = -2 * tau * tau * tau + 3 * tau * tau, h11 = tau * tau * tau - tau * tau;
      return h00 * s[i] + h10 * h * ds[i] + h01 * s[i + 1] + h11 * h * ds[i + 1];
    };
    double a = 0.0, b = 1.0;
    for (int k = 0; k < 100; ++k) {
      double m = 0.5 * (a + b);
      if ((hermite(a) < 0.0) == (hermite(m) < 0.0))
        a = m;
      else
        b = m;
    }
    out.push_back(t[i] + 0.5 * (a + b) * h);
  }
  return out;
}

// Period from successive zero crossings (two per period).
double periodFromCrossings(const std::vector<double>& crossings) {
  EXPECT_GE(crossings.size(), 3u);
  if (crossings.size() < 2) return 0.0;
  return 2.0 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

// Independent reference: RK4 on theta'' = -(g/L) sin(theta) from rest at theta0.
double rk4PendulumPeriod(double L, double g, double theta0, double tEnd, double h) {
  std::vector<double> t{0.0}, th{theta0}, om{0.0};
  double a = theta0, w = 0.0;
  auto f = [&](double x, double v, double& dx, double& dv) {
    dx = v;
    dv = -(g / L) * std::sin(x);
  };
  const int steps = static_cast<int>(std::lround(tEnd / h));
  for (int k = 1; k <= steps; ++k) {
    double k1x, k1v, k2x, k2v, k3x, k3v, k4x, k4v;
    f(a, w, k1x, k1v);
    f(a + 0.5 * h * k1x, w + 0.5 * h * k1v, k2x, k2v);
    f(a + 0.5 * h * k2x, w + 0.5 * h * k2v, k3x, k3v);
    f(a + h * k3x, w + h * k3v, k4x, k4v);
    a += h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    w += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    t.push_back(k * h);
    th.push_back(a);
    om.push_back(w);
  }
  return periodFromCrossings(zeroCrossings(t, th, om));
}

// Exact period 4 sqrt(L/g) K(sin(theta0/2)), K by the arithmetic-geometric mean.
double exactPendulumPeriod(double L, double g, double theta0) {
  double k = std::sin(theta0 / 2.0), a = 1.0, b = std::sqrt(1.0 - k * k);
  for (int i = 0; i < 40; ++i) {
    double an = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = an;
  }
  return 4.0 * std::sqrt(L / g) * M_PI / (2.0 * a);
}

// The pendulum x'' = -lambda x, y'' = -lambda y - g, x^2 + y^2 = L^2 in first-order
// Cartesian form (index 3): reduced to index 1 by dummy derivatives, compiled and integrated
// from a consistent start at rest at theta0 = 0.5 rad. The rod length holds to 1e-6 L over
// 5 s and the period agrees with an RK4 integration of theta'' = -(g/L) sin(theta).
TEST(IndexReduction, CartesianPendulumKeepsItsLengthAndPeriod) {
  const double L = 1.0, g = 9.81, theta0 = 0.5;
  EquationSystem sys = cartesianPendulum(L, g, theta0);
  StructureReport structure = analyseStructure(sys);
  ASSERT_EQ(structure.index, 3);
  IndexReduction red = reduceIndex(sys, structure);
  ASSERT_EQ(red.system.unknowns.size(), red.system.equations.size());
  StructureReport after = analyseStructure(red.system);
  EXPECT_TRUE(after.wellDetermined) << after.problem;
  EXPECT_LE(after.index, 1);
  EXPECT_FALSE(red.dummyDerivatives.empty());
  std::cout << "pendulum: " << red.system.unknowns.size() << " unknowns; dummy derivatives:";
  for (const auto& d : red.dummyDerivatives)
    std::cout << " " << d;
  std::cout << "\n";

  // Derivatives of every original unknown at rest at theta0 (theta' = 0, so every term
  // with a factor theta' vanishes): theta'' = a = -(g/L) sin(theta0), theta''' = 0.
  const double acc = -(g / L) * std::sin(theta0);
  std::map<std::pair<std::string, int>, double> at0 = {{{"x", 0}, L * std::sin(theta0)},
                                                       {{"x", 1}, 0.0},
                                                       {{"x", 2}, L * std::cos(theta0) * acc},
                                                       {{"x", 3}, 0.0},
                                                       {{"y", 0}, -L * std::cos(theta0)},
                                                       {{"y", 1}, 0.0},
                                                       {{"y", 2}, L * std::sin(theta0) * acc},
                                                       {{"y", 3}, 0.0},
                                                       {{"u", 0}, 0.0},
                                                       {{"u", 1}, L * std::cos(theta0) * acc},
                                                       {{"u", 2}, 0.0},
                                                       {{"v", 0}, 0.0},
                                                       {{"v", 1}, L * std::sin(theta0) * acc},
                                                       {{"v", 2}, 0.0},
                                                       {{"lambda", 0}, g * std::cos(theta0) / L},
                                                       {{"lambda", 1}, 0.0}};
  const size_t n = red.system.unknowns.size();
  std::vector<double> y0(n), yp0(n, 0.0);
  for (size_t i = 0; i < n; ++i) {
    auto [base, order] = variableAndOrder(red.system, i);
    auto value = at0.find({base, order});
    ASSERT_NE(value, at0.end()) << red.system.nameOf(static_cast<int>(i));
    y0[i] = value->second;
    auto rate = at0.find({base, order + 1});
    if (rate != at0.end()) yp0[i] = rate->second;
  }
  CompiledDae dae(red.system);
  for (size_t i = 0; i < n; ++i)
    if (dae.differentialIds()[i] != 0.0) {
      auto [base, order] = variableAndOrder(red.system, i);
      ASSERT_TRUE(at0.count({base, order + 1})) << red.system.nameOf(static_cast<int>(i));
    }
  // The start is consistent: every residual vanishes.
  auto ws = dae.makeWorkspace();
  std::vector<double> r(n);
  dae.residual(*ws, 0.0, y0.data(), yp0.data(), r.data());
  for (size_t i = 0; i < n; ++i)
    EXPECT_NEAR(r[i], 0.0, 1e-12) << "equation " << i;

  // x, y and u = x' of the original system from the reduced unknowns.
  OutputEvaluator outputs({red.valueOf[0], red.valueOf[1], red.valueOf[2]}, red.system.tables);
  std::vector<double> ts, xs, us;
  double worstLength = 0.0;
  std::vector<double> out(3);
  solver::SolverOptions options;
  options.tEnd = 5.0;
  options.outputStep = 0.01;
  options.rtol = 1e-10;
  options.atol = 1e-12;
  options.computeConsistentStart = false;
  solver::RunResult run =
      solver::integrate(dae, y0, yp0, options, [&](double t, const double* y, const double* yp) {
        outputs.evaluate(t, y, yp, out.data());
        ts.push_back(t);
        xs.push_back(out[0]);
        us.push_back(out[2]);
        worstLength = std::max(worstLength, std::fabs(std::hypot(out[0], out[1]) - L));
      });
  ASSERT_EQ(run.status, solver::RunStatus::Finished) << run.message;
  EXPECT_TRUE(run.warnings.empty()) << run.warnings.size() << " warnings";
  ASSERT_EQ(ts.size(), 501u);
  EXPECT_LT(worstLength, 1e-6 * L);

  double period = periodFromCrossings(zeroCrossings(ts, xs, us));
  double reference = rk4PendulumPeriod(L, g, theta0, 5.0, 1e-4);
  double exact = exactPendulumPeriod(L, g, theta0);
  std::cout << "pendulum: length error " << worstLength << ", period " << period
            << ", relative difference to RK4 " << std::fabs(period - reference) / reference
            << ", RK4 to exact " << std::fabs(reference - exact) / exact << "\n";
  EXPECT_NEAR(reference, exact, 1e-6 * exact);  // the reference itself
  EXPECT_NEAR(period, reference, 1e-4 * reference);
}

// Two inertias on one 1-junction (index 2), driven by a constant torque T with viscous
// friction b: (J1 + J2) w' = T - b w, and the torque on the second inertia is
// J2/(J1 + J2) of the net torque T - b w, exactly at every sample.
TEST(IndexReduction, RigidlyCoupledInertiasShareTheTorqueByTheirInertia) {
  const double T = 1.0, J1 = 0.5, J2 = 1.5, b = 0.2;
  BuiltModel model = buildInline(R"J(
    "parameters": [{"name": "T", "value": 1.0}, {"name": "J1", "value": 0.5}, {"name": "J2", "value": 1.5},
                   {"name": "b", "value": 0.2}],
    "elements": [{"id": "torque", "kind": "Se", "e": "T"}, {"id": "w", "kind": "1"},
                 {"id": "inertia1", "kind": "I", "I": "J1"}, {"id": "inertia2", "kind": "I", "I": "J2"},
                 {"id": "friction", "kind": "R", "R": "b"}],
    "bonds": [{"from": "torque", "to": "w"}, {"from": "w", "to": "inertia1"}, {"from": "w", "to": "inertia2"},
              {"from": "w", "to": "friction"}],
    "outputs": [{"name": "speed", "expr": "inertia1.f"}, {"name": "speed2", "expr": "inertia2.f"},
                {"name": "coupling", "expr": "inertia2.e"}, {"name": "drive", "expr": "inertia1.e"}])J");
  EXPECT_EQ(model.structure.index, 2);
  EXPECT_TRUE(model.indexReduced);
  EXPECT_FALSE(model.indexReduction.dummyDerivatives.empty());
  sim::SimulationResult r = runModel(model, 20.0, 0.01);
  expectCleanRun(r);
  auto t = column(r.table, "t"), w = column(r.table, "speed"), w2 = column(r.table, "speed2"),
       coupling = column(r.table, "coupling"), drive = column(r.table, "drive");
  ASSERT_EQ(t.size(), 2001u);
  double worstShare = 0.0, worstSpeed = 0.0;
  for (size_t i = 0; i < t.size(); ++i) {
    double net = T - b * w[i];
    worstShare = std::max(worstShare, std::fabs(coupling[i] - J2 / (J1 + J2) * net));
    EXPECT_NEAR(drive[i], J1 / (J1 + J2) * net, 1e-9) << t[i];
    EXPECT_NEAR(w2[i], w[i], 1e-12) << t[i];
    double exact = T / b * (1.0 - std::exp(-b * t[i] / (J1 + J2)));
    worstSpeed = std::max(worstSpeed, std::fabs(w[i] - exact));
  }
  std::cout << "rigid inertias: torque share error " << worstShare << ", speed error " << worstSpeed
            << "\n";
  EXPECT_LT(worstShare, 1e-9);
  EXPECT_LT(worstSpeed, 1e-7 * T / b);
}

// A flow source f(t) = 0.5 + sin(2t) driving a mass m and a damper b on one 1-junction
// (index 2: the mass's momentum is m f(t)). The source's effort is m f'(t) + b f(t).
TEST(IndexReduction, FlowSourceDrivingMassAndDamperNeedsEffortMfPrimePlusBf) {
  const double m = 2.0, b = 0.5;
  BuiltModel model = buildInline(R"J(
    "elements": [{"id": "src", "kind": "Sf", "f": "0.5 + sin(2*t)"}, {"id": "v", "kind": "1"},
                 {"id": "mass", "kind": "I", "I": 2.0}, {"id": "damper", "kind": "R", "R": 0.5}],
    "bonds": [{"from": "src", "to": "v"}, {"from": "v", "to": "mass"}, {"from": "v", "to": "damper"}],
    "outputs": [{"name": "effort", "expr": "src.e"}, {"name": "momentum", "expr": "mass.p"}])J");
  EXPECT_EQ(model.structure.index, 2);
  ASSERT_TRUE(model.indexReduced);
  // The mass's momentum is no state any more: its start (0) is replaced by m f(0).
  EXPECT_EQ(model.indexReduction.statesMadeAlgebraic, std::vector<std::string>{"mass.p"});
  sim::SimulationResult r = runModel(model, 10.0, 0.01);
  expectCleanRun(r);
  auto t = column(r.table, "t"), e = column(r.table, "effort"), p = column(r.table, "momentum");
  ASSERT_EQ(t.size(), 1001u);
  double worst = 0.0;
  for (size_t i = 0; i < t.size(); ++i) {
    double f = 0.5 + std::sin(2.0 * t[i]), fp = 2.0 * std::cos(2.0 * t[i]);
    double exact = m * fp + b * f;
    worst = std::max(worst, std::fabs(e[i] - exact) / std::max(std::fabs(exact), 1e-3));
    EXPECT_NEAR(p[i], m * f, 1e-9) << t[i];
  }
  std::cout << "flow source: largest relative error of the effort " << worst << "\n";
  EXPECT_LT(worst, 1e-7);
}

// Two flow sources into one 0-junction with a mass (index 2): the mass's flow is the sum
// sin t + cos t, so its momentum is m (sin t + cos t) and the common effort, which both
// sources feel, is m (cos t - sin t).
TEST(IndexReduction, TwoFlowSourcesIntoOneInertiaAddUp) {
  const double m = 1.5;
  BuiltModel model = buildInline(R"J(
    "elements": [{"id": "src1", "kind": "Sf", "f": "sin(t)"}, {"id": "src2", "kind": "Sf", "f": "cos(t)"},
                 {"id": "j", "kind": "0"}, {"id": "mass", "kind": "I", "I": 1.5}],
    "bonds": [{"from": "src1", "to": "j"}, {"from": "src2", "to": "j"}, {"from": "j", "to": "mass"}],
    "outputs": [{"name": "e1", "expr": "src1.e"}, {"name": "e2", "expr": "src2.e"},
                {"name": "momentum", "expr": "mass.p"}])J");
  EXPECT_EQ(model.structure.index, 2);
  ASSERT_TRUE(model.indexReduced);
  sim::SimulationResult r = runModel(model, 5.0, 0.05);
  expectCleanRun(r);
  auto t = column(r.table, "t"), e1 = column(r.table, "e1"), e2 = column(r.table, "e2"),
       p = column(r.table, "momentum");
  ASSERT_EQ(t.size(), 101u);
  for (size_t i = 0; i < t.size(); ++i) {
    double s = std::sin(t[i]), c = std::cos(t[i]);
    EXPECT_NEAR(p[i], m * (s + c), 1e-9) << t[i];
    EXPECT_NEAR(e1[i], m * (c - s), 1e-9) << t[i];
    EXPECT_NEAR(e2[i], m * (c - s), 1e-9) << t[i];
  }
}

// Vector bonds of dim 3: a matrix inertia J and a unit inertia rigidly coupled on one
// 1-junction under a constant torque T (index 2, three differentiated constraints): the
// common angular velocity is w = (J + 1)^-1 T t, the torque on the second one w'.
TEST(IndexReduction, CoupledMatrixInertiasAccelerateTogether) {
  BuiltModel model = buildInline(R"J(
    "parameters": [{"name": "J", "value": [[2.0, 0.5, 0.0], [0.5, 3.0, 0.2], [0.0, 0.2, 4.0]]}],
    "elements": [{"id": "torque", "kind": "Se", "dim": 3, "e": [1.0, 2.0, 3.0]},
                 {"id": "w", "kind": "1", "dim": 3},
                 {"id": "a", "kind": "I", "dim": 3, "I": "J"}, {"id": "b", "kind": "I", "dim": 3, "I": 1.0}],
    "bonds": [{"from": "torque", "to": "w"}, {"from": "w", "to": "a"}, {"from": "w", "to": "b"}],
    "outputs": [{"name": "w1", "expr": "a.f[1]"}, {"name": "w2", "expr": "a.f[2]"}, {"name": "w3", "expr": "a.f[3]"},
                {"name": "e1", "expr": "b.e[1]"}, {"name": "e2", "expr": "b.e[2]"}, {"name": "e3", "expr": "b.e[3]"}])J");
  EXPECT_EQ(model.structure.index, 2);
  ASSERT_TRUE(model.indexReduced);
  EXPECT_EQ(model.indexReduction.dummyDerivatives.size(), 3u);
  Eigen::Matrix3d J;
  J << 2.0, 0.5, 0.0, 0.5, 3.0, 0.2, 0.0, 0.2, 4.0;
  Eigen::Vector3d acceleration =
      (J + Eigen::Matrix3d::Identity()).inverse() * Eigen::Vector3d(1.0, 2.0, 3.0);
  sim::SimulationResult r = runModel(model, 2.0, 0.1);
  expectCleanRun(r);
  ASSERT_EQ(r.table.rows.size(), 21u);
  for (const auto& row : r.table.rows)
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(row[static_cast<size_t>(1 + k)], acceleration[k] * row[0], 1e-9)
          << "t " << row[0];
      EXPECT_NEAR(row[static_cast<size_t>(4 + k)], acceleration[k], 1e-9) << "t " << row[0];
    }
}

}  // namespace
}  // namespace ergon::dae::test
