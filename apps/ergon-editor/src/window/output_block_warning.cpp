#include "window/output_block_warning.h"

namespace ergon::editor {

QString outputBlockWarning(const std::string& id) {
  return QStringLiteral(
             "element '%1': an output block in the model's top component has no effect (it is "
             "a component's signal output port, not a model output): declare the model's "
             "outputs in the Outputs dock, or right-click a bond or element > Make output")
      .arg(QString::fromStdString(id));
}

std::set<std::string> topLevelOutputBlocks(const model::Component& top) {
  // A component with other ports (power ports, signal inputs, bundles) is one to instantiate,
  // such as a library file opened for editing: its output blocks are ports there.
  std::set<std::string> ids;
  for (const model::Element& e : top.elements) {
    if (e.kind == model::ElementKind::PowerPort || e.kind == model::ElementKind::SignalInput ||
        e.kind == model::ElementKind::Bundle)
      return {};
    if (e.kind == model::ElementKind::SignalOutput) ids.insert(e.id);
  }
  return ids;
}

}  // namespace ergon::editor
