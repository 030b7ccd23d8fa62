#include "canvas/diagram_view.h"

#include <QApplication>
#include <QClipboard>
#include <QContextMenuEvent>
#include <QCursor>
#include <QKeyEvent>
#include <QMenu>
#include <QMimeData>
#include <QResizeEvent>
#include <QShowEvent>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "canvas/canvas_style.h"
#include "canvas/causality_tracker.h"
#include "canvas/command_group.h"
#include "canvas/diagram_export.h"
#include "canvas/diagram_scene.h"
#include "canvas/draw_bond_tool.h"
#include "canvas/draw_signal_tool.h"
#include "canvas/element_item.h"
#include "canvas/line_geometry.h"
#include "canvas/link_points.h"
#include "canvas/pan_tool.h"
#include "canvas/place_element_tool.h"
#include "canvas/select_tool.h"
#include "canvas/variable_choices.h"
#include "ergon/base/error.h"

namespace ergon::editor {

namespace {

// Zoom limits and steps.
constexpr double kMinScale = 0.05;
constexpr double kMaxScale = 20.0;
constexpr double kZoomStep = 1.25;
// Offset of pasted and duplicated elements from the originals [scene units].
constexpr double kPasteOffset = 2 * kGridStep;

}  // namespace

// The view's state and the services its tools use.
namespace {

// The reference ("#Name", "library:...") of instance `id` of the scene's component; "" when
// it has none.
QString instanceRef(const DiagramScene& scene, const std::string& id) {
  const model::Component* c = scene.component();
  const model::Element* e = c ? c->findElement(id) : nullptr;
  if (e == nullptr) return {};
  auto ref = e->properties.find("ref");
  return ref != e->properties.end() && ref->second.is_string()
             ? QString::fromStdString(ref->second.get<std::string>())
             : QString();
}

}  // namespace

struct DiagramView::Impl : ToolContext {
  Impl(DiagramView& v, edit::Session& s, edit::ComponentPath p)
      : view(v),
        session(s),
        componentPath(std::move(p)),
        diagram(new DiagramScene(s, componentPath, &v)),
        causality(new CausalityTracker(s, componentPath, &v)),
        select(*this),
        place(*this),
        drawBond(*this),
        drawSignal(*this),
        pan(*this) {}

  DiagramScene& scene() override { return *diagram; }
  QGraphicsView& graphicsView() override { return view; }
  const edit::ComponentPath& path() const override { return componentPath; }

  bool run(std::unique_ptr<edit::Command> command) override {
    try {
      session.execute(std::move(command));
      return true;
    } catch (const Error& error) {
      Q_EMIT view.message(QString::fromStdString(error.what()));
      return false;
    }
  }

  QPointF snapped(QPointF p) const override { return snap ? snapToGrid(p, kGridStep) : p; }
  long newDragId() override { return nextDragId++; }
  void placePrototype(QPointF scenePos) override { view.placeElement(prototype, scenePos); }
  void openInstance(const std::string& id) override {
    const model::Component* c = diagram->component();
    if (c == nullptr || c->findElement(id) == nullptr) return;
    Q_EMIT view.openComponentRequested(QString::fromStdString(id), instanceRef(*diagram, id));
  }
  void showMessage(const QString& text) override { Q_EMIT view.message(text); }
  void resetCursor() override { view.viewport()->setCursor(activeTool()->cursor()); }

