#include "ergon/model/bgm_file.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>

#include <tsl/robin_set.h>

#include "ergon/base/error.h"
#include "ergon/base/file_io.h"
#include "ergon/model/bundle.h"
#include "json_document.h"
#include "json_value.h"

namespace ergon::model {

using Json = nlohmann::ordered_json;
using detail::JsonValue;

namespace {

/// Deepest nesting of definitions read (a component instance nests at most 64 deep too).
constexpr int kMaxDefinitionDepth = 64;

// Text from the file (a name, a key, an endpoint) as a message quotes it: its first 200 bytes
// and "..." when longer, never cutting a UTF-8 sequence, so that no message grows with the
// input (as expr::excerpt() does for expressions, which this library does not link).
std::string clipped(const std::string& text) {
  constexpr size_t kMaxQuoted = 200;
  if (text.size() <= kMaxQuoted) return text;
  size_t end = kMaxQuoted;
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80)
    --end;
  return text.substr(0, end) + "...";
}

// ---------------------------------------------------------------------------------------
// Reading
// ---------------------------------------------------------------------------------------

/// Parsing state: the file name, its text (to find line numbers) and the component path. It
/// reads the parsed text (views into simdjson's document) and checks it in a fixed order, so
/// that a file with several errors reports the same one whatever the order of its members.
class Reader {
 public:
  Reader(const std::string& text, std::string fileName) : text_(text), file_(std::move(fileName)) {}

  // Reads the document.
  Component readTop(const JsonValue& j) {
    requireObject(j, "the document");
    checkKeys(
        j,
        {"format", "version", "name", "description", "parameters", "elements", "bonds", "signals",
         "connections", "outputs", "events", "plots", "run", "layout", "definitions"},
        "the document", "");
    if (!j.contains("format") || !j["format"].is_string() ||
        j["format"].stringView() != kFormatName)
      fail("", "", "not an Ergon model: \"format\" must be \"" + std::string(kFormatName) + "\"");
    if (!j.contains("version") || !j["version"].is_number_integer())
      fail("", "", "\"version\" must be an integer");
    if (!integerIn(j["version"], 1, kFormatVersion))
      fail("", "",
           "format version " + j["version"].dump() +
               " is not supported (this Ergon reads version " + std::to_string(kFormatVersion) +
               ")");
    Component c = readComponent(j, "");
    if (j.contains("layout")) c.layout = readLayout(j["layout"]);
    return c;
  }

 private:
  // Reports an error naming the file, the component path, the element and the line.
  [[noreturn]] void fail(const std::string& path, const std::string& element,
                         const std::string& message) {
    std::string where = file_;
    int line = element.empty() ? 0 : lineOfElement(element);
    if (line > 0) where += ":" + std::to_string(line);
    where += ": ";
    if (!path.empty()) where += "component '" + clipped(path) + "': ";
    if (!element.empty()) where += "element '" + clipped(element) + "': ";
    throw InputError(where + message);
  }

  // Line of the first `"id": "<element>"` (any spacing) at or after the start of the
  // component being read, 0 when not found.
  int lineOfElement(const std::string& element) const {
    const std::string needle = "\"" + element + "\"";
    for (size_t at = text_.find("\"id\"", searchFrom_); at != std::string::npos;
         at = text_.find("\"id\"", at + 4)) {
      size_t p = at + 4;
      while (p < text_.size() &&
             (text_[p] == ' ' || text_[p] == '\t' || text_[p] == '\n' || text_[p] == '\r'))
        ++p;
      if (p >= text_.size() || text_[p] != ':') continue;
      ++p;
      while (p < text_.size() &&
             (text_[p] == ' ' || text_[p] == '\t' || text_[p] == '\n' || text_[p] == '\r'))
        ++p;
      if (text_.compare(p, needle.size(), needle) == 0)
        return 1 + static_cast<int>(
                       std::count(text_.begin(), text_.begin() + static_cast<long>(at), '\n'));
    }
    return 0;
  }

