#include "canvas/causality_tracker.h"

#include <algorithm>
#include <exception>

#include "canvas/connection_signature.h"
#include "canvas/instance_ports.h"
#include "ergon/dae/causality.h"
#include "ergon/dae/flatten.h"

namespace ergon::editor {

namespace {

// Delay between the last change and the analysis [ms].
constexpr int kDebounceMs = 20;

bool contains(const std::vector<std::string>& list, const std::string& s) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

// The name of a bond variable as shown, "x.e" or "x.e[1..3]" for a vector bond.
QString variableName(const dae::FlatModel& flat, int unknown, int dim) {
  if (unknown < 0 || static_cast<size_t>(unknown) >= flat.system.unknowns.size()) return {};
  QString name = QString::fromStdString(flat.system.nameOf(unknown));
  if (dim > 1 && name.endsWith("[1]")) {
    name.chop(1);
    name += ".." + QString::number(dim) + "]";
  }
  return name;
}

}  // namespace

CausalityTracker::CausalityTracker(const edit::Session& session, edit::ComponentPath path,
                                   QObject* parent)
    : QObject(parent), session_(session), path_(std::move(path)) {
  timer_.setSingleShot(true);
  timer_.setInterval(kDebounceMs);
  connect(&timer_, &QTimer::timeout, this, &CausalityTracker::recompute);
  schedule();
}

std::string CausalityTracker::signatureOf(const model::Element& e) const {
  std::string s = model::kindName(e.kind) + "/" + std::to_string(e.dim);
  for (const auto& [key, value] : e.properties)
    s += "/" + key + "=" + value.dump();
  for (const auto& in : e.inputs)
    s += "/<" + in;
  for (const auto& [key, value] : e.overrides)
    s += "/!" + key + "=" + value.dump();
  return s;
}

std::string CausalityTracker::elementKey(const edit::ComponentPath& path, const std::string& id) {
  std::string key;
  for (const auto& name : path)
    key += name + "/";
  return key + id;
}

void CausalityTracker::recordSignatures(const model::Component& component,
                                        const edit::ComponentPath& path) {
  for (const auto& e : component.elements)
    signatures_[elementKey(path, e.id)] = signatureOf(e);
  for (const auto& [name, definition] : component.definitions) {
    if (!definition) continue;
    edit::ComponentPath inner = path;
    inner.push_back(name);
    recordSignatures(*definition, inner);
  }
}

void CausalityTracker::onChange(const edit::Change& change) {
  // Element changes (here or in a definition the model instantiates): only those that alter
  // an element's semantics (or add or remove one) matter; a move changes nothing.
  if (change.kind == edit::Change::Kind::Elements) {
    const model::Component* component = nullptr;
    try {
      component = &session_.component(change.component);
    } catch (const std::exception&) {
    }
    bool semantic = component == nullptr;
    for (const auto& id : change.ids) {
      if (component == nullptr) break;
      const model::Element* e = component->findElement(id);
      auto known = signatures_.find(elementKey(change.component, id));
      std::string now = e ? signatureOf(*e) : std::string();
      if (known == signatures_.end() || known->second != now) semantic = true;
    }
    if (!semantic) return;
  }

  // Bond changes that only moved bend points leave causality as it is.
  if (change.kind == edit::Change::Kind::Bonds && change.component == path_ && !timer_.isActive()) {
    try {
      if (connectionSignature(session_.component(path_)) == connections_) return;
    } catch (const std::exception&) {
    }
  }
  schedule();
}

void CausalityTracker::schedule() {
  timer_.start();
}

void CausalityTracker::flush() {
  if (!timer_.isActive()) return;
  timer_.stop();
  recompute();
}

void CausalityTracker::recompute() {
  CausalityResult result;
  const model::Component* component = nullptr;
  try {
    component = &session_.component(path_);
  } catch (const std::exception&) {
  }

  // Remember the semantics this analysis saw (every component of the document), so that
  // later moves can be told apart.
  signatures_.clear();
  recordSignatures(session_.document(), {});
  connections_ = component ? connectionSignature(*component) : std::string();
  if (component) {
    result.bonds.resize(component->bonds.size());
    result.variables.resize(component->bonds.size());
  }

  // Strokes only for the top component (a definition has no single flat instance).
  if (component && path_.empty()) {
    try {
      model::ComponentLibrary library(canvasLibraryDirs(session_.file()));
      library.addDocument(session_.file(), session_.document());
      dae::FlatModel flat = dae::flatten(session_.document(), session_.file(), library);
      dae::CausalityReport report = dae::assignCausality(flat.graph);
      result.valid = true;

      // Map each top-level flat bond back onto its document bond.
      for (size_t k = 0; k < flat.graph.bonds.size(); ++k) {
        const dae::FlatBond& fb = flat.graph.bonds[k];
        if (!fb.owner.empty() || fb.documentBond < 0 ||
            static_cast<size_t>(fb.documentBond) >= result.bonds.size())
          continue;
        const dae::BondCausality& c = report.bonds[k];
        BondDecoration& d = result.bonds[static_cast<size_t>(fb.documentBond)];
        if (c.effortInto >= 0 && c.effortInto == fb.from) d.stroke = BondDecoration::Stroke::AtFrom;
        if (c.effortInto >= 0 && c.effortInto == fb.to) d.stroke = BondDecoration::Stroke::AtTo;
        result.variables[static_cast<size_t>(fb.documentBond)] = {
            variableName(flat, fb.effort, fb.dim), variableName(flat, fb.flow, fb.dim)};

        // Findings, the most serious first: conflicts, derivative storage, algebraic loops.
        const std::string& a = flat.graph.elements[static_cast<size_t>(fb.from)].path;
        const std::string& b = flat.graph.elements[static_cast<size_t>(fb.to)].path;
        auto endIn = [&](const std::vector<std::string>& list) {
          return contains(list, a) ? a : contains(list, b) ? b : std::string();
        };
        std::string where;
        if (c.conflict || !(where = endIn(report.conflicts)).empty()) {
          d.finding = true;
          d.color = kConflictColor;
          d.note = "causal conflict" +
                   (where.empty() ? QString() : " at " + QString::fromStdString(where)) +
                   ": two causality rules disagree on this bond";
        } else if (!(where = endIn(report.derivativeStorage)).empty()) {
          d.finding = true;
          d.color = kDerivativeColor;
          d.note = QString::fromStdString(where) +
                   " is in derivative causality: its state follows from the constraints "
                   "(structural index 2)";
        } else if (c.origin == dae::CausalOrigin::Arbitrary) {
          where = endIn(report.algebraicLoops);
          d.finding = true;
          d.color = kArbitraryColor;
          d.note = "arbitrary causality" +
                   (where.empty() ? QString() : " at " + QString::fromStdString(where)) +
                   ": an algebraic loop";
        }
      }
    } catch (const std::exception& error) {
      // An incomplete graph while editing: no strokes, and each distinct message once.
      result = CausalityResult();
      if (component) {
        result.bonds.resize(component->bonds.size());
        result.variables.resize(component->bonds.size());
      }
      if (reportedErrors_.insert(error.what()).second)
        Q_EMIT message(QString::fromStdString(error.what()));
    }
  }
  result_ = std::move(result);
  Q_EMIT updated();
}

}  // namespace ergon::editor
