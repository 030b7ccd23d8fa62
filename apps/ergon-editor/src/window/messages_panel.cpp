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

void MessagesPanel::addMessage(const QString& text, Severity severity) {
  // One entry per line, coloured by severity, the time in the tooltip.
  const QString time = QTime::currentTime().toString("HH:mm:ss");
  for (const QString& line : text.split('\n', Qt::SkipEmptyParts)) {
    auto* item = new QListWidgetItem(line, this);
    item->setToolTip(time);
    if (severity == Severity::Error) item->setForeground(QColor(176, 0, 0));
    if (severity == Severity::Warning) item->setForeground(QColor(160, 96, 0));
  }
  scrollToBottom();
}

QStringList MessagesPanel::messages() const {
  QStringList texts;
  for (int i = 0; i < count(); ++i)
    texts << item(i)->text();
  return texts;
}

}  // namespace ergon::editor
