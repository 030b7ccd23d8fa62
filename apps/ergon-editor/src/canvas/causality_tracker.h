#pragma once
// Causal strokes for the canvas: flattens the session's document and runs the core's
// causality analysis (dae::assignCausality), mapped back onto the bonds of the component
// the view edits. Recomputed after semantic changes only (moves do not count), debounced
// by a short timer so that a burst of commands costs one analysis.

#include <QObject>
#include <QTimer>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "canvas/bond_decoration.h"
#include "ergon/edit/session.h"

namespace ergon::editor {

/// Causality and variable names of the edited component's bonds, by document bond index.
struct CausalityResult {
  bool valid = false;                   ///< flattening succeeded (top component only)
  std::vector<BondDecoration> bonds;    ///< per document bond
  /// Hierarchical names of each bond's effort and flow ("mass.e", "mass.f").
  std::vector<std::pair<QString, QString>> variables;
};

class CausalityTracker : public QObject {
  Q_OBJECT
 public:
  CausalityTracker(const edit::Session& session, edit::ComponentPath path,
                   QObject* parent = nullptr);

  /// Called for every session change; schedules an analysis when the change can alter
  /// causality (not for pure moves of elements).
  void onChange(const edit::Change& change);
  /// Schedules an analysis (debounced).
  void schedule();
  /// Runs a scheduled analysis now (tests, export).
  void flush();
  bool pending() const { return timer_.isActive(); }
  const CausalityResult& result() const { return result_; }

 Q_SIGNALS:
  /// A new result is available.
  void updated();
  /// Flattening failed with a message not reported before.
  void message(const QString& text);

 private:
  void recompute();
  std::string signatureOf(const model::Element& element) const;
  static std::string elementKey(const edit::ComponentPath& path, const std::string& id);
  void recordSignatures(const model::Component& component, const edit::ComponentPath& path);

  const edit::Session& session_;
  edit::ComponentPath path_;
  QTimer timer_;
  CausalityResult result_;
  std::set<std::string> reportedErrors_;
  /// What causality depends on per element (kind, size, properties), by component path and
  /// id ("Cell/spring"), to ignore moves.
  std::unordered_map<std::string, std::string> signatures_;
  /// connectionSignature() of the component at the last analysis.
  std::string connections_;
};

}  // namespace ergon::editor
