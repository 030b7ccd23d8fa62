#pragma once
// The graphics item of one connection between two bundle ports (model::Connection), by index
// into the component's connections: one thick line, drawn as a cable (a dark band with a light
// core) through its bend points, so that it reads apart from bonds and signal links; its
// tooltip names the two ends (the scene's adds the members it joins).

#include "canvas/line_item.h"

namespace ergon::editor {

class ConnectionItem : public LineItem {
 public:
  enum { Type = UserType + 5 };
  explicit ConnectionItem(int index);

  int type() const override { return Type; }
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;
};

}  // namespace ergon::editor