  // What a message names: given as text, or made by a function only when a message needs it
  // (so that reading many elements and bonds builds no text).
  static std::string describe(const std::string& what) { return what; }
  static std::string describe(const char* what) { return what; }
  template <class MakeText>
  static std::string describe(const MakeText& what) {
    return what();
  }

  template <class What>
  void requireObject(const JsonValue& j, const What& what, const std::string& path = "",
                     const std::string& element = "") {
    if (!j.is_object()) fail(path, element, describe(what) + " must be a JSON object");
  }

  // Rejects keys the format does not define (catches typos such as "paramters"); `allowed`
  // tells a key the format defines.
  template <class Allowed, class What>
  void checkKeysWith(const JsonValue& j, const Allowed& allowed, const What& what,
                     const std::string& path, const std::string& element = "") {
    j.forEachKey([&](std::string_view key) {
      if (!allowed(key))
        fail(path, element,
             "unknown field \"" + clipped(std::string(key)) + "\" in " + describe(what));
      return true;
    });
  }
  template <class What>
  void checkKeys(const JsonValue& j, std::initializer_list<std::string_view> allowed,
                 const What& what, const std::string& path, const std::string& element = "") {
    checkKeysWith(
        j, [&](std::string_view key) { return isOneOf(key, allowed); }, what, path, element);
  }
  static bool isOneOf(std::string_view key, std::initializer_list<std::string_view> names) {
    return std::find(names.begin(), names.end(), key) != names.end();
  }

  std::string getString(const JsonValue& j, const char* key, const std::string& path,
                        const std::string& element, bool required) {
    JsonValue v = j;
    if (!j.find(key, &v)) {
      if (required) fail(path, element, std::string("missing field \"") + key + "\"");
      return {};
    }
    if (!v.is_string()) fail(path, element, std::string("\"") + key + "\" must be a string");
    return v.str();
  }

  double getNumber(const JsonValue& j, const char* key, const std::string& path, double fallback) {
    JsonValue v = j;
    if (!j.find(key, &v)) return fallback;
    if (!v.is_number()) fail(path, "", std::string("\"") + key + "\" must be a number");
    return v.number();
  }

  Point readPoint(const JsonValue& j, const std::string& path, const std::string& element) {
    if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
      fail(path, element, "a point must be [x, y]");
    return {j[0].number(), j[1].number()};
  }

  std::vector<Point> readPoints(const JsonValue& j, const char* key, const std::string& path,
                                const std::string& element) {
    std::vector<Point> points;
    JsonValue v = j;
    if (!j.find(key, &v)) return points;
    if (!v.is_array()) fail(path, element, std::string("\"") + key + "\" must be an array");
    for (const JsonValue& p : v.items())
      points.push_back(readPoint(p, path, element));
    return points;
  }

  // A property value: number, expression string, or array (nested at most two levels).
  void checkValue(const JsonValue& v, const std::string& key, const std::string& path,
                  const std::string& element, int depth = 0) {
    if (v.is_number() || v.is_string()) return;
    if (v.is_array() && depth < 2) {
      for (const JsonValue& x : v.items())
        checkValue(x, key, path, element, depth + 1);
      return;
    }
    fail(path, element,
         "\"" + clipped(key) + "\" must be a number, an expression or an array of them");
  }

  // An integer JSON value within [lo, hi], read without truncation.
  static bool integerIn(const JsonValue& v, int64_t lo, int64_t hi) {
    if (!v.is_number_integer()) return false;
    if (v.is_number_unsigned()) {
      uint64_t u = v.uint64();
      return u <= static_cast<uint64_t>(hi) && static_cast<int64_t>(u) >= lo;
    }
    int64_t x = v.int64();
    return x >= lo && x <= hi;
  }

