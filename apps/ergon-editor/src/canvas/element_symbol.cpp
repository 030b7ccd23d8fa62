#include "canvas/element_symbol.h"

#include <QFont>
#include <QFontMetricsF>
#include <algorithm>

#include "canvas/canvas_style.h"
#include "canvas/symbol_fonts.h"

namespace ergon::editor {

using model::ElementKind;

QString valueText(const model::Value& value) {
  if (value.is_string()) return QString::fromStdString(value.get<std::string>());
  if (value.is_null()) return {};
  return QString::fromStdString(value.dump());
}

namespace {

// Longest text shown inside a block before it is elided.
constexpr int kMaxDetailChars = 28;

QString elided(const QString& text) {
  if (text.size() <= kMaxDetailChars) return text;
  return text.left(kMaxDetailChars - 1) + QChar(0x2026);
}

// What a signal block shows under its kind: its expression, gain, signs, ...
QString blockDetail(const model::Element& e) {
  auto prop = [&](const char* key) {
    auto it = e.properties.find(key);
    return it == e.properties.end() ? QString() : valueText(it->second);
  };
  switch (e.kind) {
    case ElementKind::Expression:
      return elided(prop("expr"));
    case ElementKind::Gain:
      return elided(QString(QChar(0x00D7)) + " " + prop("k"));
    case ElementKind::Sum:
      return prop("signs");
    case ElementKind::Integrator:
      return QString(QChar(0x222B));
    case ElementKind::Table:
      return e.has("file") ? elided(prop("file")) : QString("data");
    default:
      return {};
  }
}

// The part of a ref worth showing: a file's base name ("mass-spring-cell"), a definition's name.
QString shortRef(const QString& ref) {
  QString r = ref.startsWith('#') ? ref.mid(1) : ref;
  int slash = r.lastIndexOf('/');
  if (slash >= 0) r = r.mid(slash + 1);
  if (r.startsWith("library:")) r = r.mid(8);
  if (r.endsWith(".bgm")) r.chop(4);
  return r;
}

// Lays out an instance's (or an ipc block's) ports: power ports split between the left and
// right sides, signal inputs on the left, outputs on the right, spaced evenly.
void layoutInstancePorts(ElementSymbol& s, const std::vector<PortSlot>& ports) {
  std::vector<PortSlot> left, right;
  std::vector<PortSlot> power;
  for (const auto& p : ports)
    if (p.role == PortSlot::Role::Power || p.role == PortSlot::Role::Bundle) power.push_back(p);
  size_t half = (power.size() + 1) / 2;
  for (size_t i = 0; i < power.size(); ++i)
    (i < half ? left : right).push_back(power[i]);
  for (const auto& p : ports) {
    if (p.role == PortSlot::Role::SignalIn) left.push_back(p);
    if (p.role == PortSlot::Role::SignalOut) right.push_back(p);
  }
  double pitch = 16.0;
  double h = std::max(s.body.height(),
                      pitch * static_cast<double>(std::max(left.size(), right.size())) + 12.0);
  s.body = QRectF(-s.body.width() / 2, -h / 2, s.body.width(), h);
  auto place = [&](std::vector<PortSlot>& side, double x) {
    double n = static_cast<double>(side.size());
    for (size_t i = 0; i < side.size(); ++i) {
      side[i].pos = QPointF(x, (static_cast<double>(i) + 0.5 - n / 2) * pitch);
      s.ports.push_back(side[i]);
    }
  };
  place(left, s.body.left());
  place(right, s.body.right());
}

// An ipc block's ports: its signal inputs, then the names of its returns.
std::vector<PortSlot> ipcPorts(const model::Element& e) {
  std::vector<PortSlot> ports;
  for (const auto& name : e.inputs)
    ports.push_back({name, PortSlot::Role::SignalIn, QPointF()});
  auto returns = e.properties.find("returns");
  if (returns != e.properties.end() && returns->second.is_array())
    for (const auto& name : returns->second)
      if (name.is_string())
        ports.push_back({name.get<std::string>(), PortSlot::Role::SignalOut, QPointF()});
  return ports;
}

}  // namespace

ElementSymbol makeElementSymbol(const model::Element& element,
                                const std::vector<PortSlot>& instancePorts) {
  ElementSymbol s;
  const ElementKind kind = element.kind;
  QString kindText = QString::fromStdString(model::kindName(kind));
  s.caption = QString::fromStdString(element.label.empty() ? element.id : element.label);
  QFontMetricsF symbolMetrics(symbolFont());
  QFontMetricsF detailMetrics(captionFont());

  // Component instances: the id in a rounded box, ports on its sides, the referenced file's
  // name under it.
  if (kind == ElementKind::Component) {
    s.shape = ElementSymbol::Shape::Instance;
    s.title = QString::fromStdString(element.id);
    auto ref = element.properties.find("ref");
    QString refText = ref == element.properties.end() ? QString() : valueText(ref->second);
    s.caption =
        element.label.empty() ? elided(shortRef(refText)) : QString::fromStdString(element.label);
    double w = std::max(symbolMetrics.horizontalAdvance(s.title) + 3 * kSymbolMargin, 40.0);
    double h = symbolMetrics.height() + 2 * kSymbolMargin;
    s.body = QRectF(-w / 2, -h / 2, w, h);
    layoutInstancePorts(s, instancePorts);
    s.portMarkers = true;
    return s;
  }

  // IPC blocks: a box labelled "IPC", its inputs as ports on the left, its returns (its
  // outputs "block.name") on the right.
  if (kind == ElementKind::Ipc) {
    s.shape = ElementSymbol::Shape::Block;
    s.title = "IPC";
    double w = std::max(detailMetrics.horizontalAdvance(s.title) + 3 * kSymbolMargin, 40.0);
    double h = detailMetrics.height() + 2 * kSymbolMargin;
    s.body = QRectF(-w / 2, -h / 2, w, h);
    layoutInstancePorts(s, ipcPorts(element));
    s.portMarkers = true;
    return s;
  }

  // Signal blocks: a box with the kind and the expression.
  if (model::isSignalBlock(kind) && kind != ElementKind::SignalInput &&
      kind != ElementKind::SignalOutput) {
    s.shape = ElementSymbol::Shape::Block;
    s.title = kindText;
    s.detail = blockDetail(element);
    double w = std::max(detailMetrics.horizontalAdvance(s.title),
                        symbolMetrics.horizontalAdvance(s.detail)) +
               3 * kSymbolMargin;
    double h = detailMetrics.height() + (s.detail.isEmpty() ? 0.0 : symbolMetrics.height()) +
               2 * kSymbolMargin;
    w = std::max(w, 30.0);
    s.body = QRectF(-w / 2, -h / 2, w, h);
    return s;
  }

  // External ports (inside view): a small outlined tag with the port's id.
  if (kind == ElementKind::PowerPort || kind == ElementKind::SignalInput ||
      kind == ElementKind::SignalOutput || kind == ElementKind::Bundle) {
    s.shape = ElementSymbol::Shape::Port;
    s.title = QString::fromStdString(element.id);
    auto type = element.properties.find("type");
    s.detail = kind == ElementKind::PowerPort     ? QString("port")
               : kind == ElementKind::SignalInput ? QString("in")
               : kind == ElementKind::Bundle
                   ? (type != element.properties.end() && type->second.is_string()
                          ? QString::fromStdString(type->second.get<std::string>())
                          : QString("bundle"))
                   : QString("out");
    s.caption = element.label.empty() ? QString() : QString::fromStdString(element.label);
    double w = symbolMetrics.horizontalAdvance(s.title) + 3 * kSymbolMargin;
    double h = symbolMetrics.height() + kSymbolMargin;
    s.body = QRectF(-w / 2, -h / 2, w, h);
    return s;
  }

  // Bond-graph elements: "kind:id" (or the label); junctions their symbol alone with the id
  // small at the corner. Two-ports attach p1 on the left, p2 on the right.
  s.shape = ElementSymbol::Shape::Text;
  if (!element.label.empty()) {
    s.title = QString::fromStdString(element.label);
  } else if (model::isJunction(kind)) {
    s.title = kindText;
  } else {
    s.title = kindText + ":" + QString::fromStdString(element.id);
  }
  s.caption = model::isJunction(kind) && element.label.empty() ? QString::fromStdString(element.id)
                                                               : QString();
  s.captionAtCorner = true;
  double w = symbolMetrics.horizontalAdvance(s.title) + 2 * kSymbolMargin;
  double h = symbolMetrics.ascent() + 2 * kSymbolMargin;
  w = std::max(w, h * 0.8);
  s.body = QRectF(-w / 2, -h / 2, w, h);
  const auto& names = model::powerPortNames(kind);
  if (names.size() == 2) {
    s.ports.push_back({names[0], PortSlot::Role::Power, QPointF(s.body.left(), 0.0)});
    s.ports.push_back({names[1], PortSlot::Role::Power, QPointF(s.body.right(), 0.0)});
  }
  return s;
}

}  // namespace ergon::editor
