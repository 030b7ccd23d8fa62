#pragma once
// Renaming an element, with everything in its component that names it.

#include <optional>
#include <string>
#include <vector>

#include "ergon/edit/session.h"

namespace ergon::edit {

/// Renames an element; bonds, signal links, outputs, plot series and the inputs that the
/// element feeds under its own name (a link "drag" -> "net.drag") follow. Inside a
/// definition, the ends of bonds and links to a renamed port ("cell.left") in the component
/// holding the definition follow, and so do the top component's outputs and plot columns that
/// name the element through instances ("cell.spring.q"). Keeps the lists it changes, along
/// the path from the top, before and after, so that undo and redo restore them exactly.
class RenameElementCommand : public Command {
 public:
  RenameElementCommand(ComponentPath path, std::string id, std::string newId);
  std::string text() const override;
  void apply(model::Component& top) override;
  void revert(model::Component& top) override;
  std::vector<Change> changes() const override;

 private:
  // The parts of a component a rename changes.
  struct Parts {
    std::vector<model::Element> elements;
    std::vector<model::Bond> bonds;
    std::vector<model::SignalLink> signals;
    std::vector<model::Connection> connections;
    std::vector<model::Output> outputs;
    std::vector<model::PlotSpec> plots;
  };
  // The parts of every component from the top down to the one at path_, and back.
  std::vector<Parts> partsAlong(model::Component& top) const;
  void restore(model::Component& top, const std::vector<Parts>& parts) const;
  // Renames in place (first apply).
  void rename(model::Component& top) const;

  ComponentPath path_;
  std::string id_, newId_;
  std::optional<std::vector<Parts>> before_, after_;
};

}  // namespace ergon::edit
