#pragma once
// The scene of one component: a view over the document. It keeps one graphics item per
// element (by id), bond and signal link (by index), updates them from the session's change
// notifications, draws the grid, and hands mouse events to the active tool.

#include <QGraphicsScene>
#include <QStringList>
#include <functional>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "canvas/causality_tracker.h"
#include "canvas/instance_ports.h"
#include "canvas/link_points.h"
#include "ergon/edit/commands.h"

namespace ergon::editor {

class BondItem;
class ElementItem;
class SignalItem;
class ConnectionItem;
class Tool;

class DiagramScene : public QGraphicsScene {
  Q_OBJECT
 public:
  DiagramScene(edit::Session& session, edit::ComponentPath path, QObject* parent = nullptr);
  ~DiagramScene() override;

  edit::Session& session() const { return session_; }
  const edit::ComponentPath& path() const { return path_; }
  /// The edited component; nullptr when its path names no definition any more.
  const model::Component* component() const;

  /// Re-creates every item from the document.
  void rebuild();
  /// Updates the items a change concerns (called for every session change).
  void applyChange(const edit::Change& change);
  /// Causality to draw (owned by the caller; nullptr: none). Re-read on causalityUpdated().
  void setCausality(const CausalityTracker* tracker);
  void causalityUpdated();

  // Items by document object.
  ElementItem* elementItem(const std::string& id) const;
  BondItem* bondItem(int index) const;
  SignalItem* signalItem(int index) const;
  int bondItemCount() const { return static_cast<int>(bonds_.size()); }
  int signalItemCount() const { return static_cast<int>(signals_.size()); }
  /// The item of connection `index` (model::Connection; nullptr when none).
  ConnectionItem* connectionItem(int index) const;
  int connectionItemCount() const { return static_cast<int>(connections_.size()); }
  /// The bond, signal or connection item of `link` (nullptr when none).
  QGraphicsItem* linkItem(LinkRef link) const;
  /// Draws `link` through the bend points `bends` instead of the document's (a drag's
  /// preview); redrawLink() draws it from the document again.
  void previewLinkPoints(LinkRef link, const std::vector<model::Point>& bends);
  void redrawLink(LinkRef link);
  /// The topmost element under `scenePos` (nullptr when none).
  ElementItem* elementAt(QPointF scenePos) const;
  /// The topmost element, bond, signal or connection item under `scenePos`.
  QGraphicsItem* pickAt(QPointF scenePos) const;

  /// Problems of the last build or run by element id (outlined; in the tooltips). Kept for
  /// elements made later (an undo brings a removed element back with its mark).
  void setProblems(const std::map<std::string, QStringList>& problems);
  const std::map<std::string, QStringList>& problems() const { return problems_; }

  /// The value of a variable (hierarchical name) in the document's last run, as text with
  /// where it was read ("0.5 (run 2, t = 20 s)"); "" when that run did not record it.
  using ValueLookup = std::function<QString(const QString& variable)>;
  /// The tooltips show variables with their values through `lookup` (none: names only).
  void setValueLookup(ValueLookup lookup) { valueLookup_ = std::move(lookup); }

  /// Text shown when hovering `scenePos`: an element's id, kind, law and law's properties;
  /// a port's or bond's variables (with their values in the last run); a finding's reason.
  QString toolTipAt(QPointF scenePos) const;
  /// The tooltip of connection `index`: its ends and the members it joins, one per line.
  QString connectionToolTip(int index) const;
  /// The members of the bundle `port` of instance `id` ("" when it is no bundle port).
  QString bundlePortText(const std::string& id, const std::string& port) const;
  /// How the canvas resolves instances to their components (connections' checks, members).
  edit::InstanceResolver instanceResolver() const;
  /// Hierarchical names of the variables at element `id`'s port `port` ("" for its only one).
  QString portVariables(const std::string& id, const std::string& port) const;
  /// {effort, flow} hierarchical names of bond `index` ("mass.e", "mass.f"): the flat
  /// model's when the causality analysis is current, else named from the component.
  std::pair<QString, QString> bondVariableNames(int index) const;
  /// Index of the bond at element `id`'s port `port` ("" for its only one), -1 when none.
  int bondAtPort(const std::string& id, const std::string& port) const;
  /// Indices of the bonds attached to element `id`.
  std::vector<int> bondsOf(const std::string& id) const;

