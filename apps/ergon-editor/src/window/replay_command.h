#pragma once
// Replaying a finished run in the 3D view: ergon-visual with the model's visual script and the
// run's table (`ergon-visual SCRIPT --replay RESULTS.csv`: play, pause and a time slider).

#include <QString>

#include "ergon/model/document.h"
#include "ergon/sim/simulation.h"

namespace ergon::editor {

/// The visual script of `document` (located at `file`): the "script" of its first ipc block,
/// absolute; empty when it has none.
QString visualScriptOf(const model::Component& document, const QString& file);

/// Writes `table` as CSV into `csvFile` and starts ergon-visual on it, detached (the window
/// belongs to the user). False, with `error` saying why, when there is no display, no script,
/// or the program cannot be started.
bool replayInVisualizer(const model::Component& document, const QString& file,
                        const sim::ResultTable& table, const QString& csvFile, QString* error);

}  // namespace ergon::editor
