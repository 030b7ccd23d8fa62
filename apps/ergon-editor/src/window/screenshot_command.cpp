#include "window/screenshot_command.h"

#include <QApplication>
#include <QDockWidget>
#include <QEventLoop>
#include <QPixmap>
#include <QTextStream>
#include <QTimer>

#include "window/main_window.h"

namespace ergon::editor {

int runScreenshotCommand(const QString& png, const QString& file, QTextStream& err) {
  // A window on the model, without autosave or questions.
  WindowOptions options;
  options.autosaveSeconds = 0;
  options.errorDialogs = false;
  options.askSave = [](const QString&) { return SaveChoice::Discard; };
  MainWindow window(options);
  window.resize(1600, 1000);
  window.show();
  if (!window.openFile(file)) {
    err << window.lastError() << "\n";
    return 1;
  }
  if (DiagramView* v = window.currentView()) v->zoomToFit();

  // The run with the model's settings; wait for its end, responsive meanwhile.
  QEventLoop loop;
  bool ok = false;
  QObject::connect(&window, &MainWindow::runFinished, &loop, [&] {
    ok = true;
    loop.quit();
  });
  QObject::connect(&window, &MainWindow::runFailed, &loop, [&](const QString& error) {
    err << error << "\n";
    loop.quit();
  });
  if (!window.startRun(defaultRunParameters(window.currentSession()->document()))) return 1;
  loop.exec();

  // The plots and the variables of the run's build in front, laid out and painted, then the
  // grab.
  for (QDockWidget* d : window.findChildren<QDockWidget*>()) {
    if (d->objectName() == "variablesDock") d->raise();
    if (d->objectName() != "plotsDock") continue;
    d->raise();
    window.resizeDocks({d}, {window.height() * 2 / 5}, Qt::Vertical);
  }
  QTimer::singleShot(500, &loop, &QEventLoop::quit);
  loop.exec();
  if (DiagramView* v = window.currentView()) v->zoomToFit();
  QApplication::processEvents();
  if (!window.grab().save(png, "PNG")) {
    err << "cannot write " << png << "\n";
    return 1;
  }
  window.close();
  return ok ? 0 : 1;
}

}  // namespace ergon::editor
