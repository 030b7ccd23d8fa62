#include "ergon/sim/simulation.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "ergon/expr/builders.h"

#include "ergon/base/file_io.h"
#include "ergon/dae/start_values.h"

namespace ergon::sim {

RunRequest defaultRequest(const dae::BuiltModel& model) {
  RunRequest r;
  const model::RunSettings& run = model.document.run;
  r.solver.tStart = 0.0;
  r.solver.tEnd = run.tEnd;
  r.solver.outputStep = run.step;
  r.solver.rtol = run.rtol;
  r.solver.atol = run.atol;
  if (run.maxStep) r.solver.maxStep = *run.maxStep;
  return r;
}

SimulationResult simulate(const dae::BuiltModel& model, const RunRequest& request,
                          const solver::ProgressCallback& progress) {
  SimulationResult result;
  const auto& names = request.allVariables ? model.allNames : model.outputNames;
  const std::vector<expr::ExprPtr> exprs =
      request.allVariables ? dae::allVariableExpressions(model) : model.outputExpressions;
  result.table.columns.push_back("t");
  result.table.columns.insert(result.table.columns.end(), names.begin(), names.end());

  // Each sample: evaluate the chosen expressions at the solution point.
  dae::OutputEvaluator evaluator(exprs, model.solvedSystem.tables);
  std::vector<double> values(static_cast<size_t>(evaluator.size()));
  auto sink = [&](double t, const double* y, const double* yp) {
    evaluator.evaluate(t, y, yp, values.data());
    std::vector<double> row;
    row.reserve(values.size() + 1);
    row.push_back(t);
    row.insert(row.end(), values.begin(), values.end());
    result.table.rows.push_back(std::move(row));
  };

  // States whose start the constraints fix (index reduction): compare with what was given.
  std::vector<int> fixedByConstraints;
  std::vector<expr::ExprPtr> fixedExprs;
  for (const auto& name : model.indexReduction.statesMadeAlgebraic) {
    auto it = std::find(model.allNames.begin(), model.allNames.end(), name);
    if (it == model.allNames.end()) continue;
    int i = static_cast<int>(it - model.allNames.begin());
    fixedByConstraints.push_back(i);
    fixedExprs.push_back(dae::solvedExpression(model, expr::variable(i)));
  }
  dae::OutputEvaluator startCheck(fixedExprs, model.solvedSystem.tables);
  std::vector<double> startValues(fixedExprs.size());
  bool firstSample = true;
  auto checkedSink = [&](double t, const double* y, const double* yp) {
    if (firstSample && !fixedExprs.empty()) {
      startCheck.evaluate(t, y, yp, startValues.data());
      std::string list;
      int count = 0;
      for (size_t k = 0; k < fixedExprs.size(); ++k) {
        double given = model.flat.system.unknowns[static_cast<size_t>(fixedByConstraints[k])].start;
        if (std::fabs(startValues[k] - given) > 1e-9 * std::max(1.0, std::fabs(given))) {
          char text[64];
          std::snprintf(text, sizeof text, " (given %.6g, consistent %.6g)", given, startValues[k]);
          if (count < 3) list += (count ? ", " : "") + model.allNames[static_cast<size_t>(fixedByConstraints[k])] + text;
          ++count;
        }
      }
      if (count > 0)
        result.notes.push_back("the constraints fix the start of " + std::to_string(count) +
                               (count == 1 ? " state" : " states") + " differently from the model: " + list +
                               (count > 3 ? ", and " + std::to_string(count - 3) + " more (ergon check lists them)" : ""));
    }
    firstSample = false;
    sink(t, y, yp);
  };

  // Start values: the model's, carried over to states that index reduction introduced.
  std::vector<double> y0 = model.dae->startValues();
  std::vector<double> yp0(y0.size(), 0.0);
  std::string transferNote = dae::transferStartValues(model, request.solver.tStart, y0, yp0);
  if (!transferNote.empty()) result.notes.push_back(transferNote);
  auto start = std::chrono::steady_clock::now();
  result.run = solver::integrate(*model.dae, y0, yp0, request.solver, checkedSink, progress);
  result.solveSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

std::string toCsv(const ResultTable& table) {
  std::string out;
  for (size_t i = 0; i < table.columns.size(); ++i) out += (i ? "," : "") + table.columns[i];
  out += "\n";
  char buffer[40];
  for (const auto& row : table.rows) {
    for (size_t i = 0; i < row.size(); ++i) {
      if (i) out += ",";
      if (std::isfinite(row[i])) {
        // Shortest text that reads back exactly.
        auto result = std::to_chars(buffer, buffer + sizeof buffer, row[i]);
        out.append(buffer, result.ptr);
      } else {
        out += std::isnan(row[i]) ? "nan" : (row[i] > 0 ? "inf" : "-inf");
      }
    }
    out += "\n";
  }
  return out;
}

void writeCsv(const ResultTable& table, const std::string& path) {
  writeFileAtomically(path, toCsv(table));
}

}  // namespace ergon::sim
