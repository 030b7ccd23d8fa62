#include "ergon/dae/model_build.h"

#include <chrono>

#include "ergon/base/error.h"
#include "ergon/expr/builders.h"
#include "ergon/expr/resolve.h"
#include "ergon/model/bgm_file.h"

namespace ergon::dae {

namespace ex = ergon::expr;

ex::ExprPtr solvedExpression(const BuiltModel& b, const ex::ExprPtr& e) {
  // Original unknowns to reduced ones (eliminated ones through their definitions) ...
  ex::ExprPtr reduced = ex::substitute(e, [&](const ex::Node& leaf) -> ex::ExprPtr {
    if (leaf.op == ex::Op::Variable) return b.reduced.valueOf(leaf.index);
    if (leaf.op == ex::Op::Derivative) {
      int r = b.reduced.reducedIndex[static_cast<size_t>(leaf.index)];
      if (r < 0) throw InternalError("derivative of an eliminated unknown");
      return ex::derivative(r);
    }
    return nullptr;
  });
  if (!b.indexReduced) return reduced;
  // ... and reduced ones to those of the index-reduced system.
  return ex::substitute(reduced, [&](const ex::Node& leaf) -> ex::ExprPtr {
    if (leaf.op == ex::Op::Variable) return b.indexReduction.valueOf[static_cast<size_t>(leaf.index)];
    if (leaf.op == ex::Op::Derivative) return b.indexReduction.derivativeOf[static_cast<size_t>(leaf.index)];
    return nullptr;
  });
}

std::vector<ex::ExprPtr> allVariableExpressions(const BuiltModel& b) {
  std::vector<ex::ExprPtr> out;
  out.reserve(b.flat.system.unknowns.size());
  for (size_t i = 0; i < b.flat.system.unknowns.size(); ++i)
    out.push_back(solvedExpression(b, ex::variable(static_cast<int>(i))));
  return out;
}

BuiltModel buildModel(const std::string& file, const BuildOptions& options) {
  auto start = std::chrono::steady_clock::now();
  model::Component document = model::loadComponentFile(file);
  BuiltModel built = buildModel(document, file, options);
  built.buildSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return built;
}

BuiltModel buildModel(const model::Component& document, const std::string& file,
                      const BuildOptions& options) {
  auto start = std::chrono::steady_clock::now();
  BuiltModel b;
  b.file = file;
  b.document = document;

  // Flatten and reduce.
  model::ComponentLibrary library(options.libraryDirs);
  FlattenOptions flattenOptions;
  flattenOptions.overrides = options.overrides;
  b.flat = flatten(b.document, file, library, flattenOptions);
  try {
    b.reduced = reduce(b.flat.system);
  } catch (const InputError& e) {
    throw InputError(file + ": " + e.what());
  }
  b.causality = assignCausality(b.flat.graph);

  // Structure: refuse singular models with a message naming the elements.
  b.structure = analyseStructure(b.flat.system);
  if (!b.structure.wellDetermined)
    throw InputError(file + ": the model is structurally singular: " + b.structure.problem);
  b.reducedStructure = analyseStructure(b.reduced.system);
  if (!b.reducedStructure.wellDetermined)
    throw InputError(file + ": the reduced model is structurally singular: " + b.reducedStructure.problem);

  // Constraints left between states (index 2 and up): differentiate them and select
  // dummy derivatives.
  b.solvedSystem = b.reduced.system;
  if (!b.reducedStructure.differentiatedEquations.empty()) {
    b.indexReduction = reduceIndex(b.reduced.system, b.reducedStructure);
    b.indexReduced = true;
    b.solvedSystem = b.indexReduction.system;
    StructureReport check = analyseStructure(b.solvedSystem);
    if (!check.wellDetermined || check.index > 1)
      throw InputError(file + ": index reduction left a system of index " + std::to_string(check.index) +
                       (check.problem.empty() ? "" : ": " + check.problem));
  }

  // Outputs as expressions of the solved system's unknowns.
  for (const auto& o : b.flat.outputs) {
    b.outputNames.push_back(o.name);
    b.outputExpressions.push_back(solvedExpression(b, o.expr));
  }
  for (size_t i = 0; i < b.flat.system.unknowns.size(); ++i) b.allNames.push_back(b.flat.system.unknowns[i].name);

  b.dae = std::make_shared<const CompiledDae>(b.solvedSystem);
  b.buildSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return b;
}

}  // namespace ergon::dae
