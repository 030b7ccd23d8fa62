#include "canvas/command_group.h"

namespace ergon::editor {

CommandGroup::CommandGroup(std::string text, std::vector<std::unique_ptr<edit::Command>> commands)
    : text_(std::move(text)), commands_(std::move(commands)) {}

void CommandGroup::apply(model::Component& top) {
  // Apply in order; on failure undo the applied part and pass the error on.
  size_t done = 0;
  try {
    for (; done < commands_.size(); ++done) commands_[done]->apply(top);
  } catch (...) {
    while (done > 0) commands_[--done]->revert(top);
    throw;
  }
}

void CommandGroup::revert(model::Component& top) {
  for (size_t i = commands_.size(); i > 0; --i) commands_[i - 1]->revert(top);
}

std::vector<edit::Change> CommandGroup::changes() const {
  std::vector<edit::Change> all;
  for (const auto& c : commands_) {
    auto more = c->changes();
    all.insert(all.end(), more.begin(), more.end());
  }
  return all;
}

}  // namespace ergon::editor
