#pragma once
// The DrawBond tool: drag from one power element to another; the bond points from the
// element pressed to the element released on (its half-arrow at the release end).

#include "canvas/connect_tool.h"

namespace ergon::editor {

class DrawBondTool : public ConnectTool {
 public:
  using ConnectTool::ConnectTool;

 protected:
  bool startAt(const model::Component& component, const ElementItem& item, QPointF pos,
               model::Endpoint* end, QString* why) override;
  bool finishAt(const model::Component& component, const ElementItem& item, QPointF pos,
                model::Endpoint* end, QString* why) override;
  std::unique_ptr<edit::Command> connect(model::Endpoint from, model::Endpoint to) override;
  QColor previewColor() const override;
};

}  // namespace ergon::editor
