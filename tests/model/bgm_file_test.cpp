// Tests of libs/model/src/bgm_file.cpp: the canonical writer, the reader, their round trip,
// and the loader's error messages (file, component path, element id, line).

#include "ergon/model/bgm_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "ergon/base/error.h"
#include "model_test_util.h"

namespace ergon::model {
namespace {

using model_test::expectInputError;
using model_test::readText;
using model_test::TempDir;

// ---------------------------------------------------------------------------------------
// Structural equality of documents, field by field (definitions recursively).
// ---------------------------------------------------------------------------------------

void expectSamePoints(const std::vector<Point>& a, const std::vector<Point>& b,
                      const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t i = 0; i < a.size(); ++i)
    EXPECT_TRUE(a[i] == b[i]) << what << " point " << i;
}

void expectSameComponent(const Component& a, const Component& b, const std::string& where = "top") {
  EXPECT_EQ(a.name, b.name) << where;
  EXPECT_EQ(a.description, b.description) << where;

  ASSERT_EQ(a.parameters.size(), b.parameters.size()) << where;
  for (size_t i = 0; i < a.parameters.size(); ++i) {
    const Parameter& p = a.parameters[i];
    const Parameter& q = b.parameters[i];
    EXPECT_EQ(p.name, q.name) << where;
    EXPECT_EQ(p.value, q.value) << where << " parameter " << p.name;
    EXPECT_EQ(p.unit, q.unit) << where << " parameter " << p.name;
    EXPECT_EQ(p.description, q.description) << where << " parameter " << p.name;
  }

  ASSERT_EQ(a.elements.size(), b.elements.size()) << where;
  for (size_t i = 0; i < a.elements.size(); ++i) {
    const Element& e = a.elements[i];
    const Element& f = b.elements[i];
    std::string w = where + " element " + e.id;
    EXPECT_EQ(e.id, f.id) << w;
    EXPECT_EQ(e.kind, f.kind) << w;
    EXPECT_EQ(e.dim, f.dim) << w;
    EXPECT_EQ(e.properties, f.properties) << w;
    EXPECT_EQ(e.inputs, f.inputs) << w;
    EXPECT_EQ(e.overrides, f.overrides) << w;
    EXPECT_TRUE(e.position == f.position) << w;
    EXPECT_EQ(e.rotation, f.rotation) << w;
    EXPECT_EQ(e.label, f.label) << w;
  }

  auto sameLinks = [&](const auto& x, const auto& y, const std::string& what) {
    ASSERT_EQ(x.size(), y.size()) << where << " " << what;
    for (size_t i = 0; i < x.size(); ++i) {
      EXPECT_EQ(x[i].from.element, y[i].from.element) << where << " " << what << " #" << i;
      EXPECT_EQ(x[i].from.port, y[i].from.port) << where << " " << what << " #" << i;
      EXPECT_EQ(x[i].to.element, y[i].to.element) << where << " " << what << " #" << i;
      EXPECT_EQ(x[i].to.port, y[i].to.port) << where << " " << what << " #" << i;
      expectSamePoints(x[i].points, y[i].points, where + " " + what);
    }
  };
  sameLinks(a.bonds, b.bonds, "bond");
  sameLinks(a.signals, b.signals, "signal");
  sameLinks(a.connections, b.connections, "connection");

  ASSERT_EQ(a.outputs.size(), b.outputs.size()) << where;
  for (size_t i = 0; i < a.outputs.size(); ++i) {
    EXPECT_EQ(a.outputs[i].name, b.outputs[i].name) << where;
    EXPECT_EQ(a.outputs[i].expr, b.outputs[i].expr) << where;
    EXPECT_EQ(a.outputs[i].unit, b.outputs[i].unit) << where;
  }

  ASSERT_EQ(a.plots.size(), b.plots.size()) << where;
  for (size_t i = 0; i < a.plots.size(); ++i) {
    const PlotSpec& p = a.plots[i];
    const PlotSpec& q = b.plots[i];
    EXPECT_EQ(p.name, q.name) << where;
    EXPECT_EQ(p.title, q.title) << where << " plot " << p.name;
    EXPECT_EQ(p.xLabel, q.xLabel) << where << " plot " << p.name;
    EXPECT_EQ(p.yLabel, q.yLabel) << where << " plot " << p.name;
    ASSERT_EQ(p.series.size(), q.series.size()) << where << " plot " << p.name;
    for (size_t k = 0; k < p.series.size(); ++k) {
      EXPECT_EQ(p.series[k].y, q.series[k].y) << where << " plot " << p.name;
      EXPECT_EQ(p.series[k].x, q.series[k].x) << where << " plot " << p.name;
      EXPECT_EQ(p.series[k].label, q.series[k].label) << where << " plot " << p.name;
    }
  }

  EXPECT_EQ(a.run.present, b.run.present) << where;
  EXPECT_EQ(a.run.tEnd, b.run.tEnd) << where;
  EXPECT_EQ(a.run.step, b.run.step) << where;
  EXPECT_EQ(a.run.rtol, b.run.rtol) << where;
  EXPECT_EQ(a.run.atol, b.run.atol) << where;
  EXPECT_EQ(a.run.maxStep, b.run.maxStep) << where;

  ASSERT_EQ(a.definitions.size(), b.definitions.size()) << where;
  for (const auto& [name, def] : a.definitions) {
    auto it = b.definitions.find(name);
    ASSERT_NE(it, b.definitions.end()) << where << " definition " << name;
    expectSameComponent(*def, *it->second, where + "#" + name);
  }
}

// ---------------------------------------------------------------------------------------
// A document built in C++ using every element kind and every field of the format.
// ---------------------------------------------------------------------------------------

Element element(const std::string& id, ElementKind kind, Point position,
                std::map<std::string, Value> properties = {}) {
  Element e;
  e.id = id;
  e.kind = kind;
  e.position = position;
  e.properties = std::move(properties);
  return e;
}

Component fullComponent() {
  Component c;
  c.name = "every-kind";
  c.description = "Uses every element kind; \"quoted\" text, unicode \xc2\xb5m and a\ttab.";

  // Parameters: scalar number, integer, expression, vector and matrix, with units.
  c.parameters.push_back({"m", 1.5, "kg", "mass"});
  c.parameters.push_back({"n", 3, "", ""});
  c.parameters.push_back({"k", "2*m + 1e-3", "N/m", "stiffness"});
  c.parameters.push_back({"v", Value::array({1.0, "m", -2.5}), "m/s", "a vector"});
  c.parameters.push_back({"M", Value::array({Value::array({1.0, 0.0}), Value::array({0.0, "k"})}),
                          "kg*m^2", "a matrix"});

  // One element of every kind, with the properties each kind accepts.
  c.elements.push_back(element("force", ElementKind::Se, {0, 100}, {{"e", "if(t >= 1, 2, 0)"}}));
  c.elements.push_back(element("flow", ElementKind::Sf, {10, 20}, {{"f", 0.25}}));
  Element spring = element("spring", ElementKind::C, {240, 100},
                           {{"C", "1/k"}, {"q0", Value::array({0.0, 0.1, 0.2})}});
  spring.dim = 3;
  c.elements.push_back(spring);
  Element inertia = element("mass", ElementKind::I, {120, 0}, {{"I", "M"}, {"p0", 0.0}});
  inertia.dim = 2;
  inertia.rotation = 90.0;
  c.elements.push_back(inertia);
  c.elements.push_back(element("damper", ElementKind::R, {120, 200}, {{"R", "m*2"}}));
  Element nonlinear = element("valve", ElementKind::R, {1, 2}, {{"f", "sign(e)*sqrt(abs(e))"}});
  nonlinear.label = "R: valve";
  c.elements.push_back(nonlinear);
  c.elements.push_back(
      element("lever", ElementKind::TF, {3, 4},
              {{"m", Value::array({Value::array({1.0, 2.0}), Value::array({3.0, 4.0})})}}));
  c.elements.push_back(element("motor", ElementKind::GY, {5, 6}, {{"r", 0.05}}));
  Element mtf = element("gear", ElementKind::MTF, {7, 8}, {{"m", "u"}});
  mtf.inputs = {"u"};
  c.elements.push_back(mtf);
  Element mgy = element("coil", ElementKind::MGY, {9, 10}, {{"r", "2*w"}});
  mgy.inputs = {"w"};
  c.elements.push_back(mgy);
  c.elements.push_back(element("j0", ElementKind::ZeroJunction, {11, 12}));
  Element j1 = element("j1", ElementKind::OneJunction, {13.5, -14.25});
  j1.rotation = -45.0;
  c.elements.push_back(j1);
  Element port = element("shaft", ElementKind::PowerPort, {15, 16});
  port.dim = 2;
  c.elements.push_back(port);
  c.elements.push_back(element("cmd", ElementKind::SignalInput, {17, 18}));
  c.elements.push_back(element("speed", ElementKind::SignalOutput, {19, 20}));
  Element ex = element("law", ElementKind::Expression, {21, 22}, {{"expr", "a*b - sin(t)"}});
  ex.inputs = {"a", "b"};
  c.elements.push_back(ex);
  c.elements.push_back(element("amp", ElementKind::Gain, {23, 24}, {{"k", -3}}));
  c.elements.push_back(element("err", ElementKind::Sum, {25, 26}, {{"signs", "+-"}}));
  c.elements.push_back(element("integ", ElementKind::Integrator, {27, 28}, {{"x0", 1.0}}));
  c.elements.push_back(
      element("curve", ElementKind::Table, {29, 30},
              {{"data", Value::array({Value::array({0.0, 0.0}), Value::array({1.0, 2.0})})}}));
  c.elements.push_back(
      element("measured", ElementKind::Table, {31, 32}, {{"file", "data/curve.csv"}}));
  Element peer = element("peer", ElementKind::Ipc, {37, 38},
                         {{"returns", Value::array({"px", "py"})}, {"script", "robot.visual"}});
  peer.inputs = {"a", "b"};
  c.elements.push_back(peer);
  Element inst = element("cell1", ElementKind::Component, {33, 34}, {{"ref", "#Cell"}});
  inst.overrides = {{"k", 10.0}, {"b", "2*m"}};
  c.elements.push_back(inst);
  c.elements.push_back(element("cell2", ElementKind::Component, {35, 36},
                               {{"ref", "library:mechanics1d/mass-spring-cell.bgm"}}));

  // Bonds with and without bend points and named ports; signal links likewise.
  c.bonds.push_back({{"force", ""}, {"j1", ""}, {}});
  c.bonds.push_back({{"j1", ""}, {"lever", "p1"}, {{10, 20}, {30.5, -40}}});
  c.bonds.push_back({{"cell1", "right"}, {"cell2", "left"}, {{1, 1}}});
  c.signals.push_back({{"integ", ""}, {"law", "a"}, {}});
  c.signals.push_back({{"mass", "p[2]"}, {"law", "b"}, {{5, 5}, {6, 6}, {7, 7}}});

  // A bundle port with a bond and a matrix signal, and connections between bundles.
  c.elements.push_back(
      element("frame", ElementKind::Bundle, {300, 300},
              {{"type", "frame"},
               {"members", model::Value::parse(R"([{"name": "v", "bond": 3, "direction": "in"},
                                           {"name": "R", "signal": [3, 3], "direction": "out"}])")}}));
  c.connections.push_back({{"frame", ""}, {"cell1", "a"}, {{2, 2}}});
  c.connections.push_back({{"cell1", "b"}, {"cell2", "a"}, {}});

  // Outputs with and without a unit.
  c.outputs.push_back({"x", "spring.q[1]", "m"});
  c.outputs.push_back({"power", "force.e*force.f", ""});

  // Plots: a time plot with labels and one output against another.
  c.plots.push_back(
      {"motion", "Motion", "t [s]", "x [m]", {{"x", "t", ""}, {"power", "t", "P [W]"}}});
  c.plots.push_back({"phase", "", "", "", {{"power", "x", ""}}});

  // Run settings with max_step.
  c.run.present = true;
  c.run.tEnd = 20.0;
  c.run.step = 0.005;
  c.run.rtol = 1e-8;
  c.run.atol = 1e-10;
  c.run.maxStep = 0.1;

  // Definitions: one with run settings (no max_step) and a nested definition of its own.
  auto cell = std::make_shared<Component>();
  cell->name = "Cell";
  cell->parameters.push_back({"k", 1.0, "N/m", ""});
  cell->parameters.push_back({"b", 0.5, "", ""});
  cell->elements.push_back(element("left", ElementKind::PowerPort, {0, 0}));
  cell->elements.push_back(element("right", ElementKind::PowerPort, {100, 0}));
  cell->elements.push_back(element("inner", ElementKind::Component, {50, 0}, {{"ref", "#Spring"}}));
  cell->bonds.push_back({{"left", ""}, {"inner", "a"}, {}});
  cell->bonds.push_back({{"inner", "b"}, {"right", ""}, {}});
  cell->run.present = true;
  cell->run.tEnd = 5.0;
  auto spr = std::make_shared<Component>();
  spr->description = "innermost";
  spr->elements.push_back(element("a", ElementKind::PowerPort, {0, 0}));
  spr->elements.push_back(element("b", ElementKind::PowerPort, {1, 0}));
  cell->definitions["Spring"] = spr;
  c.definitions["Cell"] = cell;
  c.definitions["Empty"] = std::make_shared<Component>();
  return c;
}

// ---------------------------------------------------------------------------------------
// Round trips
// ---------------------------------------------------------------------------------------

// Serialize, parse, serialize: identical text and an equal document.
TEST(BgmRoundTrip, FullDocumentSerializesParsesAndReserializesIdentically) {
  Component original = fullComponent();
  std::string first = serializeComponent(original);
  Component parsed = parseComponent(first, "full.bgm");
  std::string second = serializeComponent(parsed);
  EXPECT_EQ(first, second);
  expectSameComponent(original, parsed);
}

// Every element kind appears in the round-tripped document with the kind it was given.
TEST(BgmRoundTrip, FullDocumentCoversEveryElementKind) {
  Component parsed = parseComponent(serializeComponent(fullComponent()), "full.bgm");
  std::set<std::string> kinds;
  for (const auto& e : parsed.elements)
    kinds.insert(kindName(e.kind));
  for (const auto& name : allKindNames())
    EXPECT_TRUE(kinds.count(name)) << "kind " << name << " missing";
}

// Run settings without max_step stay without it; with it, it is written as "max_step".
TEST(BgmRoundTrip, RunSettingsWithAndWithoutMaxStep) {
  Component c;
  c.run.present = true;
  c.run.tEnd = 3.0;
  std::string text = serializeComponent(c);
  EXPECT_EQ(text.find("max_step"), std::string::npos) << text;
  Component parsed = parseComponent(text, "run.bgm");
  EXPECT_FALSE(parsed.run.maxStep.has_value());
  EXPECT_TRUE(parsed.run.present);
  EXPECT_EQ(parsed.run.tEnd, 3.0);
  EXPECT_EQ(serializeComponent(parsed), text);

  c.run.maxStep = 0.25;
  text = serializeComponent(c);
  EXPECT_NE(text.find("\"max_step\": 0.25"), std::string::npos) << text;
  parsed = parseComponent(text, "run.bgm");
  ASSERT_TRUE(parsed.run.maxStep.has_value());
  EXPECT_EQ(*parsed.run.maxStep, 0.25);
  EXPECT_EQ(serializeComponent(parsed), text);
}

// "states": "static" is read and written back; left out, the choice is dynamic (the
// default, which the writer leaves out), and "dynamic" written out reads as the default; any
// other value is refused naming the key and the two values it may take.
TEST(BgmRoundTrip, RunSettingsStates) {
  Component c;
  c.run.present = true;
  std::string text = serializeComponent(c);
  EXPECT_EQ(text.find("states"), std::string::npos) << text;
  EXPECT_TRUE(parseComponent(text, "run.bgm").run.dynamicStates);
  c.run.dynamicStates = false;
  text = serializeComponent(c);
  EXPECT_NE(text.find("\"states\": \"static\""), std::string::npos) << text;
  const Component parsed = parseComponent(text, "run.bgm");
  EXPECT_FALSE(parsed.run.dynamicStates);
  EXPECT_EQ(serializeComponent(parsed), text);
  // Asked for by name, dynamic is the default: read as such and not written.
  const Component dynamic = parseComponent(R"({"format": "ergon-bgm", "version": 1,
    "run": {"t_end": 2.0, "states": "dynamic"}})",
                                           "run.bgm");
  EXPECT_TRUE(dynamic.run.dynamicStates);
  EXPECT_EQ(serializeComponent(dynamic).find("states"), std::string::npos);
  // A static choice on a document without other run settings still reaches the file.
  Component bare;
  bare.run.dynamicStates = false;
  EXPECT_FALSE(parseComponent(serializeComponent(bare), "run.bgm").run.dynamicStates);
  expectInputError(
      [&] {
        parseComponent(R"({"format": "ergon-bgm", "version": 1,
          "run": {"states": "sometimes"}})",
                       "/models/bad.bgm");
      },
      {"/models/bad.bgm", "\"states\" is \"sometimes\"", "\"static\"", "\"dynamic\""});
}

