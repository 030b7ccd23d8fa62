#pragma once
// Removing a selection: elements, bonds and links, with the bonds and links of the removed
// elements.

#include <string>
#include <utility>
#include <vector>

#include "ergon/edit/commands.h"

namespace ergon::edit {

/// Removes the selection; keeps every removed item with its index, so that undo puts each
/// back where it was.
class RemoveItemsCommand : public Command {
 public:
  RemoveItemsCommand(ComponentPath path, Selection selection);
  std::string text() const override;
  void apply(model::Component& top) override;
  void revert(model::Component& top) override;
  std::vector<Change> changes() const override;

 private:
  ComponentPath path_;
  Selection selection_;
  std::vector<std::pair<int, model::Element>> elements_;  ///< removed, by ascending index
  std::vector<std::pair<int, model::Bond>> bonds_;
  std::vector<std::pair<int, model::SignalLink>> signals_;
  std::vector<std::pair<int, model::Connection>> connections_;
};

}  // namespace ergon::edit
