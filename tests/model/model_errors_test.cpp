// Build-time (semantic) errors of models, through dae::buildModel: every modelling error is
// an InputError naming the file, the component, the element and, for expressions, the position.

#include <gtest/gtest.h>

#include <string>

#include "ergon/base/error.h"
#include "ergon/dae/model_build.h"
#include "ergon/model/bgm_file.h"
#include "model_test_util.h"

namespace ergon {
namespace {

using model_test::expectInputError;
using model_test::readText;
using model_test::TempDir;
using model_test::writeText;

// The file name the in-memory documents pretend to come from.
const std::string kFakePath = "/tmp/ergon-model-errors-fake/model.bgm";

// A document from the given top-level fields (JSON text without the braces).
std::string doc(const std::string& body) {
  return R"({"format": "ergon-bgm", "version": 1, )" + body + "}";
}

// Parses `text` as if from kFakePath and builds it.
dae::BuiltModel build(const std::string& text, const dae::BuildOptions& options = {}) {
  model::Component c = model::parseComponent(text, kFakePath);
  return dae::buildModel(c, kFakePath, options);
}

// A valid mass-spring-damper, the base the error cases modify.
const std::string kElements = R"("elements": [
    {"id": "force", "kind": "Se", "e": "F"},
    {"id": "v", "kind": "1"},
    {"id": "mass", "kind": "I", "I": "m"},
    {"id": "spring", "kind": "C", "C": "1/k"},
    {"id": "damper", "kind": "R", "R": "b"}])";
const std::string kParameters = R"("parameters": [
    {"name": "m", "value": 1}, {"name": "k", "value": 4}, {"name": "b", "value": 0.5},
    {"name": "F", "value": 2}])";
const std::string kBonds = R"("bonds": [{"from": "force", "to": "v"}, {"from": "v", "to": "mass"},
    {"from": "v", "to": "spring"}, {"from": "v", "to": "damper"}])";

// ---------------------------------------------------------------------------------------
// Positive controls: the base model and the example files build.
// ---------------------------------------------------------------------------------------

// The base model builds, so the error cases below fail for the reason they change.
TEST(ModelBuild, BaseModelBuilds) {
  dae::BuiltModel b = build(doc(kParameters + ", " + kElements + ", " + kBonds));
  EXPECT_EQ(b.flat.graph.elements.size(), 5u);
  EXPECT_EQ(b.flat.graph.bonds.size(), 4u);
  EXPECT_TRUE(b.structure.wellDetermined);
  EXPECT_NE(b.dae, nullptr);
}

// The canonical example builds from its file.
TEST(ModelBuild, CanonicalExampleBuildsFromItsFile) {
  dae::BuiltModel b =
      dae::buildModel(std::string(ERGON_MODELS_DIR) + "/examples/mass-spring-damper.bgm");
  EXPECT_EQ(b.outputNames, (std::vector<std::string>{"x", "velocity", "energy"}));
  EXPECT_TRUE(b.structure.wellDetermined);
}

// ---------------------------------------------------------------------------------------
// Connection errors
// ---------------------------------------------------------------------------------------

// A C with no bond: its port is dangling.
TEST(ModelErrors, DanglingPortNamesTheElement) {
  const std::string text =
      doc(kParameters + ", " + kElements + R"(, "bonds": [{"from": "force", "to": "v"},
      {"from": "v", "to": "mass"}, {"from": "v", "to": "damper"}])");
  expectInputError([&] { build(text); },
                   {kFakePath, "element 'spring'", "port p is not connected", "dangling"});
}

// A two-port with one side unconnected names the port.
TEST(ModelErrors, DanglingTwoPortSideNamesThePort) {
  const std::string text =
      doc(R"("elements": [{"id": "s", "kind": "Se", "e": 1}, {"id": "t", "kind": "TF", "m": 2}],
      "bonds": [{"from": "s", "to": "t.p1"}])");
  expectInputError([&] { build(text); }, {kFakePath, "element 't'", "port p2 is not connected"});
}

// A junction with no bond at all.
TEST(ModelErrors, JunctionWithoutBondsNamesTheJunction) {
  const std::string text = doc(kParameters + ", " + R"("elements": [
      {"id": "force", "kind": "Se", "e": "F"}, {"id": "v", "kind": "1"}, {"id": "mass", "kind": "I", "I": "m"},
      {"id": "lonely", "kind": "0"}], "bonds": [{"from": "force", "to": "v"}, {"from": "v", "to": "mass"}])");
  expectInputError([&] { build(text); },
                   {kFakePath, "element 'lonely'", "the junction has no bonds"});
}

