#pragma once
// The cursor readout of a plot: the x under the mouse and, for each curve, the y of its
// point nearest the mouse.

#include <QPointF>
#include <QString>

class QCustomPlot;

namespace ergon::editor {

/// One line for x, then "<curve name>: <y>" for each curve with data. `pixel` is the mouse
/// position in the plot widget; graphs over time give their sample nearest in x, curves of
/// one column against another the point nearest on screen.
QString readoutText(QCustomPlot& plot, QPointF pixel);

}  // namespace ergon::editor
