#include "ergon/model/document.h"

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

}  // namespace ergon::model
