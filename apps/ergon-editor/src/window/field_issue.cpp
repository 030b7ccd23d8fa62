#include "window/field_issue.h"

#include <QLineEdit>
#include <QVariant>

namespace ergon::editor {

QString issueWithCaret(const QString& text, const ExpressionIssue& issue) {
  // The caret sits under the character the position counts from 0.
  QString message = QString::fromStdString(issue.message);
  if (issue.position < 0) return message;
  return message + "\n" + text + "\n" + QString(issue.position, ' ') + "^";
}

void markField(QLineEdit* edit, const QString& problem) {
  // Colour, tooltip and the property the docks read back.
  edit->setProperty("problem", problem);
  edit->setStyleSheet(problem.isEmpty() ? QString() : QString(kInvalidFieldStyle));
  edit->setToolTip(problem);
}

QString fieldMark(const QLineEdit* edit) {
  return edit ? edit->property("problem").toString() : QString();
}

}  // namespace ergon::editor
