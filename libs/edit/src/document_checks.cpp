#include "document_checks.h"

#include <algorithm>
#include <cmath>

#include "ergon/base/error.h"

namespace ergon::edit {

namespace {

// "C, e, q0": a list of names for messages.
std::string listText(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names)
    text += (text.empty() ? "" : ", ") + name;
  return text;
}

// isPropertyValue below `depth` levels of arrays.
bool isValueShape(const model::Value& value, int depth) {
  if (value.is_number() || value.is_string()) return true;
  if (!value.is_array() || depth >= 2) return false;
  for (const auto& x : value)
    if (!isValueShape(x, depth + 1)) return false;
  return true;
}

// The port a bond end occupies, "" for the only port of a one-port element named or not.
std::string occupiedPort(const model::Element& element, const model::Endpoint& end) {
  const auto& names = model::powerPortNames(element.kind);
  if (end.port.empty() && names.size() == 1) return names[0];
  return end.port;
}

// "bond force -> v" for messages.
std::string bondText(const model::Bond& bond) {
  return "bond " + bond.from.text() + " -> " + bond.to.text();
}

// Checks one end of a bond: the element exists and has the power port the end names.
const model::Element& checkBondEnd(const model::Component& component, const ComponentPath& path,
                                   const model::Bond& bond, const model::Endpoint& end) {
  const model::Element* element = component.findElement(end.element);
  if (!element) failAt(path, end.element, bondText(bond) + ": no such element");
  const std::string what = bondText(bond) + ": ";
  const std::string kind = model::kindName(element->kind);

  // Instances: "instance.port", the port being resolved only when the model is built.
  if (element->kind == model::ElementKind::Component) {
    if (end.port.empty())
      failAt(path, end.element,
             what + "name the instance's power port (\"" + end.element + ".port\")");
    return *element;
  }
  if (!model::isPowerElement(element->kind))
    failAt(path, end.element, what + "a " + kind + " block has no power port");

  // Junctions and component ports: unnamed ports.
  if (model::isJunction(element->kind) || element->kind == model::ElementKind::PowerPort) {
    if (!end.port.empty())
      failAt(path, end.element, what + "the ports of a " + kind + " have no names");
    return *element;
  }

  // One- and two-port elements: the port must be one of theirs.
  const auto& names = model::powerPortNames(element->kind);
  std::string port = occupiedPort(*element, end);
  if (std::find(names.begin(), names.end(), port) == names.end())
    failAt(path, end.element,
           what + kind + " has ports " + listText(names) +
               (end.port.empty() ? "; name one" : ", not \"" + end.port + "\""));
  return *element;
}

// The input a signal link feeds, "in" for single-input blocks named or not.
std::string fedInput(const model::Element& element, const model::Endpoint& end) {
  switch (element.kind) {
    case model::ElementKind::Gain:
    case model::ElementKind::Integrator:
    case model::ElementKind::Table:
    case model::ElementKind::SignalOutput:
      return end.port.empty() ? "in" : end.port;
    default:
      return end.port;
  }
}

// True when `input` is a signal input of `element` (for instances: any named port, resolved
// when the model is built).
bool hasInput(const model::Element& element, const std::string& input) {
  const auto& inputs = element.inputs;
  bool listed = std::find(inputs.begin(), inputs.end(), input) != inputs.end();
  switch (element.kind) {
    case model::ElementKind::Component:
      return !input.empty();
    case model::ElementKind::Gain:
    case model::ElementKind::Integrator:
    case model::ElementKind::Table:
    case model::ElementKind::SignalOutput:
      return input == "in";
    case model::ElementKind::Sum: {
      if (!inputs.empty()) return listed;
      auto signs = element.properties.find("signs");
      size_t n = signs != element.properties.end() && signs->second.is_string()
                     ? signs->second.get<std::string>().size()
                     : 0;
      for (size_t i = 1; i <= n; ++i)
        if (input == "in" + std::to_string(i)) return true;
      return false;
    }
    default:
      return listed;
  }
}

}  // namespace

std::string pathText(const ComponentPath& path) {
  std::string text;
  for (const auto& name : path)
    text += "#" + name;
  return text;
}

void failAt(const ComponentPath& path, const std::string& element, const std::string& message) {
  std::string where;
  if (!path.empty()) where += "component '" + pathText(path) + "': ";
  if (!element.empty()) where += "element '" + element + "': ";
  throw InputError(where + message);
}

int elementIndex(const model::Component& component, const std::string& id) {
  for (size_t i = 0; i < component.elements.size(); ++i)
    if (component.elements[i].id == id) return static_cast<int>(i);
  return -1;
}

model::Element& requireElement(model::Component& component, const ComponentPath& path,
                               const std::string& id) {
  model::Element* element = component.findElement(id);
  if (!element) failAt(path, id, "no such element");
  return *element;
}

void checkFreeId(const model::Component& component, const ComponentPath& path,
                 const std::string& id) {
  if (!model::isIdentifier(id)) failAt(path, "", "element id \"" + id + "\" is not an identifier");
  if (component.findElement(id)) failAt(path, id, "the id is already used");
}

