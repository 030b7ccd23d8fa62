#include "canvas/diagram_scene.h"

#include <QGraphicsSceneHelpEvent>
#include <QGraphicsSceneMouseEvent>
#include <QPainter>
#include <QToolTip>
#include <algorithm>
#include <cmath>

#include "canvas/bond_item.h"
#include "canvas/bond_variable_names.h"
#include "canvas/canvas_style.h"
#include "canvas/connection_item.h"
#include "canvas/connection_members.h"
#include "canvas/connection_signature.h"
#include "canvas/element_item.h"
#include "canvas/element_summary.h"
#include "canvas/line_geometry.h"
#include "canvas/signal_item.h"
#include "canvas/tool.h"
#include "ergon/base/error.h"

namespace ergon::editor {

using model::ElementKind;

DiagramScene::DiagramScene(edit::Session& session, edit::ComponentPath path, QObject* parent)
    : QGraphicsScene(parent), session_(session), path_(std::move(path)) {
  setBackgroundBrush(Qt::white);
  rebuild();
}

DiagramScene::~DiagramScene() = default;

const model::Component* DiagramScene::component() const {
  try {
    return &session_.component(path_);
  } catch (const Error&) {
    return nullptr;
  }
}

// Items -----------------------------------------------------------------------------------

void DiagramScene::rebuild() {
  // Drop everything (the tools' temporary items first), then one item per element, bond and
  // signal link.
  if (tool_) tool_->cancel();
  clear();
  elements_.clear();
  bonds_.clear();
  signals_.clear();
  connections_.clear();
  bondsOf_.clear();
  signalsOf_.clear();
  connectionsOf_.clear();
  const model::Component* c = component();
  if (c == nullptr) return;
  elements_.reserve(c->elements.size());
  for (const auto& e : c->elements)
    addElementItem(e);
  rebuildConnections();
}

ElementItem* DiagramScene::addElementItem(const model::Element& element) {
  auto* item = new ElementItem(element.id);
  refreshElement(*item, element);
  auto problems = problems_.find(element.id);
  if (problems != problems_.end()) item->setProblems(problems->second);
  addItem(item);
  elements_[element.id] = item;
  return item;
}

void DiagramScene::refreshElement(ElementItem& item, const model::Element& element) {
  // Instances show the ports of the component they refer to plus those their connections name.
  std::vector<PortSlot> ports;
  if (element.kind == ElementKind::Component) {
    auto ref = element.properties.find("ref");
    if (ref != element.properties.end() && ref->second.is_string())
      ports = instancePorts_.portsOf(session_, path_, ref->second.get<std::string>());
    if (const model::Component* c = component()) addConnectedPorts(*c, element.id, ports);
  }
  item.refresh(element, ports);
}

void DiagramScene::removeElementItem(const std::string& id) {
  auto it = elements_.find(id);
  if (it == elements_.end()) return;
  delete it->second;
  elements_.erase(it);
}

void DiagramScene::rebuildConnections() {
  const model::Component* c = component();
  size_t bondCount = c ? c->bonds.size() : 0;
  size_t signalCount = c ? c->signals.size() : 0;

  // The same number of bonds and links: the items stay and re-read their document objects
  // (cheap, and what a drag with bend points needs per mouse move).
  if (c && bondCount == bonds_.size() && signalCount == signals_.size()) {
    std::string signature = connectionSignature(*c);
    if (signature != signature_) causalityStale_ = true;
    signature_ = std::move(signature);
    indexConnections(*c);
    for (size_t i = 0; i < bondCount; ++i)
      updateBondLine(static_cast<int>(i));
    for (size_t i = 0; i < signalCount; ++i)
      updateSignalLine(static_cast<int>(i));
    rebuildBundleConnections();
    applyDecorations();
    return;
  }

  // Otherwise new items, keeping the selection by index where it still exists.
  causalityStale_ = true;
  edit::Selection keep = selection();
  for (BondItem* b : bonds_)
    delete b;
  for (SignalItem* s : signals_)
    delete s;
  bonds_.clear();
  signals_.clear();
  bondsOf_.clear();
  signalsOf_.clear();
  signature_.clear();
  if (c == nullptr) return;
  signature_ = connectionSignature(*c);
  bonds_.reserve(bondCount);
  for (size_t i = 0; i < bondCount; ++i) {
    auto* item = new BondItem(static_cast<int>(i));
    bonds_.push_back(item);
    addItem(item);
  }
  signals_.reserve(signalCount);
  for (size_t i = 0; i < signalCount; ++i) {
    auto* item = new SignalItem(static_cast<int>(i));
    signals_.push_back(item);
    addItem(item);
  }
  indexConnections(*c);
  for (size_t i = 0; i < bondCount; ++i)
    updateBondLine(static_cast<int>(i));
  for (size_t i = 0; i < signalCount; ++i)
    updateSignalLine(static_cast<int>(i));
  for (int b : keep.bonds)
    if (BondItem* item = bondItem(b)) item->setSelected(true);
  for (int s : keep.signals)
    if (SignalItem* item = signalItem(s)) item->setSelected(true);
  rebuildBundleConnections();
  applyDecorations();
}

void DiagramScene::rebuildBundleConnections() {
  // The same number of connections: the items stay and re-read their ends and bend points
  // (what a drag of a bend point needs); otherwise new items, keeping the selection by index
  // where it still exists.
  const model::Component* c = component();
  const size_t count = c ? c->connections.size() : 0;
  if (c == nullptr || count != connections_.size()) {
    std::vector<int> keep;
    for (ConnectionItem* k : connections_)
      if (k->isSelected()) keep.push_back(k->index());
    for (ConnectionItem* k : connections_)
      delete k;
    connections_.clear();
    for (size_t i = 0; i < count; ++i) {
      auto* item = new ConnectionItem(static_cast<int>(i));
      connections_.push_back(item);
      addItem(item);
    }
    for (int index : keep)
      if (ConnectionItem* item = connectionItem(index)) item->setSelected(true);
  }
  connectionsOf_.clear();
  for (size_t i = 0; i < count; ++i) {
    const model::Connection& k = c->connections[i];
    connections_[i]->setToolTip(
        QString::fromStdString("connection " + k.from.text() + " \u2014 " + k.to.text() +
                               ": one line for every member of the two bundles"));
    connectionsOf_[k.from.element].push_back(static_cast<int>(i));
    connectionsOf_[k.to.element].push_back(static_cast<int>(i));
    updateConnectionLine(static_cast<int>(i));
  }
}

void DiagramScene::updateConnectionLine(int index) {
  const model::Component* c = component();
  ConnectionItem* item = connectionItem(index);
  if (c == nullptr || item == nullptr || static_cast<size_t>(index) >= c->connections.size())
    return;
  const model::Connection& k = c->connections[static_cast<size_t>(index)];
  drawLink(item, k.from, k.to, k.points);
}

ConnectionItem* DiagramScene::connectionItem(int index) const {
  if (index < 0 || static_cast<size_t>(index) >= connections_.size()) return nullptr;
  return connections_[static_cast<size_t>(index)];
}

void DiagramScene::updateLinesOf(const std::string& id) {
  auto b = bondsOf_.find(id);
  if (b != bondsOf_.end())
    for (int index : b->second)
      updateBondLine(index);
  auto s = signalsOf_.find(id);
  if (s != signalsOf_.end())
    for (int index : s->second)
      updateSignalLine(index);
  auto k = connectionsOf_.find(id);
  if (k != connectionsOf_.end())
    for (int index : k->second)
      updateConnectionLine(index);
}

void DiagramScene::indexConnections(const model::Component& c) {
  bondsOf_.clear();
  signalsOf_.clear();
  for (size_t i = 0; i < c.bonds.size(); ++i) {
    bondsOf_[c.bonds[i].from.element].push_back(static_cast<int>(i));
    bondsOf_[c.bonds[i].to.element].push_back(static_cast<int>(i));
  }
  for (size_t i = 0; i < c.signals.size(); ++i) {
    signalsOf_[c.signals[i].from.element].push_back(static_cast<int>(i));
    signalsOf_[c.signals[i].to.element].push_back(static_cast<int>(i));
  }
}

std::vector<QPointF> DiagramScene::connectionLine(const model::Endpoint& from,
                                                  const model::Endpoint& to,
                                                  const std::vector<model::Point>& bends,
                                                  std::vector<QPointF>* route) const {
  // Each end leaves its symbol toward the first bend point or the other end's anchor.
  route->clear();
  ElementItem* a = elementItem(from.element);
  ElementItem* b = elementItem(to.element);
  if (a == nullptr || b == nullptr) return {};
  auto anchor = [](const ElementItem& item, const std::string& port) {
    QPointF slot;
    return item.slotPosition(port, &slot) ? slot : item.scenePos();
  };
  QPointF anchorA = anchor(*a, from.port);
  QPointF anchorB = anchor(*b, to.port);
  QPointF towardA = bends.empty() ? anchorB : QPointF(bends.front().x, bends.front().y);
  QPointF towardB = bends.empty() ? anchorA : QPointF(bends.back().x, bends.back().y);
  std::vector<QPointF> line;
  line.reserve(bends.size() + 2);
  for (const auto& p : bends)
    line.emplace_back(p.x, p.y);
  QPointF slot;
  const bool slotA = a->slotPosition(from.port, &slot);
  const bool slotB = b->slotPosition(to.port, &slot);

  // Straight: from the rim toward the next point; at a port marker the line stops at the
  // marker's rim, so that a causal stroke there stays clear of the instance's outline.
  if (!orthogonal_) {
    line.insert(line.begin(), a->attachPoint(from.port, towardA));
    line.push_back(b->attachPoint(to.port, towardB));
    if (slotA) line.front() += unitVector(line.front(), line[1]) * kPortRadius;
    if (slotB) line.back() += unitVector(line.back(), line[line.size() - 2]) * kPortRadius;
    return line;
  }

  // Orthogonal: perpendicular out of each side, through the bend points, round the boxes;
  // a port marker's rim is a marker radius out along the side's normal.
  RouteEnd endA = a->routeEnd(from.port, towardA);
  RouteEnd endB = b->routeEnd(to.port, towardB);
  if (slotA) endA.point += endA.normal * kPortRadius;
  if (slotB) endB.point += endB.normal * kPortRadius;
  std::vector<QPointF> via = line;
  *route = orthogonalRoute(endA, endB, via, obstacles());
  line.insert(line.begin(), endA.point);
  line.push_back(endB.point);
  return line;
}

std::vector<QRectF> DiagramScene::obstacles() const {
  std::vector<QRectF> boxes;
  boxes.reserve(elements_.size());
  for (const auto& entry : elements_)
    boxes.push_back(entry.second->sceneBody());
  return boxes;
}

template <class Item>
void DiagramScene::drawLink(Item* item, const model::Endpoint& from, const model::Endpoint& to,
                            const std::vector<model::Point>& bends) const {
  std::vector<QPointF> route;
  std::vector<QPointF> line = connectionLine(from, to, bends, &route);
  item->setLine(std::move(line), std::move(route));
}

void DiagramScene::setOrthogonalRouting(bool orthogonal) {
  if (orthogonal == orthogonal_) return;
  orthogonal_ = orthogonal;
  const model::Component* c = component();
  if (c == nullptr) return;
  for (int i = 0; i < bondItemCount(); ++i)
    updateBondLine(i);
  for (int i = 0; i < signalItemCount(); ++i)
    updateSignalLine(i);
  for (int i = 0; i < connectionItemCount(); ++i)
    updateConnectionLine(i);
  applyDecorations();
}

void DiagramScene::updateBondLine(int index) {
  const model::Component* c = component();
  BondItem* item = bondItem(index);
  if (c == nullptr || item == nullptr || static_cast<size_t>(index) >= c->bonds.size()) return;
  const model::Bond& b = c->bonds[static_cast<size_t>(index)];
  drawLink(item, b.from, b.to, b.points);
}

void DiagramScene::updateSignalLine(int index) {
  const model::Component* c = component();
  SignalItem* item = signalItem(index);
  if (c == nullptr || item == nullptr || static_cast<size_t>(index) >= c->signals.size()) return;
  const model::SignalLink& s = c->signals[static_cast<size_t>(index)];
  drawLink(item, s.from, s.to, s.points);
}

void DiagramScene::previewLinkPoints(LinkRef link, const std::vector<model::Point>& bends) {
  // The link's ends from the document, its bend points from the caller.
  const model::Component* c = component();
  if (c == nullptr || linkPoints(*c, link) == nullptr) return;
  auto i = static_cast<size_t>(link.index);
  if (link.kind == LinkRef::Kind::Bond) {
    if (BondItem* item = bondItem(link.index))
      drawLink(item, c->bonds[i].from, c->bonds[i].to, bends);
  } else if (link.kind == LinkRef::Kind::Connection) {
    if (ConnectionItem* item = connectionItem(link.index))
      drawLink(item, c->connections[i].from, c->connections[i].to, bends);
  } else if (SignalItem* item = signalItem(link.index)) {
    drawLink(item, c->signals[i].from, c->signals[i].to, bends);
  }
}

void DiagramScene::redrawLink(LinkRef link) {
  if (link.kind == LinkRef::Kind::Bond)
    updateBondLine(link.index);
  else if (link.kind == LinkRef::Kind::Connection)
    updateConnectionLine(link.index);
  else
    updateSignalLine(link.index);
}

// Changes ---------------------------------------------------------------------------------

void DiagramScene::applyChange(const edit::Change& change) {
  using Kind = edit::Change::Kind;

  // Anything may have changed, or the definitions instances refer to: start over.
  if (change.kind == Kind::Document || change.kind == Kind::Definitions) {
    instancePorts_.clear();
    causalityStale_ = true;
    rebuild();
    return;
  }
  if (change.kind == Kind::Component) return;

  // Another component changed: when it is a definition our instances refer to ("#Name"),
  // their ports may have changed.
  const model::Component* c = component();
  if (change.component != path_) {
    if (change.kind != Kind::Elements || c == nullptr || change.component.empty()) return;
    refreshInstancesOf("#" + change.component.back());
    return;
  }
  if (c == nullptr) {
    rebuild();
    return;
  }

  // Bonds or links changed: indices may have shifted, so their items are made anew.
  if (change.kind == Kind::Bonds) {
    for (const auto& e : c->elements)
      if (e.kind == ElementKind::Component)
        if (ElementItem* item = elementItem(e.id)) refreshElement(*item, e);
    rebuildConnections();
    return;
  }

  // Elements changed: refresh, add or remove their items, then redraw what attaches to them.
  bool addedOrRemoved = false;
  for (const auto& id : change.ids) {
    const model::Element* e = c->findElement(id);
    ElementItem* item = elementItem(id);
    if (e && item) {
      refreshElement(*item, *e);
    } else if (e) {
      addElementItem(*e);
      addedOrRemoved = true;
    } else if (item) {
      removeElementItem(id);
      addedOrRemoved = true;
    }
  }
  if (addedOrRemoved || c->bonds.size() != bonds_.size() || c->signals.size() != signals_.size()) {
    rebuildConnections();
    return;
  }
  for (const auto& id : change.ids)
    updateLinesOf(id);
}

void DiagramScene::refreshInstancesOf(const std::string& ref) {
  // Only instances whose port list really changed are redrawn (a move inside the definition
  // changes none).
  instancePorts_.forget(ref);
  const model::Component* c = component();
  for (const auto& e : c->elements) {
    auto r = e.properties.find("ref");
    if (e.kind != ElementKind::Component || r == e.properties.end() || r->second != ref) continue;
    ElementItem* item = elementItem(e.id);
    if (item == nullptr) continue;
    std::vector<std::string> before;
    for (const auto& p : item->symbol().ports)
      before.push_back(p.name);
    refreshElement(*item, e);
    std::vector<std::string> after;
    for (const auto& p : item->symbol().ports)
      after.push_back(p.name);
    if (before == after) continue;
    updateLinesOf(e.id);
  }
}

void DiagramScene::setCausality(const CausalityTracker* tracker) {
  causality_ = tracker;
  causalityUpdated();
}

void DiagramScene::causalityUpdated() {
  causalityStale_ = false;
  applyDecorations();
}

void DiagramScene::applyDecorations() {
  // Strokes and finding colours from the last analysis; none while it is out of date.
  const CausalityResult* result = causality_ && !causalityStale_ ? &causality_->result() : nullptr;
  for (size_t i = 0; i < bonds_.size(); ++i) {
    bool known = result && result->valid && i < result->bonds.size() &&
                 result->bonds.size() == bonds_.size();
    bonds_[i]->setDecoration(known ? result->bonds[i] : BondDecoration());
  }
}

// Lookup ----------------------------------------------------------------------------------

ElementItem* DiagramScene::elementItem(const std::string& id) const {
  auto it = elements_.find(id);
  return it == elements_.end() ? nullptr : it->second;
}

BondItem* DiagramScene::bondItem(int index) const {
  if (index < 0 || static_cast<size_t>(index) >= bonds_.size()) return nullptr;
  return bonds_[static_cast<size_t>(index)];
}

SignalItem* DiagramScene::signalItem(int index) const {
  if (index < 0 || static_cast<size_t>(index) >= signals_.size()) return nullptr;
  return signals_[static_cast<size_t>(index)];
}

QGraphicsItem* DiagramScene::linkItem(LinkRef link) const {
  if (link.kind == LinkRef::Kind::Bond) return bondItem(link.index);
  if (link.kind == LinkRef::Kind::Connection) return connectionItem(link.index);
  return signalItem(link.index);
}

QGraphicsItem* DiagramScene::pickAt(QPointF scenePos) const {
  for (QGraphicsItem* item : items(scenePos, Qt::IntersectsItemShape, Qt::DescendingOrder)) {
    int t = item->type();
    if (t == ElementItem::Type || t == BondItem::Type || t == SignalItem::Type ||
        t == ConnectionItem::Type)
      return item;
  }
  return nullptr;
}

ElementItem* DiagramScene::elementAt(QPointF scenePos) const {
  for (QGraphicsItem* item : items(scenePos, Qt::IntersectsItemShape, Qt::DescendingOrder))
    if (item->type() == ElementItem::Type) return static_cast<ElementItem*>(item);
  return nullptr;
}

// Tooltips --------------------------------------------------------------------------------

std::pair<QString, QString> DiagramScene::bondVariableNames(int index) const {
  // From the flat model when the analysis is current, else named from the component.
  const model::Component* c = component();
  if (c == nullptr) return {};
  std::pair<QString, QString> names;
  if (causality_ && !causalityStale_ && causality_->result().valid &&
      static_cast<size_t>(index) < causality_->result().variables.size())
    names = causality_->result().variables[static_cast<size_t>(index)];
  if (names.first.isEmpty()) names = localBondVariables(*c, index);
  return names;
}

QString DiagramScene::bondVariables(int index) const {
  // Each name with its value in the last run when that run recorded it.
  const std::pair<QString, QString> names = bondVariableNames(index);
  if (names.first.isEmpty()) return {};
  auto withValue = [this](const QString& name) {
    const QString value = valueLookup_ ? valueLookup_(name) : QString();
    return value.isEmpty() ? name : name + " = " + value;
  };
  QString text = withValue(names.first) + ", " + withValue(names.second);
  if (!path_.empty()) {
    QString where;
    for (const auto& p : path_)
      where += (where.isEmpty() ? "" : "/") + QString::fromStdString(p);
    text += " (inside each instance of " + where + ")";
  }
  return text;
}

int DiagramScene::bondAtPort(const std::string& id, const std::string& port) const {
  const model::Component* c = component();
  if (c == nullptr) return -1;
  const model::Element* e = c->findElement(id);
  auto names = e ? model::powerPortNames(e->kind) : std::vector<std::string>();
  // An end matches the port by name, or as the element's only port.
  auto matches = [&](const model::Endpoint& end) {
    if (end.element != id) return false;
    if (end.port == port) return true;
    return names.size() == 1 && (end.port.empty() || port.empty()) &&
           (end.port == names[0] || port == names[0] || end.port == port);
  };
  auto found = bondsOf_.find(id);
  if (found == bondsOf_.end()) return -1;
  for (int index : found->second) {
    const model::Bond& b = c->bonds[static_cast<size_t>(index)];
    if (matches(b.from) || matches(b.to)) return index;
  }
  return -1;
}

std::vector<int> DiagramScene::bondsOf(const std::string& id) const {
  auto found = bondsOf_.find(id);
  return found == bondsOf_.end() ? std::vector<int>() : found->second;
}

QString DiagramScene::portVariables(const std::string& id, const std::string& port) const {
  const int index = bondAtPort(id, port);
  return index < 0 ? QString() : bondVariables(index);
}

QString DiagramScene::toolTipAt(QPointF scenePos) const {
  const model::Component* c = component();
  QGraphicsItem* item = pickAt(scenePos);
  if (c == nullptr || item == nullptr) return {};

  // A bond: its ends, its variables and what causality found.
  if (item->type() == BondItem::Type) {
    auto* bond = static_cast<BondItem*>(item);
    const model::Bond& b = c->bonds[static_cast<size_t>(bond->index())];
    QString text = QString::fromStdString(b.from.text()) + QString(" \u2192 ") +
                   QString::fromStdString(b.to.text()) + ": " + bondVariables(bond->index());
    if (!bond->decoration().note.isEmpty()) text += "\n" + bond->decoration().note;
    return text;
  }
  if (item->type() == ConnectionItem::Type)
    return connectionToolTip(static_cast<ConnectionItem*>(item)->index());
  if (item->type() == SignalItem::Type) {
    const model::SignalLink& s =
        c->signals[static_cast<size_t>(static_cast<SignalItem*>(item)->index())];
    return QString::fromStdString(s.from.text()) + QString(" \u2192 ") +
           QString::fromStdString(s.to.text());
  }

  // An element: its id, label and kind, its law and the properties that set it; then the
  // port under the mouse (a one-port's only port), or each of its bonds.
  auto* element = static_cast<ElementItem*>(item);
  const std::string& id = element->id();
  QString header = QString::fromStdString(id + " (" + model::kindName(element->kind()) + ")");
  const model::Element* e = c->findElement(id);
  if (e != nullptr && !e->label.empty() && e->label != id)
    header += QString::fromStdString(" \u201c" + e->label + "\u201d");
  const QString law = kindSummary(element->kind());
  if (!law.isEmpty()) header += ": " + law;
  if (e != nullptr && !lawProperties(*e).isEmpty()) header += "\n" + lawProperties(*e);
  QString problems;
  for (const QString& problem : element->problems())
    problems += "\n\u26a0 " + problem;

  std::string port = element->portAt(scenePos);
  const bool onMarker = !port.empty();
  const auto& names = model::powerPortNames(element->kind());
  if (port.empty() && names.size() == 1) port = names[0];
  if (!port.empty()) {
    QString text = QString::fromStdString(id + "." + port) + ": ";
    const QString bundle = bundlePortText(id, port);
    if (!bundle.isEmpty()) {
      text += bundle;
    } else {
      const QString vars = portVariables(id, port);
      text += vars.isEmpty() ? QStringLiteral("not connected") : vars;
    }
    return (onMarker ? text : header + "\n" + text) + problems;
  }
  QString text = header + problems;
  auto found = bondsOf_.find(id);
  if (found != bondsOf_.end()) {
    for (int index : found->second) {
      const model::Bond& b = c->bonds[static_cast<size_t>(index)];
      const model::Endpoint& other = b.from.element == id ? b.to : b.from;
      text += "\n" +
              QString::fromStdString((b.from.element == id ? "to " : "from ") + other.text()) +
              ": " + bondVariables(index);
    }
  }
  return text;
}

QString DiagramScene::connectionToolTip(int index) const {
  // The ends, then one line per member the connection joins (or why it joins none).
  const model::Component* c = component();
  ConnectionItem* item = connectionItem(index);
  if (c == nullptr || item == nullptr || static_cast<size_t>(index) >= c->connections.size())
    return {};
  return item->toolTip() + "\n" +
         connectionMembersText(*c, session_.document(), c->connections[static_cast<size_t>(index)],
                               instanceResolver());
}

QString DiagramScene::bundlePortText(const std::string& id, const std::string& port) const {
  // Only bundle ports of instances whose component resolves.
  const model::Component* c = component();
  const model::Element* e = c ? c->findElement(id) : nullptr;
  if (e == nullptr || e->kind != ElementKind::Component) return {};
  try {
    auto target = instanceResolver()(*c, session_.document(), *e);
    const model::Element* bundle = target ? target->findElement(port) : nullptr;
    if (bundle == nullptr || bundle->kind != ElementKind::Bundle) return {};
    return bundleMembersText(*bundle);
  } catch (const Error&) {
    return {};
  }
}

edit::InstanceResolver DiagramScene::instanceResolver() const {
  return edit::libraryResolver(session_.file(), canvasLibraryDirs(session_.file()));
}

void DiagramScene::setProblems(const std::map<std::string, QStringList>& problems) {
  problems_ = problems;
  for (const auto& [id, item] : elements_) {
    auto found = problems_.find(id);
    item->setProblems(found == problems_.end() ? QStringList() : found->second);
  }
}

void DiagramScene::helpEvent(QGraphicsSceneHelpEvent* event) {
  QString text = toolTipAt(event->scenePos());
  if (text.isEmpty()) {
    QToolTip::hideText();
    event->ignore();
    return;
  }
  QToolTip::showText(event->screenPos(), text, event->widget());
  event->accept();
}

// Selection -------------------------------------------------------------------------------

edit::Selection DiagramScene::selection() const {
  edit::Selection s;
  for (QGraphicsItem* item : selectedItems()) {
    if (item->type() == ElementItem::Type)
      s.elements.push_back(static_cast<ElementItem*>(item)->id());
    if (item->type() == BondItem::Type) s.bonds.push_back(static_cast<BondItem*>(item)->index());
    if (item->type() == SignalItem::Type)
      s.signals.push_back(static_cast<SignalItem*>(item)->index());
    if (item->type() == ConnectionItem::Type)
      s.connections.push_back(static_cast<ConnectionItem*>(item)->index());
  }
  std::sort(s.elements.begin(), s.elements.end());
  std::sort(s.bonds.begin(), s.bonds.end());
  std::sort(s.signals.begin(), s.signals.end());
  std::sort(s.connections.begin(), s.connections.end());
  return s;
}

void DiagramScene::setSelection(const edit::Selection& s) {
  clearSelection();
  for (const auto& id : s.elements)
    if (ElementItem* item = elementItem(id)) item->setSelected(true);
  for (int b : s.bonds)
    if (BondItem* item = bondItem(b)) item->setSelected(true);
  for (int i : s.signals)
    if (SignalItem* item = signalItem(i)) item->setSelected(true);
  for (int i : s.connections)
    if (ConnectionItem* item = connectionItem(i)) item->setSelected(true);
}

// Events to tools --------------------------------------------------------------------------

void DiagramScene::setTools(Tool* tool, Tool* pan) {
  if (grabbing_ && grabbing_ != tool && grabbing_ != pan) grabbing_ = nullptr;
  tool_ = tool;
  pan_ = pan;
}

void DiagramScene::mousePressEvent(QGraphicsSceneMouseEvent* event) {
  grabbing_ = event->button() == Qt::MiddleButton ? pan_ : tool_;
  if (grabbing_) grabbing_->press(*event);
  event->accept();
}

void DiagramScene::mouseMoveEvent(QGraphicsSceneMouseEvent* event) {
  Tool* t = grabbing_ ? grabbing_ : tool_;
  if (t) t->move(*event);
  event->accept();
}

void DiagramScene::mouseReleaseEvent(QGraphicsSceneMouseEvent* event) {
  Tool* t = grabbing_;
  grabbing_ = nullptr;
  if (t) t->release(*event);
  event->accept();
}

void DiagramScene::mouseDoubleClickEvent(QGraphicsSceneMouseEvent* event) {
  grabbing_ = event->button() == Qt::MiddleButton ? pan_ : tool_;
  if (grabbing_) grabbing_->doubleClick(*event);
  event->accept();
}

// Grid ------------------------------------------------------------------------------------

void DiagramScene::setGridVisible(bool visible) {
  gridVisible_ = visible;
  update();
}

void DiagramScene::drawBackground(QPainter* painter, const QRectF& rect) {
  painter->fillRect(rect, Qt::white);
  if (!gridVisible_ || exporting_) return;

  // Thin lines every grid step; coarser when zoomed out so that they stay a few pixels apart.
  double scale = std::abs(painter->worldTransform().m11());
  double step = kGridStep;
  while (step * scale < 6.0)
    step *= 5.0;
  QPen pen(kGridColor, 0.0);
  painter->setPen(pen);
  double x0 = std::floor(rect.left() / step) * step;
  double y0 = std::floor(rect.top() / step) * step;
  QVector<QLineF> lines;
  for (double x = x0; x <= rect.right(); x += step)
    lines.append(QLineF(x, rect.top(), x, rect.bottom()));
  for (double y = y0; y <= rect.bottom(); y += step)
    lines.append(QLineF(rect.left(), y, rect.right(), y));
  painter->drawLines(lines);
}

}  // namespace ergon::editor
