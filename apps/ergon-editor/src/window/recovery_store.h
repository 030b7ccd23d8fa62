#pragma once
// Autosave recovery files: each modified document of a window is written, atomically, to a
// slot of a per-user directory (QStandardPaths::AppDataLocation/recovery) beside a small
// record of its original path. Slots go on save and clean exit; those found at start-up
// that no live window owns were left by a crash and are offered for recovery.

#include <QDateTime>
#include <QString>
#include <vector>

#include "ergon/model/document.h"

namespace ergon::editor {

/// A recovery file left behind.
struct RecoveryEntry {
  QString recoveryFile;  ///< the autosaved .bgm
  QString originalFile;  ///< where the document came from ("" for a new document)
  QString name;          ///< the document's name
  QDateTime saved;       ///< when it was autosaved
};

class RecoveryStore {
 public:
  /// `directory` empty: defaultDirectory().
  explicit RecoveryStore(QString directory = {});

  /// AppDataLocation/recovery.
  static QString defaultDirectory();
  const QString& directory() const { return directory_; }

  /// A fresh slot (a recovery file path) owned by this process until released.
  QString newSlot();
  /// Writes `document` to `slot` and records `originalFile`; throws ergon::Error.
  void write(const QString& slot, const model::Component& document, const QString& originalFile);
  /// Deletes a slot's files and gives it up.
  void remove(const QString& slot);
  /// Gives a slot up without deleting it (a window that goes away uncleanly).
  void release(const QString& slot);

  /// Recovery files that no live window owns: left by a crashed process (or a window of
  /// this one that went away without a clean exit). Oldest first.
  std::vector<RecoveryEntry> orphans() const;
  /// Deletes an orphan's files after it was recovered or declined.
  void discard(const RecoveryEntry& entry);

 private:
  QString directory_;
};

}  // namespace ergon::editor