std::string freshId(const model::Component& component, const std::string& base,
                    const std::set<std::string>& taken) {
  for (int n = 1;; ++n) {
    std::string id = base + std::to_string(n);
    if (!component.findElement(id) && !taken.count(id)) return id;
  }
}

std::string idStem(model::ElementKind kind) {
  if (kind == model::ElementKind::ZeroJunction) return "zero";
  if (kind == model::ElementKind::OneJunction) return "one";
  return model::kindName(kind);
}

bool isPropertyValue(const model::Value& value) {
  return isValueShape(value, 0);
}

void checkElementFields(const model::Element& element, const ComponentPath& path) {
  const std::string& id = element.id;
  const std::string kind = model::kindName(element.kind);

  // Vector size, as the reader accepts it.
  if (element.dim < 1 || element.dim > 1000)
    failAt(path, id, "\"dim\" must be an integer from 1 to 1000");

  // Properties: the kind's keys only, values of the file's shapes.
  const auto& keys = model::propertyKeys(element.kind);
  for (const auto& [key, value] : element.properties) {
    if (std::find(keys.begin(), keys.end(), key) == keys.end())
      failAt(path, id,
             "a " + kind + " has no property \"" + key + "\"" +
                 (keys.empty() ? "" : " (it has " + listText(keys) + ")"));
    if (!isPropertyValue(value))
      failAt(path, id, "\"" + key + "\" must be a number, an expression or an array of them");
  }

  // Instances: a reference, and overrides of valid shape; other kinds have no overrides.
  if (element.kind == model::ElementKind::Component) {
    auto ref = element.properties.find("ref");
    if (ref == element.properties.end() || !ref->second.is_string() ||
        ref->second.get<std::string>().empty())
      failAt(path, id, "a component instance needs \"ref\" (a string)");
  } else if (!element.overrides.empty()) {
    failAt(path, id, "only component instances take parameter overrides");
  }
  for (const auto& [name, value] : element.overrides)
    if (!model::isIdentifier(name) || !isPropertyValue(value))
      failAt(path, id, "override \"" + name + "\" must name a parameter and give a value");

  // Signal inputs: distinct identifiers.
  std::set<std::string> seen;
  for (const auto& input : element.inputs) {
    if (!model::isIdentifier(input))
      failAt(path, id, "input name \"" + input + "\" is not an identifier");
    if (!seen.insert(input).second) failAt(path, id, "input \"" + input + "\" is named twice");
  }

  // Geometry: finite numbers.
  if (!std::isfinite(element.position.x) || !std::isfinite(element.position.y) ||
      !std::isfinite(element.rotation))
    failAt(path, id, "position and rotation must be finite");
}

void checkBond(const model::Component& component, const ComponentPath& path,
               const model::Bond& bond, int ignore) {
  // Both ends exist and name real ports; no element is bonded to itself.
  const model::Element& from = checkBondEnd(component, path, bond, bond.from);
  const model::Element& to = checkBondEnd(component, path, bond, bond.to);
  if (from.id == to.id) failAt(path, from.id, bondText(bond) + " connects the element to itself");

  // A port other than a junction's carries one bond.
  for (const auto* end : {&bond.from, &bond.to}) {
    const model::Element& element = end == &bond.from ? from : to;
    if (model::isJunction(element.kind)) continue;
    std::string port = occupiedPort(element, *end);
    for (size_t i = 0; i < component.bonds.size(); ++i) {
      if (static_cast<int>(i) == ignore) continue;
      const model::Bond& other = component.bonds[i];
      for (const auto* otherEnd : {&other.from, &other.to})
        if (otherEnd->element == element.id && occupiedPort(element, *otherEnd) == port)
          failAt(path, element.id,
                 (port.empty() ? std::string("the port") : "port " + port) +
                     " already has a bond (" + bondText(other) + ")");
    }
  }
}

void checkSignal(const model::Component& component, const ComponentPath& path,
                 const model::SignalLink& link, int ignore) {
  const std::string what = "signal " + link.from.text() + " -> " + link.to.text() + ": ";

  // The source exists; an instance's source names one of its outputs.
  const model::Element* from = component.findElement(link.from.element);
  if (!from) failAt(path, link.from.element, what + "no such element");
  if (from->kind == model::ElementKind::Component && link.from.port.empty())
    failAt(path, from->id, what + "name the instance's output (\"" + from->id + ".output\")");

  // The destination is an input of its element.
  const model::Element* to = component.findElement(link.to.element);
  if (!to) failAt(path, link.to.element, what + "no such element");
  std::string input = fedInput(*to, link.to);
  if (!hasInput(*to, input))
    failAt(path, to->id,
           what + "\"" + (input.empty() ? to->id : input) + "\" is not an input of " +
               model::kindName(to->kind) + " '" + to->id + "'");

  // One link per input.
  for (size_t i = 0; i < component.signals.size(); ++i) {
    if (static_cast<int>(i) == ignore) continue;
    const model::SignalLink& other = component.signals[i];
    if (other.to.element == to->id && fedInput(*to, other.to) == input)
      failAt(
          path, to->id,
          what + "input \"" + input + "\" already has a signal (from " + other.from.text() + ")");
  }
}

}  // namespace ergon::edit
