#pragma once
// Exports of the whole diagram (every item, without grid and selection) as SVG and PNG.

#include <QRectF>
#include <QString>

namespace ergon::editor {

class DiagramScene;

/// The part of the scene an export shows: every item plus a margin [scene units].
QRectF exportArea(const DiagramScene& scene);
/// Writes an SVG file (1 scene unit = 1 SVG user unit); false with `error` on failure.
bool writeSvg(DiagramScene& scene, const QString& file, const QString& title, QString* error);
/// Writes a PNG image at `pixelsPerUnit` pixels per scene unit on white.
bool writePng(DiagramScene& scene, const QString& file, double pixelsPerUnit, QString* error);

}  // namespace ergon::editor
