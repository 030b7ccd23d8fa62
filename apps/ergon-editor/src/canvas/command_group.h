#pragma once
// Several commands as one user action (one undo step), e.g. reversing every selected bond.
// Applies them in order and reverts them in reverse order; when one fails, the ones already
// applied are reverted so that the document is unchanged.

#include <memory>
#include <string>
#include <vector>

#include "ergon/edit/session.h"

namespace ergon::editor {

class CommandGroup : public edit::Command {
 public:
  CommandGroup(std::string text, std::vector<std::unique_ptr<edit::Command>> commands);

  std::string text() const override { return text_; }
  void apply(model::Component& top) override;
  void revert(model::Component& top) override;
  std::vector<edit::Change> changes() const override;

 private:
  std::string text_;
  std::vector<std::unique_ptr<edit::Command>> commands_;
};

}  // namespace ergon::editor