// Two bonds on the one port of an I.
TEST(ModelErrors, DoublyConnectedPortNamesTheElement) {
  const std::string text =
      doc(kParameters + ", " + kElements + R"(, "bonds": [{"from": "force", "to": "v"},
      {"from": "v", "to": "mass"}, {"from": "v", "to": "spring"}, {"from": "v", "to": "damper"},
      {"from": "v", "to": "mass"}])");
  expectInputError([&] { build(text); },
                   {kFakePath, "element 'mass'", "port p has 2 bonds; a port takes one"});
}

// A bond to an element that does not exist.
TEST(ModelErrors, BondToMissingElementNamesIt) {
  const std::string text =
      doc(kParameters + ", " + kElements + ", " +
          R"("bonds": [{"from": "force", "to": "v"}, {"from": "v", "to": "ghost"}])");
  expectInputError([&] { build(text); },
                   {kFakePath, "bond #2 (v -> ghost)", "no element \"ghost\""});
}

// A bond from an element to itself.
TEST(ModelErrors, BondFromAnElementToItselfIsRefused) {
  const std::string text =
      doc(R"("elements": [{"id": "j", "kind": "0"}], "bonds": [{"from": "j", "to": "j"}])");
  expectInputError([&] { build(text); },
                   {kFakePath, "element 'j'", "connects an element to itself"});
}

// Bonds to things without power ports: a signal block, a wrong port name, a junction port name.
TEST(ModelErrors, BondToElementsWithoutThatPowerPort) {
  const std::string gain =
      doc(R"("elements": [{"id": "s", "kind": "Se", "e": 1}, {"id": "g", "kind": "gain", "k": 2}],
      "bonds": [{"from": "s", "to": "g"}])");
  expectInputError([&] { build(gain); },
                   {kFakePath, "element 'g'", "a gain block has no power port"});
  const std::string port =
      doc(R"("elements": [{"id": "s", "kind": "Se", "e": 1}, {"id": "t", "kind": "TF", "m": 1}],
      "bonds": [{"from": "s", "to": "t.p3"}])");
  expectInputError([&] { build(port); },
                   {kFakePath, "element 't'", "TF has ports p1, p2, not \"p3\""});
  const std::string unnamed =
      doc(R"("elements": [{"id": "s", "kind": "Se", "e": 1}, {"id": "t", "kind": "TF", "m": 1}],
      "bonds": [{"from": "s", "to": "t"}])");
  expectInputError([&] { build(unnamed); },
                   {kFakePath, "element 't'", "TF has ports p1, p2; name one"});
  const std::string junction =
      doc(R"("elements": [{"id": "s", "kind": "Se", "e": 1}, {"id": "j", "kind": "0"}],
      "bonds": [{"from": "s", "to": "j.a"}])");
  expectInputError([&] { build(junction); },
                   {kFakePath, "element 'j'", "junction ports have no names"});
}

// A dim-3 I bonded to a scalar 1-junction: the sizes differ, both ends named.
TEST(ModelErrors, MismatchedVectorSizesNameBothEnds) {
  const std::string text = doc(R"("elements": [
      {"id": "force", "kind": "Se", "e": 1}, {"id": "v", "kind": "1"},
      {"id": "mass", "kind": "I", "dim": 3, "I": 2}],
      "bonds": [{"from": "force", "to": "v"}, {"from": "v", "to": "mass"}])");
  expectInputError([&] { build(text); }, {kFakePath, "bond #2 (v -> mass)", "vector sizes differ",
                                          "v has 1", "mass has 3"});
}

// A matrix TF sets its port sizes: a 2x3 modulus needs 3 on p1 and 2 on p2.
TEST(ModelErrors, MatrixTransformerPortSizesAreChecked) {
  const std::string text = doc(R"("elements": [
      {"id": "s", "kind": "Se", "dim": 2, "e": 1}, {"id": "t", "kind": "TF", "m": [[1, 0, 0], [0, 1, 0]]},
      {"id": "r", "kind": "R", "dim": 2, "R": 1}],
      "bonds": [{"from": "s", "to": "t.p1"}, {"from": "t.p2", "to": "r"}])");
  expectInputError([&] { build(text); },
                   {kFakePath, "bond #1 (s -> t.p1)", "vector sizes differ", "s has 2", "t has 3"});
}

