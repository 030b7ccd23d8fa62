#include "ergon/dae/model_build.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <tuple>
#include <unordered_map>
#include <utility>

#include "element_laws.h"
#include "ergon/base/error.h"
#include "ergon/expr/builders.h"
#include "ergon/expr/differentiate.h"
#include "ergon/expr/discontinuities.h"
#include "ergon/expr/evaluate.h"
#include "ergon/expr/graph_rewrite.h"
#include "ergon/expr/recipe_trace.h"
#include "ergon/expr/resolve.h"
#include "ergon/model/bgm_file.h"
#include "solved_events.h"

namespace ergon::dae {

namespace ex = ergon::expr;

namespace {

// A system's residuals as the start guesses read them: trees or nodes of an arena.
struct TreeResiduals {
  const EquationSystem& system;
  size_t size() const { return system.equations.size(); }
  template <class Visit>
  void forEachLeaf(size_t e, Visit&& visit) const {
    ex::forEachNode(system.equations[e].residual,
                    [&](const ex::Node& node) { visit(node.op, node.index); });
  }
  ex::LinearDependence dependence(size_t e, int v) const {
    return ex::linearDependence(system.equations[e].residual, v, false);
  }
  double value(size_t e, const ex::EvalContext& ctx) const {
    return ex::evaluate(system.equations[e].residual, ctx);
  }
};
struct ArenaResiduals {
  const FlatSystem& system;
  size_t size() const { return system.equations.size(); }
  template <class Visit>
  void forEachLeaf(size_t e, Visit&& visit) const {
    const ex::Graph& g = *system.graph;
    ex::forEachUse(g, system.equations[e].residual,
                   [&](ex::NodeId id) { visit(g.op(id), g.index(id)); });
  }
  ex::LinearDependence dependence(size_t e, int v) const {
    return ex::linearDependence(*system.graph, system.equations[e].residual, v, false);
  }
  double value(size_t e, const ex::EvalContext& ctx) const {
    return ex::evaluate(*system.graph, system.equations[e].residual, ctx);
  }
};

// Better start guesses for signal-block outputs than 0: every equation that is linear with a
// constant coefficient in an algebraic unknown without a given start value defines it from
// the others; a few sweeps of these definitions (derivatives taken as 0) give, for example,
// rotation matrices computed from their quaternions, so the solver's first iteration matrix
// is not singular for want of a sensible point. IDACalcIC still makes the start consistent.
template <class Residuals>
void guessStarts(std::vector<Unknown>& unknowns, const ex::Tables& tables,
                 const Residuals& residuals) {
  const int n = static_cast<int>(unknowns.size());
  std::vector<double> y(static_cast<size_t>(n)), yp(static_cast<size_t>(n), 0.0);
  for (int i = 0; i < n; ++i)
    y[static_cast<size_t>(i)] = unknowns[static_cast<size_t>(i)].start;

  // One defined unknown per equation, each unknown defined once.
  struct Definition {
    size_t equation;
    int unknown;
    double coefficient;
  };
  std::vector<Definition> definitions;
  std::vector<bool> taken(static_cast<size_t>(n), false);
  std::vector<int> vars;
  for (size_t e = 0; e < residuals.size(); ++e) {
    vars.clear();
    residuals.forEachLeaf(e, [&](ex::Op op, int index) {
      if (op == ex::Op::Variable) vars.push_back(index);
    });
    for (int v : vars) {
      const Unknown& u = unknowns[static_cast<size_t>(v)];
      if (taken[static_cast<size_t>(v)] || u.fixedStart || u.role != UnknownRole::Signal) continue;
      ex::LinearDependence lin = residuals.dependence(e, v);
      if (!lin.contains || !lin.linear || lin.coefficient == 0.0) continue;
      taken[static_cast<size_t>(v)] = true;
      definitions.push_back({e, v, lin.coefficient});
      break;
    }
  }

  // Sweeps: v <- v - F(y) / coefficient (exact for an equation linear in v).
  ex::EvalContext ctx;
  ctx.y = y.data();
  ctx.yp = yp.data();
  ctx.tables = &tables;
  for (int sweep = 0; sweep < 8; ++sweep) {
    bool changed = false;
    for (const auto& d : definitions) {
      double r = residuals.value(d.equation, ctx);
      double next = y[static_cast<size_t>(d.unknown)] - r / d.coefficient;
      if (!std::isfinite(next)) continue;
      if (next != y[static_cast<size_t>(d.unknown)]) changed = true;
      y[static_cast<size_t>(d.unknown)] = next;
    }
    if (!changed) break;
  }
  for (const auto& d : definitions)
    unknowns[static_cast<size_t>(d.unknown)].start = y[static_cast<size_t>(d.unknown)];
}

}  // namespace

// The residuals' nodes of a system in an arena.
static std::vector<ex::NodeId> residualsOf(const FlatSystem& system) {
  std::vector<ex::NodeId> out;
  out.reserve(system.equations.size());
  for (const auto& eq : system.equations)
    out.push_back(eq.residual);
  return out;
}

void guessStartValues(EquationSystem& system) {
  guessStarts(system.unknowns, system.tables, TreeResiduals{system});
}

void guessStartValues(FlatSystem& system) {
  guessStarts(system.unknowns, system.tables, ArenaResiduals{system});
}

std::vector<ex::ExprPtr> reducedExpressions(const BuiltModel& b,
                                            const std::vector<ex::ExprPtr>& exprs) {
  ERGON_ASSERT(b.listable);  // not when built without keepForListings
  // The eliminated unknowns the expressions use, resolved together (one memo) ...
  std::vector<int> used;
  for (const auto& e : exprs)
    ex::forEachNode(e, [&](const ex::Node& leaf) {
      if (leaf.op == ex::Op::Variable) used.push_back(leaf.index);
    });
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  const std::vector<ex::ExprPtr> values = b.reduced.valuesOf(used);
  auto valueOf = [&](int v) -> const ex::ExprPtr& {
    return values[static_cast<size_t>(std::lower_bound(used.begin(), used.end(), v) -
                                      used.begin())];
  };
  // ... and the original unknowns replaced by reduced ones (eliminated ones through their
  // definitions).
  std::vector<ex::ExprPtr> out;
  out.reserve(exprs.size());
  for (const auto& e : exprs)
    out.push_back(ex::substitute(e, [&](const ex::Node& leaf) -> ex::ExprPtr {
      if (leaf.op == ex::Op::Variable) return valueOf(leaf.index);
      if (leaf.op == ex::Op::Derivative) {
        int r = b.reduced.reducedIndex[static_cast<size_t>(leaf.index)];
        if (r < 0) throw InternalError("derivative of an eliminated unknown");
        return ex::derivative(r);
      }
      return nullptr;
    }));
  return out;
}

std::vector<ex::ExprPtr> solvedExpressions(const BuiltModel& b,
                                           const std::vector<ex::ExprPtr>& exprs) {
  std::vector<ex::ExprPtr> out = reducedExpressions(b, exprs);
  // Reduced unknowns to those of the index-reduced system.
  if (b.indexReduced)
    for (auto& e : out)
      e = overIndexReduction(b.indexReduction, e);
  return out;
}

ex::ExprPtr solvedExpression(const BuiltModel& b, const ex::ExprPtr& e) {
  return solvedExpressions(b, {e}).front();
}

std::vector<ex::ExprPtr> allVariableExpressions(const BuiltModel& b) {
  std::vector<ex::ExprPtr> leaves;
  leaves.reserve(b.flat.system.unknowns.size());
  ex::LeafCache cache;
  for (size_t i = 0; i < b.flat.system.unknowns.size(); ++i)
    leaves.push_back(cache.variable(static_cast<int>(i)));
  return solvedExpressions(b, leaves);
}

std::vector<std::string> allVariableNames(const BuiltModel& b) {
  ERGON_ASSERT(b.listable);  // not when built without keepForListings
  std::vector<std::string> names;
  names.reserve(b.flat.system.unknowns.size());
  for (size_t i = 0; i < b.flat.system.unknowns.size(); ++i)
    names.push_back(b.flat.system.nameOf(static_cast<int>(i)));
  return names;
}

// For a model built only to run: frees what a run does not read (see
// BuildOptions::keepForListings) but the solved system's equations, which compiling needs.
// What stays: the outputs and ipc blocks over the solved unknowns, the solved unknowns and
// tables, the external slots, the constrained starts and the names of the states index
// reduction made algebraic (the start values need them).
static void releaseListingData(BuiltModel& model) {
  const int externalCount = model.flat.externalCount;
  model.flat = FlatModel();
  model.flat.externalCount = externalCount;
  model.reduced = ReducedSystem();
  model.structure = StructureReport();
  model.reducedStructure = StructureReport();
  model.causality = CausalityReport();
  // What is kept of the index reduction: the start values and the state selection need it.
  IndexReduction kept;
  kept.statesMadeAlgebraic = std::move(model.indexReduction.statesMadeAlgebraic);
  kept.slots = std::move(model.indexReduction.slots);
  kept.dummies = std::move(model.indexReduction.dummies);
  kept.levels = std::move(model.indexReduction.levels);
  model.indexReduction = std::move(kept);
  model.listable = false;
}

BuiltModel buildModel(const std::string& file, const BuildOptions& options) {
  auto start = std::chrono::steady_clock::now();
  BuiltModel built = buildModel(model::loadComponentFile(file), file, options);
  built.buildSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return built;
}

BuiltModel buildModel(model::Component document, const std::string& file,
                      const BuildOptions& options) {
  auto start = std::chrono::steady_clock::now();
  BuiltModel b;
  auto phaseStart = start;
  auto phase = [&](const char* name) {
    auto now = std::chrono::steady_clock::now();
    b.phaseSeconds.emplace_back(name, std::chrono::duration<double>(now - phaseStart).count());
    phaseStart = now;
  };
  b.file = file;
  b.name = document.name;
  b.run = document.run;
  b.declaredOutputs = document.outputs;

  // Flatten; the document and the definitions it referred to are freed once flattened.
  {
    model::ComponentLibrary library(options.libraryDirs);
    library.addDocument(file, document);  // its definitions see each other
    FlattenOptions flattenOptions;
    flattenOptions.overrides = options.overrides;
    flattenOptions.arrayOverrides = options.arrayOverrides;
    b.flat = flatten(std::move(document), file, library, flattenOptions);
  }
  document = model::Component();
  // The flat bond graph serves causality only, which a model built only to run does not
  // assign: the reduction reuses its memory.
  if (!options.keepForListings) b.flat.graph = FlatGraph();
  phase("flatten");

  // The full system's structure first (the reduction then adds to the arena it reads), and
  // causality on the flat bond graph on a second thread while the reduction runs here. A
  // model built only to run frees the causality report unread (it is a diagnostic of
  // listings: ergon check, the editor), so it is not computed: neither the second core's
  // time nor the second thread's heap arena.
  b.structure = analyseStructure(b.flat.system);
  phase("structure");
  std::future<CausalityReport> causality;
  if (options.keepForListings)
    causality = std::async(std::launch::async, [&b] { return assignCausality(b.flat.graph); });
  // A model built only to run keeps its reduced residuals in the arena (no trees) unless
  // index reduction, which works on trees, asks for them below.
  ReductionOptions reduction;
  reduction.treeResiduals = options.keepForListings;
  try {
    b.reduced = reduce(b.flat.system, reduction);
  } catch (const InputError& e) {
    if (causality.valid()) causality.wait();
    throw InputError(file + ": " + e.what());
  }
  // The arena makes no more nodes (definitions are only read from now on).
  b.flat.system.graph->releaseIndex();
  phase("reduce");
  if (causality.valid()) {
    b.causality = causality.get();
    phase("causality (waited for)");
  }

  // Structure: refuse singular models with a message naming the elements.
  if (!b.structure.wellDetermined)
    throw InputError(file + ": the model is structurally singular: " + b.structure.problem);
  b.reducedStructure = analyseStructure(b.reduced.remaining);
  if (!b.reducedStructure.wellDetermined)
    throw InputError(file +
                     ": the reduced model is structurally singular: " + b.reducedStructure.problem);
  phase("reduced structure");

  // Compiled straight from the arena: a model built only to run whose reduced system is the
  // one solved (index 1), with no switching points and no events of its own (what the
  // tapes and the events would read from trees: holdRelations, findDiscontinuities). Any
  // other exports its reduced residuals as trees now, as a listing's build did in reduce().
  const bool fromArena =
      !options.keepForListings && b.reducedStructure.differentiatedEquations.empty() &&
      b.flat.events.empty() && !ex::activeTrace() &&
      !ex::maySwitch(*b.reduced.remaining.graph, residualsOf(b.reduced.remaining));
  if (!options.keepForListings && !fromArena) b.reduced.system = treesOf(b.reduced.remaining);

  // Constraints left between states (index 2 and up): differentiate them and select
  // dummy derivatives.
  b.solvedSystem = b.reduced.system;
  if (!b.reducedStructure.differentiatedEquations.empty()) {
    b.indexReduction = reduceIndex(b.reduced.system, b.reducedStructure);
    b.indexReduced = true;
    b.solvedSystem = b.indexReduction.system;
    StructureReport check = analyseStructure(b.solvedSystem);
    if (!check.wellDetermined || check.index > 1)
      throw InputError(file + ": index reduction left a system of index " +
                       std::to_string(check.index) +
                       (check.problem.empty() ? "" : ": " + check.problem));
  }

  phase("index reduction");
  // Outputs as expressions of the solved system's unknowns.
  std::vector<ex::ExprPtr> outputs;
  for (const auto& o : b.flat.outputs) {
    b.outputNames.push_back(o.name);
    outputs.push_back(o.expr);
  }
  b.outputExpressions = solvedExpressions(b, outputs);

  // IPC blocks: what they send, over the solved unknowns. What they receive is held between
  // output times, so it may reach outputs but not the equations the solver integrates.
  for (IpcBlock block : b.flat.ipcBlocks) {
    block.inputs = solvedExpressions(b, block.inputs);
    b.ipcBlocks.push_back(std::move(block));
  }
  auto refuseExternal = [&](const std::string& element, const std::string& what) {
    throw InputError(file + ": element " + element + " (" + what +
                     ") uses values returned by an ipc block; they are held between output times, "
                     "so only outputs (and blocks that feed only outputs) may use them");
  };
  for (const auto& eq : b.solvedSystem.equations)
    if (expr::usesExternal(eq.residual)) refuseExternal(eq.element, eq.what);
  if (fromArena)
    for (const auto& eq : b.reduced.remaining.equations)
      if (ex::containsOp(*b.reduced.remaining.graph, eq.residual, ex::Op::External))
        refuseExternal(b.reduced.remaining.elementOf(eq), b.reduced.remaining.descriptionOf(eq));

  // States whose start the constraints fix (index reduction): a run compares the consistent
  // start with the given one.
  if (!b.indexReduction.statesMadeAlgebraic.empty()) {
    std::unordered_map<std::string, int> flatIndex;
    for (size_t i = 0; i < b.flat.system.unknowns.size(); ++i)
      flatIndex.emplace(b.flat.system.nameOf(static_cast<int>(i)), static_cast<int>(i));
    std::vector<ex::ExprPtr> leaves;
    for (const auto& name : b.indexReduction.statesMadeAlgebraic) {
      auto it = flatIndex.find(name);
      if (it == flatIndex.end()) continue;
      const Unknown& u = b.flat.system.unknowns[static_cast<size_t>(it->second)];
      b.constrainedStarts.push_back({name, u.start, u.startRecipe, nullptr});
      leaves.push_back(ex::variable(it->second));
    }
    std::vector<ex::ExprPtr> values = solvedExpressions(b, leaves);
    for (size_t k = 0; k < values.size(); ++k)
      b.constrainedStarts[k].value = std::move(values[k]);
  }

  // Position-level constraints (rigid C elements): their residuals over the solved unknowns.
  {
    ex::TreeExporter exporter(*b.flat.system.graph);
    std::vector<ex::ExprPtr> residuals;
    for (const auto& eq : b.flat.system.equations) {
      if (b.flat.system.descriptionOf(eq) != detail::kRigidConstraint) continue;
      b.positionConstraints.push_back({b.flat.system.elementOf(eq), nullptr});
      residuals.push_back(exporter.tree(eq.residual));
    }
    std::vector<ex::ExprPtr> solved = solvedExpressions(b, residuals);
    for (size_t k = 0; k < solved.size(); ++k)
      b.positionConstraints[k].residual = std::move(solved[k]);
  }

  // Switching points and the model's events, over the solved unknowns (none from the arena:
  // no switches, no events).
  if (!fromArena) detail::solveEvents(b);
  // For another choice of states during a run: the outputs, ipc inputs and position
  // constraints over the reduced system's unknowns, before index reduction.
  if (b.indexReduced && hasStateChoice(b.indexReduction)) {
    auto before = std::make_shared<BuiltModel::BeforeIndexReduction>();
    before->outputs = reducedExpressions(b, outputs);
    for (const auto& block : b.flat.ipcBlocks)
      before->ipcInputs.push_back(reducedExpressions(b, block.inputs));
    std::vector<ex::ExprPtr> residuals;
    ex::TreeExporter exporter(*b.flat.system.graph);
    for (const auto& eq : b.flat.system.equations)
      if (b.flat.system.descriptionOf(eq) == detail::kRigidConstraint)
        residuals.push_back(exporter.tree(eq.residual));
    before->positionConstraints = reducedExpressions(b, residuals);
    b.beforeIndexReduction = std::move(before);
  }
  phase("outputs and ipc blocks");
  // The arena's system (which shares the arena) outlives the listing data while it compiles.
  FlatSystem arenaSystem;
  if (fromArena) {
    arenaSystem = std::move(b.reduced.remaining);
    guessStartValues(arenaSystem);
    b.solvedSystem.unknowns = arenaSystem.unknowns;
  } else {
    guessStartValues(b.solvedSystem);
  }
  phase("start guesses");
  if (!options.keepForListings) releaseListingData(b);
  if (fromArena)
    b.dae = std::make_shared<const CompiledDae>(arenaSystem);
  else
    b.dae = std::make_shared<const CompiledDae>(b.solvedSystem);
  arenaSystem = FlatSystem();
  if (!options.keepForListings) b.solvedSystem.equations = std::vector<Equation>();
  phase("compile");
  b.buildSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return b;
}

BuiltModel withStateChoice(const BuiltModel& model, const std::vector<int>& dummies) {
  ERGON_ASSERT(model.beforeIndexReduction);
  const BuiltModel::BeforeIndexReduction& before = *model.beforeIndexReduction;
  BuiltModel b;
  b.file = model.file;
  b.name = model.name;
  b.run = model.run;
  b.declaredOutputs = model.declaredOutputs;
  b.flat.externalCount = model.flat.externalCount;
  b.indexReduced = true;
  b.indexReduction = reselect(model.indexReduction, dummies);
  b.solvedSystem = b.indexReduction.system;
  b.beforeIndexReduction = model.beforeIndexReduction;
  b.listable = false;
  // Outputs, ipc inputs and position constraints over the new unknowns.
  b.outputNames = model.outputNames;
  for (const auto& e : before.outputs)
    b.outputExpressions.push_back(overIndexReduction(b.indexReduction, e));
  b.ipcBlocks = model.ipcBlocks;
  for (size_t k = 0; k < b.ipcBlocks.size() && k < before.ipcInputs.size(); ++k)
    for (size_t i = 0; i < b.ipcBlocks[k].inputs.size(); ++i)
      b.ipcBlocks[k].inputs[i] = overIndexReduction(b.indexReduction, before.ipcInputs[k][i]);
  b.positionConstraints = model.positionConstraints;
  for (size_t k = 0; k < b.positionConstraints.size(); ++k)
    b.positionConstraints[k].residual =
        overIndexReduction(b.indexReduction, before.positionConstraints[k]);
  // The switching points of the new equations (a model with its own events does not
  // switch: see simulate).
  detail::solveEvents(b);
  b.dae = std::make_shared<const CompiledDae>(b.solvedSystem);
  b.solvedSystem.equations = std::vector<Equation>();
  return b;
}

}  // namespace ergon::dae
