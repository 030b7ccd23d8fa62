#include "ergon/dae/start_values.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>

namespace ergon::dae {

namespace {
// How far from zero [the unit of q] a position constraint may be at the start.
constexpr double kPositionTolerance = 1e-9;
}  // namespace

std::string transferStartValues(const BuiltModel& model, double t0, std::vector<double>& y0,
                                std::vector<double>& yp0) {
  const CompiledDae& dae = *model.dae;
  const int n = dae.size();
  const auto& ids = dae.differentialIds();
  const auto& unknowns = model.solvedSystem.unknowns;

  // The states made algebraic (with their given values) and the new states.
  std::vector<int> given, fresh;
  const auto& madeAlgebraic = model.indexReduction.statesMadeAlgebraic;
  std::vector<std::string> names;  // the solved unknowns', made once when there are any
  for (int i = 0; i < n && !madeAlgebraic.empty(); ++i)
    names.push_back(model.solvedSystem.nameOf(i));
  for (const auto& name : madeAlgebraic)
    for (int i = 0; i < n; ++i)
      if (names[static_cast<size_t>(i)] == name) given.push_back(i);
  for (int i = 0; i < n; ++i)
    if (ids[static_cast<size_t>(i)] != 0.0 && !unknowns[static_cast<size_t>(i)].fixedStart)
      fresh.push_back(i);
  // Position-level constraints are assembled here too: the algebraic positions are solved
  // from them, from the states' given values, before IDACalcIC sees the start.
  const bool assemble = !model.positionConstraints.empty();
  if ((given.empty() || fresh.empty()) && !assemble) return {};

  // Free: every algebraic y, the new states' y, every differential y'. Fixed: the given
  // states' y and the algebraic y' (which appear nowhere).
  std::vector<int> freeY, freeYp;
  for (int i = 0; i < n; ++i) {
    bool differential = ids[static_cast<size_t>(i)] != 0.0;
    if (!differential || !unknowns[static_cast<size_t>(i)].fixedStart) freeY.push_back(i);
    if (differential) freeYp.push_back(i);
  }
  const int m = static_cast<int>(freeY.size() + freeYp.size());
  const int rows = n + static_cast<int>(given.size());
  const double equationWeight = 1e6;  // constraints far above the soft start values

  auto ws = dae.makeWorkspace();
  const auto& pattern = dae.jacobianPattern();
  std::vector<double> r(static_cast<size_t>(n)), j0(static_cast<size_t>(pattern.nonZeros())),
      j1(static_cast<size_t>(pattern.nonZeros()));
  std::vector<int> columnY(static_cast<size_t>(n), -1), columnYp(static_cast<size_t>(n), -1);
  for (size_t k = 0; k < freeY.size(); ++k)
    columnY[static_cast<size_t>(freeY[k])] = static_cast<int>(k);
  for (size_t k = 0; k < freeYp.size(); ++k)
    columnYp[static_cast<size_t>(freeYp[k])] = static_cast<int>(freeY.size() + k);

  // Gauss-Newton: minimise |w F|^2 + |y_given - start|^2.
  double lastNorm = 0.0;
  for (int iteration = 0; iteration < 30; ++iteration) {
    dae.residual(*ws, t0, y0.data(), yp0.data(), r.data());
    dae.jacobian(*ws, t0, y0.data(), yp0.data(), 0.0, j0.data());  // dF/dy
    dae.jacobian(*ws, t0, y0.data(), yp0.data(), 1.0, j1.data());  // dF/dy + dF/dy'
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(rows, m);
    Eigen::VectorXd b(rows);
    for (int i = 0; i < n; ++i)
      b[i] = -equationWeight * r[static_cast<size_t>(i)];
    for (int c = 0; c < n; ++c)
      for (int k = pattern.columnStart[static_cast<size_t>(c)];
           k < pattern.columnStart[static_cast<size_t>(c) + 1]; ++k) {
        int row = pattern.rowIndex[static_cast<size_t>(k)];
        if (columnY[static_cast<size_t>(c)] >= 0)
          A(row, columnY[static_cast<size_t>(c)]) = equationWeight * j0[static_cast<size_t>(k)];
        if (columnYp[static_cast<size_t>(c)] >= 0)
          A(row, columnYp[static_cast<size_t>(c)]) =
              equationWeight * (j1[static_cast<size_t>(k)] - j0[static_cast<size_t>(k)]);
      }
    for (size_t g = 0; g < given.size(); ++g) {
      int i = given[g];
      A(n + static_cast<int>(g), columnY[static_cast<size_t>(i)]) = 1.0;
      b[n + static_cast<int>(g)] =
          unknowns[static_cast<size_t>(i)].start - y0[static_cast<size_t>(i)];
    }
    Eigen::VectorXd step = A.colPivHouseholderQr().solve(b);
    if (!step.allFinite()) return "the start values could not be carried over to the new states";
    for (size_t k = 0; k < freeY.size(); ++k)
      y0[static_cast<size_t>(freeY[k])] += step[static_cast<Eigen::Index>(k)];
    for (size_t k = 0; k < freeYp.size(); ++k)
      yp0[static_cast<size_t>(freeYp[k])] += step[static_cast<Eigen::Index>(freeY.size() + k)];
    lastNorm = step.norm();
    if (lastNorm <= 1e-13 * (1.0 + Eigen::Map<Eigen::VectorXd>(y0.data(), n).norm())) break;
  }

  // How far the given values could be met.
  double worst = 0.0;
  std::string worstName;
  for (int i : given) {
    double gap = std::fabs(y0[static_cast<size_t>(i)] - unknowns[static_cast<size_t>(i)].start);
    if (gap > worst) {
      worst = gap;
      worstName = names[static_cast<size_t>(i)];
    }
  }
  if (worst > 1e-9) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "the constraints do not allow the given start values: %s is %.6g off",
                  worstName.c_str(), worst);
    return text;
  }
  return {};
}