  editor::Tool* activeTool() {
    switch (toolKind) {
      case Tool::Select:
        return &select;
      case Tool::PlaceElement:
        return &place;
      case Tool::DrawBond:
        return &drawBond;
      case Tool::DrawSignal:
        return &drawSignal;
      case Tool::Pan:
        return &pan;
    }
    return &select;
  }
  DiagramView& view;
  edit::Session& session;
  edit::ComponentPath componentPath;
  DiagramScene* diagram;
  CausalityTracker* causality;
  SelectTool select;
  PlaceElementTool place;
  DrawBondTool drawBond;
  DrawSignalTool drawSignal;
  PanTool pan;
  Tool toolKind = Tool::Select;
  model::Element prototype;
  int listener = 0;
  long nextDragId = 1;
  bool snap = true;
  bool shownOnce = false;  ///< the first show showed the whole diagram
};

DiagramView::DiagramView(edit::Session& session, edit::ComponentPath component, QWidget* parent)
    : QGraphicsView(parent), impl_(new Impl(*this, session, std::move(component))) {
  // The scene, drawn smoothly, zooming about the mouse.
  setScene(impl_->diagram);
  setRenderHints(QPainter::Antialiasing | QPainter::TextAntialiasing);
  // The view stays where the user put it: a resize (a dock growing) keeps the top left
  // corner, and the scroll area always holds what is shown (keepViewStill).
  setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
  setResizeAnchor(QGraphicsView::NoAnchor);
  setDragMode(QGraphicsView::NoDrag);
  setViewportUpdateMode(QGraphicsView::MinimalViewportUpdate);
  setFocusPolicy(Qt::StrongFocus);
  impl_->prototype.kind = model::ElementKind::OneJunction;
  impl_->diagram->setTools(&impl_->select, &impl_->pan);
  impl_->diagram->setCausality(impl_->causality);

  // Redraw on the session's changes; causal strokes after the (debounced) analysis.
  impl_->listener = session.subscribe([this](const edit::Change& change) {
    impl_->diagram->applyChange(change);
    impl_->causality->onChange(change);
    keepViewStill();
  });
  connect(impl_->causality, &CausalityTracker::updated, this,
          [this] { impl_->diagram->causalityUpdated(); });
  connect(impl_->causality, &CausalityTracker::message, this, &DiagramView::message);
  connect(impl_->diagram, &QGraphicsScene::selectionChanged, this, &DiagramView::selectionChanged);
}

DiagramView::~DiagramView() {
  impl_->session.unsubscribe(impl_->listener);
  impl_->diagram->setTools(nullptr, nullptr);
  impl_->select.cancel();
  impl_->drawBond.cancel();
  impl_->drawSignal.cancel();
  setScene(nullptr);
  delete impl_;
}

edit::Session& DiagramView::session() const {
  return impl_->session;
}
const edit::ComponentPath& DiagramView::component() const {
  return impl_->componentPath;
}

// Tools -------------------------------------------------------------------------------------

void DiagramView::setTool(Tool tool) {
  impl_->activeTool()->cancel();
  impl_->toolKind = tool;
  impl_->diagram->setTools(impl_->activeTool(), &impl_->pan);
  impl_->resetCursor();
}

DiagramView::Tool DiagramView::tool() const {
  return impl_->toolKind;
}

void DiagramView::setPlacementPrototype(const model::Element& prototype) {
  impl_->prototype = prototype;
}

std::string DiagramView::placeElement(const model::Element& prototype, QPointF scenePos) {
  // One addElement command at the (snapped) place; the new element becomes the selection.
  model::Element element = prototype;
  QPointF p = impl_->snapped(scenePos);
  element.position = {p.x(), p.y()};
  auto command = edit::addElement(impl_->componentPath, std::move(element));
  const edit::Command* added = command.get();
  if (!impl_->run(std::move(command))) return {};
  std::string id = edit::addedElementId(*added);
  edit::Selection s;
  s.elements.push_back(id);
  setSelection(s);
  return id;
}

// Selection ---------------------------------------------------------------------------------

edit::Selection DiagramView::selection() const {
  return impl_->diagram->selection();
}

void DiagramView::setSelection(const edit::Selection& selection) {
  impl_->diagram->setSelection(selection);
}

void DiagramView::selectAll() {
  // Every element, bond, signal link and connection of the component.
  const model::Component* c = impl_->diagram->component();
  if (c == nullptr) return;
  edit::Selection s;
  for (const auto& e : c->elements)
    s.elements.push_back(e.id);
  for (size_t i = 0; i < c->bonds.size(); ++i)
    s.bonds.push_back(static_cast<int>(i));
  for (size_t i = 0; i < c->signals.size(); ++i)
    s.signals.push_back(static_cast<int>(i));
  for (size_t i = 0; i < c->connections.size(); ++i)
    s.connections.push_back(static_cast<int>(i));
  setSelection(s);
}

void DiagramView::selectElement(const QString& id) {
  edit::Selection s;
  s.elements.push_back(id.toStdString());
  setSelection(s);
  if (ElementItem* item = impl_->diagram->elementItem(id.toStdString())) centerOn(item);
}

void DiagramView::setProblems(const std::map<std::string, QStringList>& problems) {
  impl_->diagram->setProblems(problems);
}

// Edit actions ------------------------------------------------------------------------------

void DiagramView::deleteSelection() {
  edit::Selection s = selection();
  if (s.empty()) return;
  impl_->run(edit::removeItems(impl_->componentPath, s));
}

void DiagramView::copySelection() {
  // The fragment under its own media type and as plain text (readable JSON elsewhere).
  const model::Component* c = impl_->diagram->component();
  edit::Selection s = selection();
  if (c == nullptr || s.empty()) return;
  const QByteArray text = QByteArray::fromStdString(edit::copyToText(*c, s));
  auto* mime = new QMimeData;
  mime->setData(QString::fromLatin1(edit::kFragmentMimeType), text);
  mime->setText(QString::fromUtf8(text));
  QApplication::clipboard()->setMimeData(mime);
}

void DiagramView::cutSelection() {
  if (selection().empty()) return;
  copySelection();
  deleteSelection();
}

namespace {

// The clipboard's fragment: its own media type, else its text ("" when empty).
std::string clipboardFragment() {
  const QMimeData* data = QApplication::clipboard()->mimeData();
  if (data == nullptr) return {};
  const QString type = QString::fromLatin1(edit::kFragmentMimeType);
  if (data->hasFormat(type)) return data->data(type).toStdString();
  return data->text().toStdString();
}

}  // namespace

std::optional<QPointF> DiagramView::mouseScenePos() const {
  // The cursor's place when the canvas is the widget under it (not a dock, menu or other window).
  const QPoint global = QCursor::pos();
  if (QApplication::widgetAt(global) != viewport()) return std::nullopt;
  return mapToScene(viewport()->mapFromGlobal(global));
}

void DiagramView::paste() {
  // The clipboard's fragment at the mouse when it is over the canvas, else offset from where
  // it was copied.
  if (const std::optional<QPointF> mouse = mouseScenePos()) {
    pasteAt(*mouse);
    return;
  }
  const std::string text = clipboardFragment();
  if (text.empty()) return;
  pasteCommand([&] {
    return edit::paste(impl_->componentPath, text, {kPasteOffset, kPasteOffset});
  });
}

void DiagramView::pasteAt(QPointF scenePos) {
  // The clipboard's fragment centred at `scenePos`, in whole grid steps when snapping.
  const std::string text = clipboardFragment();
  if (text.empty()) return;
  pasteCommand([&] {
    return edit::pasteAt(impl_->componentPath, text, toPoint(scenePos),
                         impl_->snap ? kGridStep : 0.0);
  });
}

void DiagramView::pasteCommand(const std::function<std::unique_ptr<edit::Command>()>& make) {
  // Text that is no fragment is named in the messages; the pasted elements are selected.
  std::unique_ptr<edit::Command> command;
  try {
    command = make();
  } catch (const Error& error) {
    Q_EMIT message(tr("Paste: %1").arg(QString::fromStdString(error.what())));
    return;
  }
  const edit::Command* pasted = command.get();
  if (!impl_->run(std::move(command))) return;
  edit::Selection s;
  s.elements = edit::pastedElementIds(*pasted);
  setSelection(s);
}

void DiagramView::duplicateSelection() {
  // Copy and paste in one command, without touching the clipboard.
  const model::Component* c = impl_->diagram->component();
  edit::Selection s = selection();
  if (c == nullptr || s.elements.empty()) return;
  const std::string text = edit::copyToText(*c, s);
  pasteCommand([&] {
    return edit::paste(impl_->componentPath, text, {kPasteOffset, kPasteOffset});
  });
}

void DiagramView::rotateSelection(double degrees) {
  edit::Selection s = selection();
  if (s.elements.empty()) return;
  impl_->run(edit::rotateElements(impl_->componentPath, s.elements, degrees));
}

void DiagramView::alignSelection(edit::Alignment alignment) {
  edit::Selection s = selection();
  if (s.elements.empty()) return;
  impl_->run(edit::alignElements(impl_->componentPath, s.elements, alignment));
}

QString DiagramView::findElement(const QString& text) {
  // The id as typed, then as an id or label ignoring case, then a part of one; in the
  // document's order.
  const model::Component* c = impl_->diagram->component();
  const QString wanted = text.trimmed();
  if (!c || wanted.isEmpty()) return {};
  auto label = [](const model::Element& e) { return QString::fromStdString(e.label); };
  std::vector<std::function<bool(const model::Element&)>> tests = {
      [&](const model::Element& e) { return QString::fromStdString(e.id) == wanted; },
      [&](const model::Element& e) {
        return QString::fromStdString(e.id).compare(wanted, Qt::CaseInsensitive) == 0 ||
               label(e).compare(wanted, Qt::CaseInsensitive) == 0;
      },
      [&](const model::Element& e) {
        return QString::fromStdString(e.id).contains(wanted, Qt::CaseInsensitive) ||
               label(e).contains(wanted, Qt::CaseInsensitive);
      }};
  for (const auto& test : tests)
    for (const model::Element& e : c->elements)
      if (test(e)) {
        const QString id = QString::fromStdString(e.id);
        selectElement(id);
        return id;
      }
  return {};
}

void DiagramView::reverseSelectedBonds() {
  // One command: a single reverse, or a group of them.
  edit::Selection s = selection();
  if (s.bonds.empty()) return;
  if (s.bonds.size() == 1) {
    impl_->run(edit::reverseBond(impl_->componentPath, s.bonds.front()));
    return;
  }
  std::vector<std::unique_ptr<edit::Command>> reverses;
  for (int b : s.bonds)
    reverses.push_back(edit::reverseBond(impl_->componentPath, b));
  impl_->run(std::make_unique<CommandGroup>("Reverse " + std::to_string(s.bonds.size()) + " bonds",
                                            std::move(reverses)));
}

// View --------------------------------------------------------------------------------------

namespace {

// Scales `view` by `factor`, keeping the scale within the limits.
void zoomBy(QGraphicsView& view, double factor) {
  double current = view.transform().m11();
  double target = std::clamp(current * factor, kMinScale, kMaxScale);
  view.scale(target / current, target / current);
}

}  // namespace

void DiagramView::zoomIn() {
  zoomBy(*this, kZoomStep);
  keepViewStill();
}
void DiagramView::zoomOut() {
  zoomBy(*this, 1.0 / kZoomStep);
  keepViewStill();
}

void DiagramView::zoomToFit() {
  fitArea(exportArea(*impl_->diagram));
}

void DiagramView::zoomToSelection() {
  // The selected items' box, with a margin; the whole diagram when nothing is selected.
  QRectF area;
  for (QGraphicsItem* item : impl_->diagram->selectedItems())
    area = area.united(item->sceneBoundingRect());
  if (area.isEmpty()) return zoomToFit();
  fitArea(area.adjusted(-kGridStep, -kGridStep, kGridStep, kGridStep));
}

void DiagramView::fitArea(const QRectF& area) {
  // Fitted within the zoom limits, centred; the scroll area holds it first.
  if (area.isEmpty()) return;
  keepViewStill(area);
  fitInView(area, Qt::KeepAspectRatio);
  zoomBy(*this, 1.0);
  keepViewStill(area);
  centerOn(area.center());
}

void DiagramView::keepViewStill(const QRectF& also) {
  // The scroll area: the items with a margin of half a viewport on each side, what the
  // viewport shows now with a whole viewport round it (so that no change of the items makes
  // the view jump or re-centre, and a pan can always go on) and `also`.
  const QRectF visible = mapToScene(viewport()->rect()).boundingRect();
  const double w = visible.width();
  const double h = visible.height();
  QRectF area = impl_->diagram->itemsBoundingRect().adjusted(-w / 2, -h / 2, w / 2, h / 2);
  area = area.united(visible.adjusted(-w, -h, w, h)).united(also);
  if (area != sceneRect()) setSceneRect(area);
}

void DiagramView::resizeEvent(QResizeEvent* event) {
  QGraphicsView::resizeEvent(event);
  keepViewStill();
}

void DiagramView::scrollContentsBy(int dx, int dy) {
  QGraphicsView::scrollContentsBy(dx, dy);
  keepViewStill();
}

void DiagramView::showWhole() {
  // Scale 1 and centred when the diagram fits the viewport, else fitted (never enlarged).
  const QRectF area = exportArea(*impl_->diagram);
  if (area.isEmpty()) return;
  resetTransform();
  const QRectF visible = mapToScene(viewport()->rect()).boundingRect();
  if (area.width() > visible.width() || area.height() > visible.height()) {
    zoomToFit();
  } else {
    keepViewStill(area);
    centerOn(area.center());
  }
}

void DiagramView::showEvent(QShowEvent* event) {
  QGraphicsView::showEvent(event);
  if (impl_->shownOnce) return;
  impl_->shownOnce = true;
  showWhole();
}

void DiagramView::setGridVisible(bool visible) {
  impl_->diagram->setGridVisible(visible);
}
void DiagramView::setSnapToGrid(bool snap) {
  impl_->snap = snap;
}
void DiagramView::setOrthogonalRouting(bool orthogonal) {
  impl_->diagram->setOrthogonalRouting(orthogonal);
}
bool DiagramView::orthogonalRouting() const {
  return impl_->diagram->orthogonalRouting();
}

bool DiagramView::exportSvg(const QString& file, QString* error) {
  impl_->causality->flush();
  QString title = impl_->componentPath.empty()
                      ? QString::fromStdString(impl_->session.document().name)
                      : QString::fromStdString(impl_->componentPath.back());
  return writeSvg(*impl_->diagram, file, title, error);
}

bool DiagramView::exportPng(const QString& file, QString* error) {
  impl_->causality->flush();
  return writePng(*impl_->diagram, file, 2.0, error);
}

DiagramScene& DiagramView::diagramScene() const {
  return *impl_->diagram;
}

void DiagramView::updateCausalityNow() {
  impl_->causality->flush();
}

bool DiagramView::causalityPending() const {
  return impl_->causality->pending();
}

// Events ------------------------------------------------------------------------------------

void DiagramView::wheelEvent(QWheelEvent* event) {
  // The wheel zooms about the mouse (120 units per notch: one zoom step).
  double notches = event->angleDelta().y() / 120.0;
  if (notches == 0.0) return QGraphicsView::wheelEvent(event);
  zoomBy(*this, std::pow(kZoomStep, notches));
  keepViewStill();
  event->accept();
}

void DiagramView::keyPressEvent(QKeyEvent* event) {
  // Escape abandons the tool's operation; Delete removes the selection.
  if (event->key() == Qt::Key_Escape) {
    impl_->activeTool()->cancel();
    event->accept();
    return;
  }
  if (event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) {
    deleteSelection();
    event->accept();
    return;
  }
  QGraphicsView::keyPressEvent(event);
}

// Context menu ------------------------------------------------------------------------------

QMenu* DiagramView::createContextMenu(QPoint viewPos, QWidget* parent) {
  auto* menu = new QMenu(parent);
  const QPointF scenePos = mapToScene(viewPos);

  // The item under the mouse joins the selection the edit actions work on.
  if (QGraphicsItem* item = impl_->diagram->pickAt(scenePos); item && !item->isSelected()) {
    impl_->diagram->clearSelection();
    item->setSelected(true);
  }

  // An instance: its inside (this instance's, read-only) or the definition it refers to.
  if (ElementItem* item = impl_->diagram->elementAt(scenePos);
      item && item->kind() == model::ElementKind::Component) {
    const QString id = QString::fromStdString(item->id());
    const QString refText = instanceRef(*impl_->diagram, item->id());
    menu->addAction(tr("Show inside (this instance)"), this,
                    [this, id, refText] { Q_EMIT openComponentRequested(id, refText); });
    menu->addAction(tr("Edit definition"), this,
                    [this, id, refText] { Q_EMIT editDefinitionRequested(id, refText); });
    menu->addSeparator();
  }

  // Its variables: plot each, or make it an output.
  const std::vector<VariableChoice> choices = variablesAt(*impl_->diagram, scenePos);
  for (const VariableChoice& v : choices) {
    QAction* a = menu->addAction(tr("Plot %1 (%2)").arg(v.what, v.name));
    connect(a, &QAction::triggered, this,
            [this, name = v.name] { Q_EMIT plotVariableRequested(name); });
  }
  if (!choices.empty()) menu->addSeparator();
  for (const VariableChoice& v : choices) {
    QAction* a = menu->addAction(tr("Make output of %1 (%2)").arg(v.what, v.name));
    connect(a, &QAction::triggered, this, [this, name = v.name] { Q_EMIT outputRequested(name); });
  }
  if (choices.empty() && !impl_->componentPath.empty() && impl_->diagram->pickAt(scenePos)) {
    menu->addAction(tr("Variables: plot them from the model's top tab (one per instance)"))
        ->setEnabled(false);
  }
  if (!choices.empty()) menu->addSeparator();

  // Edit actions on the selection.
  const bool selected = !selection().empty();
  menu->addAction(tr("Rotate"), this, [this] { rotateSelection(90.0); })->setEnabled(selected);
  menu->addAction(tr("Reverse bond"), this, [this] { reverseSelectedBonds(); })
      ->setEnabled(!selection().bonds.empty());
  menu->addAction(tr("Cut"), this, [this] { cutSelection(); })->setEnabled(selected);
  menu->addAction(tr("Copy"), this, [this] { copySelection(); })->setEnabled(selected);
  menu->addAction(tr("Paste here"), this, [this, scenePos] { pasteAt(scenePos); })
      ->setEnabled(!clipboardFragment().empty());
  menu->addAction(tr("Delete"), this, [this] { deleteSelection(); })->setEnabled(selected);
  return menu;
}

void DiagramView::contextMenuEvent(QContextMenuEvent* event) {
  QMenu* menu = createContextMenu(event->pos(), this);
  menu->setAttribute(Qt::WA_DeleteOnClose);
  menu->popup(event->globalPos());
  event->accept();
}

}  // namespace ergon::editor