// The top model's own power port has nothing outside to connect to.
TEST(ModelErrors, TopLevelPowerPortIsRefused) {
  const std::string text =
      doc(R"("elements": [{"id": "p", "kind": "port"}, {"id": "r", "kind": "R", "R": 1}],
      "bonds": [{"from": "p", "to": "r"}])");
  expectInputError([&] { build(text); },
                   {kFakePath, "element 'p'", "not connected to anything outside"});
}

// ---------------------------------------------------------------------------------------
// Expressions and parameters
// ---------------------------------------------------------------------------------------

// An undefined name: the expression, the character position and the element.
TEST(ModelErrors, UndefinedParameterNamesExpressionAndPosition) {
  const std::string text = doc(kParameters + ", " + R"("elements": [
      {"id": "force", "kind": "Se", "e": "F"}, {"id": "v", "kind": "1"}, {"id": "mass", "kind": "I", "I": "m"},
      {"id": "spring", "kind": "C", "C": "1/k"}, {"id": "damper", "kind": "R", "R": "2*bb + 1"}], )" +
                               kBonds);
  expectInputError([&] { build(text); }, {kFakePath, "element 'damper'", "\"2*bb + 1\"",
                                          "at character 3", "unknown name 'bb'"});
}

// An undefined name in a parameter's own value names the parameter.
TEST(ModelErrors, UndefinedNameInAParameterValueNamesTheParameter) {
  const std::string text =
      doc(std::string(R"("parameters": [{"name": "a", "value": "1 + zz"}], )") +
          R"("elements": [{"id": "s", "kind": "Se", "e": "a"}, {"id": "r", "kind": "R", "R": 1}],
      "bonds": [{"from": "s", "to": "r"}])");
  expectInputError([&] { build(text); }, {kFakePath, "parameter \"a\"", "\"1 + zz\"",
                                          "at character 5", "unknown name 'zz'"});
}

// An expression syntax error gives the position.
TEST(ModelErrors, ExpressionSyntaxErrorGivesThePosition) {
  const std::string text = doc(kParameters + ", " + R"("elements": [
      {"id": "force", "kind": "Se", "e": "F * (1 +"}, {"id": "v", "kind": "1"}, {"id": "mass", "kind": "I", "I": "m"},
      {"id": "spring", "kind": "C", "C": "1/k"}, {"id": "damper", "kind": "R", "R": "b"}], )" +
                               kBonds);
  std::string message = expectInputError(
      [&] { build(text); }, {kFakePath, "element 'force'", "\"F * (1 +\"", "at character"});
  // "F * (1 +" has 8 characters: the end of the expression is character 9.
  EXPECT_NE(message.find("at character 9"), std::string::npos) << message;
}

// A parameter defined through a cycle of parameters, or directly in terms of itself.
TEST(ModelErrors, ParameterDefinedInTermsOfItself) {
  const std::string cycle =
      doc(R"("parameters": [{"name": "a", "value": "b + 1"}, {"name": "b", "value": "2*a"}],
      "elements": [{"id": "s", "kind": "Se", "e": "a"}, {"id": "r", "kind": "R", "R": 1}],
      "bonds": [{"from": "s", "to": "r"}])");
  expectInputError([&] { build(cycle); },
                   {kFakePath, "parameter \"a\" is defined in terms of itself"});
  const std::string direct = doc(R"("parameters": [{"name": "k", "value": "k"}],
      "elements": [{"id": "s", "kind": "Se", "e": 1}, {"id": "r", "kind": "R", "R": "k"}],
      "bonds": [{"from": "s", "to": "r"}])");
  expectInputError([&] { build(direct); },
                   {kFakePath, "parameter \"k\" is defined in terms of itself"});
}

// A parameter must be constant: time in a parameter is refused.
TEST(ModelErrors, TimeDependentParameterIsRefused) {
  const std::string text = doc(R"~("parameters": [{"name": "a", "value": "sin(t)"}],
      "elements": [{"id": "s", "kind": "Se", "e": "a"}, {"id": "r", "kind": "R", "R": 1}],
      "bonds": [{"from": "s", "to": "r"}])~");
  expectInputError([&] { build(text); },
                   {kFakePath, "parameter \"a\" must not depend on time or variables"});
}

