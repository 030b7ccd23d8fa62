#include "window/messages_panel.h"

#include <QTime>

namespace ergon::editor {

MessagesPanel::MessagesPanel(QWidget* parent) : QListWidget(parent) {
  setWordWrap(true);
  setAlternatingRowColors(true);
  connect(this, &QListWidget::itemClicked, this,
          [this](QListWidgetItem* item) { Q_EMIT messageActivated(item->text()); });
  connect(this, &QListWidget::itemActivated, this,
          [this](QListWidgetItem* item) { Q_EMIT messageActivated(item->text()); });
}

void MessagesPanel::append(const Entry& entry) {
  // Coloured by severity, the time in the tooltip.
  auto* item = new QListWidgetItem(entry.text, this);
  item->setToolTip(entry.time);
  item->setData(Qt::UserRole, static_cast<int>(entry.severity));
  if (entry.severity == Severity::Error) item->setForeground(QColor(176, 0, 0));
  if (entry.severity == Severity::Warning) item->setForeground(QColor(160, 96, 0));
}

void MessagesPanel::addMessage(const QString& text, Severity severity) {
  addMessageTo(shown_, text, severity);
}

void MessagesPanel::addMessageTo(const void* key, const QString& text, Severity severity) {
  // One entry per line, to the list shown or kept for later.
  const QString time = QTime::currentTime().toString("HH:mm:ss");
  for (const QString& line : text.split('\n', Qt::SkipEmptyParts)) {
    if (key == shown_)
      append({line, severity, time});
    else
      hidden_[key].push_back({line, severity, time});
  }
  if (key == shown_) scrollToBottom();
  if (severity != Severity::Info) Q_EMIT problemsChanged(key);
}

void MessagesPanel::showDocument(const void* key) {
  if (key == shown_) return;
  // The list shown is kept; the other document's comes back.
  std::vector<Entry>& keep = hidden_[shown_];
  keep.clear();
  for (int i = 0; i < count(); ++i)
    keep.push_back({item(i)->text(), static_cast<Severity>(item(i)->data(Qt::UserRole).toInt()),
                    item(i)->toolTip()});
  clear();
  shown_ = key;
  auto found = hidden_.find(key);
  if (found != hidden_.end()) {
    for (const Entry& e : found->second)
      append(e);
    hidden_.erase(found);
  }
  scrollToBottom();
}

void MessagesPanel::clearDocument(const void* key) {
  const bool had = !problems(key).isEmpty();
  if (key == shown_)
    clear();
  else
    hidden_.erase(key);
  if (had) Q_EMIT problemsChanged(key);
}

QStringList MessagesPanel::problems(const void* key) const {
  QStringList texts;
  if (key == shown_) {
    for (int i = 0; i < count(); ++i)
      if (static_cast<Severity>(item(i)->data(Qt::UserRole).toInt()) != Severity::Info)
        texts << item(i)->text();
    return texts;
  }
  auto found = hidden_.find(key);
  if (found != hidden_.end())
    for (const Entry& e : found->second)
      if (e.severity != Severity::Info) texts << e.text;
  return texts;
}

void MessagesPanel::forgetDocument(const void* key) {
  hidden_.erase(key);
  if (key != shown_) return;
  clear();
  shown_ = nullptr;
}

QStringList MessagesPanel::messages() const {
  QStringList texts;
  for (int i = 0; i < count(); ++i)
    texts << item(i)->text();
  return texts;
}

}  // namespace ergon::editor
