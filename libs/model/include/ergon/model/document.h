#pragma once
// The model document: a hierarchy of components holding elements, bonds, signal links,
// parameters and outputs, with the diagram's geometry beside the semantics.
// Pure data: no Qt, no solver. The editor and the CLI both work on it.

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ergon/model/element_kind.h"

namespace ergon::model {

/// A property value as written in the file: a number, an expression string, or an array
/// (vector or matrix, rows of numbers/expressions). Kept as JSON so that files round-trip.
using Value = nlohmann::ordered_json;

/// Diagram coordinates [scene units, y down as in Qt scenes].
struct Point {
  double x = 0.0;
  double y = 0.0;
  bool operator==(const Point& o) const { return x == o.x && y == o.y; }
};

/// A named parameter of a component; value is an expression of the component's other
/// parameters (or an array of them for vectors and matrices).
struct Parameter {
  std::string name;
  Value value;
  std::string unit;  ///< informative, e.g. "kg*m^2"
  std::string description;
};

/// One element of a component: a bond-graph element, a signal block, a port or an instance.
struct Element {
  std::string id;  ///< unique within its component, [A-Za-z_][A-Za-z0-9_]*
  ElementKind kind = ElementKind::OneJunction;
  int dim = 1;  ///< vector size of its power ports (1: scalar bonds)
  /// Kind-specific properties (see propertyKeys): "e", "f", "C", "I", "R", "m", "r", "q0",
  /// "p0", "k", "x0", "signs", "expr", "data", "file", "ref".
  std::map<std::string, Value> properties;
  std::vector<std::string> inputs;         ///< names of its signal inputs
  std::map<std::string, Value> overrides;  ///< Component: parameter overrides ("set")
  Point position;
  double rotation = 0.0;  ///< [deg], clockwise in the diagram
  std::string label;      ///< optional display text

  bool has(const std::string& key) const { return properties.count(key) != 0; }
};

/// One end of a bond or signal link: "elem", "elem.port" or "instance.port".
struct Endpoint {
  std::string element;
  std::string port;  ///< empty: the element's only port (or a new junction port)
  std::string text() const { return port.empty() ? element : element + "." + port; }
};

/// A power bond; power is positive from `from` to `to` (the half-arrow points at `to`).
struct Bond {
  Endpoint from;
  Endpoint to;
  std::vector<Point> points;  ///< bend points between the two ends
};

/// A signal connection from a source (block output, sensed variable, instance output) to an input.
struct SignalLink {
  Endpoint from;
  Endpoint to;
  std::vector<Point> points;
};

/// A connection between two bundle ports (bundle.h): it joins every member of one with the
/// member of the same name of the other (bonds pointing from the "out" side to the "in" side,
/// signals from the side that gives them to the side that takes them). Ends are
/// "instance.bundle" or, for the component's own bundles, "bundle".
struct Connection {
  Endpoint from;
  Endpoint to;
  std::vector<Point> points;  ///< bend points between the two ends
};

/// A named result of a run: an expression of the component's variables (dotted names such
/// as "spring.q" or "link2.body.Irot.p[1]") and parameters.
struct Output {
  std::string name;
  std::string expr;
  std::string unit;
};

/// A state event of the top component: when the condition `when` (one comparison of its
/// variables, such as "ball.q < 0") becomes true, each state named in `reinit` takes the value
/// of its expression, evaluated just before the event.
struct EventAction {
  std::string when;
  std::vector<std::pair<std::string, std::string>> reinit;  ///< (state name, expression)
};

/// One curve of a plot: column `y` of a run against column `x` ("t" for time). Columns are
/// the model's outputs (or variables by hierarchical name when a run keeps them all).
struct PlotSeries {
  std::string y;
  std::string x = "t";
  std::string label;  ///< legend text; empty: the column name
};

/// A plot the model opens with, drawn by the editor and exported by `ergon-editor --figures`.
struct PlotSpec {
  std::string name;  ///< identifier, also the exported file's base name
  std::string title;
  std::string xLabel;  ///< axis titles with units, e.g. "t [s]"
  std::string yLabel;
  std::vector<PlotSeries> series;
};

/// Default run settings of a model.
struct RunSettings {
  double tEnd = 10.0;  ///< [s]
  double step = 0.01;  ///< [s] output interval
  double rtol = 1e-6;
  double atol = 1e-8;
  std::optional<double> maxStep;  ///< [s]
  /// "states": "dynamic" (the default): the run may choose its states again where the choice
  /// made at the start becomes ill-conditioned (dynamic state selection); "static" keeps the
  /// start's choice for the whole run.
  bool dynamicStates = true;
  /// Written to the file only when given there (or when a setting differs from its default
  /// that has no number to show it: "states": "static").
  bool present = false;
};

/// How the editor draws a document's bonds, signal links and connections: straight through
/// their bend points (the default) or as horizontal and vertical segments.
enum class Routing { Straight, Orthogonal };

/// The diagram's drawing settings (the file's "layout" object, top component only). The
/// defaults are left out of the file, so that a file without "layout" reads and writes unchanged.
struct Layout {
  Routing routing = Routing::Straight;
  bool operator==(const Layout& o) const { return routing == o.routing; }
  bool operator!=(const Layout& o) const { return !(*this == o); }
};

/// A component document: the top-level model or a library component.
struct Component {
  std::string name;
  std::string description;
  std::vector<Parameter> parameters;
  std::vector<Element> elements;
  std::vector<Bond> bonds;
  std::vector<SignalLink> signals;
  std::vector<Connection> connections;
  std::vector<Output> outputs;
  std::vector<EventAction> events;  ///< the top component's only
  std::vector<PlotSpec> plots;
  RunSettings run;
  Layout layout;  ///< the top component's only (a definition's is not read or written)
  /// Components defined inside this file, instantiated with "ref": "#Name".
  std::map<std::string, std::shared_ptr<Component>> definitions;

  const Element* findElement(const std::string& id) const;
  Element* findElement(const std::string& id);
  const Parameter* findParameter(const std::string& parameterName) const;
};

/// True when `text` is an identifier, [A-Za-z_][A-Za-z0-9_]*: the form of element ids and of
/// parameter, output and plot names.
bool isIdentifier(const std::string& text);

/// Format identification written at the top of every .bgm file.
inline constexpr const char* kFormatName = "ergon-bgm";
inline constexpr int kFormatVersion = 1;

}  // namespace ergon::model
