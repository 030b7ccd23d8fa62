#include "canvas/endpoint_choice.h"

#include <algorithm>
#include <set>

#include "canvas/element_item.h"

namespace ergon::editor {

using model::ElementKind;

namespace {

// Ports of `id` that bonds (or signal links ending there) already use.
std::set<std::string> usedBondPorts(const model::Component& c, const std::string& id) {
  std::set<std::string> used;
  for (const auto& b : c.bonds) {
    if (b.from.element == id) used.insert(b.from.port);
    if (b.to.element == id) used.insert(b.to.port);
  }
  return used;
}

std::set<std::string> usedInputs(const model::Component& c, const std::string& id) {
  std::set<std::string> used;
  for (const auto& s : c.signals)
    if (s.to.element == id) used.insert(s.to.port);
  return used;
}

// The first of `names` not in `used` (the first one when all are used).
std::string firstFree(const std::vector<std::string>& names, const std::set<std::string>& used) {
  for (const auto& n : names)
    if (!used.count(n)) return n;
  return names.empty() ? std::string() : names.front();
}

}  // namespace

bool chooseBundleEnd(const ElementItem& item, QPointF scenePos, bool pressed,
                     model::Endpoint* end) {
  end->element = item.id();
  end->port.clear();
  if (item.kind() == ElementKind::Bundle) return true;
  if (item.kind() != ElementKind::Component) return false;

  // An instance: the bundle port pressed, or the nearest one at the release.
  std::string port;
  if (pressed) {
    const std::string at = item.portAt(scenePos);
    for (const auto& p : item.symbol().ports)
      if (p.name == at && p.role == PortSlot::Role::Bundle) port = at;
  } else {
    port = item.portNear(scenePos, false, false, false, true);
  }
  end->port = port;
  return !port.empty();
}

bool chooseBondEnd(const model::Component& component, const ElementItem& item, QPointF scenePos,
                   model::Endpoint* end, QString* why) {
  const model::Element* e = component.findElement(item.id());
  if (e == nullptr) return false;
  end->element = e->id;
  end->port.clear();

  // Instances: the nearest power port, a free one first.
  if (e->kind == ElementKind::Component) {
    std::string near = item.portNear(scenePos, true, false, false);
    if (near.empty()) {
      *why = QString::fromStdString(e->id) + " has no power ports";
      return false;
    }
    auto used = usedBondPorts(component, e->id);
    if (used.count(near)) {
      for (const auto& p : item.symbol().ports)
        if (p.role == PortSlot::Role::Power && !used.count(p.name)) {
          near = p.name;
          break;
        }
    }
    end->port = near;
    return true;
  }
  if (!model::isPowerElement(e->kind)) {
    *why = "bonds connect power elements; " + QString::fromStdString(e->id) + " is a signal block";
    return false;
  }

  // Two-ports: the side nearer the mouse unless it is taken.
  const auto& names = model::powerPortNames(e->kind);
  if (names.size() == 2) {
    std::string near = item.portNear(scenePos, true, false, false);
    auto used = usedBondPorts(component, e->id);
    if (used.count(near)) near = near == names[0] ? names[1] : names[0];
    end->port = near;
  }
  return true;
}

bool chooseSignalSource(const model::Component& component, const ElementItem& item,
                        QPointF scenePos, model::Endpoint* end, QString* why) {
  const model::Element* e = component.findElement(item.id());
  if (e == nullptr) return false;
  end->element = e->id;
  end->port.clear();
  switch (e->kind) {
    // Blocks and input ports give their output.
    case ElementKind::SignalInput:
    case ElementKind::Expression:
    case ElementKind::Gain:
    case ElementKind::Sum:
    case ElementKind::Integrator:
    case ElementKind::Table:
      return true;
    case ElementKind::SignalOutput:
      *why = "an output port takes a signal; it gives none";
      return false;
    // Instances: their nearest output port.
    case ElementKind::Component:
      end->port = item.portNear(scenePos, false, false, true);
      if (end->port.empty()) *why = QString::fromStdString(e->id) + " has no signal outputs";
      return !end->port.empty();
    // IPC blocks: the return nearest the mouse.
    case ElementKind::Ipc:
      end->port = item.portNear(scenePos, false, false, true);
      if (end->port.empty())
        *why = QString::fromStdString(e->id) + " returns nothing; name its returns";
      return !end->port.empty();
    // Power elements: the variable that tells most about them.
    case ElementKind::C:
      end->port = "q";
      return true;
    case ElementKind::I:
      end->port = "p";
      return true;
    case ElementKind::ZeroJunction:
      end->port = "e";
      return true;
    case ElementKind::OneJunction:
      end->port = "f";
      return true;
    case ElementKind::Se:
      end->port = "f";
      return true;
    case ElementKind::Sf:
      end->port = "e";
      return true;
    case ElementKind::R:
      end->port = "f";
      return true;
    case ElementKind::TF:
    case ElementKind::GY:
    case ElementKind::MTF:
    case ElementKind::MGY:
      end->port = item.portNear(scenePos, true, false, false) == "p1" ? "f1" : "f2";
      return true;
    case ElementKind::PowerPort:
      *why = "sense a port's variables on the element it connects to";
      return false;
    default:
      // Other signal elements give their output.
      return model::isSignalBlock(e->kind);
  }
}

bool chooseSignalTarget(const model::Component& component, const ElementItem& item,
                        QPointF scenePos, model::Endpoint* end, QString* why) {
  const model::Element* e = component.findElement(item.id());
  if (e == nullptr) return false;
  end->element = e->id;
  end->port.clear();
  auto used = usedInputs(component, e->id);
  switch (e->kind) {
    // Single-input blocks: the block itself.
    case ElementKind::Gain:
    case ElementKind::Integrator:
    case ElementKind::Table:
    case ElementKind::SignalOutput:
      return true;
    // A sum: its named inputs, or in1, in2, ... one per sign.
    case ElementKind::Sum: {
      std::vector<std::string> names = e->inputs;
      if (names.empty()) {
        auto signs = e->properties.find("signs");
        size_t n = signs != e->properties.end() && signs->second.is_string()
                       ? signs->second.get<std::string>().size()
                       : 2;
        for (size_t i = 1; i <= n; ++i)
          names.push_back("in" + std::to_string(i));
      }
      end->port = firstFree(names, used);
      return true;
    }
    case ElementKind::Component:
      end->port = item.portNear(scenePos, false, true, false);
      if (end->port.empty()) *why = QString::fromStdString(e->id) + " has no signal inputs";
      return !end->port.empty();
    // IPC blocks: the input nearest the mouse, or the first free one when it is taken.
    case ElementKind::Ipc:
      end->port = item.portNear(scenePos, false, true, false);
      if (end->port.empty()) break;
      if (used.count(end->port)) end->port = firstFree(e->inputs, used);
      return true;
    case ElementKind::SignalInput:
      *why = "an input port gives a signal; it takes none";
      return false;
    default:
      break;
  }

  // Expressions and controlled power elements: their first unconnected named input.
  if (e->inputs.empty()) {
    *why = QString::fromStdString(e->id) + " has no signal inputs; name one in its properties";
    return false;
  }
  end->port = firstFree(e->inputs, used);
  return true;
}

}  // namespace ergon::editor