// A constant TF modulus may not use time; MTF is suggested.
TEST(ModelErrors, VaryingModulusOfAConstantTransformerIsRefused) {
  const std::string text = doc(
      R"("elements": [{"id": "s", "kind": "Se", "e": 1}, {"id": "t", "kind": "TF", "m": "1 + t"},
      {"id": "r", "kind": "R", "R": 1}], "bonds": [{"from": "s", "to": "t.p1"}, {"from": "t.p2", "to": "r"}])");
  expectInputError([&] { build(text); }, {kFakePath, "element 't'", "use MTF"});
}

// Elements lacking their defining property.
TEST(ModelErrors, MissingDefiningPropertiesNameTheElement) {
  const std::string noValue =
      doc(R"("elements": [{"id": "s", "kind": "Se"}, {"id": "r", "kind": "R", "R": 1}],
      "bonds": [{"from": "s", "to": "r"}])");
  expectInputError([&] { build(noValue); }, {kFakePath, "element 's'", "needs its value \"e\""});
  const std::string noR =
      doc(R"("elements": [{"id": "s", "kind": "Se", "e": 1}, {"id": "r", "kind": "R"}],
      "bonds": [{"from": "s", "to": "r"}])");
  expectInputError([&] { build(noR); }, {kFakePath, "element 'r'", "needs \"R\""});
  const std::string noC =
      doc(R"("elements": [{"id": "s", "kind": "Sf", "f": 1}, {"id": "c", "kind": "C"}],
      "bonds": [{"from": "s", "to": "c"}])");
  expectInputError([&] { build(noC); }, {kFakePath, "element 'c'", "needs \"C\""});
}

// An output naming something that does not exist.
TEST(ModelErrors, OutputWithUnknownNameGivesItsPosition) {
  const std::string text = doc(kParameters + ", " + kElements + ", " + kBonds +
                               R"(, "outputs": [{"name": "x", "expr": "spring.q + nothing"}])");
  expectInputError([&] { build(text); }, {kFakePath, "output \"x\"", "at character 12", "nothing"});
}

// A variable an element does not have.
TEST(ModelErrors, OutputWithUnknownVariableOfAnElement) {
  const std::string text = doc(kParameters + ", " + kElements + ", " + kBonds +
                               R"(, "outputs": [{"name": "x", "expr": "spring.p"}])");
  expectInputError([&] { build(text); },
                   {kFakePath, "output \"x\"", "\"spring\" has no variable \"p\""});
}

// Table abscissae must increase.
TEST(ModelErrors, TableWithDecreasingAbscissaeNamesTheElement) {
  const std::string text =
      doc(R"("elements": [{"id": "tab", "kind": "table", "data": [[0, 1], [2, 3], [1, 4]]},
      {"id": "s", "kind": "Se", "e": "u", "inputs": ["u"]}, {"id": "r", "kind": "R", "R": 1}],
      "bonds": [{"from": "s", "to": "r"}], "signals": [{"from": "tab", "to": "s.u"}])");
  expectInputError([&] { build(text); },
                   {kFakePath, "element 'tab'", "must increase strictly (row 3)"});
}

// A model beside the CSV files of tests/data, whose table reads `csv`.
std::string tableModel(const std::string& csv) {
  return doc(R"("elements": [{"id": "tab", "kind": "table", "file": ")" + csv + R"("},
      {"id": "s", "kind": "Se", "e": "u", "inputs": ["u"]}, {"id": "r", "kind": "R", "R": 1}],
      "bonds": [{"from": "s", "to": "r"}], "signals": [{"from": "tab", "to": "s.u"}])");
}
const std::string kDataModel = std::string(ERGON_TEST_DATA_DIR) + "/model.bgm";

// Control: a CSV table with a header, a comment, and ',', ';' and tab separators loads.
TEST(ModelBuild, TableFileFromTestDataLoads) {
  model::Component c = model::parseComponent(tableModel("table-ramp.csv"), kDataModel);
  dae::BuiltModel b = dae::buildModel(c, kDataModel);
  ASSERT_EQ(b.flat.system.tables.size(), 1u);
  EXPECT_EQ(b.flat.system.tables[0].x, (std::vector<double>{0, 1, 2, 3}));
  EXPECT_EQ(b.flat.system.tables[0].y, (std::vector<double>{0, 2, 2, 0}));
}

