#include "ergon/dae/compiled_dae.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <functional>
#include <utility>

#include "ergon/base/error.h"
#include "ergon/expr/builders.h"
#include "ergon/expr/differentiate.h"
#include "ergon/expr/discontinuities.h"
#include "ergon/expr/recipe_trace.h"
#include "ergon/expr/resolve.h"

namespace ergon::dae {

namespace ex = ergon::expr;

namespace {

/// Scratch for one thread: tape registers and the Jacobian's two halves.
class Workspace : public solver::DaeWorkspace {
 public:
  std::vector<double> residualScratch;
  std::vector<double> jacobianScratch;
  std::vector<double> jacobianParts;  ///< 2 * nnz
  /// The held relations' modes (the run's), or null: live, into liveModes at each evaluation.
  const double* modes = nullptr;
  std::vector<double> liveModes;
  std::vector<double> relationScratch;
  std::vector<double> relationParts;  ///< 3 m: values, switching functions, sizes
};

}  // namespace

CompiledDae::CompiledDae(const EquationSystem& system)
    : n_(static_cast<int>(system.unknowns.size())),
      unknowns_(system.unknowns),
      names_(system.names),
      tables_(system.tables) {
  compileTrees(system);
}

// The tapes of a system of trees.
void CompiledDae::compileTrees(const EquationSystem& system) {
  if (static_cast<int>(system.equations.size()) != n_)
    throw InternalError("CompiledDae needs a square system");
  for (const Equation& eq : system.equations)
    equationElements_.push_back(eq.element);

  // The relations of unknowns held between events (discontinuity locking): the residuals
  // read them from the run's modes, and one tape gives their live values, switching
  // functions and operand sizes. An unknown whose derivative only a relation reads stays
  // differential, as it was with the relation in the residual.
  std::vector<ex::ExprPtr> residuals;
  ids_.assign(static_cast<size_t>(n_), 0.0);
  {
    std::vector<ex::ExprPtr> written;
    written.reserve(system.equations.size());
    for (const Equation& eq : system.equations)
      written.push_back(eq.residual);
    ex::HeldRelations held = ex::holdRelations(written);
    residuals = std::move(held.expressions);
    std::vector<ex::ExprPtr> parts;
    for (const auto& relation : held.relations) {
      relationKinds_.push_back(relation.kind);
      parts.push_back(relation.value);
      ex::forEachNode(relation.value, [&](const ex::Node& node) {
        if (node.op == ex::Op::Derivative) ids_[static_cast<size_t>(node.index)] = 1.0;
      });
    }
    for (const auto& relation : held.relations)
      parts.push_back(relation.switching);
    for (const auto& relation : held.relations)
      parts.push_back(relation.scale);
    relationTape_ = std::make_unique<ex::Tape>(parts, &tables_);
    for (const auto& relation : held.relations)
      relationNames_.push_back("the switching function " +
                               ex::toString(relation.switching, [&system](const ex::Node& leaf) {
                                 const std::string name = system.nameOf(leaf.index);
                                 return leaf.op == ex::Op::Derivative ? "der(" + name + ")" : name;
                               }));
  }
  // How each residual depends on each of its leaves (one walk per equation).
  std::vector<std::vector<ex::LeafDependence>> dependences(static_cast<size_t>(n_));
  for (int i = 0; i < n_; ++i)
    dependences[static_cast<size_t>(i)] = ex::linearDependences(residuals[static_cast<size_t>(i)]);
  // The residual tape. (On this thread: memory a second thread allocates comes from a heap
  // arena of its own, which cannot reuse what the build freed before; that was 23 MB more
  // at the peak of a 10000-cell chain for a few milliseconds saved.)
  residualTape_ = std::make_unique<ex::Tape>(residuals, &tables_);
  compileJacobian(dependences,
                  [&](int i) -> const ex::ExprPtr& { return residuals[static_cast<size_t>(i)]; });
}

// Straight from the arena when no residual holds a relation and no recipe trace is active
// (the tapes are those of the exported trees: the same walks over the same nodes); otherwise
// through the trees, which holdRelations rewrites.
CompiledDae::CompiledDae(const FlatSystem& system)
    : n_(static_cast<int>(system.unknowns.size())),
      unknowns_(system.unknowns),
      names_(system.names),
      tables_(system.tables) {
  if (static_cast<int>(system.equations.size()) != n_)
    throw InternalError("CompiledDae needs a square system");
  const ex::Graph& g = *system.graph;
  std::vector<ex::NodeId> residuals;
  residuals.reserve(system.equations.size());
  for (const FlatEquation& eq : system.equations)
    residuals.push_back(eq.residual);
  if (ex::activeTrace() || ex::mayHoldRelations(g, residuals)) {
    compileTrees(treesOf(system));
    return;
  }
  equationElements_.reserve(system.equations.size());
  for (const FlatEquation& eq : system.equations)
    equationElements_.push_back(system.elementOf(eq));
  ids_.assign(static_cast<size_t>(n_), 0.0);
  relationTape_ = std::make_unique<ex::Tape>(std::vector<ex::ExprPtr>{}, &tables_);
  // How each residual depends on each of its leaves, read from the arena.
  std::vector<std::vector<ex::LeafDependence>> dependences(static_cast<size_t>(n_));
  for (int i = 0; i < n_; ++i)
    dependences[static_cast<size_t>(i)] =
        ex::linearDependences(g, residuals[static_cast<size_t>(i)]);
  residualTape_ = std::make_unique<ex::Tape>(g, residuals, &tables_);
  // The rows with nonlinear entries are differentiated as trees (expr::partials), made
  // for those rows only.
  ex::TreeExporter exporter(g);
  ex::ExprPtr row;
  compileJacobian(dependences, [&](int i) -> const ex::ExprPtr& {
    row = exporter.tree(residuals[static_cast<size_t>(i)]);
    return row;
  });
}

// Which unknowns are differential, the CSC pattern of dF/dy + cj dF/dy' and the Jacobian's
// tape: linear entries as constants, the others partial derivatives of `residual(i)` (asked
// only for rows with a nonlinear entry).
void CompiledDae::compileJacobian(const std::vector<std::vector<ex::LeafDependence>>& dependences,
                                  const std::function<const ex::ExprPtr&(int)>& residual) {
  for (const auto& row : dependences)
    for (const auto& d : row)
      if (d.isDerivative) ids_[static_cast<size_t>(d.index)] = 1.0;
  // CSC pattern; the leaves come sorted by index, a Variable before the Derivative of the
  // same index.
  std::vector<std::vector<int>> rowsOf(static_cast<size_t>(n_));  // column -> rows
  for (int i = 0; i < n_; ++i) {
    const auto& row = dependences[static_cast<size_t>(i)];
    for (size_t k = 0; k < row.size(); ++k)
      if (k == 0 || row[k].index != row[k - 1].index)
        rowsOf[static_cast<size_t>(row[k].index)].push_back(i);
  }
  pattern_.n = n_;
  pattern_.columnStart.assign(1, 0);
  // The nonlinear entries of each row, all of a row's partials in one walk of its residual
  // (aligned with the row's dependences; empty where the entry is a constant).
  std::vector<std::vector<ex::ExprPtr>> rowPartials(static_cast<size_t>(n_));
  for (int i = 0; i < n_; ++i) {
    const auto& row = dependences[static_cast<size_t>(i)];
    std::vector<ex::UnknownLeaf> leaves;
    for (const auto& d : row)
      if (d.dependence.contains && !d.dependence.linear)
        leaves.push_back({d.index, d.isDerivative});
    if (leaves.empty()) continue;
    std::vector<ex::ExprPtr> found = ex::partials(residual(i), leaves);
    auto& aligned = rowPartials[static_cast<size_t>(i)];
    aligned.resize(row.size());
    for (size_t k = 0, next = 0; k < row.size(); ++k)
      if (row[k].dependence.contains && !row[k].dependence.linear)
        aligned[k] = std::move(found[next++]);
  }
  // The entries in pattern order; constant entries compile as constants (one slot per
  // value; under a recipe trace the coefficient's recipe). A row's columns come in
  // increasing order, so a cursor per row finds its dependences.
  ex::TapeCompiler entries(&tables_);
  std::vector<size_t> cursor(static_cast<size_t>(n_), 0);
  for (int j = 0; j < n_; ++j) {
    for (int i : rowsOf[static_cast<size_t>(j)]) {
      pattern_.rowIndex.push_back(i);
      const auto& row = dependences[static_cast<size_t>(i)];
      size_t& at = cursor[static_cast<size_t>(i)];
      while (at < row.size() && row[at].index < j)
        ++at;
      for (bool isDerivative : {false, true}) {
        ex::LinearDependence lin;
        size_t k = row.size();
        if (at < row.size() && row[at].index == j && row[at].isDerivative == isDerivative) {
          k = at++;
          lin = row[k].dependence;
        }
        if (!lin.contains)
          entries.addConstant(0.0);
        else if (lin.linear)
          entries.addConstant(lin.coefficient, lin.recipe);
        else
          entries.add(rowPartials[static_cast<size_t>(i)][k]);
      }
    }
    pattern_.columnStart.push_back(static_cast<int>(pattern_.rowIndex.size()));
  }
  jacobianTape_ = std::make_unique<ex::Tape>(entries.finish());

  y0_.resize(static_cast<size_t>(n_));
  for (int i = 0; i < n_; ++i)
    y0_[static_cast<size_t>(i)] = unknowns_[static_cast<size_t>(i)].start;
}

// A copy with other recipe values: the tapes copied with their constant slots rewritten, the
// rest shared or copied as it is.
std::shared_ptr<const CompiledDae> CompiledDae::withRecipeValues(
    const std::vector<double>& recipeValues, const std::vector<Unknown>& unknowns) const {
  ERGON_ASSERT(static_cast<int>(unknowns.size()) == n_);
  std::shared_ptr<CompiledDae> copy(new CompiledDae(*this, unknowns));
  copy->residualTape_ =
      std::make_unique<ex::Tape>(residualTape_->withRecipeValues(recipeValues, &copy->tables_));
  copy->jacobianTape_ =
      std::make_unique<ex::Tape>(jacobianTape_->withRecipeValues(recipeValues, &copy->tables_));
  copy->relationTape_ =
      std::make_unique<ex::Tape>(relationTape_->withRecipeValues(recipeValues, &copy->tables_));
  return copy;
}

CompiledDae::CompiledDae(const CompiledDae& other, const std::vector<Unknown>& unknowns)
    : n_(other.n_),
      unknowns_(unknowns),
      names_(other.names_),
      equationElements_(other.equationElements_),
      tables_(other.tables_),
      relationKinds_(other.relationKinds_),
      relationNames_(other.relationNames_),
      pattern_(other.pattern_),
      ids_(other.ids_) {
  y0_.resize(static_cast<size_t>(n_));
  for (int i = 0; i < n_; ++i)
    y0_[static_cast<size_t>(i)] = unknowns_[static_cast<size_t>(i)].start;
}

std::unique_ptr<solver::DaeWorkspace> CompiledDae::makeWorkspace() const {
  auto ws = std::make_unique<Workspace>();
  ws->residualScratch.resize(static_cast<size_t>(residualTape_->registerCount()));
  ws->jacobianScratch.resize(static_cast<size_t>(jacobianTape_->registerCount()));
  ws->jacobianParts.resize(static_cast<size_t>(2 * pattern_.nonZeros()));
  ws->liveModes.resize(relationKinds_.size());
  ws->relationScratch.resize(static_cast<size_t>(relationTape_->registerCount()));
  ws->relationParts.resize(3 * relationKinds_.size());
  return ws;
}

// The held relations: modes bound to a workspace, their values, switching functions and sizes.
void CompiledDae::holdRelations(solver::DaeWorkspace& base, const double* modes) const {
  static_cast<Workspace&>(base).modes = modes;
}

const double* CompiledDae::modesFor(solver::DaeWorkspace& base, double t, const double* y,
                                    const double* yp) const {
  auto& ws = static_cast<Workspace&>(base);
  if (ws.modes || relationKinds_.empty()) return ws.modes;
  // Live: the values (the first m outputs, which read no mode) at this point.
  relationTape_->evaluate(t, y, yp, nullptr, ws.liveModes.data(), ws.relationScratch.data(),
                          ws.relationParts.data());
  std::copy(ws.relationParts.begin(), ws.relationParts.begin() + ws.liveModes.size(),
            ws.liveModes.begin());
  return ws.liveModes.data();
}

void CompiledDae::evaluateRelations(solver::DaeWorkspace& base, double t, const double* y,
                                    const double* yp, double* values, double* g,
                                    double* scales) const {
  auto& ws = static_cast<Workspace&>(base);
  const size_t m = relationKinds_.size();
  if (m == 0) return;
  const double* modes = modesFor(base, t, y, yp);
  relationTape_->evaluate(t, y, yp, nullptr, modes, ws.relationScratch.data(),
                          ws.relationParts.data());
  const double* parts = ws.relationParts.data();
  if (values) std::copy(parts, parts + m, values);
  if (g) std::copy(parts + m, parts + 2 * m, g);
  if (scales) std::copy(parts + 2 * m, parts + 3 * m, scales);
}

double CompiledDae::relationValueOnSide(int k, int side) const {
  return ex::heldValueOnSide(relationKinds_.at(static_cast<size_t>(k)), side);
}

int CompiledDae::relationSide(int k, double value) const {
  return ex::sideOfHeldValue(relationKinds_.at(static_cast<size_t>(k)), value);
}

std::string CompiledDae::relationName(int k) const {
  return relationNames_.at(static_cast<size_t>(k));
}

void CompiledDae::residual(solver::DaeWorkspace& base, double t, const double* y, const double* yp,
                           double* r) const {
  auto& ws = static_cast<Workspace&>(base);
  residualTape_->evaluate(t, y, yp, nullptr, modesFor(base, t, y, yp), ws.residualScratch.data(),
                          r);
}

void CompiledDae::jacobian(solver::DaeWorkspace& base, double t, const double* y, const double* yp,
                           double cj, double* values) const {
  auto& ws = static_cast<Workspace&>(base);
  jacobianTape_->evaluate(t, y, yp, nullptr, modesFor(base, t, y, yp), ws.jacobianScratch.data(),
                          ws.jacobianParts.data());
  const int nnz = pattern_.nonZeros();
  const double* parts = ws.jacobianParts.data();
  for (int k = 0; k < nnz; ++k)
    values[k] = parts[2 * k] + cj * parts[2 * k + 1];
}

std::string CompiledDae::variableName(int i) const {
  return i >= 0 && i < n_ ? names_->name(unknowns_[static_cast<size_t>(i)]) : "?";
}

std::string CompiledDae::variableElement(int i) const {
  return i >= 0 && i < n_ ? std::string(names_->element(unknowns_[static_cast<size_t>(i)])) : "?";
}

std::string CompiledDae::equationElement(int i) const {
  return i >= 0 && i < n_ ? equationElements_[static_cast<size_t>(i)] : "?";
}

OutputEvaluator::OutputEvaluator(const std::vector<ex::ExprPtr>& expressions,
                                 const ex::Tables& tables)
    : tables_(tables), tape_(std::make_unique<ex::Tape>(expressions, &tables_)) {
  scratch_.resize(static_cast<size_t>(tape_->registerCount()));
}

void OutputEvaluator::evaluate(double t, const double* y, const double* yp, double* out) {
  tape_->evaluate(t, y, yp, scratch_.data(), out);
}

void OutputEvaluator::evaluate(double t, const double* y, const double* yp, const double* externals,
                               double* out) {
  tape_->evaluate(t, y, yp, externals, scratch_.data(), out);
}

}  // namespace ergon::dae
