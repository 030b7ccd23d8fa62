#include "ergon/model/document.h"

#include <cctype>

namespace ergon::model {

const Element* Component::findElement(const std::string& id) const {
  for (const auto& e : elements)
    if (e.id == id) return &e;
  return nullptr;
}

Element* Component::findElement(const std::string& id) {
  for (auto& e : elements)
    if (e.id == id) return &e;
  return nullptr;
}

const Parameter* Component::findParameter(const std::string& parameterName) const {
  for (const auto& p : parameters)
    if (p.name == parameterName) return &p;
  return nullptr;
}

// A plain scan: std::regex cost an eighth of the load time of large models.
bool isIdentifier(const std::string& text) {
  if (text.empty()) return false;
  auto letter = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_'; };
  if (!letter(text[0])) return false;
  for (char c : text)
    if (!letter(c) && std::isdigit(static_cast<unsigned char>(c)) == 0) return false;
  return true;
}

}  // namespace ergon::model
