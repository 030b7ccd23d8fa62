#include "rename_element.h"

#include <algorithm>

#include "document_checks.h"
#include "expression_names.h"
#include "local_definitions.h"

namespace ergon::edit {

RenameElementCommand::RenameElementCommand(ComponentPath path, std::string id, std::string newId)
    : path_(std::move(path)), id_(std::move(id)), newId_(std::move(newId)) {}

std::string RenameElementCommand::text() const {
  return "Rename '" + id_ + "' to '" + newId_ + "'";
}

std::vector<RenameElementCommand::Parts> RenameElementCommand::partsAlong(
    model::Component& top) const {
  std::vector<Parts> parts;
  for (size_t depth = 0; depth <= path_.size(); ++depth) {
    const model::Component& c =
        componentAt(top, ComponentPath(path_.begin(), path_.begin() + static_cast<long>(depth)));
    parts.push_back({c.elements, c.bonds, c.signals, c.connections, c.outputs, c.plots});
  }
  return parts;
}

void RenameElementCommand::restore(model::Component& top, const std::vector<Parts>& parts) const {
  for (size_t depth = 0; depth <= path_.size(); ++depth) {
    model::Component& c =
        componentAt(top, ComponentPath(path_.begin(), path_.begin() + static_cast<long>(depth)));
    const Parts& p = parts[depth];
    c.elements = p.elements;
    c.bonds = p.bonds;
    c.signals = p.signals;
    c.connections = p.connections;
    c.outputs = p.outputs;
    c.plots = p.plots;
  }
}

void RenameElementCommand::rename(model::Component& top) const {
  model::Component& component = componentAt(top, path_);
  // The element itself.
  model::Element& element = *component.findElement(id_);
  element.id = newId_;

  // Bond and link ends.
  auto renameEnds = [&](auto& links) {
    for (auto& link : links)
      for (auto* end : {&link.from, &link.to})
        if (end->element == id_) end->element = newId_;
  };
  renameEnds(component.bonds);
  renameEnds(component.signals);
  renameEnds(component.connections);

  // Outputs: dotted references, and the bare id unless a parameter has that name.
  auto isParameter = [&](const std::string& name) {
    return component.findParameter(name) != nullptr;
  };
  for (auto& output : component.outputs)
    output.expr = renameReferences(output.expr, id_, newId_, isParameter);

  // Plot columns: variables under the element ("id.p"); a bare name is an output's.
  auto always = [](const std::string&) { return true; };
  for (auto& plot : component.plots)
    for (auto& series : plot.series) {
      series.y = renameReferences(series.y, id_, newId_, always);
      series.x = renameReferences(series.x, id_, newId_, always);
    }

  // Inputs named after the element that feeds them ("drag" -> "net.drag") take the new name,
  // in the input list, the link and the element's expressions.
  for (auto& link : component.signals) {
    if (link.from.element != newId_ || link.to.port != id_) continue;
    model::Element* target = component.findElement(link.to.element);
    if (!target) continue;
    auto& inputs = target->inputs;
    auto input = std::find(inputs.begin(), inputs.end(), id_);
    if (input == inputs.end() || std::find(inputs.begin(), inputs.end(), newId_) != inputs.end())
      continue;
    *input = newId_;
    link.to.port = newId_;
    for (auto& [key, value] : target->properties)
      if (key != "ref" && key != "file" && key != "script")
        value = renameValueReferences(value, id_, newId_);
  }
  if (path_.empty()) return;

  // A port of a definition: the bonds and links to it from outside, in the component that
  // holds the definition, name it through the instances.
  const bool port = element.kind == model::ElementKind::PowerPort ||
                    element.kind == model::ElementKind::SignalInput ||
                    element.kind == model::ElementKind::SignalOutput ||
                    element.kind == model::ElementKind::Bundle;
  if (port) {
    model::Component& parent = componentAt(top, ComponentPath(path_.begin(), path_.end() - 1));
    for (const auto& instance : instancesOf(parent, path_.back())) {
      auto renamePortEnds = [&](auto& links) {
        for (auto& link : links)
          for (auto* end : {&link.from, &link.to})
            if (end->element == instance && end->port == id_) end->port = newId_;
      };
      renamePortEnds(parent.bonds);
      renamePortEnds(parent.signals);
      renamePortEnds(parent.connections);
      // A bundle's members are named through it from outside ("body.a.t").
      if (element.kind == model::ElementKind::Bundle) {
        auto renameMemberEnds = [&](auto& links) {
          for (auto& link : links)
            for (auto* end : {&link.from, &link.to})
              if (end->element == instance && end->port.rfind(id_ + ".", 0) == 0)
                end->port = newId_ + end->port.substr(id_.size());
        };
        renameMemberEnds(parent.bonds);
        renameMemberEnds(parent.signals);
      }
    }
  }

  // The top component's outputs and plot columns that reach the element through instances.
  for (const auto& instance : instanceNames(top, path_)) {
    const std::string from = instance + "." + id_, to = instance + "." + newId_;
    for (auto& output : top.outputs)
      output.expr = renameReferences(output.expr, from, to);
    for (auto& plot : top.plots)
      for (auto& series : plot.series) {
        series.y = renameReferences(series.y, from, to);
        series.x = renameReferences(series.x, from, to);
      }
  }
}

void RenameElementCommand::apply(model::Component& top) {
  if (!after_) {
    // Check, then rename keeping the parts before and after.
    model::Component& component = componentAt(top, path_);
    requireElement(component, path_, id_);
    if (newId_ == id_) failAt(path_, id_, "the element already has this id");
    checkFreeId(component, path_, newId_);
    before_ = partsAlong(top);
    rename(top);
    after_ = partsAlong(top);
    return;
  }
  restore(top, *after_);
}

void RenameElementCommand::revert(model::Component& top) {
  restore(top, *before_);
}

std::vector<Change> RenameElementCommand::changes() const {
  std::vector<Change> changes{Change{Change::Kind::Elements, path_, {id_, newId_}},
                              Change{Change::Kind::Bonds, path_, {}},
                              Change{Change::Kind::Component, path_, {}}};
  // Inside a definition: links to its ports outside, the top component's outputs.
  if (!path_.empty()) {
    changes.push_back(
        Change{Change::Kind::Bonds, ComponentPath(path_.begin(), path_.end() - 1), {}});
    changes.push_back(Change{Change::Kind::Component, {}, {}});
  }
  return changes;
}

}  // namespace ergon::edit