  template <class What>
  Endpoint readEndpoint(const JsonValue& j, const char* key, const std::string& path,
                        const What& what) {
    JsonValue v = j;
    if (!j.find(key, &v)) fail(path, "", std::string("missing field \"") + key + "\"");
    if (!v.is_string()) fail(path, "", std::string("\"") + key + "\" must be a string");
    const std::string_view text = v.stringView();
    Endpoint ep;
    const size_t dot = text.find('.');
    ep.element = std::string(text.substr(0, dot));
    if (dot != std::string_view::npos) ep.port = std::string(text.substr(dot + 1));
    if (!isIdentifier(ep.element))
      fail(path, "",
           describe(what) + ": \"" + clipped(std::string(text)) +
               "\" is not an endpoint (element or element.port)");
    return ep;
  }

  Component readComponent(const JsonValue& j, const std::string& path) {
    Component c;
    c.name = getString(j, "name", path, "", false);
    c.description = getString(j, "description", path, "", false);

    // Parameters, in file order.
    if (j.contains("parameters")) {
      if (!j["parameters"].is_array()) fail(path, "", "\"parameters\" must be an array");
      std::set<std::string> seen;
      for (const JsonValue& pj : j["parameters"].items()) {
        requireObject(pj, "a parameter", path);
        checkKeys(pj, {"name", "value", "unit", "description"}, "a parameter", path);
        Parameter p;
        p.name = getString(pj, "name", path, "", true);
        if (!isIdentifier(p.name))
          fail(path, "", "parameter name \"" + clipped(p.name) + "\" is not an identifier");
        if (!seen.insert(p.name).second)
          fail(path, "", "parameter \"" + clipped(p.name) + "\" is defined twice");
        if (!pj.contains("value"))
          fail(path, "", "parameter \"" + clipped(p.name) + "\" has no \"value\"");
        checkValue(pj["value"], p.name, path, "");
        p.value = pj["value"].toJson();
        p.unit = getString(pj, "unit", path, "", false);
        p.description = getString(pj, "description", path, "", false);
        c.parameters.push_back(std::move(p));
      }
    }

    // Local definitions first, so that "#Name" instances can be checked against them. The
    // reading recurses once per level of definitions, so their nesting is limited.
    if (j.contains("definitions")) {
      if (!j["definitions"].is_object()) fail(path, "", "\"definitions\" must be an object");
      if (!j["definitions"].empty() && definitionDepth_ >= kMaxDefinitionDepth)
        fail(path, "",
             "definitions nested more than " + std::to_string(kMaxDefinitionDepth) + " deep");
      ++definitionDepth_;
      // Each key is searched from the previous one on (the keys are in file order), so that
      // many definitions cost one pass over the text.
      const size_t definitions = text_.find("\"definitions\"", searchFrom_);
      size_t previousKey = definitions;
      for (const auto& [keyText, definition] : j["definitions"].members()) {
        const std::string name(keyText);
        std::string sub = path.empty() ? "#" + name : path + "#" + name;
        // Element lines of this definition are searched from its key on.
        size_t saved = searchFrom_;
        size_t key = previousKey == std::string::npos ? std::string::npos
                                                      : text_.find("\"" + name + "\"", previousKey);
        if (key != std::string::npos) searchFrom_ = previousKey = key;
        requireObject(
            definition, [&] { return "definition \"" + clipped(name) + "\""; }, path);
        checkKeys(
            definition,
            {"name", "description", "parameters", "elements", "bonds", "signals", "connections",
             "outputs", "plots", "run", "definitions"},
            [&] { return "definition \"" + clipped(name) + "\""; }, sub);
        c.definitions[name] = std::make_shared<Component>(readComponent(definition, sub));
        searchFrom_ = saved;
      }
      --definitionDepth_;
    }

    // Elements.
    if (j.contains("elements")) {
      if (!j["elements"].is_array()) fail(path, "", "\"elements\" must be an array");
      const std::vector<JsonValue> elements = j["elements"].items();
      c.elements.reserve(elements.size());  // one allocation, no element moved
      // The ids seen, as views of the elements' own (which stay where they are).
      tsl::robin_set<std::string_view> ids;
      ids.reserve(elements.size());
      for (const JsonValue& ej : elements) {
        c.elements.push_back(readElement(ej, path));
        const std::string& id = c.elements.back().id;
        if (!ids.insert(id).second) fail(path, id, "the id is used twice");
      }
    }

    // Bonds and signal links.
    auto readLinks = [&](const char* key, auto& out) {
      if (!j.contains(key)) return;
      if (!j[key].is_array()) fail(path, "", std::string("\"") + key + "\" must be an array");
      int n = 0;
      const std::vector<JsonValue> links = j[key].items();
      out.reserve(links.size());
      for (const JsonValue& bj : links) {
        ++n;
        auto what = [&] { return std::string(key) + " #" + std::to_string(n); };
        requireObject(bj, what, path);
        checkKeys(bj, {"from", "to", "points"}, what, path);
        typename std::decay_t<decltype(out)>::value_type link;
        link.from = readEndpoint(bj, "from", path, what);
        link.to = readEndpoint(bj, "to", path, what);
        link.points = readPoints(bj, "points", path, "");
        out.push_back(std::move(link));
      }
    };
    readLinks("bonds", c.bonds);
    readLinks("signals", c.signals);
    readLinks("connections", c.connections);

    // Outputs.
    if (j.contains("outputs")) {
      if (!j["outputs"].is_array()) fail(path, "", "\"outputs\" must be an array");
      std::set<std::string> names;
      for (const JsonValue& oj : j["outputs"].items()) {
        requireObject(oj, "an output", path);
        checkKeys(oj, {"name", "expr", "unit"}, "an output", path);
        Output o;
        o.name = getString(oj, "name", path, "", true);
        o.expr = getString(oj, "expr", path, "", true);
        o.unit = getString(oj, "unit", path, "", false);
        if (!isIdentifier(o.name))
          fail(path, "", "output name \"" + clipped(o.name) + "\" is not an identifier");
        if (!names.insert(o.name).second)
          fail(path, "", "output \"" + clipped(o.name) + "\" is declared twice");
        c.outputs.push_back(std::move(o));
      }
    }

    // Events (the top component's; a definition with them is refused by its keys).
    if (j.contains("events")) {
      if (!j["events"].is_array()) fail(path, "", "\"events\" must be an array");
      for (const JsonValue& ej : j["events"].items()) {
        requireObject(ej, "an event", path);
        checkKeys(ej, {"when", "reinit"}, "an event", path);
        EventAction event;
        event.when = getString(ej, "when", path, "", true);
        if (!ej.contains("reinit") || !ej["reinit"].is_array() || ej["reinit"].empty())
          fail(path, "",
               "event \"" + clipped(event.when) + "\": \"reinit\" must be a non-empty array");
        for (const JsonValue& rj : ej["reinit"].items()) {
          requireObject(rj, "a reinit", path);
          checkKeys(rj, {"state", "value"}, "a reinit", path);
          event.reinit.emplace_back(getString(rj, "state", path, "", true),
                                    getString(rj, "value", path, "", true));
        }
        c.events.push_back(std::move(event));
      }
    }

    // Plots.
    if (j.contains("plots")) {
      if (!j["plots"].is_array()) fail(path, "", "\"plots\" must be an array");
      std::set<std::string> names;
      for (const JsonValue& pj : j["plots"].items()) {
        requireObject(pj, "a plot", path);
        checkKeys(pj, {"name", "title", "x_label", "y_label", "series"}, "a plot", path);
        PlotSpec plot;
        plot.name = getString(pj, "name", path, "", true);
        if (!isIdentifier(plot.name))
          fail(path, "", "plot name \"" + clipped(plot.name) + "\" is not an identifier");
        if (!names.insert(plot.name).second)
          fail(path, "", "plot \"" + clipped(plot.name) + "\" is declared twice");
        plot.title = getString(pj, "title", path, "", false);
        plot.xLabel = getString(pj, "x_label", path, "", false);
        plot.yLabel = getString(pj, "y_label", path, "", false);
        std::string what = "plot \"" + clipped(plot.name) + "\"";
        if (!pj.contains("series") || !pj["series"].is_array() || pj["series"].empty())
          fail(path, "", what + ": \"series\" must be a non-empty array");
        for (const JsonValue& sj : pj["series"].items()) {
          requireObject(sj, what + ": a series", path);
          checkKeys(sj, {"y", "x", "label"}, what + ": a series", path);
          PlotSeries series;
          series.y = getString(sj, "y", path, "", true);
          series.x = sj.contains("x") ? getString(sj, "x", path, "", true) : std::string("t");
          series.label = getString(sj, "label", path, "", false);
          plot.series.push_back(std::move(series));
        }
        c.plots.push_back(std::move(plot));
      }
    }

    // Run settings.
    if (j.contains("run")) {
      const JsonValue r = j["run"];
      requireObject(r, "\"run\"", path);
      checkKeys(r, {"t_end", "step", "rtol", "atol", "max_step", "states"}, "\"run\"", path);
      c.run.present = true;
      c.run.tEnd = getNumber(r, "t_end", path, c.run.tEnd);
      c.run.step = getNumber(r, "step", path, c.run.step);
      c.run.rtol = getNumber(r, "rtol", path, c.run.rtol);
      c.run.atol = getNumber(r, "atol", path, c.run.atol);
      if (r.contains("max_step")) c.run.maxStep = getNumber(r, "max_step", path, 0.0);
      if (r.contains("states")) {
        const std::string states = getString(r, "states", path, "", true);
        if (states != "static" && states != "dynamic")
          fail(path, "",
               "\"run\": \"states\" is \"" + states +
                   "\"; it is \"dynamic\" (the default: chosen again during the run) or "
                   "\"static\" (the choice of states made at the start, kept)");
        c.run.dynamicStates = states == "dynamic";
      }
    }
    return c;
  }