// A document without run settings writes no "run" and reads back with present == false.
TEST(BgmRoundTrip, AbsentRunSettingsAreNotWritten) {
  Component c;
  c.name = "bare";
  std::string text = serializeComponent(c);
  EXPECT_EQ(text.find("\"run\""), std::string::npos) << text;
  EXPECT_FALSE(parseComponent(text, "bare.bgm").run.present);
}

// Events of the top component are read, written after the outputs and read back alike; a
// definition cannot have them, and an event needs a non-empty reinit list.
TEST(BgmRoundTrip, EventsRoundTrip) {
  Component c;
  c.name = "ball";
  c.events.push_back({"height < 0", {{"ball.p", "-e_r*ball.p"}, {"spin.p", "0"}}});
  const std::string text = serializeComponent(c);
  EXPECT_NE(text.find("\"events\": [\n    {\n      \"when\": \"height < 0\""), std::string::npos)
      << text;
  const Component back = parseComponent(text, "ball.bgm");
  ASSERT_EQ(back.events.size(), 1u);
  EXPECT_EQ(back.events[0].when, "height < 0");
  ASSERT_EQ(back.events[0].reinit.size(), 2u);
  EXPECT_EQ(back.events[0].reinit[0].first, "ball.p");
  EXPECT_EQ(back.events[0].reinit[0].second, "-e_r*ball.p");
  EXPECT_EQ(serializeComponent(back), text);
  expectInputError(
      [&] {
        parseComponent(R"({"format": "ergon-bgm", "version": 1,
          "definitions": {"D": {"events": []}}})",
                       "/models/bad.bgm");
      },
      {"unknown field \"events\""});
  expectInputError(
      [&] {
        parseComponent(R"({"format": "ergon-bgm", "version": 1,
          "events": [{"when": "x < 0", "reinit": []}]})",
                       "/models/bad.bgm");
      },
      {"\"reinit\" must be a non-empty array"});
}

