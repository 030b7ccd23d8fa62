#include "window/value_text.h"

namespace ergon::editor {

QString valueToText(const model::Value& value) {
  if (value.is_null()) return {};
  if (value.is_string()) return QString::fromStdString(value.get<std::string>());
  return QString::fromStdString(value.dump());
}

model::Value valueFromText(const QString& text) {
  // Empty: no value; JSON numbers and arrays as such; anything else is an expression.
  const std::string trimmed = text.trimmed().toStdString();
  if (trimmed.empty()) return nullptr;
  const auto parsed = model::Value::parse(trimmed, nullptr, false);
  if (!parsed.is_discarded() && (parsed.is_number() || parsed.is_array())) return parsed;
  return trimmed;
}

}  // namespace ergon::editor
