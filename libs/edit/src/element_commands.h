#pragma once
// Commands on elements: add, move, rotate, set a property, edit the fields (see commands.h).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ergon/edit/commands.h"
#include "ergon/edit/session.h"

namespace ergon::edit {

/// The positions `alignment` gives `positions` (fewer than two: as they are).
std::vector<model::Point> alignedPositions(std::vector<model::Point> positions,
                                           Alignment alignment);

/// Appends an element, under a fresh id when its own is empty or taken.
class AddElementCommand : public Command {
 public:
  AddElementCommand(ComponentPath path, model::Element element);
  std::string text() const override;
  void apply(model::Component& top) override;
  void revert(model::Component& top) override;
  std::vector<Change> changes() const override;
  /// The id the last apply() used.
  const std::string& id() const { return id_; }

 private:
  ComponentPath path_;
  model::Element element_;  ///< as asked for (its id may be empty)
  std::string id_;
};

/// Moves elements and the bend points of the bonds and links between two of them; keeps the
/// old and new coordinates so that undo restores them bit for bit.
class MoveElementsCommand : public Command {
 public:
  /// New positions from the old ones, in ids order (alignments).
  using Layout = std::function<std::vector<model::Point>(const std::vector<model::Point>&)>;
  MoveElementsCommand(ComponentPath path, std::vector<std::string> ids, model::Point delta,
                      long dragId);
  /// Moves each element where `layout` puts it, named `text` ("Align 3 elements").
  MoveElementsCommand(ComponentPath path, std::vector<std::string> ids, Layout layout,
                      std::string text);
  std::string text() const override;
  void apply(model::Component& top) override;
  void revert(model::Component& top) override;
  std::vector<Change> changes() const override;
  bool mergeWith(const Command& next) override;
  long mergeKey() const override { return dragId_; }

 private:
  // Bend points of one bond or link, by index, before and after the move.
  struct Points {
    int index = 0;
    std::vector<model::Point> before, after;
  };
  // Computes the new coordinates from the document (first apply).
  void plan(const model::Component& component);
  // Writes positions and bend points, the new ones or the old ones.
  void write(model::Component& component, bool after) const;

  ComponentPath path_;
  std::vector<std::string> ids_;
  model::Point delta_;
  long dragId_;
  Layout layout_;     ///< set: the positions come from it instead of delta_
  std::string text_;  ///< with a layout: the menu text
  bool planned_ = false;
  std::vector<model::Point> before_, after_;  ///< element positions, in ids_ order
  std::vector<Points> bonds_, signals_;
};

/// Rotates elements about their own positions; keeps the old angles.
class RotateElementsCommand : public Command {
 public:
  RotateElementsCommand(ComponentPath path, std::vector<std::string> ids, double degrees);
  std::string text() const override;
  void apply(model::Component& top) override;
  void revert(model::Component& top) override;
  std::vector<Change> changes() const override;

 private:
  ComponentPath path_;
  std::vector<std::string> ids_;
  double degrees_;
  std::vector<double> before_;  ///< [deg], in ids_ order
};

/// Replaces one element, all but its id and kind (setElementProperty and editElement).
class ReplaceElementCommand : public Command {
 public:
  /// `change` makes the new element from the current one; it runs at the first apply.
  ReplaceElementCommand(ComponentPath path, std::string id, std::string text,
                        std::function<model::Element(const model::Element&)> change);
  std::string text() const override { return text_; }
  void apply(model::Component& top) override;
  void revert(model::Component& top) override;
  std::vector<Change> changes() const override;

 private:
  ComponentPath path_;
  std::string id_;
  std::string text_;
  std::function<model::Element(const model::Element&)> change_;
  std::optional<model::Element> before_, after_;
};

}  // namespace ergon::edit