// The minimal document is exactly the format header, 2-space indented, final newline.
TEST(BgmRoundTrip, EmptyDocumentIsTheFormatHeader) {
  EXPECT_EQ(serializeComponent(Component{}),
            "{\n  \"format\": \"ergon-bgm\",\n  \"version\": 1\n}\n");
}

// The writer's layout: matrices one row a line, flat arrays on one line, bend points as rows.
TEST(BgmRoundTrip, WriterKeepsVectorsOnOneLineAndMatricesOneRowALine) {
  std::string text = serializeComponent(fullComponent());
  EXPECT_NE(text.find("\"value\": [1.0, \"m\", -2.5]"), std::string::npos) << text;
  EXPECT_NE(text.find("\"value\": [\n        [1.0, 0.0],\n        [0.0, \"k\"]\n      ]"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\"points\": [\n        [10.0, 20.0],\n        [30.5, -40.0]\n      ]"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\"from\": \"mass.p[2]\""), std::string::npos) << text;
}

// A position or bend point that is a negative zero (as snapping -0.4 to the grid makes) is
// written 0.0: saved files never hold -0.0.
TEST(BgmRoundTrip, NegativeZeroPositionsAreWrittenAsZero) {
  Component c;
  Element a;
  a.id = "a";
  a.kind = ElementKind::ZeroJunction;
  a.position = {-0.0, -0.0};
  Element b = a;
  b.id = "b";
  b.position = {20.0, -0.0};
  c.elements = {a, b};
  Bond bond;
  bond.from.element = "a";
  bond.to.element = "b";
  bond.points = {{-0.0, 10.0}};
  c.bonds = {bond};
  const std::string text = serializeComponent(c);
  EXPECT_EQ(text.find("-0.0"), std::string::npos) << text;
  EXPECT_NE(text.find("\"position\": [0.0, 0.0]"), std::string::npos) << text;
  EXPECT_NE(text.find("[0.0, 10.0]"), std::string::npos) << text;
}

