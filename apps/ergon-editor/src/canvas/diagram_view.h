#pragma once
// The bond-graph canvas of one component of a document: a QGraphicsView over a scene whose
// items are views of the document's elements, bonds and signal links (they own no model
// state and redraw on the session's changes). User actions go through edit:: commands.
//
// Interface agreed between the canvas and the main window; the canvas owns the
// implementation (apps/ergon-editor/src/canvas/).

#include <QGraphicsView>
#include <QString>
#include <QStringList>
#include <functional>
#include <map>
#include <memory>
#include <optional>

#include "ergon/edit/commands.h"
#include "ergon/edit/session.h"
#include "ergon/model/document.h"

class QMenu;

namespace ergon::editor {

class DiagramScene;

class DiagramView : public QGraphicsView {
  Q_OBJECT
 public:
  /// `session` outlives the view; `component` is the component this tab edits.
  DiagramView(edit::Session& session, edit::ComponentPath component, QWidget* parent = nullptr);
  ~DiagramView() override;

  edit::Session& session() const;
  const edit::ComponentPath& component() const;

  /// Editing tools (small state classes inside the canvas).
  enum class Tool { Select, PlaceElement, DrawBond, DrawSignal, Pan };
  void setTool(Tool tool);
  Tool tool() const;
  /// Element placed by the PlaceElement tool at each click (its id is chosen on placement).
  void setPlacementPrototype(const model::Element& prototype);
  /// Places `prototype` at `scenePos` at once (library drops and tests).
  std::string placeElement(const model::Element& prototype, QPointF scenePos);

  edit::Selection selection() const;
  void setSelection(const edit::Selection& selection);
  /// Selects every element, bond, signal link and connection of the component (Edit > Select
  /// all).
  void selectAll();
  /// Selects and centres on an element (from a message naming it).
  void selectElement(const QString& id);
  /// Marks the elements the last build or run found problems at (by id: the messages).
  void setProblems(const std::map<std::string, QStringList>& problems);

  // Edit actions on the selection (each one command).
  void deleteSelection();
  /// Puts the selection on the clipboard as a fragment (edit::copyToText): under
  /// edit::kFragmentMimeType and as plain text.
  void copySelection();
  void cutSelection();
  /// Pastes the clipboard's fragment (Ctrl+V): centred at the mouse when it is over the canvas
  /// (mouseScenePos, as pasteAt), else two grid steps right and down of where it was copied.
  /// pasteAt centres it at a scene point (the context menu's "Paste here"). One command each,
  /// the pasted elements selected; text that is no fragment is refused with a message.
  void paste();
  void pasteAt(QPointF scenePos);
  /// The mouse's place in the scene [scene units] when the canvas is the widget under it;
  /// nothing when it is elsewhere (a dock, a menu, another window).
  std::optional<QPointF> mouseScenePos() const;
  void duplicateSelection();
  void rotateSelection(double degrees = 90.0);
  void reverseSelectedBonds();
  /// Aligns or distributes the selected elements (one command; a message when refused).
  void alignSelection(edit::Alignment alignment);
  /// Selects and centres the first element whose id is `text`, else whose id or label is
  /// `text` ignoring case, else contains it; returns its id ("" when none).
  QString findElement(const QString& text);

  // View.
  void zoomIn();
  void zoomOut();
  void zoomToFit();
  /// Fits the selected items (with a grid step round them) into the view; the whole diagram
  /// when nothing is selected (View > Zoom to selection).
  void zoomToSelection();
  /// The view as a diagram opens: the whole diagram at scale 1 when it fits, else fitted.
  void showWhole();
  void setGridVisible(bool visible);
  void setSnapToGrid(bool snap);
  /// Orthogonal routes (true) or straight lines through the bend points (false, the
  /// default) for the tab's bonds, signal links and connections (DiagramScene).
  void setOrthogonalRouting(bool orthogonal);
  bool orthogonalRouting() const;

  /// Exports the whole diagram; returns false and sets `error` when the file cannot be written.
  bool exportSvg(const QString& file, QString* error = nullptr);
  bool exportPng(const QString& file, QString* error = nullptr);

  /// The context menu for `viewPos` (viewport coordinates): plot or declare as an output
  /// the variables there (a bond's effort and flow, a port's, an element's bonds and state),
  /// then the edit actions on the selection. The caller owns the menu (contextMenuEvent
  /// shows it; tests trigger its actions).
  QMenu* createContextMenu(QPoint viewPos, QWidget* parent);

  /// The scene behind the view (its items, for tests and the benchmark).
  DiagramScene& diagramScene() const;
  /// Runs a pending causality analysis at once instead of after its debounce delay.
  void updateCausalityNow();
  /// True while a causality analysis waits for its debounce delay.
  bool causalityPending() const;

 Q_SIGNALS:
  void selectionChanged();
  /// Double-click on a component instance (and "Show inside" in its context menu): its
  /// reference ("#Name", "library:...", path). The window shows this instance's inside.
  void openComponentRequested(const QString& elementId, const QString& ref);
  /// "Edit definition" in an instance's context menu: open the component it refers to.
  void editDefinitionRequested(const QString& elementId, const QString& ref);
  /// A command failed (an InputError) or a tool has something to say.
  void message(const QString& text);
  /// "Plot effort" and the like: plot the variable `variable` (hierarchical name) against t.
  void plotVariableRequested(const QString& variable);
  /// "Make output": declare `variable` as an output of the model.
  void outputRequested(const QString& variable);

 protected:
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  /// The first time the view is shown it shows the whole diagram (showWhole).
  void showEvent(QShowEvent* event) override;
  void contextMenuEvent(QContextMenuEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void scrollContentsBy(int dx, int dy) override;

 private:
  /// Scales and scrolls so that `area` [scene] fills the view, centred.
  void fitArea(const QRectF& area);
  /// Sets the view's scroll area to the items (with half a viewport round them), what the
  /// viewport shows (with a viewport round it) and `also`, so that no edit, drop, move or
  /// resize scrolls the view and a pan can always go on.
  void keepViewStill(const QRectF& also = {});
  void pasteCommand(const std::function<std::unique_ptr<edit::Command>()>& make);

  struct Impl;
  Impl* impl_;
};

}  // namespace ergon::editor
