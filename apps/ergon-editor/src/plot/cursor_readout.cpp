#include "plot/cursor_readout.h"

#include <cmath>
#include <limits>

#include <QStringList>
#include "plot/qcustomplot_header.h"

namespace ergon::editor {

namespace {

// The value of the graph sample whose key is nearest `x`; false when the graph is empty.
bool nearestByKey(const QCPGraph& graph, double x, double* key, double* value) {
  const auto data = graph.data();
  if (data->isEmpty()) return false;
  auto it = data->findBegin(x, false);
  if (it == data->constEnd()) --it;
  // findBegin gives the first sample at or after x; the one before may be nearer.
  if (it != data->constBegin()) {
    auto before = it - 1;
    if (std::abs(before->key - x) < std::abs(it->key - x)) it = before;
  }
  *key = it->key;
  *value = it->value;
  return true;
}

// The curve point nearest `pixel` on screen; false when the curve is empty.
bool nearestOnScreen(const QCPCurve& curve, QPointF pixel, double* key, double* value) {
  const auto data = curve.data();
  double best = std::numeric_limits<double>::infinity();
  for (auto it = data->constBegin(); it != data->constEnd(); ++it) {
    const double dx = curve.keyAxis()->coordToPixel(it->key) - pixel.x();
    const double dy = curve.valueAxis()->coordToPixel(it->value) - pixel.y();
    const double d = dx * dx + dy * dy;
    if (d < best) {
      best = d;
      *key = it->key;
      *value = it->value;
    }
  }
  return std::isfinite(best);
}

}  // namespace

QString readoutText(QCustomPlot& plot, QPointF pixel) {
  // The x under the mouse.
  const double x = plot.xAxis->pixelToCoord(pixel.x());
  QStringList lines{QStringLiteral("x = %1").arg(x, 0, 'g', 6)};

  // Each curve's nearest point (curves also name their own x, which differs per point).
  for (int i = 0; i < plot.plottableCount(); ++i) {
    QCPAbstractPlottable* p = plot.plottable(i);
    if (!p->visible()) continue;  // a hidden run's curve
    double key = 0.0, value = 0.0;
    if (auto graph = qobject_cast<QCPGraph*>(p)) {
      if (nearestByKey(*graph, x, &key, &value))
        lines << QStringLiteral("%1: %2").arg(p->name()).arg(value, 0, 'g', 6);
    } else if (auto curve = qobject_cast<QCPCurve*>(p)) {
      if (nearestOnScreen(*curve, pixel, &key, &value))
        lines << QStringLiteral("%1: %2 (at x = %3)")
                     .arg(p->name())
                     .arg(value, 0, 'g', 6)
                     .arg(key, 0, 'g', 6);
    }
  }
  return lines.join(QStringLiteral("   "));
}

}  // namespace ergon::editor
