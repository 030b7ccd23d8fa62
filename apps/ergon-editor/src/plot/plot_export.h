#pragma once
// Writing a plot to files: PNG (raster), SVG (vector, through QSvgGenerator) and CSV (the
// plotted numbers).

#include <QString>
#include <string>
#include <vector>

#include "plot/plot_data.h"

class QCustomPlot;

namespace ergon::editor {

/// One graph's columns in a CSV export.
struct CsvGraph {
  QString name;     ///< legend text, "x — run 1"
  QString xColumn;  ///< result column on x, "t"
  QString yColumn;  ///< result column on y
  PlotPoints points;
};

/// Draws `plot` at `width` x `height` pixels into a PNG file.
bool writePlotPng(QCustomPlot& plot, const QString& file, int width, int height, QString* error);

/// Draws `plot` at `width` x `height` into an SVG file (vector lines and text).
bool writePlotSvg(QCustomPlot& plot, const QString& file, int width, int height, QString* error);

/// CSV text: a header naming "<graph>: <column>" for each pair of columns, then one row per
/// point index; a graph with fewer points leaves its cells empty.
std::string csvText(const std::vector<CsvGraph>& graphs);

/// Writes `text` to `file` atomically.
bool writeTextFile(const QString& file, const std::string& text, QString* error);

}  // namespace ergon::editor