// Parsing then serializing the canonical example reproduces it byte for byte.
TEST(BgmRoundTrip, CanonicalExampleFileIsReproducedByteForByte) {
  const std::string path = std::string(ERGON_MODELS_DIR) + "/examples/mass-spring-damper.bgm";
  const std::string text = readText(path);
  ASSERT_FALSE(text.empty()) << path;
  Component c = parseComponent(text, path);
  EXPECT_EQ(c.name, "mass-spring-damper");
  EXPECT_EQ(c.elements.size(), 5u);
  EXPECT_EQ(c.bonds.size(), 4u);
  EXPECT_EQ(serializeComponent(c), text);
}

// Every model shipped under models/ (examples and library) is in canonical form.
TEST(BgmRoundTrip, EveryShippedModelFileIsCanonical) {
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(ERGON_MODELS_DIR)) {
    if (entry.path().extension() != ".bgm") continue;
    ++files;
    const std::string text = readText(entry.path().string());
    EXPECT_EQ(serializeComponent(parseComponent(text, entry.path().string())), text)
        << entry.path();
  }
  EXPECT_GE(files, 2);
}

// loadComponentFile and saveComponentFile go through the same text.
TEST(BgmRoundTrip, SaveThenLoadGivesTheSameDocument) {
  TempDir dir;
  Component original = fullComponent();
  saveComponentFile(original, dir.file("saved.bgm"));
  EXPECT_EQ(readText(dir.file("saved.bgm")), serializeComponent(original));
  expectSameComponent(original, loadComponentFile(dir.file("saved.bgm")));
}

