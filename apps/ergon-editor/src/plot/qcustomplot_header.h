#pragma once
// QCustomPlot's header, which uses Qt's keyword macros, for the editor's code, which is built
// with QT_NO_KEYWORDS (see apps/ergon-editor/CMakeLists.txt): the keywords are defined while
// it is read, and only then.

#define signals Q_SIGNALS
#define slots Q_SLOTS
#define emit Q_EMIT
#define foreach Q_FOREACH
#include <qcustomplot.h>
#undef signals
#undef slots
#undef emit
#undef foreach
