#include "canvas/draw_signal_tool.h"

#include "canvas/canvas_style.h"
#include "canvas/endpoint_choice.h"
#include "ergon/edit/commands.h"

namespace ergon::editor {

bool DrawSignalTool::startAt(const model::Component& component, const ElementItem& item,
                             QPointF pos, model::Endpoint* end, QString* why) {
  return chooseSignalSource(component, item, pos, end, why);
}

bool DrawSignalTool::finishAt(const model::Component& component, const ElementItem& item,
                              QPointF pos, model::Endpoint* end, QString* why) {
  return chooseSignalTarget(component, item, pos, end, why);
}

std::unique_ptr<edit::Command> DrawSignalTool::connect(model::Endpoint from, model::Endpoint to) {
  model::SignalLink link;
  link.from = std::move(from);
  link.to = std::move(to);
  return edit::addSignal(context_.path(), std::move(link));
}

QColor DrawSignalTool::previewColor() const { return kSignalColor; }

}  // namespace ergon::editor
