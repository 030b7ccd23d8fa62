#pragma once
// Result tables and images shared by the plot tests.

#include <cmath>
#include <memory>

#include <QColor>
#include <QImage>

#include "plot/plot_widget.h"

namespace ergon::editor::test {

/// A run of `n` samples over [0, 2 pi]: columns t, x = a cos t, v = a sin t, so that v
/// against x is a circle (x goes back and forth).
inline NamedRun circleRun(const QString& name, int n = 101, double a = 1.0) {
  auto table = std::make_shared<sim::ResultTable>();
  table->columns = {"t", "x", "v"};
  const double pi = std::acos(-1.0);
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * pi * i / (n - 1);
    table->rows.push_back({t, a * std::cos(t), a * std::sin(t)});
  }
  return {name, table};
}

/// Plot spec of x and v over time.
inline model::PlotSpec timeSpec() {
  model::PlotSpec spec;
  spec.name = "motion";
  spec.title = "Motion";
  spec.xLabel = "t [s]";
  spec.yLabel = "x [m], v [m/s]";
  spec.series = {{"x", "t", "position"}, {"v", "t", ""}};
  return spec;
}

/// Number of pixels of `image` that differ from its top-left (background) pixel.
inline int nonBackgroundPixels(const QImage& image) {
  const QRgb background = image.pixel(0, 0);
  int count = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      if (image.pixel(x, y) != background) ++count;
  return count;
}

}  // namespace ergon::editor::test
