#pragma once
// The DrawSignal tool: drag from a signal source (block, sensed power element, instance
// output) to a signal input; one addSignal command.

#include "canvas/connect_tool.h"

namespace ergon::editor {

class DrawSignalTool : public ConnectTool {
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