  // The top component's drawing settings ("layout"); a value the format does not define is
  // refused, naming it.
  Layout readLayout(const JsonValue& lj) {
    requireObject(lj, "\"layout\"");
    checkKeys(lj, {"routing"}, "\"layout\"", "");
    Layout layout;
    if (lj.contains("routing")) {
      const std::string routing = getString(lj, "routing", "", "", true);
      if (routing != "straight" && routing != "orthogonal")
        fail("", "",
             "\"layout\": \"routing\" is \"" + clipped(routing) +
                 "\"; it is \"straight\" (lines through their bend points, the default) or "
                 "\"orthogonal\" (horizontal and vertical segments)");
      layout.routing = routing == "orthogonal" ? Routing::Orthogonal : Routing::Straight;
    }
    return layout;
  }

  // The members of an element, read in one pass over its object: the keys every element may
  // have into their own places, the others (the kind's properties) in file order. A repeated
  // key keeps its last value, as find() gives it.
  struct ElementMembers {
    std::optional<JsonValue> id, kind, dim, inputs, position, rotation, label, set;
    std::vector<std::pair<std::string_view, JsonValue>> others;
    /// The last value of one of `others`, or nullptr.
    const JsonValue* other(std::string_view key) const {
      for (auto it = others.rbegin(); it != others.rend(); ++it)
        if (it->first == key) return &it->second;
      return nullptr;
    }
  };
  static ElementMembers elementMembers(const JsonValue& ej) {
    ElementMembers m;
    ej.forEachMember([&](std::string_view key, const JsonValue& value) {
      std::optional<JsonValue>* place = key == "id"         ? &m.id
                                        : key == "kind"     ? &m.kind
                                        : key == "dim"      ? &m.dim
                                        : key == "inputs"   ? &m.inputs
                                        : key == "position" ? &m.position
                                        : key == "rotation" ? &m.rotation
                                        : key == "label"    ? &m.label
                                                            : nullptr;
      if (place)
        *place = value;
      else
        m.others.emplace_back(key, value);
    });
    if (const JsonValue* set = m.other("set")) m.set = *set;
    return m;
  }

