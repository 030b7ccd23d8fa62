#pragma once
// Making a component from a selection (see makeComponent in commands.h).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ergon/edit/commands.h"

namespace ergon::edit {

/// Moves the selected elements into a new definition and puts an instance of it in their
/// place; keeps the component before and after (and, inside a definition, the top
/// component's outputs and plots, which follow the moved elements), so that undo and redo
/// restore them exactly.
class MakeComponentCommand : public Command {
 public:
  MakeComponentCommand(ComponentPath path, Selection selection, std::string name,
                       std::string instanceId);
  std::string text() const override;
  void apply(model::Component& top) override;
  void revert(model::Component& top) override;
  std::vector<Change> changes() const override;

 private:
  // The component with the selection replaced by the instance (first apply).
  model::Component build(const model::Component& component) const;

  // The top component's outputs and plots, which name elements through instances.
  struct TopNames {
    std::vector<model::Output> outputs;
    std::vector<model::PlotSpec> plots;
  };

  ComponentPath path_;
  Selection selection_;
  std::string name_, instanceId_;
  std::optional<model::Component> before_, after_;
  std::optional<TopNames> topBefore_, topAfter_;  ///< for a definition's path only
};

}  // namespace ergon::edit