std::string positionConstraintGap(const BuiltModel& model, double t0, const std::vector<double>& y0,
                                  const std::vector<double>& yp0) {
  if (model.positionConstraints.empty()) return {};
  std::vector<expr::ExprPtr> residuals;
  for (const auto& c : model.positionConstraints)
    residuals.push_back(c.residual);
  OutputEvaluator evaluate(residuals, model.solvedSystem.tables);
  std::vector<double> value(residuals.size());
  evaluate.evaluate(t0, y0.data(), yp0.data(), value.data());
  // Met when every component is within the tolerance (a value that is not finite is not).
  bool met = true;
  for (double v : value)
    met = met && std::fabs(v) <= kPositionTolerance;
  if (met) return {};
  // The gap of each element at `value`: the length |q| of its residual vector (the components
  // of one rigid C) [the unit of q], in the order of the model's constraints.
  auto gapsOf = [&](const std::vector<double>& values) {
    std::vector<std::pair<std::string, double>> gaps;
    for (size_t k = 0; k < values.size(); ++k) {
      const std::string& element = model.positionConstraints[k].element;
      auto at = std::find_if(gaps.begin(), gaps.end(),
                             [&](const auto& gap) { return gap.first == element; });
      if (at == gaps.end()) at = gaps.insert(gaps.end(), {element, 0.0});
      at->second += values[k] * values[k];
    }
    for (auto& gap : gaps)
      gap.second = std::sqrt(gap.second);
    return gaps;
  };
  // The worst element after assembly (one not finite is the worst), and its gap at the
  // model's given start values (derivatives 0), before the assembly moved anything.
  const auto assembled = gapsOf(value);
  size_t worst = 0;
  for (size_t k = 1; k < assembled.size(); ++k)
    if (std::isfinite(assembled[worst].second) && !(assembled[k].second <= assembled[worst].second))
      worst = k;
  const std::vector<double> givenYp(model.dae->startValues().size(), 0.0);
  evaluate.evaluate(t0, model.dae->startValues().data(), givenYp.data(), value.data());
  const double given = gapsOf(value)[worst].second;
  char text[96];
  std::snprintf(text, sizeof text, "%.6g after assembly and %.6g at the given start values",
                assembled[worst].second, given);
  return "the start positions cannot meet the position constraint of element " +
         assembled[worst].first + ": its residual q is " + text +
         " (its length |q|; the states it depends on keep their given values)";
}

std::unique_ptr<BuiltModel> chooseStatesAtStart(const BuiltModel& model, double t0,
                                                std::vector<double>& y0, std::vector<double>& yp0,
                                                std::string& note) {
  if (!model.beforeIndexReduction) return nullptr;
  // The model's choice at the start, and the selection's there.
  const SelectionPoint point = selectionPoint(model.indexReduction, t0, y0.data(), yp0.data());
  if (selectionQuality(model.indexReduction, point) > kSingularChoice) return nullptr;
  const SelectionCheck check = checkSelection(model.indexReduction, point);
  if (check.bestDummies.empty() || check.best <= kSingularChoice) return nullptr;
  auto chosen = std::make_unique<BuiltModel>(withStateChoice(model, check.bestDummies));
  // The same start (every unknown and derivative) in the new choice's unknowns.
  y0.assign(chosen->solvedSystem.unknowns.size(), 0.0);
  yp0.assign(y0.size(), 0.0);
  fillFromPoint(chosen->indexReduction, point, y0.data(), yp0.data());
  char text[200];
  std::snprintf(text, sizeof text,
                "state selection: the states chosen by the build are singular at the assembled "
                "start (quality %.3g); chosen there instead (quality %.3g), dummy derivatives: ",
                check.current, check.best);
  note = text;
  const auto& dummies = chosen->indexReduction.dummyDerivatives;
  for (size_t k = 0; k < dummies.size(); ++k)
    note += (k ? ", " : "") + dummies[k];
  return chosen;
}

}  // namespace ergon::dae
