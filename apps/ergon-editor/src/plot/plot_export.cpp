#include "plot/plot_export.h"

#include <algorithm>
#include <cmath>

#include "plot/qcustomplot_header.h"
#include <QFileInfo>
#include <QSvgGenerator>

#include "ergon/base/error.h"
#include "ergon/base/file_io.h"

namespace ergon::editor {

namespace {

// Sets `error` (when given) and returns false.
bool fail(QString* error, const QString& text) {
  if (error) *error = text;
  return false;
}

// A CSV cell: quoted when it holds a comma, a quote or a line break.
std::string csvCell(const QString& text) {
  std::string s = text.toStdString();
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string quoted = "\"";
  for (char c : s)
    quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// A number with 17 significant digits (reads back exactly), "nan"/"inf" otherwise.
std::string csvNumber(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return QString::number(v, 'g', 17).toStdString();
}

}  // namespace

bool writePlotPng(QCustomPlot& plot, const QString& file, int width, int height, QString* error) {
  if (width <= 0 || height <= 0)
    return fail(error, QStringLiteral("%1: the image size must be positive").arg(file));
  if (!plot.savePng(file, width, height))
    return fail(error, QStringLiteral("%1: cannot write the PNG file").arg(file));
  return true;
}

bool writePlotSvg(QCustomPlot& plot, const QString& file, int width, int height, QString* error) {
  if (width <= 0 || height <= 0)
    return fail(error, QStringLiteral("%1: the image size must be positive").arg(file));

  // The generator opens the file when painting begins.
  QSvgGenerator generator;
  generator.setFileName(file);
  generator.setSize(QSize(width, height));
  generator.setViewBox(QRect(0, 0, width, height));
  generator.setTitle(QFileInfo(file).completeBaseName());
  QCPPainter painter;
  if (!painter.begin(&generator))
    return fail(error, QStringLiteral("%1: cannot write the SVG file").arg(file));

  // Vector mode, no cached pixmaps: lines and text stay vectors.
  painter.setMode(QCPPainter::pmVectorized);
  painter.setMode(QCPPainter::pmNoCaching);
  plot.toPainter(&painter, width, height);
  painter.end();
  return true;
}

std::string csvText(const std::vector<CsvGraph>& graphs) {
  // Header: two cells per graph.
  std::string out;
  for (size_t g = 0; g < graphs.size(); ++g) {
    if (g) out += ",";
    out += csvCell(graphs[g].name + QStringLiteral(": ") + graphs[g].xColumn) + "," +
           csvCell(graphs[g].name + QStringLiteral(": ") + graphs[g].yColumn);
  }
  out += "\n";

  // Rows up to the longest graph.
  size_t rows = 0;
  for (const auto& graph : graphs)
    rows = std::max(rows, graph.points.size());
  for (size_t r = 0; r < rows; ++r) {
    for (size_t g = 0; g < graphs.size(); ++g) {
      if (g) out += ",";
      const auto& points = graphs[g].points;
      if (r < points.size())
        out += csvNumber(points[r].first) + "," + csvNumber(points[r].second);
      else
        out += ",";
    }
    out += "\n";
  }
  return out;
}

bool writeTextFile(const QString& file, const std::string& text, QString* error) {
  try {
    writeFileAtomically(file.toStdString(), text);
  } catch (const Error& e) {
    return fail(error, QString::fromStdString(e.what()));
  }
  return true;
}

}  // namespace ergon::editor
