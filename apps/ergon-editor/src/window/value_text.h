#pragma once
// Property and parameter values as the text fields show them: expressions as written,
// numbers and arrays as JSON.

#include <QString>

#include "ergon/model/document.h"

namespace ergon::editor {

/// "1/k" for an expression, "4.0" for a number, "[1.0, 2.0]" for an array; "" for null.
QString valueToText(const model::Value& value);
/// Inverse: a number or an array when the text is one in JSON, null when empty, else the
/// text as an expression string.
model::Value valueFromText(const QString& text);

}  // namespace ergon::editor
