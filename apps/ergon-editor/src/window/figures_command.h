#pragma once
// `ergon-editor --figures DIR FILE.bgm [--visual]`: runs the model without a window, draws
// its plots offscreen into DIR and prints the files written.

#include <QString>

class QTextStream;

namespace ergon::editor {

/// Returns the process exit code; messages go to `out` (files written) and `err`.
int runFiguresCommand(const QString& dir, const QString& file, bool visual, QTextStream& out,
                      QTextStream& err);

}  // namespace ergon::editor
