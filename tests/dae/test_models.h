#pragma once
// Helpers shared by the dae tests: inline models from JSON text, simulation with the
// checks every run must pass, and lookups of unknowns and result columns by name.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "ergon/dae/flatten.h"
#include "ergon/dae/model_build.h"
#include "ergon/expr/builders.h"
#include "ergon/expr/evaluate.h"
#include "ergon/model/bgm_file.h"
#include "ergon/model/component_library.h"
#include "ergon/sim/simulation.h"

namespace ergon::dae::test {

/// A document from the JSON text of its body (everything but "format" and "version").
inline model::Component parseModel(const std::string& body) {
  return model::parseComponent("{\"format\": \"ergon-bgm\", \"version\": 1, " + body + "}",
                               "/tmp/x.bgm");
}

/// Flattens an inline model (no reduction, no structural check).
inline FlatModel flattenModel(const std::string& body, const FlattenOptions& options = {}) {
  model::ComponentLibrary library;
  return flatten(parseModel(body), "/tmp/x.bgm", library, options);
}

/// Builds an inline model through the whole pipeline.
inline BuiltModel buildInline(const std::string& body, const BuildOptions& options = {}) {
  return buildModel(parseModel(body), "/tmp/x.bgm", options);
}

/// The value of `e` (over the unknowns of `system`) at (t, y, yp).
inline double evaluateAt(const expr::ExprPtr& e, const EquationSystem& system, double t,
                         const std::vector<double>& y, const std::vector<double>& yp) {
  expr::EvalContext ctx;
  ctx.t = t;
  ctx.y = y.data();
  ctx.yp = yp.data();
  ctx.tables = &system.tables;
  return expr::evaluate(e, ctx);
}

/// Index of the unknown called `name`, -1 when there is none (for a system of trees and for a
/// flat system).
template <class System>
int unknownIndex(const System& system, const std::string& name) {
  for (size_t i = 0; i < system.unknowns.size(); ++i)
    if (system.nameOf(static_cast<int>(i)) == name) return static_cast<int>(i);
  return -1;
}

/// Index of a result column, -1 when there is none.
inline int columnIndex(const sim::ResultTable& table, const std::string& name) {
  for (size_t i = 0; i < table.columns.size(); ++i)
    if (table.columns[i] == name) return static_cast<int>(i);
  return -1;
}

/// Runs `model` from 0 to tEnd with samples every `step`; tolerances tight unless given.
/// Every successful run must finish without warnings: the caller checks with
/// expectCleanRun().
inline sim::SimulationResult runModel(const BuiltModel& model, double tEnd, double step,
                                      bool all = false, double rtol = 1e-10, double atol = 1e-12) {
  sim::RunRequest request = sim::defaultRequest(model);
  request.solver.tEnd = tEnd;
  request.solver.outputStep = step;
  request.solver.rtol = rtol;
  request.solver.atol = atol;
  request.allVariables = all;
  return sim::simulate(model, request);
}

/// The checks every run that should succeed must pass.
inline void expectCleanRun(const sim::SimulationResult& result) {
  EXPECT_EQ(result.run.status, solver::RunStatus::Finished) << result.run.message;
  EXPECT_TRUE(result.run.warnings.empty())
      << result.run.warnings.size()
      << " warnings, first: " << (result.run.warnings.empty() ? "" : result.run.warnings.front());
}

/// One column of a result table as a vector.
inline std::vector<double> column(const sim::ResultTable& table, const std::string& name) {
  int c = columnIndex(table, name);
  EXPECT_GE(c, 0) << "no column " << name;
  std::vector<double> out;
  if (c < 0) return out;
  for (const auto& row : table.rows)
    out.push_back(row[static_cast<size_t>(c)]);
  return out;
}

}  // namespace ergon::dae::test

namespace ergon::dae::test {

/// The mass-spring-damper of models/examples, inline (m = 1, k = 4, b = 0.4, F0 = 2).
inline const char* kMassSpringDamper = R"J(
  "name": "msd",
  "parameters": [{"name": "m", "value": 1.0}, {"name": "k", "value": 4.0},
                 {"name": "b", "value": 0.4}, {"name": "F0", "value": 2.0}],
  "elements": [{"id": "force", "kind": "Se", "e": "F0"}, {"id": "v", "kind": "1"},
               {"id": "mass", "kind": "I", "I": "m"}, {"id": "spring", "kind": "C", "C": "1/k"},
               {"id": "damper", "kind": "R", "R": "b"}],
  "bonds": [{"from": "force", "to": "v"}, {"from": "v", "to": "mass"},
            {"from": "v", "to": "spring"}, {"from": "v", "to": "damper"}],
  "outputs": [{"name": "x", "expr": "spring.q"}, {"name": "velocity", "expr": "mass.f"},
              {"name": "energy", "expr": "mass.p^2/(2*m) + spring.q^2*k/2"}],
  "run": {"t_end": 20.0, "step": 0.01, "rtol": 1e-08, "atol": 1e-10})J";

/// Analytic step response x(t) of m x'' + b x' + k x = F0 from rest (underdamped).
inline double msdPosition(double t, double m, double k, double b, double F0) {
  double wn = std::sqrt(k / m), zeta = b / (2.0 * std::sqrt(k * m));
  double wd = wn * std::sqrt(1.0 - zeta * zeta);
  return F0 / k *
         (1.0 - std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t)));
}

/// The pendulum in Cartesian coordinates (unit mass, rod length L, gravity g), index 3:
///   u' = -lambda x, v' = -lambda y - g, x' = u, y' = v, 0 = x^2 + y^2 - L^2.
/// Unknowns in the order x, y, u, v, lambda; start at rest at angle theta0 from the vertical.
inline EquationSystem cartesianPendulum(double L, double g, double theta0) {
  namespace ex = ergon::expr;
  EquationSystem s;
  s.addUnknown("rod", "x", UnknownRole::State, L * std::sin(theta0), true);
  s.addUnknown("rod", "y", UnknownRole::State, -L * std::cos(theta0), true);
  s.addUnknown("bob", "u", UnknownRole::State, 0.0, true);
  s.addUnknown("bob", "v", UnknownRole::State, 0.0, true);
  s.addUnknown("rod", "lambda", UnknownRole::Signal, g * std::cos(theta0) / L, false);
  auto x = ex::variable(0), y = ex::variable(1), u = ex::variable(2), v = ex::variable(3),
       lambda = ex::variable(4);
  s.equations = {
      {ex::add(ex::derivative(2), ex::mul(lambda, x)), "bob", "u' = -lambda x"},
      {ex::add(ex::add(ex::derivative(3), ex::mul(lambda, y)), ex::constant(g)), "bob",
       "v' = -lambda y - g"},
      {ex::sub(ex::derivative(0), u), "bob", "x' = u"},
      {ex::sub(ex::derivative(1), v), "bob", "y' = v"},
      {ex::sub(ex::add(ex::mul(x, x), ex::mul(y, y)), ex::constant(L * L)), "rod", "length"},
  };
  return s;
}

}  // namespace ergon::dae::test
