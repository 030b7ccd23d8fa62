#include "window/figures_command.h"

#include <QCoreApplication>
#include <QDir>
#include <QEventLoop>
#include <QTextStream>

#include "ergon/model/bgm_file.h"
#include "plot/plot_widget.h"
#include "run/run_controller.h"
#include "window/default_plot.h"
#include "window/plot_columns.h"

namespace ergon::editor {

namespace {

// Whether a component or one of its definitions holds an IPC block.
bool holdsIpc(const model::Component& c) {
  for (const auto& e : c.elements)
    if (e.kind == model::ElementKind::Ipc) return true;
  for (const auto& [name, def] : c.definitions)
    if (def && holdsIpc(*def)) return true;
  return false;
}

}  // namespace

int runFiguresCommand(const QString& dir, const QString& file, bool visual, QTextStream& out,
                      QTextStream& err) {
  // The model, with the loader's message when it cannot be used.
  model::Component document;
  const QString path = QDir().absoluteFilePath(file);
  try {
    document = model::loadComponentFile(path.toStdString());
  } catch (const std::exception& e) {
    err << e.what() << "\n";
    return 1;
  }

  // One run with the model's settings, coupled to the 3D view when asked and possible.
  RunController controller;
  RunParameters params = defaultRunParameters(document);
  params.visual = visual && holdsIpc(document);
  std::shared_ptr<const sim::SimulationResult> result;
  QString runName, failure;
  QEventLoop loop;
  QObject::connect(&controller, &RunController::finished, &loop,
                   [&](std::shared_ptr<const sim::SimulationResult> r, const QString& name) {
                     result = std::move(r);
                     runName = name;
                     loop.quit();
                   });
  QObject::connect(&controller, &RunController::failed, &loop, [&](const QString& error) {
    failure = error;
    loop.quit();
  });
  QObject::connect(&controller, &RunController::message, &loop,
                   [&](const QString& text) { err << text << "\n"; });
  QString error;
  if (!controller.start(document, path, params, &error)) {
    err << error << "\n";
    return 1;
  }
  loop.exec();
  // A failure may come with the partial table: let a pending result arrive.
  controller.wait();
  QCoreApplication::processEvents();
  if (!result) {
    err << (failure.isEmpty() ? QStringLiteral("the run gave no result") : failure) << "\n";
    return 1;
  }
  if (!result->run.message.empty()) err << QString::fromStdString(result->run.message) << "\n";

  // The figures, one file per plot of the model (every output against t when it has none).
  if (document.plots.empty())
    document.plots.push_back(outputsPlot(result->table.columns, outputNames(document)));
  QDir().mkpath(dir);
  QStringList written;
  if (!exportFigures(
          document,
          {NamedRun{runName, std::shared_ptr<const sim::ResultTable>(result, &result->table)}}, dir,
          &written, &error)) {
    err << error << "\n";
    return 1;
  }
  for (const QString& f : written)
    out << f << "\n";
  out.flush();
  return result->run.status == solver::RunStatus::Finished ? 0 : 1;
}

}  // namespace ergon::editor