// A CSV line that is not two numbers: the CSV file and its line, and the element.
TEST(ModelErrors, BadTableFileLineNamesFileAndLine) {
  model::Component c = model::parseComponent(tableModel("table-bad.csv"), kDataModel);
  expectInputError([&] { dae::buildModel(c, kDataModel); },
                   {"element 'tab'", std::string(ERGON_TEST_DATA_DIR) + "/table-bad.csv:3:",
                    "expected two numbers"});
}

// Repeated abscissae in a CSV table, and a missing CSV file.
TEST(ModelErrors, RepeatedOrMissingTableFileNamesTheElement) {
  model::Component repeated = model::parseComponent(tableModel("table-repeated.csv"), kDataModel);
  expectInputError([&] { dae::buildModel(repeated, kDataModel); },
                   {"element 'tab'", "must increase strictly (row 2)"});
  model::Component missing = model::parseComponent(tableModel("no-such-table.csv"), kDataModel);
  expectInputError([&] { dae::buildModel(missing, kDataModel); },
                   {"element 'tab'", std::string(ERGON_TEST_DATA_DIR) + "/no-such-table.csv"});
}

// ---------------------------------------------------------------------------------------
// Signals
// ---------------------------------------------------------------------------------------

// A gain whose input nothing feeds.
TEST(ModelErrors, UnconnectedSignalInputNamesTheBlock) {
  const std::string text = doc(R"("elements": [{"id": "g", "kind": "gain", "k": 2},
      {"id": "s", "kind": "Se", "e": "u", "inputs": ["u"]}, {"id": "r", "kind": "R", "R": 1}],
      "bonds": [{"from": "s", "to": "r"}], "signals": [{"from": "g", "to": "s.u"}])");
  expectInputError([&] { build(text); }, {kFakePath, "element 'g'", "the input is not connected"});
}

// A named input of an element that nothing feeds.
TEST(ModelErrors, UnconnectedNamedInputNamesTheElementAndInput) {
  const std::string text = doc(R"("elements": [{"id": "s", "kind": "Se", "e": "u", "inputs": ["u"]},
      {"id": "r", "kind": "R", "R": 1}], "bonds": [{"from": "s", "to": "r"}])");
  expectInputError([&] { build(text); },
                   {kFakePath, "element 's'", "input \"u\" is not connected"});
}

// Two signals into one input.
TEST(ModelErrors, TwoSignalsIntoOneInputAreRefused) {
  const std::string text = doc(
      R"("elements": [{"id": "a", "kind": "expr", "expr": "1"}, {"id": "b", "kind": "expr", "expr": "2"},
      {"id": "s", "kind": "Se", "e": "u", "inputs": ["u"]}, {"id": "r", "kind": "R", "R": 1}],
      "bonds": [{"from": "s", "to": "r"}], "signals": [{"from": "a", "to": "s.u"}, {"from": "b", "to": "s.u"}])");
  expectInputError([&] { build(text); }, {kFakePath, "element 's'", "more than one signal"});
}

// A signal from an element that does not exist.
TEST(ModelErrors, SignalFromMissingElementIsNamed) {
  const std::string text = doc(R"("elements": [{"id": "s", "kind": "Se", "e": "u", "inputs": ["u"]},
      {"id": "r", "kind": "R", "R": 1}], "bonds": [{"from": "s", "to": "r"}],
      "signals": [{"from": "ghost", "to": "s.u"}])");
  expectInputError([&] { build(text); },
                   {kFakePath, "element 's'", "ghost", "no element \"ghost\""});
}

// The top model's signal input has no source.
TEST(ModelErrors, TopLevelSignalInputHasNoSource) {
  const std::string text = doc(R"("elements": [{"id": "cmd", "kind": "input"},
      {"id": "s", "kind": "Se", "e": "u", "inputs": ["u"]}, {"id": "r", "kind": "R", "R": 1}],
      "bonds": [{"from": "s", "to": "r"}], "signals": [{"from": "cmd", "to": "s.u"}])");
  expectInputError([&] { build(text); }, {kFakePath, "element 's'",
                                          "input \"cmd\" of the model has no source outside it"});
}

