#include "canvas/bend_handles.h"

#include "canvas/canvas_style.h"

namespace ergon::editor {

void paintBendHandles(QPainter& painter, const std::vector<QPointF>& line) {
  // White squares outlined in the selection colour, centred on the bend points.
  if (line.size() < 3) return;
  painter.save();
  painter.setPen(QPen(kSelectionColor, 1.0));
  painter.setBrush(Qt::white);
  const double h = kBendHandleSize / 2;
  for (size_t i = 1; i + 1 < line.size(); ++i)
    painter.drawRect(QRectF(line[i].x() - h, line[i].y() - h, kBendHandleSize, kBendHandleSize));
  painter.restore();
}

}  // namespace ergon::editor
