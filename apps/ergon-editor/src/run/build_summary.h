#pragma once
// What the editor says after a build: counts, structural index, index reduction, causality
// findings and build time, one line each.

#include <QStringList>

#include "ergon/dae/model_build.h"

namespace ergon::editor {

/// Lines for the messages dock after `model` was built.
QStringList buildSummary(const dae::BuiltModel& model);

}  // namespace ergon::editor
