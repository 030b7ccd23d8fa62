#include "run/document_copy.h"

namespace ergon::editor {

model::Component deepCopy(const model::Component& document) {
  // Copy the component, then replace each shared definition by a deep copy of its own.
  model::Component copy = document;
  for (auto& [name, definition] : copy.definitions)
    if (definition) definition = std::make_shared<model::Component>(deepCopy(*definition));
  return copy;
}

}  // namespace ergon::editor