// Regression: the port sizes of an MTF/MGY were found by compiling its modulus in
// connectBonds, before the block outputs existed, so a modulus using a signal input threw
// std::out_of_range ("map::at") instead of building (fixed in flatten.cpp, portDim).
TEST(ModelBuild, ModulatedTransformerWithSignalInputBuilds) {
  const std::string text = doc(R"~("elements": [{"id": "u", "kind": "expr", "expr": "2 + sin(t)"},
      {"id": "s", "kind": "Se", "e": 1}, {"id": "t", "kind": "MTF", "m": "x", "inputs": ["x"]},
      {"id": "r", "kind": "R", "R": 1}],
      "bonds": [{"from": "s", "to": "t.p1"}, {"from": "t.p2", "to": "r"}],
      "signals": [{"from": "u", "to": "t.x"}])~");
  EXPECT_NO_THROW(build(text));
}

// ---------------------------------------------------------------------------------------
// Overrides
// ---------------------------------------------------------------------------------------

// --set of a parameter the model does not have.
TEST(ModelErrors, OverrideOfUnknownParameterIsNamed) {
  dae::BuildOptions options;
  options.overrides = {{"nosuch", 1.0}};
  const std::string text = doc(kParameters + ", " + kElements + ", " + kBonds);
  expectInputError([&] { build(text, options); }, {"--set nosuch", "no parameter of that name"});
  options.overrides = {{"v.m", 1.0}};
  expectInputError([&] { build(text, options); }, {"--set v.m", "no parameter of that name"});
}

// --set of a known parameter is used (control for the test above).
TEST(ModelBuild, OverrideOfKnownParameterIsApplied) {
  dae::BuildOptions options;
  options.overrides = {{"k", 9.0}};
  dae::BuiltModel b = build(doc(kParameters + ", " + kElements + ", " + kBonds), options);
  EXPECT_EQ(b.flat.parameters.at("k"), 9.0);
  EXPECT_EQ(b.flat.parameters.at("m"), 1.0);
}

// ---------------------------------------------------------------------------------------
// Component references
// ---------------------------------------------------------------------------------------

// A cell component with ports "a" and "b" and a parameter "k".
const std::string kCellFile = R"({"format": "ergon-bgm", "version": 1, "name": "cell",
  "parameters": [{"name": "k", "value": 1}],
  "elements": [{"id": "a", "kind": "port"}, {"id": "j", "kind": "0"}, {"id": "c", "kind": "C", "C": "1/k"},
               {"id": "b", "kind": "port"}],
  "bonds": [{"from": "a", "to": "j"}, {"from": "j", "to": "c"}, {"from": "j", "to": "b"}]})";

