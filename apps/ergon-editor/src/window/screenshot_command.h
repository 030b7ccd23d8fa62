#pragma once
// `ergon-editor --screenshot FILE.png FILE.bgm`: the window on the model, run, with its
// plots shown, grabbed to a PNG (the README's screenshot, under xvfb-run).

#include <QString>

class QTextStream;

namespace ergon::editor {

/// Returns the process exit code; errors go to `err`.
int runScreenshotCommand(const QString& png, const QString& file, QTextStream& err);

}  // namespace ergon::editor
