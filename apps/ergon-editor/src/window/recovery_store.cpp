#include "window/recovery_store.h"

#include <signal.h>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <algorithm>
#include <cerrno>
#include <set>

#include "ergon/base/error.h"
#include "ergon/base/file_io.h"
#include "ergon/model/bgm_file.h"

namespace ergon::editor {

namespace {

// Slots owned by live windows of this process (GUI thread only).
std::set<QString>& liveSlots() {
  static std::set<QString> owned;
  return owned;
}

// The record beside a recovery file.
QString recordOf(const QString& slot) {
  return slot + ".origin.json";
}

// True when a process with this id runs (signal 0 probes without sending anything).
bool processAlive(qint64 pid) {
  if (pid <= 0) return false;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

}  // namespace

RecoveryStore::RecoveryStore(QString directory)
    : directory_(directory.isEmpty() ? defaultDirectory() : std::move(directory)) {}

QString RecoveryStore::defaultDirectory() {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/recovery";
}

QString RecoveryStore::newSlot() {
  // <pid>-<n>.bgm, n counting up in this process (a slot's name is never reused) and
  // skipping files a former process of the same id left.
  QDir().mkpath(directory_);
  const qint64 pid = QCoreApplication::applicationPid();
  static int counter = 0;
  for (int n = ++counter;; n = ++counter) {
    const QString slot = QDir(directory_).filePath(QString("%1-%2.bgm").arg(pid).arg(n));
    if (liveSlots().count(slot) || QFile::exists(slot) || QFile::exists(recordOf(slot))) continue;
    liveSlots().insert(slot);
    return slot;
  }
}

void RecoveryStore::write(const QString& slot, const model::Component& document,
                          const QString& originalFile) {
  // The document first (atomic), then the record naming its origin (atomic too).
  QDir().mkpath(directory_);
  model::saveComponentFile(document, slot.toStdString());
  QJsonObject record;
  record["original"] = originalFile;
  record["name"] = QString::fromStdString(document.name);
  record["pid"] = QCoreApplication::applicationPid();
  record["saved"] = QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs);
  writeFileAtomically(recordOf(slot).toStdString(), QJsonDocument(record).toJson().toStdString());
  liveSlots().insert(slot);
}

void RecoveryStore::remove(const QString& slot) {
  if (slot.isEmpty()) return;
  QFile::remove(slot);
  QFile::remove(recordOf(slot));
  liveSlots().erase(slot);
}

void RecoveryStore::release(const QString& slot) {
  liveSlots().erase(slot);
}

std::vector<RecoveryEntry> RecoveryStore::orphans() const {
  // Every recovery file not owned here nor by another running process.
  std::vector<RecoveryEntry> found;
  const qint64 ownPid = QCoreApplication::applicationPid();
  const QDir dir(directory_);
  for (const QString& name : dir.entryList({"*.bgm"}, QDir::Files)) {
    const QString slot = dir.filePath(name);
    if (liveSlots().count(slot)) continue;
    RecoveryEntry entry;
    entry.recoveryFile = slot;
    entry.saved = QFileInfo(slot).lastModified();
    QFile recordFile(recordOf(slot));
    if (recordFile.open(QIODevice::ReadOnly)) {
      const QJsonObject record = QJsonDocument::fromJson(recordFile.readAll()).object();
      const qint64 pid = record["pid"].toVariant().toLongLong();
      if (pid != ownPid && processAlive(pid)) continue;
      entry.originalFile = record["original"].toString();
      entry.name = record["name"].toString();
      const QDateTime saved = QDateTime::fromString(record["saved"].toString(), Qt::ISODateWithMs);
      if (saved.isValid()) entry.saved = saved;
    }
    found.push_back(entry);
  }
  std::sort(found.begin(), found.end(),
            [](const RecoveryEntry& a, const RecoveryEntry& b) { return a.saved < b.saved; });
  return found;
}

void RecoveryStore::discard(const RecoveryEntry& entry) {
  QFile::remove(entry.recoveryFile);
  QFile::remove(recordOf(entry.recoveryFile));
}

}  // namespace ergon::editor