// A top document instantiating `ref` as "cell1" between a source and a resistor.
std::string topUsing(const std::string& ref, const std::string& set = "") {
  return doc(R"("elements": [{"id": "s", "kind": "Sf", "f": 1},
      {"id": "cell1", "kind": "component", "ref": ")" +
             ref + "\"" + (set.empty() ? "" : ", \"set\": " + set) +
             R"(}, {"id": "r", "kind": "R", "R": 1}],
      "bonds": [{"from": "s", "to": "cell1.a"}, {"from": "cell1.b", "to": "r"}])");
}

// Control: the library cell builds, and a "set" override reaches it.
TEST(ModelBuild, LibraryComponentBuildsWithOverride) {
  TempDir dir;
  writeText(dir.file("lib/cell.bgm"), kCellFile);
  dae::BuildOptions options;
  options.libraryDirs = {dir.file("lib")};
  dae::BuiltModel b = build(topUsing("library:cell.bgm", R"({"k": 5})"), options);
  EXPECT_EQ(b.flat.parameters.at("cell1.k"), 5.0);
}

// A component file that instantiates itself.
TEST(ModelErrors, ComponentFileReferencingItselfIsRefused) {
  TempDir dir;
  writeText(dir.file("self.bgm"),
            doc(R"("elements": [{"id": "me", "kind": "component", "ref": "self.bgm"}])"));
  expectInputError(
      [&] { dae::buildModel(dir.file("self.bgm")); },
      {dir.path(), "self.bgm", "element 'me'", "component \"self.bgm\" contains itself"});
}

// Two files instantiating each other.
TEST(ModelErrors, MutuallyReferencingComponentFilesAreRefused) {
  TempDir dir;
  writeText(dir.file("a.bgm"),
            doc(R"("elements": [{"id": "useB", "kind": "component", "ref": "b.bgm"}])"));
  writeText(dir.file("b.bgm"),
            doc(R"("elements": [{"id": "useA", "kind": "component", "ref": "a.bgm"}])"));
  expectInputError([&] { dae::buildModel(dir.file("a.bgm")); },
                   {"contains itself", "element 'use"});
}

// A definition that instantiates itself: "#Name" sees the definitions of the components it is
// defined in, so the reference is found, and refused as a recursion.
TEST(ModelErrors, DefinitionReferringToItselfIsRefused) {
  const std::string text = doc(R"("elements": [{"id": "x", "kind": "component", "ref": "#Loop"}],
      "definitions": {"Loop": {"elements": [{"id": "again", "kind": "component", "ref": "#Loop"}]}})");
  expectInputError([&] { build(text); },
                   {kFakePath, "component 'x'", "element 'again'", "\"#Loop\" contains itself"});
}

// A library component that no library directory has.
TEST(ModelErrors, MissingLibraryComponentNamesTheInstance) {
  TempDir dir;
  dae::BuildOptions options;
  options.libraryDirs = {dir.path()};
  expectInputError([&] { build(topUsing("library:nope/cell.bgm"), options); },
                   {kFakePath, "element 'cell1'",
                    "\"library:nope/cell.bgm\" not found in the library", dir.path()});
}

// A relative component file that does not exist.
TEST(ModelErrors, MissingRelativeComponentFileNamesTheInstance) {
  expectInputError(
      [&] { build(topUsing("parts/none.bgm")); },
      {kFakePath, "element 'cell1'", "/tmp/ergon-model-errors-fake/parts/none.bgm", "not found"});
}

// A referenced file with a loader error names that file.
TEST(ModelErrors, BrokenComponentFileNamesThatFile) {
  TempDir dir;
  writeText(dir.file("cell.bgm"),
            "{\"format\": \"ergon-bgm\", \"version\": 1,\n \"elements\": [}\n");
  writeText(dir.file("top.bgm"), topUsing("cell.bgm"));
  expectInputError(
      [&] { dae::buildModel(dir.file("top.bgm")); },
      {dir.file("top.bgm"), "element 'cell1'", dir.file("cell.bgm") + ":2:", "malformed JSON"});
}

// "set" of a parameter the component does not have.
TEST(ModelErrors, SetOfUnknownComponentParameterNamesTheInstance) {
  TempDir dir;
  writeText(dir.file("lib/cell.bgm"), kCellFile);
  dae::BuildOptions options;
  options.libraryDirs = {dir.file("lib")};
  expectInputError([&] { build(topUsing("library:cell.bgm", R"({"zz": 5})"), options); },
                   {kFakePath, "element 'cell1'", "sets \"zz\"", "does not have"});
}

// A bond to a port the component does not have.
TEST(ModelErrors, BondToMissingComponentPortNamesThePort) {
  TempDir dir;
  writeText(dir.file("lib/cell.bgm"), kCellFile);
  dae::BuildOptions options;
  options.libraryDirs = {dir.file("lib")};
  std::string text = topUsing("library:cell.bgm");
  text.replace(text.find("cell1.b"), 7, "cell1.q");
  expectInputError([&] { build(text, options); },
                   {kFakePath, "element 'cell1'", "component has no power port \"q\""});
}

// An error inside a library component names the component path and its file.
TEST(ModelErrors, ErrorInsideAComponentNamesPathAndFile) {
  TempDir dir;
  std::string cell = kCellFile;
  cell.replace(cell.find("\"1/k\""), 5, "\"1/kk\"");
  writeText(dir.file("lib/cell.bgm"), cell);
  dae::BuildOptions options;
  options.libraryDirs = {dir.file("lib")};
  expectInputError(
      [&] { build(topUsing("library:cell.bgm"), options); },
      {dir.file("lib/cell.bgm"), "component 'cell1'", "element 'c'", "\"1/kk\"", "at character 3"});
}

// ---------------------------------------------------------------------------------------
// Structurally singular models
// ---------------------------------------------------------------------------------------

// Two time-varying effort sources on one 0-junction both impose its effort: the junction's
// flows are under-determined and one equation is surplus.
TEST(ModelErrors, TwoEffortSourcesOnAZeroJunctionAreSingular) {
  const std::string text = doc(R"~("elements": [{"id": "s1", "kind": "Se", "e": "sin(t)"},
      {"id": "s2", "kind": "Se", "e": "cos(t)"}, {"id": "j", "kind": "0"}],
      "bonds": [{"from": "s1", "to": "j"}, {"from": "s2", "to": "j"}])~");
  std::string message =
      expectInputError([&] { build(text); }, {kFakePath, "structurally singular"});
  EXPECT_TRUE(message.find("s1") != std::string::npos || message.find("s2") != std::string::npos)
      << message;
}

