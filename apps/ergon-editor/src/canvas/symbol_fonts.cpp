#include "canvas/symbol_fonts.h"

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

}  // namespace ergon::editor
