#include "canvas/connection_signature.h"

namespace ergon::editor {

std::string connectionSignature(const model::Component& component) {
  std::string s;
  s.reserve(24 * (component.bonds.size() + component.signals.size()));
  for (const auto& b : component.bonds) s += b.from.text() + ">" + b.to.text() + ";";
  s += "|";
  for (const auto& l : component.signals) s += l.from.text() + ">" + l.to.text() + ";";
  return s;
}

}  // namespace ergon::editor
