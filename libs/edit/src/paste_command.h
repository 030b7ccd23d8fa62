#pragma once
// Pasting a copied fragment (see copyToText in commands.h).

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ergon/edit/session.h"

namespace ergon::edit {

/// The fragment clipboard text holds; InputError when it is not one (not a .bgm document,
/// no elements, or a bond, link or connection to an element it does not hold).
model::Component parseFragment(const std::string& text);
/// The centre of the box round a fragment's element positions [scene units].
model::Point fragmentCentre(const model::Component& fragment);

/// Appends a fragment's elements (moved by an offset, clashing ids renamed), bonds, links and
/// connections, and the parameters and definitions the component lacks; undo takes them off
/// the ends.
class PasteCommand : public Command {
 public:
  PasteCommand(ComponentPath path, model::Component fragment, model::Point offset);
  std::string text() const override;
  void apply(model::Component& top) override;
  void revert(model::Component& top) override;
  std::vector<Change> changes() const override;
  /// The ids the pasted elements got (after the first apply).
  std::vector<std::string> ids() const;

 private:
  // Renames and moves the fragment for `component` and checks it (first apply).
  void plan(const model::Component& component);

  ComponentPath path_;
  model::Component fragment_;
  model::Point offset_;
  bool planned_ = false;
  std::vector<model::Element> elements_;
  std::vector<model::Bond> bonds_;
  std::vector<model::SignalLink> signals_;
  std::vector<model::Connection> connections_;
  std::vector<model::Parameter> parameters_;
  std::map<std::string, std::shared_ptr<model::Component>> definitions_;
  size_t elementsBefore_ = 0, bondsBefore_ = 0, signalsBefore_ = 0, connectionsBefore_ = 0;
  size_t parametersBefore_ = 0;
};

}  // namespace ergon::edit
