#pragma once
// One document open in a window: its editing session (shared by the tabs of its
// definitions), autosave state and results.

#include <QString>
#include <QStringList>
#include <map>
#include <memory>
#include <set>
#include <string>

#include "ergon/edit/session.h"

namespace ergon::dae {
struct BuiltModel;
}

namespace ergon::editor {

class PlotArea;
class RunController;

struct OpenDocument {
  std::unique_ptr<edit::Session> session;
  int listener = 0;              ///< the window's subscription to the session
  QString untitledName;          ///< the name shown while the document has no file
  QString recoverySlot;          ///< its autosave file ("" until first autosaved)
  long changes = 0;              ///< changes announced so far
  long autosavedChanges = 0;     ///< `changes` at the last autosave
  PlotArea* plots = nullptr;     ///< its results (owned by the plot dock's stack)
  RunController* run = nullptr;  ///< its runs (owned by the window; deleted with the document)
  std::string plotsKey;          ///< the document plots shown, to see when they change
  /// A read-only inside of an instance (MainWindow::showInstance): the document, component
  /// and instance it shows; it follows that instance's overrides and closes with it.
  OpenDocument* insideOf = nullptr;
  edit::ComponentPath insidePath;
  std::string insideInstance;
  /// The watched result columns of the variables dock.
  QStringList watched;
  /// Its last build (by Build or a run), whose variables the variables dock lists.
  std::shared_ptr<const dae::BuiltModel> build;
  /// What its last run started from, to name the next one by what changed: each parameter's
  /// value and the run settings, as text ("k" -> "9", "rtol" -> "1e-09").
  std::map<std::string, QString> lastRunInputs;
  /// The `output` blocks of its top component warned about since its messages were last
  /// cleared (window/output_block_warning.h), so that each is named once.
  std::set<std::string> warnedOutputBlocks;

  /// The file name shown in tabs and the title ("robot.bgm", "untitled"; an instance's
  /// inside: "robot.bgm › link2").
  QString displayName() const;
  /// The document whose file holds how its tabs are drawn (its layout): this one, or for an
  /// instance's inside the document it is shown from (followed up to a document of its own).
  const OpenDocument& layoutOwner() const;
  /// Whether its tabs draw orthogonal routes (the layout owner's "layout": "routing").
  bool orthogonal() const;
};

}  // namespace ergon::editor