  // A string member of an element ("" when absent and not required).
  std::string elementString(const std::optional<JsonValue>& v, const char* key,
                            const std::string& path, const std::string& element, bool required) {
    if (!v) {
      if (required) fail(path, element, std::string("missing field \"") + key + "\"");
      return {};
    }
    if (!v->is_string()) fail(path, element, std::string("\"") + key + "\" must be a string");
    return v->str();
  }

  Element readElement(const JsonValue& ej, const std::string& path) {
    requireObject(ej, "an element", path);
    const ElementMembers m = elementMembers(ej);
    Element e;
    e.id = elementString(m.id, "id", path, "", true);
    if (!isIdentifier(e.id))
      fail(path, "", "element id \"" + clipped(e.id) + "\" is not an identifier");
    std::string kind = elementString(m.kind, "kind", path, e.id, true);
    auto k = kindFromName(kind);
    if (!k) {
      std::string all;
      for (const auto& n : allKindNames())
        all += (all.empty() ? "" : ", ") + n;
      fail(path, e.id, "unknown element kind \"" + clipped(kind) + "\" (known kinds: " + all + ")");
    }
    e.kind = *k;

    // Allowed keys: the common ones plus the kind's properties (the first other key, in file
    // order, is the one a message names).
    const std::vector<std::string>& properties = propertyKeys(e.kind);
    for (const auto& [key, value] : m.others)
      if (std::find(properties.begin(), properties.end(), key) == properties.end() &&
          !(e.kind == ElementKind::Component && key == "set"))
        fail(path, e.id,
             "unknown field \"" + clipped(std::string(key)) + "\" in element '" + clipped(e.id) +
                 "' (kind " + clipped(kind) + ")");

    if (m.dim) {
      // Read as 64-bit so that huge values are refused, not truncated.
      if (!integerIn(*m.dim, 1, 1000))
        fail(path, e.id, "\"dim\" must be an integer from 1 to 1000");
      e.dim = static_cast<int>(m.dim->int64());
    }
    for (const auto& key : properties) {
      const JsonValue* value = m.other(key);
      if (!value) continue;
      if (e.kind != ElementKind::Bundle) checkValue(*value, key, path, e.id);
      e.properties[key] = value->toJson();
    }
    // A bundle's members and type (bundle.h).
    if (e.kind == ElementKind::Bundle) {
      if (e.has("type") && (!e.properties["type"].is_string() ||
                            !isIdentifier(e.properties["type"].get<std::string>())))
        fail(path, e.id, "\"type\" must be a name (an identifier)");
      try {
        bundleMembers(e);
      } catch (const InputError& err) {
        fail(path, e.id, err.what());
      }
    }
    if (m.inputs) {
      if (!m.inputs->is_array()) fail(path, e.id, "\"inputs\" must be an array of names");
      for (const JsonValue& in : m.inputs->items()) {
        if (!in.is_string() || !isIdentifier(in.str()))
          fail(path, e.id, "\"inputs\" must be an array of names");
        e.inputs.push_back(in.str());
      }
    }
    if (m.set) {
      if (!m.set->is_object()) fail(path, e.id, "\"set\" must be an object of parameter values");
      for (const auto& [name, value] : m.set->members()) {
        const std::string key(name);
        checkValue(value, key, path, e.id);
        e.overrides[key] = value.toJson();
      }
    }
    if (e.kind == ElementKind::Component && !e.has("ref"))
      fail(path, e.id, "a component instance needs \"ref\"");
    if (e.has("ref") && !e.properties["ref"].is_string())
      fail(path, e.id, "\"ref\" must be a string");
    if (m.position) e.position = readPoint(*m.position, path, e.id);
    if (m.rotation) {
      if (!m.rotation->is_number()) fail(path, e.id, "\"rotation\" must be a number");
      e.rotation = m.rotation->number();
    }
    e.label = elementString(m.label, "label", path, e.id, false);
    return e;
  }