  edit::Selection selection() const;
  void setSelection(const edit::Selection& selection);

  /// Tools that receive the mouse events: `tool` for the left and right buttons, `pan`
  /// for the middle button.
  void setTools(Tool* tool, Tool* pan);
  void setGridVisible(bool visible);
  bool gridVisible() const { return gridVisible_; }
  /// Straight lines through the bend points (false, the default) or orthogonal routes
  /// (orthogonal_route.h) for every bond, signal link and connection; redraws them all.
  void setOrthogonalRouting(bool orthogonal);
  bool orthogonalRouting() const { return orthogonal_; }
  /// While exporting the grid is not drawn.
  void setExporting(bool exporting) { exporting_ = exporting; }

 protected:
  void mousePressEvent(QGraphicsSceneMouseEvent* event) override;
  void mouseMoveEvent(QGraphicsSceneMouseEvent* event) override;
  void mouseReleaseEvent(QGraphicsSceneMouseEvent* event) override;
  void mouseDoubleClickEvent(QGraphicsSceneMouseEvent* event) override;
  void helpEvent(QGraphicsSceneHelpEvent* event) override;
  void drawBackground(QPainter* painter, const QRectF& rect) override;

 private:
  ElementItem* addElementItem(const model::Element& element);
  void refreshElement(ElementItem& item, const model::Element& element);
  void removeElementItem(const std::string& id);
  /// Re-creates the bond and signal items (indices may have shifted) and the index of
  /// the connections by element.
  void rebuildConnections();
  void indexConnections(const model::Component& component);
  /// Redraws the instances referring to `ref` whose ports changed.
  void refreshInstancesOf(const std::string& ref);
  void updateBondLine(int index);
  void updateSignalLine(int index);
  /// Updates the items of the component's connections between bundles (made anew when their
  /// number changes), and redraws one.
  void rebuildBundleConnections();
  void updateConnectionLine(int index);
  /// Redraws every bond, link and connection attached to element `id`.
  void updateLinesOf(const std::string& id);
  void applyDecorations();
  /// The line of a link: its two ends and its bend points; `route` receives the orthogonal
  /// route drawn through them (left empty for straight lines).
  std::vector<QPointF> connectionLine(const model::Endpoint& from, const model::Endpoint& to,
                                      const std::vector<model::Point>& bends,
                                      std::vector<QPointF>* route) const;
  /// Gives `item` (a bond, signal or connection item) the line and route of a link.
  template <class Item>
  void drawLink(Item* item, const model::Endpoint& from, const model::Endpoint& to,
                const std::vector<model::Point>& bends) const;
  /// The element boxes routes keep out of (scene).
  std::vector<QRectF> obstacles() const;
  QString bondVariables(int index) const;

  edit::Session& session_;
  edit::ComponentPath path_;
  std::unordered_map<std::string, ElementItem*> elements_;
  std::vector<BondItem*> bonds_;
  std::vector<SignalItem*> signals_;
  std::vector<ConnectionItem*> connections_;
  /// Bonds, signal links and connections attached to each element id (indices).
  std::unordered_map<std::string, std::vector<int>> bondsOf_, signalsOf_, connectionsOf_;
  InstancePorts instancePorts_;
  std::map<std::string, QStringList> problems_;
  ValueLookup valueLookup_;
  const CausalityTracker* causality_ = nullptr;
  bool causalityStale_ = true;  ///< bonds changed since the last analysis
  std::string signature_;       ///< connectionSignature() the items were made for
  Tool* tool_ = nullptr;
  Tool* pan_ = nullptr;
  Tool* grabbing_ = nullptr;  ///< the tool that got the last press, until release
  bool gridVisible_ = true;
  bool orthogonal_ = false;
  bool exporting_ = false;
};

}  // namespace ergon::editor
