#include "canvas/instance_ports.h"

#include <algorithm>

#include "ergon/base/error.h"
#include "ergon/edit/commands.h"

namespace ergon::editor {

using model::ElementKind;

std::vector<std::string> canvasLibraryDirs(const std::string& file) {
  std::vector<std::string> dirs =
      model::ComponentLibrary().libraryDirsFor(file.empty() ? "." : file);
#ifdef ERGON_SOURCE_MODELS_DIR
  if (dirs.empty()) dirs.push_back(std::string(ERGON_SOURCE_MODELS_DIR) + "/library");
#endif
  return dirs;
}

const std::vector<PortSlot>& InstancePorts::portsOf(const edit::Session& session,
                                                    const edit::ComponentPath& path,
                                                    const std::string& ref) {
  auto found = cache_.find(ref);
  if (found != cache_.end()) return found->second;
  std::vector<PortSlot>& ports = cache_[ref];

  // Resolved as a connection's checks resolve it (edit::libraryResolver).
  std::shared_ptr<const model::Component> target;
  model::Element instance;
  instance.kind = ElementKind::Component;
  instance.properties["ref"] = ref;
  const edit::InstanceResolver resolve =
      edit::libraryResolver(session.file(), canvasLibraryDirs(session.file()));
  try {
    const model::Component* scope = &session.document();
    try {
      scope = &session.component(path);
    } catch (const Error&) {
    }
    target = resolve(*scope, session.document(), instance);
  } catch (const Error&) {
  }
  if (!target) return ports;

  // Its port elements, in document order.
  for (const auto& e : target->elements) {
    if (e.kind == ElementKind::PowerPort) ports.push_back({e.id, PortSlot::Role::Power, {}});
    if (e.kind == ElementKind::SignalInput) ports.push_back({e.id, PortSlot::Role::SignalIn, {}});
    if (e.kind == ElementKind::SignalOutput) ports.push_back({e.id, PortSlot::Role::SignalOut, {}});
    if (e.kind == ElementKind::Bundle) ports.push_back({e.id, PortSlot::Role::Bundle, {}});
  }
  return ports;
}

void InstancePorts::clear() {
  cache_.clear();
}

void addConnectedPorts(const model::Component& component, const std::string& id,
                       std::vector<PortSlot>& ports) {
  auto add = [&](const model::Endpoint& end, PortSlot::Role role) {
    if (end.element != id || end.port.empty()) return;
    bool known = std::any_of(ports.begin(), ports.end(),
                             [&](const PortSlot& p) { return p.name == end.port; });
    if (!known) ports.push_back({end.port, role, {}});
  };
  for (const auto& b : component.bonds) {
    add(b.from, PortSlot::Role::Power);
    add(b.to, PortSlot::Role::Power);
  }
  for (const auto& s : component.signals) {
    add(s.from, PortSlot::Role::SignalOut);
    add(s.to, PortSlot::Role::SignalIn);
  }
  for (const auto& k : component.connections) {
    add(k.from, PortSlot::Role::Bundle);
    add(k.to, PortSlot::Role::Bundle);
  }
}

}  // namespace ergon::editor
