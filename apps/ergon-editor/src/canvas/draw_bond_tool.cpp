#include "canvas/draw_bond_tool.h"

#include "canvas/canvas_style.h"
#include "canvas/endpoint_choice.h"
#include "ergon/edit/commands.h"

namespace ergon::editor {

bool DrawBondTool::startAt(const model::Component& component, const ElementItem& item,
                           QPointF pos, model::Endpoint* end, QString* why) {
  return chooseBondEnd(component, item, pos, end, why);
}

bool DrawBondTool::finishAt(const model::Component& component, const ElementItem& item,
                            QPointF pos, model::Endpoint* end, QString* why) {
  return chooseBondEnd(component, item, pos, end, why);
}

std::unique_ptr<edit::Command> DrawBondTool::connect(model::Endpoint from, model::Endpoint to) {
  model::Bond bond;
  bond.from = std::move(from);
  bond.to = std::move(to);
  return edit::addBond(context_.path(), std::move(bond));
}

QColor DrawBondTool::previewColor() const { return kInkColor; }

}  // namespace ergon::editor
