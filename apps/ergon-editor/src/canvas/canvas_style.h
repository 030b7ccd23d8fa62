#pragma once
// Sizes and colours shared by the canvas items and tools (scene units: 1 = one diagram unit
// of the .bgm file).

#include <QColor>

namespace ergon::editor {

inline constexpr double kGridStep = 20.0;            ///< grid spacing [scene units]
inline constexpr double kSymbolMargin = 4.0;         ///< space around a symbol's text
inline constexpr double kProblemMargin = 3.0;        ///< a problem's outline outside the body
inline constexpr double kPortRadius = 3.5;           ///< port marker radius
inline constexpr double kHalfArrowLength = 10.0;     ///< length of the bond's half-arrow barb
inline constexpr double kSignalArrowLength = 9.0;    ///< length of a signal link's arrowhead
inline constexpr double kCausalStrokeLength = 14.0;  ///< causal stroke, across the bond
inline constexpr double kPickWidth = 8.0;            ///< width of a line's hit area
inline constexpr double kBendHandleSize = 6.0;       ///< side of a selected line's bend handles
inline constexpr int kSymbolFontSize = 13;           ///< [pt] bond-graph symbol text
inline constexpr int kCaptionFontSize = 8;           ///< [pt] ids and labels
/// [screen pixels] Level of detail: a label whose font would be drawn with a smaller pixel
/// size on screen is left out (drawn again when zoomed in), so that a large diagram at fit
/// size is not a smear of text.
inline constexpr double kMinLabelPixels = 6.0;

// Colours of the diagram.
inline const QColor kInkColor{20, 20, 20};
inline const QColor kCaptionColor{90, 90, 90};
inline const QColor kSelectionColor{30, 110, 230};
inline const QColor kProblemColor{200, 0, 0};  ///< outline of an element with a problem
inline const QColor kSignalColor{30, 100, 60};
inline const QColor kGridColor{220, 220, 225};
inline const QColor kBlockFill{245, 248, 252};
inline const QColor kInstanceFill{250, 246, 236};
/// A bond-graph symbol's text too small to read (level of detail): a bar where it would be.
inline const QColor kGreekedTextColor{175, 175, 180};
// Causality findings drawn on bonds.
inline const QColor kDerivativeColor{200, 40, 40};  ///< storage in derivative causality
inline const QColor kArbitraryColor{220, 130, 0};   ///< arbitrary choice (algebraic loop)
inline const QColor kConflictColor{170, 0, 170};    ///< causal rules clash

}  // namespace ergon::editor
