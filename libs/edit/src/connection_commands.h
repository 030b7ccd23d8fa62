#pragma once
// The command that adds a connection between two bundles, and the resolver of instances its
// checks use.

#include <string>
#include <vector>

#include "ergon/edit/commands.h"

namespace ergon::edit {

/// Appends a connection, checked as the build checks it (model/bundle_connection.h): both
/// ends are bundles that fit member by member, and neither bundle has a connection already.
class AddConnectionCommand : public Command {
 public:
  AddConnectionCommand(ComponentPath path, model::Connection connection, InstanceResolver resolve);
  std::string text() const override;
  void apply(model::Component& top) override;
  void revert(model::Component& top) override;
  std::vector<Change> changes() const override;

 private:
  ComponentPath path_;
  model::Connection connection_;
  InstanceResolver resolve_;
};

}  // namespace ergon::edit
