#pragma once
// The messages dock: build and run output, load errors, notes of the tools. Clicking a
// message asks the window to select the element it names. Each document has its own list:
// the dock shows the current document's (showDocument), messages of another document wait
// in its list (addMessageTo), and a build or run clears its document's list first.

#include <QListWidget>
#include <map>
#include <vector>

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

  /// Shows the list of document `key` (null: the window's own), keeping the one shown.
  void showDocument(const void* key);
  /// Appends to the list of document `key` (shown at once when it is the one shown).
  void addMessageTo(const void* key, const QString& text, Severity severity = Severity::Info);
  /// Empties the list of document `key`.
  void clearDocument(const void* key);
  /// Drops the list of document `key` (it was closed).
  void forgetDocument(const void* key);
  /// The document whose list is shown.
  const void* shownDocument() const { return shown_; }
  /// The errors and warnings in the list of document `key` (what the canvas marks).
  QStringList problems(const void* key) const;

 Q_SIGNALS:
  /// The errors and warnings of document `key` changed (added or cleared).
  void problemsChanged(const void* key);
  /// A message was clicked (or activated): select what it names.
  void messageActivated(const QString& text);

 private:
  struct Entry {
    QString text;
    Severity severity;
    QString time;
  };
  void append(const Entry& entry);

  const void* shown_ = nullptr;
  std::map<const void*, std::vector<Entry>> hidden_;  ///< lists of the documents not shown
};

}  // namespace ergon::editor
