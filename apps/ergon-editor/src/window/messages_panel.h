#pragma once
// The messages dock: build and run output, load errors, notes of the tools. Clicking a
// message asks the window to select the element it names.

#include <QListWidget>

namespace ergon::editor {

class MessagesPanel : public QListWidget {
  Q_OBJECT
 public:
  enum class Severity { Info, Warning, Error };
  explicit MessagesPanel(QWidget* parent = nullptr);

  /// Appends a message (several lines become several entries) and scrolls to it.
  void addMessage(const QString& text, Severity severity = Severity::Info);
  /// Every message's text, oldest first (tests).
  QStringList messages() const;

 Q_SIGNALS:
  /// A message was clicked (or activated): select what it names.
  void messageActivated(const QString& text);
};

}  // namespace ergon::editor