// Key order in the input does not matter; the output uses the canonical order.
TEST(BgmRoundTrip, KeysInAnyOrderAreWrittenInCanonicalOrder) {
  const std::string shuffled =
      R"({"elements": [{"position": [1, 2], "kind": "Se", "e": 1, "id": "s"}],
    "version": 1, "name": "n", "format": "ergon-bgm"})";
  Component c = parseComponent(shuffled, "shuffled.bgm");
  std::string text = serializeComponent(c);
  EXPECT_LT(text.find("\"format\""), text.find("\"name\""));
  EXPECT_LT(text.find("\"id\""), text.find("\"kind\""));
  EXPECT_LT(text.find("\"kind\""), text.find("\"e\""));
  EXPECT_LT(text.find("\"e\""), text.find("\"position\""));
  EXPECT_EQ(serializeComponent(parseComponent(text, "again.bgm")), text);
}

// Endpoints split at the first dot into element and port.
TEST(BgmReader, EndpointsSplitIntoElementAndPort) {
  const std::string text = R"({"format": "ergon-bgm", "version": 1,
    "bonds": [{"from": "cell1.right", "to": "j"}],
    "signals": [{"from": "sub.mass.p[2]", "to": "law.a"}]})";
  Component c = parseComponent(text, "ends.bgm");
  ASSERT_EQ(c.bonds.size(), 1u);
  EXPECT_EQ(c.bonds[0].from.element, "cell1");
  EXPECT_EQ(c.bonds[0].from.port, "right");
  EXPECT_EQ(c.bonds[0].to.element, "j");
  EXPECT_EQ(c.bonds[0].to.port, "");
  ASSERT_EQ(c.signals.size(), 1u);
  EXPECT_EQ(c.signals[0].from.element, "sub");
  EXPECT_EQ(c.signals[0].from.port, "mass.p[2]");
  EXPECT_EQ(c.signals[0].to.text(), "law.a");
}

// ---------------------------------------------------------------------------------------
// Loader errors: each names the file and, where known, the component, the element and the line.
// ---------------------------------------------------------------------------------------

// Wraps element JSON in a valid document header; the first element starts on line 4.
std::string withElements(const std::string& elements) {
  return "{\n  \"format\": \"ergon-bgm\",\n  \"version\": 1,\n  \"elements\": [\n" + elements +
         "\n  ]\n}\n";
}

Component parseIt(const std::string& text) {
  return parseComponent(text, "/models/bad.bgm");
}

// Malformed JSON: the message gives file:line:column of the offending character.
TEST(BgmLoaderErrors, MalformedJsonGivesLineAndColumn) {
  const std::string text = "{\n  \"format\": \"ergon-bgm\",\n  \"version\": 1,,\n}\n";
  expectInputError([&] { parseIt(text); }, {"/models/bad.bgm:3:16:", "malformed JSON"});
}

// Malformed JSON on the first line and truncated input also give positions (the column
// is where the offending token ends, as nlohmann::json reports it).
TEST(BgmLoaderErrors, MalformedJsonOnFirstLineAndTruncatedInput) {
  expectInputError([&] { parseIt("{\"format\" \"ergon-bgm\"}"); },
                   {"/models/bad.bgm:1:21:", "malformed JSON"});
  expectInputError([&] { parseIt("{\n  \"format\": \"ergon-bgm\",\n"); },
                   {"/models/bad.bgm:3:", "malformed JSON"});
  expectInputError([&] { parseIt(""); }, {"/models/bad.bgm:1:", "malformed JSON"});
}

// A JSON document that is not an object.
TEST(BgmLoaderErrors, TopLevelArrayIsRejected) {
  expectInputError([&] { parseIt("[1, 2]"); }, {"/models/bad.bgm", "must be a JSON object"});
}

// Wrong or missing "format".
TEST(BgmLoaderErrors, WrongFormatIsRejected) {
  expectInputError([&] { parseIt(R"({"format": "other-tool", "version": 1})"); },
                   {"/models/bad.bgm", "not an Ergon model", "\"format\" must be \"ergon-bgm\""});
  expectInputError([&] { parseIt(R"({"version": 1})"); },
                   {"/models/bad.bgm", "not an Ergon model"});
  expectInputError([&] { parseIt(R"({"format": 7, "version": 1})"); },
                   {"/models/bad.bgm", "\"format\""});
}

// A newer (or invalid) version is refused with both version numbers.
TEST(BgmLoaderErrors, NewerVersionIsRejected) {
  expectInputError([&] { parseIt(R"({"format": "ergon-bgm", "version": 2})"); },
                   {"/models/bad.bgm", "format version 2 is not supported", "reads version 1"});
  expectInputError([&] { parseIt(R"({"format": "ergon-bgm", "version": 0})"); },
                   {"/models/bad.bgm", "format version 0"});
  expectInputError([&] { parseIt(R"({"format": "ergon-bgm", "version": "1"})"); },
                   {"/models/bad.bgm", "\"version\" must be an integer"});
  expectInputError([&] { parseIt(R"({"format": "ergon-bgm", "version": 1.0})"); },
                   {"/models/bad.bgm", "\"version\" must be an integer"});
}

// An unknown top-level field (a typo) is named.
TEST(BgmLoaderErrors, UnknownTopLevelFieldIsNamed) {
  expectInputError([&] { parseIt(R"({"format": "ergon-bgm", "version": 1, "paramters": []})"); },
                   {"/models/bad.bgm", "unknown field \"paramters\"", "the document"});
}

// Unknown element kind: the element, its line and the list of known kinds.
TEST(BgmLoaderErrors, UnknownElementKindListsKnownKinds) {
  const std::string text = withElements(
      "    {\n      \"id\": \"s\",\n      \"kind\": \"Se\",\n      \"e\": 1\n    },\n"
      "    {\n      \"id\": \"thing\",\n      \"kind\": \"Capacitor\"\n    }");
  std::string message = expectInputError([&] { parseIt(text); },
                                         {"/models/bad.bgm:11:", "element 'thing'",
                                          "unknown element kind \"Capacitor\"", "known kinds:"});
  for (const auto& name : allKindNames())
    EXPECT_NE(message.find(name), std::string::npos)
        << "known kinds lack " << name << ": " << message;
}

