#include "canvas/diagram_export.h"

#include <QFileInfo>
#include <QImage>
#include <QPainter>
#include <QSvgGenerator>
#include <cmath>

#include "canvas/diagram_scene.h"

namespace ergon::editor {

namespace {

// Space around the drawing [scene units].
constexpr double kExportMargin = 20.0;

// Renders with the grid and the selection hidden, restoring both afterwards.
void renderClean(DiagramScene& scene, QPainter& painter, const QRectF& target, const QRectF& area) {
  edit::Selection selection = scene.selection();
  bool blocked = scene.blockSignals(true);
  scene.clearSelection();
  scene.setExporting(true);
  scene.render(&painter, target, area);
  scene.setExporting(false);
  scene.setSelection(selection);
  scene.blockSignals(blocked);
}

void setError(QString* error, const QString& text) {
  if (error) *error = text;
}

}  // namespace

QRectF exportArea(const DiagramScene& scene) {
  QRectF r = scene.itemsBoundingRect();
  if (r.isEmpty()) r = QRectF(0, 0, 100, 100);
  return r.adjusted(-kExportMargin, -kExportMargin, kExportMargin, kExportMargin);
}

bool writeSvg(DiagramScene& scene, const QString& file, const QString& title, QString* error) {
  QRectF area = exportArea(scene);
  QSvgGenerator svg;
  svg.setFileName(file);
  svg.setTitle(title);
  svg.setDescription("Bond graph exported by ergon-editor");
  svg.setSize(QSize(static_cast<int>(std::ceil(area.width())), static_cast<int>(std::ceil(area.height()))));
  svg.setViewBox(QRectF(0, 0, area.width(), area.height()));
  QPainter painter;
  if (!painter.begin(&svg)) {
    setError(error, "cannot write " + file);
    return false;
  }
  painter.setRenderHint(QPainter::Antialiasing);
  renderClean(scene, painter, QRectF(0, 0, area.width(), area.height()), area);
  painter.end();
  if (QFileInfo(file).size() <= 0) {
    setError(error, "cannot write " + file);
    return false;
  }
  return true;
}

bool writePng(DiagramScene& scene, const QString& file, double pixelsPerUnit, QString* error) {
  QRectF area = exportArea(scene);
  QSize size(static_cast<int>(std::ceil(area.width() * pixelsPerUnit)),
             static_cast<int>(std::ceil(area.height() * pixelsPerUnit)));
  QImage image(size, QImage::Format_ARGB32_Premultiplied);
  if (image.isNull()) {
    setError(error, "the diagram is too large for an image");
    return false;
  }
  image.fill(Qt::white);
  {
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setRenderHint(QPainter::TextAntialiasing);
    renderClean(scene, painter, QRectF(QPointF(0, 0), QSizeF(size)), area);
  }
  if (!image.save(file, "PNG")) {
    setError(error, "cannot write " + file);
    return false;
  }
  return true;
}

}  // namespace ergon::editor
