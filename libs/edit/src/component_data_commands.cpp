#include "component_data_commands.h"

#include <cmath>
#include <set>

#include "document_checks.h"

namespace ergon::edit {

namespace {

// A list's names are identifiers, each used once.
template <typename T>
void checkNames(const std::vector<T>& items, const ComponentPath& path, const char* what) {
  std::set<std::string> seen;
  for (const auto& item : items) {
    if (!model::isIdentifier(item.name))
      failAt(path, "", std::string(what) + " name \"" + item.name + "\" is not an identifier");
    if (!seen.insert(item.name).second)
      failAt(path, "", std::string(what) + " \"" + item.name + "\" is declared twice");
  }
}

}  // namespace

void checkParameters(const std::vector<model::Parameter>& parameters, const ComponentPath& path) {
  checkNames(parameters, path, "parameter");
  for (const auto& p : parameters)
    if (!isPropertyValue(p.value))
      failAt(path, "",
             "parameter \"" + p.name +
                 "\" needs a value: a number, an expression or an array of them");
}

void checkOutputs(const std::vector<model::Output>& outputs, const ComponentPath& path) {
  checkNames(outputs, path, "output");
  for (const auto& o : outputs)
    if (o.expr.empty()) failAt(path, "", "output \"" + o.name + "\" needs an expression");
}

void checkPlots(const std::vector<model::PlotSpec>& plots, const ComponentPath& path) {
  checkNames(plots, path, "plot");
  for (const auto& plot : plots) {
    if (plot.series.empty()) failAt(path, "", "plot \"" + plot.name + "\" needs a series");
    for (const auto& series : plot.series)
      if (series.y.empty() || series.x.empty())
        failAt(path, "", "plot \"" + plot.name + "\": a series needs its columns x and y");
  }
}

void checkRunSettings(const model::RunSettings& run, const ComponentPath& path) {
  auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (!positive(run.tEnd) || !positive(run.step) || !positive(run.rtol) || !positive(run.atol) ||
      (run.maxStep && !positive(*run.maxStep)))
    failAt(path, "", "run settings: end time, step, tolerances and maximum step must be positive");
}

}  // namespace ergon::edit
