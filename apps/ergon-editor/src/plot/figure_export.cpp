// exportFigures (declared in plot_widget.h): the document's plots drawn offscreen to PNG.

#include <QDir>

#include "plot/plot_widget.h"

namespace ergon::editor {

namespace {

// Size of an exported figure [pixels].
constexpr int kFigureWidth = 900;
constexpr int kFigureHeight = 600;

}  // namespace

bool exportFigures(const model::Component& document, const std::vector<NamedRun>& runs,
                   const QString& dir, QStringList* written, QString* error) {
  // The output folder, made when missing.
  if (!QDir().mkpath(dir)) {
    if (error) *error = QStringLiteral("%1: cannot create the folder").arg(dir);
    return false;
  }

  // One never-shown plot per spec, with every run overlaid.
  int unnamed = 0;
  for (const model::PlotSpec& spec : document.plots) {
    PlotWidget plot;
    plot.resize(kFigureWidth, kFigureHeight);
    plot.setSpec(spec);
    for (const NamedRun& run : runs)
      plot.addRun(run);
    QString base = spec.name.empty() ? QStringLiteral("plot%1").arg(++unnamed)
                                     : QString::fromStdString(spec.name);
    base.replace(QLatin1Char('/'), QLatin1Char('_')).replace(QLatin1Char('\\'), QLatin1Char('_'));
    const QString file = QDir(dir).filePath(base + QStringLiteral(".png"));
    if (!plot.exportPng(file, kFigureWidth, kFigureHeight, error)) return false;
    if (written) *written << file;
  }
  return true;
}

}  // namespace ergon::editor