  const std::string& text_;
  std::string file_;
  size_t searchFrom_ = 0;    ///< where the component being read starts in text_ (for lines)
  int definitionDepth_ = 0;  ///< definitions around the component being read
};

// ---------------------------------------------------------------------------------------
// Writing: canonical JSON, 2-space indent, arrays of scalars on one line.
// ---------------------------------------------------------------------------------------

bool isFlatArray(const Json& j) {
  if (!j.is_array()) return false;
  for (const auto& x : j)
    if (x.is_structured()) return false;
  return true;
}

void writeJson(std::ostringstream& out, const Json& j, int indent) {
  std::string pad(static_cast<size_t>(indent), ' ');
  std::string padIn(static_cast<size_t>(indent + 2), ' ');
  if (j.is_object()) {
    if (j.empty()) {
      out << "{}";
      return;
    }
    out << "{\n";
    bool first = true;
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (!first) out << ",\n";
      first = false;
      out << padIn << Json(it.key()).dump() << ": ";
      writeJson(out, it.value(), indent + 2);
    }
    out << "\n" << pad << "}";
  } else if (j.is_array()) {
    if (j.empty()) {
      out << "[]";
      return;
    }
    if (isFlatArray(j)) {
      out << "[";
      for (size_t i = 0; i < j.size(); ++i)
        out << (i ? ", " : "") << j[i].dump();
      out << "]";
      return;
    }
    // Arrays of flat arrays (matrices, bend points) stay compact: one row a line.
    out << "[\n";
    for (size_t i = 0; i < j.size(); ++i) {
      if (i) out << ",\n";
      out << padIn;
      writeJson(out, j[i], indent + 2);
    }
    out << "\n" << pad << "]";
  } else {
    out << j.dump();
  }
}

