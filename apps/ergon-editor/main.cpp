// ergon-editor: the Qt bond-graph editor.
//   ergon-editor [FILE.bgm]                           the window, on FILE when given
//   ergon-editor --figures DIR [--visual] FILE.bgm    run, write the model's plots, exit
//   ergon-editor --screenshot FILE.png FILE.bgm       window, run, grab to PNG, exit

#include <QApplication>
#include <QCommandLineParser>
#include <QSettings>
#include <QTextStream>
#include <QTimer>

#include "window/figures_command.h"
#include "window/main_window.h"
#include "window/screenshot_command.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("Ergon");
  QApplication::setApplicationName("ergon-editor");
  QTextStream out(stdout);
  QTextStream err(stderr);

  // Options.
  QCommandLineParser parser;
  parser.setApplicationDescription("Ergon bond-graph editor");
  parser.addHelpOption();
  QCommandLineOption figures("figures", "Run FILE.bgm and write its plots into DIR, then exit.",
                             "DIR");
  QCommandLineOption screenshot("screenshot",
                                "Open FILE.bgm, run it, grab the window to PNG, then exit.", "PNG");
  QCommandLineOption visual("visual",
                            "With --figures: couple the 3D view (models with an IPC block).");
  parser.addOptions({figures, screenshot, visual});
  parser.addPositionalArgument("FILE.bgm", "The model to open.", "[FILE.bgm]");
  parser.process(app);
  const QStringList files = parser.positionalArguments();
  if (files.size() > 1) {
    err << "ergon-editor: one model file at most\n";
    return 2;
  }

  // Headless figures and the screenshot.
  if (parser.isSet(figures) || parser.isSet(screenshot)) {
    if (files.isEmpty()) {
      err << "ergon-editor: --figures and --screenshot need FILE.bgm\n";
      return 2;
    }
    if (parser.isSet(figures))
      return ergon::editor::runFiguresCommand(parser.value(figures), files.front(),
                                              parser.isSet(visual), out, err);
    return ergon::editor::runScreenshotCommand(parser.value(screenshot), files.front(), err);
  }

  // The window: recovery of a crashed session first, then the file asked for.
  ergon::editor::WindowOptions options;
  options.autosaveSeconds = QSettings().value(ergon::editor::kAutosaveSetting, 60).toInt();
  ergon::editor::MainWindow window(options);
  window.show();
  QTimer::singleShot(0, &window, [&window, files] {
    window.recoverCrashedDocuments();
    if (!files.isEmpty()) window.openFile(files.front());
  });
  return app.exec();
}
