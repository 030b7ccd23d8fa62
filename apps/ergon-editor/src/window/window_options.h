#pragma once
// Settings of a main window that tests replace: the autosave interval and directory, and
// the questions it would otherwise ask in dialogs.

#include <QString>
#include <functional>

#include "window/recovery_store.h"

namespace ergon::editor {

/// Answer to "save the changes?".
enum class SaveChoice { Save, Discard, Cancel };

/// QSettings key of the autosave interval the user chose [s].
inline constexpr const char* kAutosaveSetting = "autosaveSeconds";

struct WindowOptions {
  QString recoveryDirectory;  ///< empty: RecoveryStore::defaultDirectory()
  int autosaveSeconds = 60;   ///< [s] between autosaves; 0: no autosave
  /// Whether to recover a file left by a crash; empty: ask with a dialog.
  std::function<bool(const RecoveryEntry&)> acceptRecovery;
  /// Whether to save a modified document being closed; empty: ask with a dialog.
  std::function<SaveChoice(const QString& documentName)> askSave;
  /// Show load and save errors in a message box too (always in the messages dock).
  bool errorDialogs = true;
};

}  // namespace ergon::editor
