#include "plot/plot_style.h"

#include <array>

namespace ergon::editor {

QColor seriesColor(int series) {
  // Ten well-separated hues, then the cycle again a little darker.
  static const std::array<QColor, 10> kColors = {
      QColor(31, 100, 180), QColor(230, 110, 20), QColor(40, 150, 50),   QColor(200, 30, 40),
      QColor(130, 90, 180), QColor(140, 80, 60),  QColor(220, 100, 180), QColor(100, 100, 100),
      QColor(170, 170, 30), QColor(20, 170, 190)};
  const int n = static_cast<int>(kColors.size());
  const int k = series < 0 ? 0 : series;
  QColor c = kColors[static_cast<size_t>(k % n)];
  return k < n ? c : c.darker(100 + 30 * (k / n));
}

QPen seriesPen(int series, int run) {
  // The run picks the dash pattern; every fourth run the colour gets lighter.
  static const std::array<Qt::PenStyle, 4> kStyles = {Qt::SolidLine, Qt::DashLine, Qt::DotLine,
                                                      Qt::DashDotLine};
  const int r = run < 0 ? 0 : run;
  const int n = static_cast<int>(kStyles.size());
  QColor color = seriesColor(series);
  if (r >= n) color = color.lighter(100 + 35 * (r / n));
  QPen pen(color);
  pen.setWidthF(1.6);
  pen.setStyle(kStyles[static_cast<size_t>(r % n)]);
  return pen;
}

}  // namespace ergon::editor
