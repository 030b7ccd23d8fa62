#include "paste_command.h"

#include <algorithm>
#include <cctype>
#include <set>

#include "document_checks.h"
#include "ergon/base/error.h"
#include "ergon/model/bgm_file.h"

namespace ergon::edit {

namespace {

// The id without its trailing digits ("C12" -> "C"), the stem of its fresh replacements.
std::string idStemOf(const std::string& id) {
  size_t end = id.size();
  while (end > 1 && std::isdigit(static_cast<unsigned char>(id[end - 1])))
    --end;
  return id.substr(0, end);
}

model::Point shifted(model::Point p, model::Point offset) {
  return {p.x + offset.x, p.y + offset.y};
}

}  // namespace

model::Component parseFragment(const std::string& text) {
  model::Component fragment = model::parseComponent(text, "the clipboard");
  // Elements, and bonds and links among them only.
  if (fragment.elements.empty()) throw InputError("the clipboard holds no elements to paste");
  auto checkEnds = [&](const auto& links, const char* word) {
    for (const auto& link : links)
      for (const auto* end : {&link.from, &link.to})
        if (!fragment.findElement(end->element))
          throw InputError(std::string("the clipboard is not a copied fragment: ") + word + " " +
                           link.from.text() + " -> " + link.to.text() + " names element '" +
                           end->element + "', which it does not hold");
  };
  checkEnds(fragment.bonds, "bond");
  checkEnds(fragment.signals, "signal");
  checkEnds(fragment.connections, "connection");
  return fragment;
}

model::Point fragmentCentre(const model::Component& fragment) {
  // The middle of the smallest and largest coordinates.
  if (fragment.elements.empty()) return {0, 0};
  model::Point low = fragment.elements.front().position, high = low;
  for (const auto& element : fragment.elements) {
    low = {std::min(low.x, element.position.x), std::min(low.y, element.position.y)};
    high = {std::max(high.x, element.position.x), std::max(high.y, element.position.y)};
  }
  return {(low.x + high.x) / 2, (low.y + high.y) / 2};
}

PasteCommand::PasteCommand(ComponentPath path, model::Component fragment, model::Point offset)
    : path_(std::move(path)), fragment_(std::move(fragment)), offset_(offset) {}

std::string PasteCommand::text() const {
  size_t n = fragment_.elements.size();
  return "Paste " + std::to_string(n) + (n == 1 ? " element" : " elements");
}

void PasteCommand::plan(const model::Component& component) {
  // New ids: each clashing one becomes its stem with the next free number.
  std::map<std::string, std::string> renamed;
  std::set<std::string> taken;
  std::vector<model::Element> elements;
  for (model::Element element : fragment_.elements) {
    std::string id = element.id;
    if (component.findElement(id) || taken.count(id)) id = freshId(component, idStemOf(id), taken);
    taken.insert(id);
    renamed[element.id] = id;
    element.id = id;
    element.position = shifted(element.position, offset_);
    checkElementFields(element, path_);
    elements.push_back(std::move(element));
  }

  // Bonds, links and connections follow the new ids and the offset; bonds and links are
  // checked among the pasted elements (their ports are free in the component). A connection
  // joins two pasted elements, which no other connection reaches: its bundles' types and
  // members the build checks, as it does for the copied document.
  model::Component scratch;
  scratch.elements = elements;
  auto follow = [&](auto link) {
    link.from.element = renamed.at(link.from.element);
    link.to.element = renamed.at(link.to.element);
    for (auto& p : link.points)
      p = shifted(p, offset_);
    return link;
  };
  for (const auto& bond : fragment_.bonds) {
    scratch.bonds.push_back(follow(bond));
    checkBond(scratch, path_, scratch.bonds.back(), static_cast<int>(scratch.bonds.size()) - 1);
  }
  for (const auto& link : fragment_.signals) {
    scratch.signals.push_back(follow(link));
    checkSignal(scratch, path_, scratch.signals.back(),
                static_cast<int>(scratch.signals.size()) - 1);
  }

  std::vector<model::Connection> connections;
  for (const auto& connection : fragment_.connections)
    connections.push_back(follow(connection));

  // Parameters and definitions the component does not have yet.
  std::vector<model::Parameter> parameters;
  for (const auto& p : fragment_.parameters)
    if (!component.findParameter(p.name)) parameters.push_back(p);
  std::map<std::string, std::shared_ptr<model::Component>> definitions;
  for (const auto& [name, definition] : fragment_.definitions)
    if (!component.definitions.count(name)) definitions[name] = definition;

  elements_ = std::move(elements);
  bonds_ = std::move(scratch.bonds);
  signals_ = std::move(scratch.signals);
  connections_ = std::move(connections);
  parameters_ = std::move(parameters);
  definitions_ = std::move(definitions);
  planned_ = true;
}

void PasteCommand::apply(model::Component& top) {
  model::Component& component = componentAt(top, path_);
  if (!planned_) plan(component);
  // Append, remembering where the pasted items start.
  elementsBefore_ = component.elements.size();
  bondsBefore_ = component.bonds.size();
  signalsBefore_ = component.signals.size();
  connectionsBefore_ = component.connections.size();
  parametersBefore_ = component.parameters.size();
  component.elements.insert(component.elements.end(), elements_.begin(), elements_.end());
  component.bonds.insert(component.bonds.end(), bonds_.begin(), bonds_.end());
  component.signals.insert(component.signals.end(), signals_.begin(), signals_.end());
  component.connections.insert(component.connections.end(), connections_.begin(),
                               connections_.end());
  component.parameters.insert(component.parameters.end(), parameters_.begin(), parameters_.end());
  for (const auto& [name, definition] : definitions_)
    component.definitions[name] = definition;
}

void PasteCommand::revert(model::Component& top) {
  model::Component& component = componentAt(top, path_);
  component.elements.resize(elementsBefore_);
  component.bonds.resize(bondsBefore_);
  component.signals.resize(signalsBefore_);
  component.connections.resize(connectionsBefore_);
  component.parameters.resize(parametersBefore_);
  for (const auto& [name, definition] : definitions_)
    component.definitions.erase(name);
}

std::vector<Change> PasteCommand::changes() const {
  std::vector<Change> changes{Change{Change::Kind::Elements, path_, ids()},
                              Change{Change::Kind::Bonds, path_, {}}};
  if (!parameters_.empty()) changes.push_back(Change{Change::Kind::Component, path_, {}});
  if (!definitions_.empty()) changes.push_back(Change{Change::Kind::Definitions, path_, {}});
  return changes;
}

std::vector<std::string> PasteCommand::ids() const {
  std::vector<std::string> ids;
  for (const auto& element : elements_)
    ids.push_back(element.id);
  return ids;
}

}  // namespace ergon::edit
