#include "canvas/element_summary.h"

#include <array>
#include <utility>

#include "canvas/element_symbol.h"

namespace ergon::editor {

using model::ElementKind;

QString kindSummary(ElementKind kind) {
  // The laws of docs/file-format.md ("Elements", "Signal blocks"), f into the element.
  switch (kind) {
    case ElementKind::Se:
      return QStringLiteral("effort source: e = value");
    case ElementKind::Sf:
      return QStringLiteral("flow source: flow out of the source = value");
    case ElementKind::C:
      return QStringLiteral("capacitive storage: q' = f; e = q/C (linear) or e = e(q)");
    case ElementKind::I:
      return QStringLiteral("inertia: p' = e; f = p/I (linear) or f = f(p)");
    case ElementKind::R:
      return QStringLiteral("resistor: e = R f, e = e(f) or f = f(e)");
    case ElementKind::TF:
    case ElementKind::MTF:
      return QStringLiteral("transformer: f2 = m f1, e1 = m\u1d40 e2");
    case ElementKind::GY:
    case ElementKind::MGY:
      return QStringLiteral("gyrator: e2 = r f1, e1 = r\u1d40 f2");
    case ElementKind::ZeroJunction:
      return QStringLiteral("0-junction: efforts equal; inward flows sum to zero");
    case ElementKind::OneJunction:
      return QStringLiteral(
          "1-junction: flows equal; efforts of inward bonds minus those of outward bonds sum "
          "to zero");
    case ElementKind::PowerPort:
      return QStringLiteral("power port of the component: effort and flow pass through");
    case ElementKind::SignalInput:
      return QStringLiteral("signal input port of the component");
    case ElementKind::SignalOutput:
      return QStringLiteral(
          "signal output port of the component (not a model output: declare those by "
          "right-click or in the Outputs dock)");
    case ElementKind::Bundle:
      return QStringLiteral("bundle port: one connection outside joins its bonds and signals");
    case ElementKind::Expression:
      return QStringLiteral("expression block: out = expr(inputs)");
    case ElementKind::Gain:
      return QStringLiteral("gain: out = k in");
    case ElementKind::Sum:
      return QStringLiteral("sum: out = signed sum of the inputs (signs)");
    case ElementKind::Integrator:
      return QStringLiteral("integrator: out' = in, out(0) = x0");
    case ElementKind::Table:
      return QStringLiteral("table: out interpolated in its input (or in t)");
    case ElementKind::Ipc:
      return QStringLiteral("exchange with another program at each output time");
    case ElementKind::Component:
      return QStringLiteral("instance of a component");
  }
  return {};
}

QString lawProperties(const model::Element& element) {
  // The properties a law reads, in a fixed order; the others (label, ports) are left out.
  static const std::array<const char*, 13> kLawKeys = {"e",  "f",  "C",    "I", "R",     "m", "r",
                                                       "q0", "p0", "expr", "k", "signs", "x0"};
  QString text;
  for (const char* key : kLawKeys) {
    const auto found = element.properties.find(key);
    if (found == element.properties.end()) continue;
    text +=
        (text.isEmpty() ? "" : "\n") + QString::fromLatin1(key) + " = " + valueText(found->second);
  }
  return text;
}

}  // namespace ergon::editor