// A position or bend point [scene units]; a negative zero (a snapped -0.4, a centred paste)
// is written 0.0, never -0.0.
Json pointJson(const Point& p) {
  return Json::array({p.x + 0.0, p.y + 0.0});
}

Json componentJson(const Component& c, bool top) {
  Json j = Json::object();
  if (top) {
    j["format"] = kFormatName;
    j["version"] = kFormatVersion;
  }
  if (!c.name.empty()) j["name"] = c.name;
  if (!c.description.empty()) j["description"] = c.description;
  if (!c.parameters.empty()) {
    Json ps = Json::array();
    for (const auto& p : c.parameters) {
      Json pj = Json::object();
      pj["name"] = p.name;
      pj["value"] = p.value;
      if (!p.unit.empty()) pj["unit"] = p.unit;
      if (!p.description.empty()) pj["description"] = p.description;
      ps.push_back(pj);
    }
    j["parameters"] = ps;
  }
  if (!c.elements.empty()) {
    Json es = Json::array();
    for (const auto& e : c.elements) {
      Json ej = Json::object();
      ej["id"] = e.id;
      ej["kind"] = kindName(e.kind);
      if (e.dim != 1) ej["dim"] = e.dim;
      for (const auto& key : propertyKeys(e.kind)) {
        auto it = e.properties.find(key);
        if (it != e.properties.end()) ej[key] = it->second;
      }
      if (!e.overrides.empty()) {
        Json set = Json::object();
        for (const auto& [name, value] : e.overrides)
          set[name] = value;
        ej["set"] = set;
      }
      if (!e.inputs.empty()) ej["inputs"] = e.inputs;
      if (!e.label.empty()) ej["label"] = e.label;
      ej["position"] = pointJson(e.position);
      if (e.rotation != 0.0) ej["rotation"] = e.rotation;
      es.push_back(ej);
    }
    j["elements"] = es;
  }
  auto writeLinks = [&](const char* key, const auto& links) {
    if (links.empty()) return;
    Json ls = Json::array();
    for (const auto& l : links) {
      Json lj = Json::object();
      lj["from"] = l.from.text();
      lj["to"] = l.to.text();
      if (!l.points.empty()) {
        Json pts = Json::array();
        for (const auto& p : l.points)
          pts.push_back(pointJson(p));
        lj["points"] = pts;
      }
      ls.push_back(lj);
    }
    j[key] = ls;
  };
  writeLinks("bonds", c.bonds);
  writeLinks("signals", c.signals);
  writeLinks("connections", c.connections);
  if (!c.outputs.empty()) {
    Json os = Json::array();
    for (const auto& o : c.outputs) {
      Json oj = Json::object();
      oj["name"] = o.name;
      oj["expr"] = o.expr;
      if (!o.unit.empty()) oj["unit"] = o.unit;
      os.push_back(oj);
    }
    j["outputs"] = os;
  }
  if (!c.events.empty()) {
    Json es = Json::array();
    for (const auto& event : c.events) {
      Json ej = Json::object();
      ej["when"] = event.when;
      Json rs = Json::array();
      for (const auto& [state, value] : event.reinit) {
        Json rj = Json::object();
        rj["state"] = state;
        rj["value"] = value;
        rs.push_back(rj);
      }
      ej["reinit"] = rs;
      es.push_back(ej);
    }
    j["events"] = es;
  }
  if (!c.plots.empty()) {
    Json ps = Json::array();
    for (const auto& plot : c.plots) {
      Json pj = Json::object();
      pj["name"] = plot.name;
      if (!plot.title.empty()) pj["title"] = plot.title;
      if (!plot.xLabel.empty()) pj["x_label"] = plot.xLabel;
      if (!plot.yLabel.empty()) pj["y_label"] = plot.yLabel;
      Json ss = Json::array();
      for (const auto& series : plot.series) {
        Json sj = Json::object();
        sj["y"] = series.y;
        if (series.x != "t") sj["x"] = series.x;
        if (!series.label.empty()) sj["label"] = series.label;
        ss.push_back(sj);
      }
      pj["series"] = ss;
      ps.push_back(pj);
    }
    j["plots"] = ps;
  }
  if (c.run.present || !c.run.dynamicStates) {
    Json r = Json::object();
    r["t_end"] = c.run.tEnd;
    r["step"] = c.run.step;
    r["rtol"] = c.run.rtol;
    r["atol"] = c.run.atol;
    if (c.run.maxStep) r["max_step"] = *c.run.maxStep;
    if (!c.run.dynamicStates) r["states"] = "static";  // "dynamic" is the default
    j["run"] = r;
  }
  // The drawing settings, only where they differ from the defaults.
  if (top && c.layout != Layout{}) {
    Json l = Json::object();
    if (c.layout.routing == Routing::Orthogonal) l["routing"] = "orthogonal";
    j["layout"] = l;
  }
  if (!c.definitions.empty()) {
    Json ds = Json::object();
    for (const auto& [name, def] : c.definitions)
      ds[name] = componentJson(*def, false);
    j["definitions"] = ds;
  }
  return j;
}

}  // namespace

Component parseComponent(const std::string& text, const std::string& fileName) {
  // The text parsed by simdjson (malformed JSON is refused there), then read into the document.
  const detail::JsonDocument json(text, fileName);
  return Reader(text, fileName).readTop(json.root());
}

std::string serializeComponent(const Component& component) {
  std::ostringstream out;
  writeJson(out, componentJson(component, true), 0);
  out << "\n";
  return out.str();
}

Component loadComponentFile(const std::string& path) {
  // Room for simdjson's padding after the text, so that it is parsed in place: the buffer is
  // moved once here, and the file's text is not held twice while the document is read.
  std::string text = readFile(path);
  text.reserve(text.size() + detail::kJsonPadding);
  return parseComponent(text, path);
}

void saveComponentFile(const Component& component, const std::string& path) {
  writeFileAtomically(path, serializeComponent(component));
}

}  // namespace ergon::model
