#pragma once
// The elements a message names, for selecting them when the message is clicked: quoted
// element names ("component 'cell2': element 'spring'") and hierarchical variable names
// ("cell1.mass.p").

#include <QStringList>

namespace ergon::editor {

/// Dotted element paths a message may name, the most specific first ("cell2.spring",
/// "spring", "cell1.mass.p"); file names (x.bgm, x.csv) are left out.
QStringList messageTargets(const QString& message);

}  // namespace ergon::editor