// Two flow sources on one 1-junction: the dual case.
TEST(ModelErrors, TwoFlowSourcesOnAOneJunctionAreSingular) {
  const std::string text = doc(R"~("elements": [{"id": "f1", "kind": "Sf", "f": "sin(t)"},
      {"id": "f2", "kind": "Sf", "f": "cos(t)"}, {"id": "j", "kind": "1"}],
      "bonds": [{"from": "f1", "to": "j"}, {"from": "f2", "to": "j"}])~");
  std::string message =
      expectInputError([&] { build(text); }, {kFakePath, "structurally singular"});
  EXPECT_TRUE(message.find("f1") != std::string::npos || message.find("f2") != std::string::npos)
      << message;
}

// A lone time-varying Se on a 1-junction: its effort must sum to zero with nothing else,
// and nothing determines the flow.
TEST(ModelErrors, LoneEffortSourceOnAOneJunctionIsSingular) {
  const std::string text = doc(R"~("elements": [{"id": "src", "kind": "Se", "e": "1 + sin(t)"},
      {"id": "j", "kind": "1"}], "bonds": [{"from": "src", "to": "j"}])~");
  expectInputError([&] { build(text); }, {kFakePath, "structurally singular", "src"});
}

// Two different constant efforts on one 0-junction: reduction finds 0 = 1 and names the
// junction whose equation contradicts.
// The message names the element whose equation is left contradictory: the flattening takes
// elements by id (j, s1, s2), so the reduction meets the contradiction in s2's equation, in
// whatever order the file lists them.
TEST(ModelErrors, ContradictoryConstantSourcesNameAnElement) {
  const std::string text =
      doc(R"("elements": [{"id": "s1", "kind": "Se", "e": 1}, {"id": "s2", "kind": "Se", "e": 2},
      {"id": "j", "kind": "0"}], "bonds": [{"from": "s1", "to": "j"}, {"from": "s2", "to": "j"}])");
  expectInputError([&] { build(text); }, {"element 's2'", "contradict"});
}

// Regression: a contradiction found by reduction ("... reduces to 0 = 1") named neither the
// file nor the component path (fixed in model_build.cpp, which now adds the file).
TEST(ModelErrors, ContradictionMessageNamesTheFile) {
  const std::string text =
      doc(R"("elements": [{"id": "s1", "kind": "Se", "e": 1}, {"id": "s2", "kind": "Se", "e": 2},
      {"id": "j", "kind": "0"}], "bonds": [{"from": "s1", "to": "j"}, {"from": "s2", "to": "j"}])");
  expectInputError([&] { build(text); }, {kFakePath, "element 's2'", "contradict"});
}

// A lone I on a 0-junction is not singular: the zero flow is a constraint on p (index 2),
// which index reduction handles. A lone C on a 0-junction is an ODE (q' = 0).
TEST(ModelBuild, LoneStorageOnAJunctionIsNotSingular) {
  const std::string inertia =
      doc(R"("elements": [{"id": "mass", "kind": "I", "I": 1}, {"id": "j", "kind": "0"}],
      "bonds": [{"from": "j", "to": "mass"}])");
  dae::BuiltModel bi = build(inertia);
  EXPECT_TRUE(bi.structure.wellDetermined);
  EXPECT_GE(bi.structure.index, 1);
  const std::string capacitor =
      doc(R"("elements": [{"id": "spring", "kind": "C", "C": 1}, {"id": "j", "kind": "0"}],
      "bonds": [{"from": "j", "to": "spring"}])");
  dae::BuiltModel bc = build(capacitor);
  EXPECT_TRUE(bc.structure.wellDetermined);
  EXPECT_FALSE(bc.indexReduced);
}

// A small file whose definitions double at every level would expand to about a million
// instances (found by libFuzzer): refused at once with a message, not built for minutes.
TEST(ModelErrors, InstanceExplosionIsRefused) {
  const std::string path =
      std::string(ERGON_TEST_DATA_DIR) + "/../fuzz/corpus_bgm/regress-flatten-instance-blowup.bgm";
  expectInputError([&] { dae::buildModel(path); },
                   {"regress-flatten-instance-blowup.bgm", "more than 100000 component instances"});
}

}  // namespace
}  // namespace ergon
