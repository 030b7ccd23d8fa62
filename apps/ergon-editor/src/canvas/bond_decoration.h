#pragma once
// How causality marks one bond: where its causal stroke goes and whether a finding colours it.

#include <QColor>
#include <QString>

#include "canvas/canvas_style.h"

namespace ergon::editor {

struct BondDecoration {
  /// The end that receives the effort (the stroke is drawn there, across the bond).
  enum class Stroke { None, AtFrom, AtTo };
  Stroke stroke = Stroke::None;
  bool finding = false;       ///< derivative storage, arbitrary choice or conflict
  QColor color = kInkColor;   ///< colour of the bond (a finding's colour when `finding`)
  QString note;               ///< why the bond is coloured, for the tooltip ("" when plain)
};

}  // namespace ergon::editor
