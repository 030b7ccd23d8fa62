#include "canvas/symbol_fonts.h"

#include <QFontInfo>

#include "canvas/canvas_style.h"

namespace ergon::editor {

const QFont& symbolFont() {
  static const QFont font = [] {
    QFont f("Sans Serif");
    f.setPointSize(kSymbolFontSize);
    return f;
  }();
  return font;
}

const QFont& captionFont() {
  static const QFont font = [] {
    QFont f("Sans Serif");
    f.setPointSize(kCaptionFontSize);
    return f;
  }();
  return font;
}

double screenPixelSize(const QFont& font, double scale) {
  // The font's pixel size in scene units (points at the screen's resolution), scaled.
  return QFontInfo(font).pixelSize() * scale;
}

bool labelReadable(const QFont& font, double scale) {
  return screenPixelSize(font, scale) >= kMinLabelPixels;
}

}  // namespace ergon::editor
