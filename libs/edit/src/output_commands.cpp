#include "output_commands.h"

#include "component_data_commands.h"
#include "document_checks.h"

namespace ergon::edit {

OutputListCommand::OutputListCommand(ComponentPath path, std::string text, Edit edit)
    : path_(std::move(path)), text_(std::move(text)), edit_(std::move(edit)) {}

void OutputListCommand::apply(model::Component& top) {
  model::Component& component = componentAt(top, path_);
  // The first apply makes the new lists (and checks them) before anything changes.
  if (!after_) {
    Lists lists{component.outputs, component.plots};
    edit_(lists.outputs, lists.plots);
    checkOutputs(lists.outputs, path_);
    before_ = Lists{component.outputs, component.plots};
    after_ = std::move(lists);
  }
  component.outputs = after_->outputs;
  component.plots = after_->plots;
}

void OutputListCommand::revert(model::Component& top) {
  model::Component& component = componentAt(top, path_);
  component.outputs = before_->outputs;
  component.plots = before_->plots;
}

std::vector<Change> OutputListCommand::changes() const {
  return {Change{Change::Kind::Component, path_, {}}};
}

size_t requireOutput(const std::vector<model::Output>& outputs, const ComponentPath& path,
                     const std::string& name) {
  for (size_t i = 0; i < outputs.size(); ++i)
    if (outputs[i].name == name) return i;
  failAt(path, "", "there is no output \"" + name + "\"");
}

}  // namespace ergon::edit
