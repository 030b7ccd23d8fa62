#pragma once
// One document open in a window: its editing session (shared by the tabs of its
// definitions), autosave state and results.

#include <QString>
#include <memory>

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
  /// Its last build (by Build or a run), whose variables the variables dock lists.
  std::shared_ptr<const dae::BuiltModel> build;

  /// The file name shown in tabs and the title ("robot.bgm", "untitled").
  QString displayName() const;
};

}  // namespace ergon::editor
