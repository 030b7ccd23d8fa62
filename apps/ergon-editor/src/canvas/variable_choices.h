#pragma once
// The variables a context menu offers at a point of the diagram: a bond's effort and flow,
// a port's (the bond on it, though that bond is drawn over the port), an element's bonds
// and its own state (q of a C, p of an I), each with the hierarchical name runs and outputs
// use ("mass.f", "spring.q").

#include <QPointF>
#include <QString>
#include <vector>

namespace ergon::editor {

class DiagramScene;

/// One variable to plot or declare: what it is ("effort", "flow at p2", "state") and its
/// hierarchical name.
struct VariableChoice {
  QString what;
  QString name;
};

/// The variables at `scenePos` of `scene` (none off the items, and none in a definition's
/// tab: its variables exist once per instance, under the instance's name).
std::vector<VariableChoice> variablesAt(const DiagramScene& scene, QPointF scenePos);

}  // namespace ergon::editor