// A property that the kind does not accept ("e" on a TF) is named with the kind.
TEST(BgmLoaderErrors, UnknownPropertyForKindIsNamed) {
  const std::string text = withElements(
      "    {\n      \"id\": \"lever\",\n      \"kind\": \"TF\",\n"
      "      \"m\": 2,\n      \"e\": 1\n    }");
  expectInputError([&] { parseIt(text); },
                   {"/models/bad.bgm:6:", "element 'lever'", "unknown field \"e\"", "kind TF"});
  // "C" belongs to C elements only.
  const std::string onI =
      withElements("    {\n      \"id\": \"mass\",\n      \"kind\": \"I\",\n      \"C\": 2\n    }");
  expectInputError([&] { parseIt(onI); },
                   {"/models/bad.bgm:6:", "element 'mass'", "unknown field \"C\"", "kind I"});
}

// A duplicate element id is refused, naming the id and a line.
TEST(BgmLoaderErrors, DuplicateElementIdIsRejected) {
  const std::string text = withElements(
      "    {\n      \"id\": \"v\",\n      \"kind\": \"1\"\n    },\n"
      "    {\n      \"id\": \"v\",\n      \"kind\": \"0\"\n    }");
  // The line given is that of the first "id": "v" (line 6), not of the duplicate (line 10).
  expectInputError([&] { parseIt(text); }, {"/models/bad.bgm:6:", "element 'v'", "used twice"});
}

// Regression: an error in a definition's element that shares its id with a top-level
// element gives the definition's line (16), not the top-level one (6).
TEST(BgmLoaderErrors, ErrorInADefinitionGivesTheLineOfThatElement) {
  const std::string text =
      "{\n  \"format\": \"ergon-bgm\",\n  \"version\": 1,\n  \"elements\": [\n    {\n"
      "      \"id\": \"spring\",\n      \"kind\": \"C\",\n      \"C\": 1\n    }\n  ],\n"
      "  \"definitions\": {\n    \"Cell\": {\n      \"elements\": [\n        {\n"
      "          \"kind\": \"Q\",\n          \"id\": \"spring\"\n        }\n      ]\n    }\n  "
      "}\n}\n";
  expectInputError([&] { parseIt(text); },
                   {"/models/bad.bgm:16:", "component '#Cell'", "element 'spring'"});
}

// A parameter defined twice is named.
TEST(BgmLoaderErrors, DuplicateParameterIsRejected) {
  const std::string text = R"({"format": "ergon-bgm", "version": 1, "parameters": [
    {"name": "k", "value": 1}, {"name": "m", "value": 2}, {"name": "k", "value": 3}]})";
  expectInputError([&] { parseIt(text); }, {"/models/bad.bgm", "parameter \"k\" is defined twice"});
}

// Other parameter errors: bad name, no value, bad value type, unknown field.
TEST(BgmLoaderErrors, BadParametersAreRejected) {
  auto doc = [](const std::string& p) {
    return R"({"format": "ergon-bgm", "version": 1, "parameters": [)" + p + "]}";
  };
  expectInputError([&] { parseIt(doc(R"({"name": "2k", "value": 1})")); },
                   {"/models/bad.bgm", "parameter name \"2k\" is not an identifier"});
  expectInputError([&] { parseIt(doc(R"({"name": "k"})")); },
                   {"/models/bad.bgm", "parameter \"k\" has no \"value\""});
  expectInputError([&] { parseIt(doc(R"({"name": "k", "value": true})")); },
                   {"/models/bad.bgm", "\"k\" must be a number, an expression or an array"});
  expectInputError([&] { parseIt(doc(R"({"name": "k", "value": [[[1]]]})")); },
                   {"/models/bad.bgm", "\"k\" must be a number, an expression or an array"});
  expectInputError([&] { parseIt(doc(R"({"name": "k", "value": 1, "units": "m"})")); },
                   {"/models/bad.bgm", "unknown field \"units\" in a parameter"});
  expectInputError([&] { parseIt(R"({"format": "ergon-bgm", "version": 1, "parameters": {}})"); },
                   {"/models/bad.bgm", "\"parameters\" must be an array"});
}

// "dim" must be an integer from 1 to 1000: 0, -1, 1.5, "3" and 1001 are refused.
TEST(BgmLoaderErrors, BadDimIsRejected) {
  for (const std::string dim : {"0", "-1", "1.5", "\"3\"", "1001", "null", "[2]"}) {
    const std::string text = withElements(
        "    {\n      \"id\": \"mass\",\n      \"kind\": \"I\",\n"
        "      \"I\": 1,\n      \"dim\": " +
        dim + "\n    }");
    expectInputError([&] { parseIt(text); }, {"/models/bad.bgm:6:", "element 'mass'",
                                              "\"dim\" must be an integer from 1 to 1000"});
  }
}

// The boundary values 1 and 1000 are accepted.
TEST(BgmReader, DimBoundsOneAndThousandAreAccepted) {
  for (int dim : {1, 1000}) {
    const std::string text =
        withElements("{\"id\": \"j\", \"kind\": \"0\", \"dim\": " + std::to_string(dim) + "}");
    EXPECT_EQ(parseIt(text).elements.at(0).dim, dim);
  }
}

