#include "window/recent_files.h"

#include <QFileInfo>
#include <QSettings>

namespace ergon::editor {

namespace {
constexpr const char* kKey = "recentFiles";
}  // namespace

QStringList RecentFiles::list() {
  QStringList files;
  for (const QString& f : QSettings().value(kKey).toStringList())
    if (QFileInfo::exists(f)) files << f;
  return files;
}

void RecentFiles::add(const QString& file) {
  QSettings settings;
  QStringList files = settings.value(kKey).toStringList();
  const QString path = QFileInfo(file).absoluteFilePath();
  files.removeAll(path);
  files.prepend(path);
  while (files.size() > kMaxFiles)
    files.removeLast();
  settings.setValue(kKey, files);
}

void RecentFiles::clear() {
  QSettings().remove(kKey);
}

}  // namespace ergon::editor
