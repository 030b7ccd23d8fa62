#pragma once
// The File menu's recent files, kept in QSettings (most recent first).

#include <QStringList>

namespace ergon::editor {

class RecentFiles {
 public:
  static constexpr int kMaxFiles = 10;
  /// The list, dropping files that no longer exist.
  static QStringList list();
  /// Puts `file` (an absolute path) at the front.
  static void add(const QString& file);
  static void clear();
};

}  // namespace ergon::editor