// Regression: "dim" and "version" were read with get<int>(), which truncated 64-bit
// integers, so "dim": 4294967297 passed the 1..1000 check as 1 and "version": 4294967297
// read as 1 (fixed in bgm_file.cpp, integerIn).
TEST(BgmLoaderErrors, HugeIntegerDimIsRejectedNotTruncated) {
  const std::string text = withElements("{\"id\": \"j\", \"kind\": \"0\", \"dim\": 4294967297}");
  expectInputError([&] { parseIt(text); },
                   {"element 'j'", "\"dim\" must be an integer from 1 to 1000"});
  expectInputError([&] { parseIt(R"({"format": "ergon-bgm", "version": 4294967297})"); },
                   {"/models/bad.bgm", "version"});
}

// Bad endpoint text in a bond or a signal: named with the link's number.
TEST(BgmLoaderErrors, BadEndpointTextIsRejected) {
  for (const std::string end : {"", ".p", "1abc", "a-b", "a b", " a"}) {
    const std::string text =
        R"({"format": "ergon-bgm", "version": 1, "bonds": [{"from": "a", "to": "b"},
      {"from": "a", "to": ")" +
        end + R"("}]})";
    expectInputError([&] { parseIt(text); },
                     {"/models/bad.bgm", "bonds #2", "\"" + end + "\" is not an endpoint"});
  }
  const std::string signal =
      R"({"format": "ergon-bgm", "version": 1, "signals": [{"from": "9x", "to": "g"}]})";
  expectInputError([&] { parseIt(signal); },
                   {"/models/bad.bgm", "signals #1", "\"9x\" is not an endpoint"});
  const std::string missing = R"({"format": "ergon-bgm", "version": 1, "bonds": [{"from": "a"}]})";
  expectInputError([&] { parseIt(missing); }, {"/models/bad.bgm", "missing field \"to\""});
  const std::string number =
      R"({"format": "ergon-bgm", "version": 1, "bonds": [{"from": "a", "to": 3}]})";
  expectInputError([&] { parseIt(number); }, {"/models/bad.bgm", "\"to\" must be a string"});
}

// "elements", "bonds", "signals" and "outputs" must be arrays.
TEST(BgmLoaderErrors, NonArrayListsAreRejected) {
  for (const std::string key : {"elements", "bonds", "signals", "outputs"}) {
    const std::string text =
        R"({"format": "ergon-bgm", "version": 1, ")" + key + R"(": {"id": "x"}})";
    expectInputError([&] { parseIt(text); },
                     {"/models/bad.bgm", "\"" + key + "\" must be an array"});
  }
}

// An element that is not an object, or lacks "id" / "kind", or has a bad id.
TEST(BgmLoaderErrors, MalformedElementsAreRejected) {
  expectInputError([&] { parseIt(withElements("42")); },
                   {"/models/bad.bgm", "an element must be a JSON object"});
  expectInputError([&] { parseIt(withElements(R"({"kind": "0"})")); },
                   {"/models/bad.bgm", "missing field \"id\""});
  expectInputError([&] { parseIt(withElements("{\n      \"id\": \"j\"\n    }")); },
                   {"/models/bad.bgm:6:", "element 'j'", "missing field \"kind\""});
  expectInputError([&] { parseIt(withElements(R"({"id": "a.b", "kind": "0"})")); },
                   {"/models/bad.bgm", "element id \"a.b\" is not an identifier"});
}

// Element fields of the wrong type: position, rotation, label, inputs, property values.
TEST(BgmLoaderErrors, ElementFieldsOfWrongTypeAreRejected) {
  auto one = [](const std::string& fields) {
    return withElements("    {\n      \"id\": \"g\",\n      \"kind\": \"gain\",\n      " + fields +
                        "\n    }");
  };
  expectInputError([&] { parseIt(one(R"("position": [1])")); },
                   {"/models/bad.bgm:6:", "element 'g'", "a point must be [x, y]"});
  expectInputError([&] { parseIt(one(R"("rotation": "90")")); },
                   {"/models/bad.bgm:6:", "element 'g'", "\"rotation\" must be a number"});
  expectInputError([&] { parseIt(one(R"("label": 3)")); },
                   {"/models/bad.bgm:6:", "element 'g'", "\"label\" must be a string"});
  expectInputError([&] { parseIt(one(R"("inputs": ["a", "b c"])")); },
                   {"/models/bad.bgm:6:", "element 'g'", "\"inputs\" must be an array of names"});
  expectInputError([&] { parseIt(one(R"("inputs": "a")")); },
                   {"/models/bad.bgm:6:", "element 'g'", "\"inputs\" must be an array of names"});
  expectInputError(
      [&] { parseIt(one(R"("k": {"x": 1})")); },
      {"/models/bad.bgm:6:", "element 'g'", "\"k\" must be a number, an expression or an array"});
}

// Outputs: bad name, duplicate name, missing expression.
TEST(BgmLoaderErrors, BadOutputsAreRejected) {
  auto doc = [](const std::string& o) {
    return R"({"format": "ergon-bgm", "version": 1, "outputs": [)" + o + "]}";
  };
  expectInputError([&] { parseIt(doc(R"({"name": "x.y", "expr": "1"})")); },
                   {"/models/bad.bgm", "output name \"x.y\" is not an identifier"});
  expectInputError([&] { parseIt(doc(R"({"name": "", "expr": "1"})")); },
                   {"/models/bad.bgm", "output name \"\" is not an identifier"});
  expectInputError(
      [&] { parseIt(doc(R"({"name": "x", "expr": "1"}, {"name": "x", "expr": "2"})")); },
      {"/models/bad.bgm", "output \"x\" is declared twice"});
  expectInputError([&] { parseIt(doc(R"({"name": "x"})")); },
                   {"/models/bad.bgm", "missing field \"expr\""});
}

