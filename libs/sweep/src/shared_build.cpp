// One build for many runs: the traced build, the check of a run's values against its guards,
// a run's model from the build, and the comparison of two models that verifies it.

#include "ergon/sweep/shared_build.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <unordered_set>
#include <utility>

#include "ergon/base/error.h"
#include "ergon/expr/discontinuities.h"
#include "ergon/expr/tape.h"

namespace ergon::sweep {

namespace ex = ergon::expr;

SharedBuild::SharedBuild(const std::string& file, const std::map<std::string, double>& overrides,
                         const std::vector<std::string>& names, const std::vector<double>& base,
                         const std::map<std::string, dae::ArrayParameter>& arrayOverrides)
    : trace_(std::make_unique<ex::RecipeTrace>(names)) {
  ERGON_ASSERT(names.size() == base.size());
  dae::BuildOptions options;
  options.overrides = overrides;
  options.arrayOverrides = arrayOverrides;
  for (size_t k = 0; k < names.size(); ++k)
    options.overrides[names[k]] = base[k];
  {
    ex::TraceScope scope(*trace_);
    base_ = dae::buildModel(file, options);
  }
  refused_ = trace_->escaped();
}

std::string SharedBuild::check(const std::vector<double>& values) const {
  if (!refused_.empty()) return refused_;
  return trace_->broken(trace_->evaluate(values));
}

// A run's model: what a run reads from a build, with the constants of the run's values; what
// follows from the equations (start guesses, switching points, the compiled tapes) made again
// from them, as the build makes it.
std::shared_ptr<const dae::BuiltModel> SharedBuild::modelFor(const std::vector<double>& values,
                                                             bool keepEquations) const {
  const std::vector<double> recipeValues = trace_->evaluate(values);
  ex::RecipeRewriter rewrite(*trace_, recipeValues);
  const dae::BuiltModel& b = base_;
  auto m = std::make_shared<dae::BuiltModel>();
  m->file = b.file;
  m->name = b.name;
  m->run = b.run;
  m->declaredOutputs = b.declaredOutputs;
  m->flat.externalCount = b.flat.externalCount;
  m->flat.parameters = b.flat.parameters;
  for (size_t k = 0; k < trace_->parameters().size(); ++k)
    m->flat.parameters[trace_->parameters()[k]] = values[k];
  m->outputNames = b.outputNames;
  for (const auto& e : b.outputExpressions)
    m->outputExpressions.push_back(rewrite(e));
  m->ipcBlocks = b.ipcBlocks;
  for (auto& block : m->ipcBlocks)
    for (auto& input : block.inputs)
      input = rewrite(input);
  m->constrainedStarts = b.constrainedStarts;
  for (auto& c : m->constrainedStarts) {
    c.value = rewrite(c.value);
    if (c.givenRecipe >= 0) c.given = recipeValues[static_cast<size_t>(c.givenRecipe)];
  }
  m->positionConstraints = b.positionConstraints;
  for (auto& c : m->positionConstraints)
    c.residual = rewrite(c.residual);
  m->events = b.events;
  for (auto& event : m->events) {
    event.rise = rewrite(event.rise);
    for (auto& reinit : event.reinit)
      reinit.second = rewrite(reinit.second);
  }
  m->indexReduced = b.indexReduced;
  m->indexReduction.statesMadeAlgebraic = b.indexReduction.statesMadeAlgebraic;
  // What a run that chooses its states anew reads (dynamic state selection): the levels of
  // the differentiated equations and the columns before index reduction, with the run's values.
  if (b.indexReduction.levels)
    m->indexReduction = dae::withRecipeValues(
        b.indexReduction, [&](const ex::ExprPtr& e) { return rewrite(e); }, recipeValues);
  if (b.beforeIndexReduction) {
    auto before = std::make_shared<dae::BuiltModel::BeforeIndexReduction>();
    for (const auto& e : b.beforeIndexReduction->outputs)
      before->outputs.push_back(rewrite(e));
    for (const auto& inputs : b.beforeIndexReduction->ipcInputs) {
      before->ipcInputs.emplace_back();
      for (const auto& e : inputs)
        before->ipcInputs.back().push_back(rewrite(e));
    }
    for (const auto& e : b.beforeIndexReduction->positionConstraints)
      before->positionConstraints.push_back(rewrite(e));
    m->beforeIndexReduction = std::move(before);
  }
  // The solved system: its unknowns as before the start guesses (the starts made from varied
  // parameters with the run's values), its equations rewritten.
  const dae::EquationSystem& before = b.indexReduced ? b.indexReduction.system : b.reduced.system;
  m->solvedSystem.unknowns = before.unknowns;
  for (dae::Unknown& u : m->solvedSystem.unknowns)
    if (u.startRecipe >= 0) u.start = recipeValues[static_cast<size_t>(u.startRecipe)];
  m->solvedSystem.names = b.solvedSystem.names;  // the names the unknowns' indices refer to
  m->solvedSystem.tables = b.solvedSystem.tables;
  m->solvedSystem.equations = b.solvedSystem.equations;
  std::vector<ex::ExprPtr> residuals;
  for (auto& eq : m->solvedSystem.equations) {
    eq.residual = rewrite(eq.residual);
    residuals.push_back(eq.residual);
  }
  m->switching = ex::findDiscontinuities(residuals, m->solvedSystem.tables, false);
  dae::guessStartValues(m->solvedSystem);
  // The compiled tapes: the base build's, their constant slots with recipes rewritten.
  m->dae = b.dae->withRecipeValues(recipeValues, m->solvedSystem.unknowns);
  m->listable = false;
  if (!keepEquations) m->solvedSystem.equations = std::vector<dae::Equation>();
  return m;
}

namespace {

// The same bits.
bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Two trees alike node for node, constants bit for bit (each pair of shared nodes once).
bool sameTree(const ex::ExprPtr& a, const ex::ExprPtr& b) {
  if (!a || !b) return !a && !b;
  std::vector<std::pair<const ex::Node*, const ex::Node*>> pending{{a.get(), b.get()}};
  std::set<std::pair<const ex::Node*, const ex::Node*>> seen;
  while (!pending.empty()) {
    const auto [x, y] = pending.back();
    pending.pop_back();
    if (x == y) continue;
    if (x->op != y->op || x->index != y->index || x->args.size() != y->args.size() ||
        x->name != y->name || x->symbolIndex != y->symbolIndex ||
        (x->op == ex::Op::Constant && !sameBits(x->value, y->value)))
      return false;
    for (size_t k = 0; k < x->args.size(); ++k)
      if (seen.insert({x->args[k].get(), y->args[k].get()}).second)
        pending.emplace_back(x->args[k].get(), y->args[k].get());
  }
  return true;
}

// The first of two lists of trees that differ ("" when none does).
std::string treesDiffer(const std::string& what, const std::vector<ex::ExprPtr>& a,
                        const std::vector<ex::ExprPtr>& b) {
  if (a.size() != b.size())
    return what + ": " + std::to_string(a.size()) + " against " + std::to_string(b.size());
  for (size_t k = 0; k < a.size(); ++k)
    if (!sameTree(a[k], b[k])) return what + " " + std::to_string(k + 1) + " differs";
  return "";
}

// The first of two tapes' differences: instruction counts, or a constant slot's bits.
std::string tapesDiffer(const std::string& what, const ex::Tape& a, const ex::Tape& b) {
  if (a.instructionCount() != b.instructionCount() || a.outputCount() != b.outputCount())
    return what + ": " + std::to_string(a.instructionCount()) + " instructions against " +
           std::to_string(b.instructionCount());
  const std::vector<double> ca = a.constants(), cb = b.constants();
  for (size_t k = 0; k < ca.size(); ++k)
    if (!sameBits(ca[k], cb[k]))
      return what + ": constant slot " + std::to_string(k + 1) + " differs";
  return "";
}

}  // namespace

std::string tapeDifference(const dae::CompiledDae& a, const dae::CompiledDae& b) {
  if (a.size() != b.size()) return "the compiled systems' sizes differ";
  std::string d = tapesDiffer("the residual tape", a.residualTape(), b.residualTape());
  if (d.empty()) d = tapesDiffer("the Jacobian tape", a.jacobianTape(), b.jacobianTape());
  if (d.empty()) d = tapesDiffer("the relations' tape", a.relationTape(), b.relationTape());
  if (d.empty() && a.relationCount() != b.relationCount()) d = "the held relations differ";
  if (!d.empty()) return d;
  for (size_t i = 0; i < a.startValues().size(); ++i)
    if (!sameBits(a.startValues()[i], b.startValues()[i]))
      return "the compiled start value " + std::to_string(i + 1) + " differs";
  return "";
}

std::string modelDifference(const dae::BuiltModel& a, const dae::BuiltModel& b) {
  if (a.outputNames != b.outputNames) return "the outputs' names differ";
  if (a.flat.externalCount != b.flat.externalCount) return "the ipc slots differ";
  if (a.indexReduced != b.indexReduced) return "one is index reduced, the other not";
  const auto& ua = a.solvedSystem.unknowns;
  const auto& ub = b.solvedSystem.unknowns;
  if (ua.size() != ub.size())
    return "solved unknowns: " + std::to_string(ua.size()) + " against " +
           std::to_string(ub.size());
  for (size_t i = 0; i < ua.size(); ++i) {
    const std::string name = a.solvedSystem.nameOf(static_cast<int>(i));
    if (name != b.solvedSystem.nameOf(static_cast<int>(i)) || ua[i].role != ub[i].role ||
        ua[i].fixedStart != ub[i].fixedStart || !sameBits(ua[i].start, ub[i].start))
      return "solved unknown " + name + " differs (or its start value)";
  }
  std::vector<ex::ExprPtr> ea, eb;
  for (const auto& eq : a.solvedSystem.equations)
    ea.push_back(eq.residual);
  for (const auto& eq : b.solvedSystem.equations)
    eb.push_back(eq.residual);
  std::string d = treesDiffer("solved equation", ea, eb);
  if (d.empty()) d = treesDiffer("output", a.outputExpressions, b.outputExpressions);
  if (d.empty() && a.ipcBlocks.size() != b.ipcBlocks.size()) d = "the ipc blocks differ";
  for (size_t k = 0; d.empty() && k < a.ipcBlocks.size(); ++k)
    d = treesDiffer("ipc input", a.ipcBlocks[k].inputs, b.ipcBlocks[k].inputs);
  if (!d.empty()) return d;
  if (a.constrainedStarts.size() != b.constrainedStarts.size())
    return "the constrained starts differ";
  for (size_t k = 0; k < a.constrainedStarts.size(); ++k)
    if (!sameBits(a.constrainedStarts[k].given, b.constrainedStarts[k].given) ||
        !sameTree(a.constrainedStarts[k].value, b.constrainedStarts[k].value))
      return "constrained start " + a.constrainedStarts[k].name + " differs";
  if (!a.beforeIndexReduction != !b.beforeIndexReduction)
    return "one can choose its states anew, the other not";
  if (a.beforeIndexReduction) {
    const auto& x = *a.beforeIndexReduction;
    const auto& y = *b.beforeIndexReduction;
    d = treesDiffer("output before index reduction", x.outputs, y.outputs);
    if (d.empty())
      d = treesDiffer("position constraint before index reduction", x.positionConstraints,
                      y.positionConstraints);
    if (!d.empty()) return d;
  }
  if (a.positionConstraints.size() != b.positionConstraints.size())
    return "the position constraints differ";
  for (size_t k = 0; k < a.positionConstraints.size(); ++k)
    if (!sameTree(a.positionConstraints[k].residual, b.positionConstraints[k].residual))
      return "the position constraint of " + a.positionConstraints[k].element + " differs";
  const auto& ta = a.switching.times;
  const auto& tb = b.switching.times;
  if (ta.size() != tb.size()) return "the time events differ";
  for (size_t k = 0; k < ta.size(); ++k)
    if (!sameBits(ta[k].t, tb[k].t) || ta[k].jump != tb[k].jump) return "a time event differs";
  d = treesDiffer("switching function", a.switching.roots, b.switching.roots);
  if (!d.empty()) return d;
  if (!a.dae || !b.dae) return a.dae || b.dae ? "one has no compiled system" : "";
  d = tapeDifference(*a.dae, *b.dae);
  if (!d.empty()) return d;
  if (a.events.size() != b.events.size()) return "the events differ";
  for (size_t k = 0; k < a.events.size(); ++k) {
    const auto& x = a.events[k];
    const auto& y = b.events[k];
    if (!sameTree(x.rise, y.rise) || x.reinit.size() != y.reinit.size())
      return "event " + x.when + " differs";
    for (size_t r = 0; r < x.reinit.size(); ++r)
      if (x.reinit[r].first != y.reinit[r].first ||
          !sameTree(x.reinit[r].second, y.reinit[r].second))
        return "event " + x.when + " differs";
  }
  return "";
}

// For each parameter: the run value nearest the middle of its range that is not 0 or +-1.
std::vector<double> baseValues(const std::vector<std::vector<double>>& runs) {
  std::vector<double> base;
  if (runs.empty()) return base;
  const size_t n = runs.front().size();
  for (size_t k = 0; k < n; ++k) {
    double lo = runs.front()[k], hi = lo;
    for (const auto& r : runs) {
      lo = std::min(lo, r[k]);
      hi = std::max(hi, r[k]);
    }
    const double middle = lo + (hi - lo) / 2;
    double best = middle, distance = std::numeric_limits<double>::infinity();
    for (const auto& r : runs) {
      const double v = r[k];
      if (v == 0.0 || std::fabs(v) == 1.0) continue;
      if (std::fabs(v - middle) < distance) {
        distance = std::fabs(v - middle);
        best = v;
      }
    }
    base.push_back(best);
  }
  return base;
}

}  // namespace ergon::sweep
