#pragma once
// How a field or table cell whose text is refused while it is typed is shown, the same in
// every dock: red (kInvalidFieldStyle for a line edit, kInvalidFieldColour for a cell), the
// message in its tooltip, and the message with the text and a caret under the position the
// check stopped at (issueWithCaret) on a line below the form or table.

#include <QColor>
#include <QString>

#include "window/expression_check.h"

class QLineEdit;

namespace ergon::editor {

/// The style sheet of a line edit whose text is refused.
inline const char* const kInvalidFieldStyle =
    "QLineEdit { background: #ffd6d6; border: 1px solid #c00000; }";
/// The background of a table cell whose text is refused (the same red as the style).
inline const QColor kInvalidFieldColour{255, 214, 214};

/// The message of an expression issue, then `text` and a caret under the issue's position on
/// two more lines ("at character 5: ...", "1/(k", "    ^"); the message alone when the issue
/// has no position.
QString issueWithCaret(const QString& text, const ExpressionIssue& issue);

/// Marks `edit` as holding refused text when `problem` is not empty (red, the problem in its
/// tooltip and in its "problem" property), as valid when it is.
void markField(QLineEdit* edit, const QString& problem);

/// The "problem" property markField set on `edit` ("" when valid).
QString fieldMark(const QLineEdit* edit);

}  // namespace ergon::editor
