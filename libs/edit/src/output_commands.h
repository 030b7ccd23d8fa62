#pragma once
// Commands on a component's declared outputs, one at a time: add, rename (with the plot
// columns that name the output), change the expression or unit, remove.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ergon/edit/session.h"

namespace ergon::edit {

/// Replaces a component's outputs and plots with what `edit` makes of them, after
/// checkOutputs; keeps both lists before and after so that undo and redo restore them
/// exactly.
class OutputListCommand : public Command {
 public:
  /// Changes `outputs` and `plots` in place; throws InputError when it cannot.
  using Edit =
      std::function<void(std::vector<model::Output>& outputs, std::vector<model::PlotSpec>& plots)>;
  OutputListCommand(ComponentPath path, std::string text, Edit edit);
  std::string text() const override { return text_; }
  void apply(model::Component& top) override;
  void revert(model::Component& top) override;
  std::vector<Change> changes() const override;

 private:
  struct Lists {
    std::vector<model::Output> outputs;
    std::vector<model::PlotSpec> plots;
  };
  ComponentPath path_;
  std::string text_;
  Edit edit_;
  std::optional<Lists> before_, after_;
};

/// Index of output `name` in `outputs`, or InputError naming the component and the output.
size_t requireOutput(const std::vector<model::Output>& outputs, const ComponentPath& path,
                     const std::string& name);

}  // namespace ergon::edit