TEST(BgmLoaderErrors, BadPlotsAreRejected) {
  auto doc = [](const std::string& p) {
    return R"({"format": "ergon-bgm", "version": 1, "plots": [)" + p + "]}";
  };
  expectInputError([&] { parseIt(doc(R"({"name": "fig 1", "series": [{"y": "x"}]})")); },
                   {"/models/bad.bgm", "plot name \"fig 1\" is not an identifier"});
  expectInputError(
      [&] {
        parseIt(
            doc(R"({"name": "a", "series": [{"y": "x"}]}, {"name": "a", "series": [{"y": "x"}]})"));
      },
      {"/models/bad.bgm", "plot \"a\" is declared twice"});
  expectInputError([&] { parseIt(doc(R"({"name": "a", "series": []})")); },
                   {"/models/bad.bgm", "plot \"a\": \"series\" must be a non-empty array"});
  expectInputError([&] { parseIt(doc(R"({"name": "a", "series": [{"x": "t"}]})")); },
                   {"/models/bad.bgm", "missing field \"y\""});
  expectInputError(
      [&] { parseIt(doc(R"({"name": "a", "series": [{"y": "x", "colour": "red"}]})")); },
      {"/models/bad.bgm", "colour"});
}

// "set" belongs to component instances only.
TEST(BgmLoaderErrors, SetOnANonComponentIsRejected) {
  const std::string text = withElements(
      "    {\n      \"id\": \"spring\",\n      \"kind\": \"C\",\n"
      "      \"C\": 1,\n      \"set\": {\"k\": 2}\n    }");
  expectInputError([&] { parseIt(text); },
                   {"/models/bad.bgm:6:", "element 'spring'", "unknown field \"set\"", "kind C"});
}

// "set" on a component must be an object of values.
TEST(BgmLoaderErrors, SetOfWrongTypeIsRejected) {
  const std::string text = withElements(
      "    {\n      \"id\": \"cell\",\n      \"kind\": \"component\",\n"
      "      \"ref\": \"#C\",\n      \"set\": [1]\n    }");
  expectInputError([&] { parseIt(text); },
                   {"/models/bad.bgm:6:", "element 'cell'", "\"set\" must be an object"});
}

// A component instance without "ref", or with a "ref" that is not a string.
TEST(BgmLoaderErrors, ComponentWithoutRefIsRejected) {
  const std::string text =
      withElements("    {\n      \"id\": \"cell1\",\n      \"kind\": \"component\"\n    }");
  expectInputError([&] { parseIt(text); },
                   {"/models/bad.bgm:6:", "element 'cell1'", "needs \"ref\""});
  const std::string numeric = withElements(
      "    {\n      \"id\": \"cell1\",\n      \"kind\": \"component\",\n      \"ref\": 3\n    }");
  expectInputError([&] { parseIt(numeric); },
                   {"/models/bad.bgm:6:", "element 'cell1'", "\"ref\" must be a string"});
}

// Errors inside a definition name the component path ("#Cell").
TEST(BgmLoaderErrors, ErrorsInDefinitionsNameTheComponentPath) {
  const std::string text =
      "{\n  \"format\": \"ergon-bgm\",\n  \"version\": 1,\n  \"definitions\": {\n    \"Cell\": {\n"
      "      \"elements\": [\n        {\n          \"id\": \"bad\",\n          \"kind\": \"Q\"\n   "
      "     }\n"
      "      ]\n    }\n  }\n}\n";
  expectInputError([&] { parseIt(text); }, {"/models/bad.bgm:8:", "component '#Cell'",
                                            "element 'bad'", "unknown element kind \"Q\""});
  // Nested definitions give the full path.
  const std::string nested =
      R"({"format": "ergon-bgm", "version": 1, "definitions": {"A": {"definitions":
    {"B": {"elements": [{"id": "x", "kind": "0", "bogus": 1}]}}}}})";
  expectInputError([&] { parseIt(nested); }, {"/models/bad.bgm", "component '#A#B'", "element 'x'",
                                              "unknown field \"bogus\""});
  // A definition may not carry "format" / "version".
  const std::string header =
      R"({"format": "ergon-bgm", "version": 1, "definitions": {"A": {"version": 1}}})";
  expectInputError([&] { parseIt(header); },
                   {"/models/bad.bgm", "component '#A'", "unknown field \"version\""});
}

// Run settings: unknown field and non-numeric values.
TEST(BgmLoaderErrors, BadRunSettingsAreRejected) {
  expectInputError([&] { parseIt(R"({"format": "ergon-bgm", "version": 1, "run": {"tend": 1}})"); },
                   {"/models/bad.bgm", "unknown field \"tend\" in \"run\""});
  expectInputError(
      [&] { parseIt(R"({"format": "ergon-bgm", "version": 1, "run": {"t_end": "10"}})"); },
      {"/models/bad.bgm", "\"t_end\" must be a number"});
  expectInputError([&] { parseIt(R"({"format": "ergon-bgm", "version": 1, "run": 5})"); },
                   {"/models/bad.bgm", "\"run\" must be a JSON object"});
}

// A missing file gives an InputError naming the path.
TEST(BgmLoaderErrors, MissingFileIsNamed) {
  TempDir dir;
  expectInputError([&] { loadComponentFile(dir.file("nope.bgm")); },
                   {dir.file("nope.bgm"), "cannot open"});
}

// Regression: a number too large for a double (1e400) made nlohmann::json throw
// json::out_of_range (406), which escaped parseComponent as a non-ergon exception; the
// loader now gives an InputError with the file and line (found by the loader fuzzer).
TEST(BgmLoaderErrors, OutOfRangeNumberIsAnInputErrorWithFileAndLine) {
  const std::string text =
      "{\n  \"format\": \"ergon-bgm\",\n  \"version\": 1,\n"
      "  \"parameters\": [{\"name\": \"k\", \"value\": 1e400}]\n}\n";
  expectInputError([&] { parseIt(text); }, {"/models/bad.bgm:4:"});
}

}  // namespace
}  // namespace ergon::model
