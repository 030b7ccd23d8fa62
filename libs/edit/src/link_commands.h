#pragma once
// Commands on bonds and signal links: add one, reverse a bond, set bend points.

#include <string>
#include <vector>

#include "ergon/edit/session.h"

namespace ergon::edit {

/// Appends a bond (checked: existing ends and ports, one bond per port).
class AddBondCommand : public Command {
 public:
  AddBondCommand(ComponentPath path, model::Bond bond);
  std::string text() const override;
  void apply(model::Component& top) override;
  void revert(model::Component& top) override;
  std::vector<Change> changes() const override;

 private:
  ComponentPath path_;
  model::Bond bond_;
};

/// Appends a signal link (checked: existing ends, a real input fed once).
class AddSignalCommand : public Command {
 public:
  AddSignalCommand(ComponentPath path, model::SignalLink link);
  std::string text() const override;
  void apply(model::Component& top) override;
  void revert(model::Component& top) override;
  std::vector<Change> changes() const override;

 private:
  ComponentPath path_;
  model::SignalLink link_;
};

/// Swaps the ends of a bond and reverses its bend points (its own inverse).
class ReverseBondCommand : public Command {
 public:
  ReverseBondCommand(ComponentPath path, int index);
  std::string text() const override { return "Reverse bond"; }
  void apply(model::Component& top) override;
  void revert(model::Component& top) override { apply(top); }
  std::vector<Change> changes() const override;

 private:
  ComponentPath path_;
  int index_;
};

/// Sets the bend points of a bond (`Link` = model::Bond), a signal link (model::SignalLink) or
/// a connection between bundles (model::Connection).
template <typename Link>
class SetPointsCommand : public Command {
 public:
  SetPointsCommand(ComponentPath path, int index, std::vector<model::Point> points);
  std::string text() const override;
  void apply(model::Component& top) override;
  void revert(model::Component& top) override;
  std::vector<Change> changes() const override;

 private:
  ComponentPath path_;
  int index_;
  std::vector<model::Point> before_, after_;
};

}  // namespace ergon::edit
