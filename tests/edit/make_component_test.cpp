// Making a component of a selection: the definition, its ports and the instance, and a model
// that runs exactly as before.

#include <gtest/gtest.h>

#include "../model/model_test_util.h"
#include "edit_test_util.h"
#include "error_checks.h"
#include "model_run.h"

namespace ergon::edit_test {
namespace {

using edit::Selection;
using edit::Session;
using model::ElementKind;

// Runs a document with its own settings; the run must end cleanly.
sim::SimulationResult runDocument(const model::Component& document, const std::string& file) {
  dae::BuiltModel built = dae::buildModel(document, file);
  sim::SimulationResult result = sim::simulate(built, sim::defaultRequest(built));
  EXPECT_EQ(result.run.status, solver::RunStatus::Finished) << result.run.message;
  EXPECT_TRUE(result.run.warnings.empty());
  return result;
}

// Both runs give the same samples of every output.
void expectSameResults(const sim::SimulationResult& a, const sim::SimulationResult& b) {
  ASSERT_EQ(a.table.columns, b.table.columns);
  ASSERT_EQ(a.table.rows.size(), b.table.rows.size());
  ASSERT_GT(a.table.rows.size(), 100u);
  for (size_t i = 0; i < a.table.rows.size(); ++i)
    for (size_t j = 0; j < a.table.columns.size(); ++j)
      ASSERT_NEAR(a.table.rows[i][j], b.table.rows[i][j], 1e-9)
          << a.table.columns[j] << " at row " << i;
}

// The definition holds the selection and one power port per crossing bond; the instance
// takes the outer bonds the same way round and sets the parameters used inside.
TEST(MakeComponent, MassSpringDamperOscillatorHasPortsAndOverrides) {
  const std::string file = modelPath("examples/mass-spring-damper.bgm");
  Session session(massSpringDamper(), file);
  std::string after = expectUndoRedo(
      session,
      edit::makeComponent({}, elements({"mass", "spring", "damper"}), "Oscillator", "osc"));
  EXPECT_EQ(session.undoText(), "Make component 'Oscillator'");
  const model::Component& d = session.document();

  // Outside: force, v and the instance where the mass was, bonds to its ports.
  ASSERT_EQ(d.elements.size(), 3u);
  EXPECT_EQ(d.elements[2].id, "osc");
  EXPECT_EQ(d.elements[2].kind, ElementKind::Component);
  EXPECT_EQ(d.elements[2].properties.at("ref"), "#Oscillator");
  EXPECT_EQ(d.elements[2].position, (model::Point{180, 100}));
  std::map<std::string, model::Value> overrides{{"b", "b"}, {"k", "k"}, {"m", "m"}};
  EXPECT_EQ(d.elements[2].overrides, overrides);
  ASSERT_EQ(d.bonds.size(), 4u);
  EXPECT_EQ(d.bonds[1].from.text(), "v");
  EXPECT_EQ(d.bonds[1].to.text(), "osc.v");
  EXPECT_EQ(d.bonds[2].to.text(), "osc.v2");
  EXPECT_EQ(d.bonds[3].to.text(), "osc.v3");
  EXPECT_EQ(d.outputs[0].expr, "osc.spring.q");
  EXPECT_EQ(d.outputs[2].expr, "osc.mass.p^2/(2*m) + osc.spring.q^2*k/2");

  // Inside: the three elements and three ports, each bond from a port.
  const model::Component& def = *d.definitions.at("Oscillator");
  EXPECT_EQ(def.name, "Oscillator");
  ASSERT_EQ(def.elements.size(), 6u);
  EXPECT_EQ(def.elements[3].id, "v");
  EXPECT_EQ(def.elements[3].kind, ElementKind::PowerPort);
  EXPECT_EQ(def.elements[3].position, (model::Point{120, 100}));
  ASSERT_EQ(def.bonds.size(), 3u);
  EXPECT_EQ(def.bonds[0].from.text(), "v");
  EXPECT_EQ(def.bonds[0].to.text(), "mass");
  EXPECT_EQ(def.bonds[2].from.text(), "v3");
  ASSERT_EQ(def.parameters.size(), 3u);
  EXPECT_EQ(def.parameters[0].name, "m");

  // The text saves and reloads as it is.
  model_test::TempDir dir;
  session.save(dir.file("osc.bgm"));
  EXPECT_EQ(model::serializeComponent(model::loadComponentFile(dir.file("osc.bgm"))), after);
}

// The component version has the same states and runs to the same results.
TEST(MakeComponent, MassSpringDamperRunsTheSame) {
  const std::string file = modelPath("examples/mass-spring-damper.bgm");
  for (const auto& selection :
       std::vector<std::vector<std::string>>{{"mass", "spring", "damper"},
                                             {"v", "mass"},
                                             {"force", "v", "mass", "spring", "damper"}}) {
    SCOPED_TRACE(selection.size());
    Session session(massSpringDamper(), file);
    sim::SimulationResult before = runDocument(session.document(), file);
    dae::BuiltModel original = dae::buildModel(session.document(), file);
    session.execute(edit::makeComponent({}, elements(selection), "Part", "part"));
    dae::BuiltModel made = dae::buildModel(session.document(), file);
    EXPECT_EQ(made.reduced.system.unknowns.size(), original.reduced.system.unknowns.size());
    EXPECT_EQ(made.reduced.system.equations.size(), original.reduced.system.equations.size());
    expectSameResults(runDocument(session.document(), file), before);
  }
}

// Signal links across the boundary become input and output ports (one output for a source
// feeding two blocks outside), and the model still runs the same.
TEST(MakeComponent, SignalLinksBecomeInputAndOutputPorts) {
  const std::string file = modelPath("examples/signal-blocks.bgm");
  Session session(model::loadComponentFile(file), file);
  sim::SimulationResult before = runDocument(session.document(), file);
  expectUndoRedo(
      session, edit::makeComponent({}, elements({"force", "v", "mass", "damper"}), "Body", "body"));
  const model::Component& def = *session.document().definitions.at("Body");
  std::vector<std::string> ports;
  for (const auto& e : def.elements)
    if (e.kind == ElementKind::SignalInput || e.kind == ElementKind::SignalOutput)
      ports.push_back(model::kindName(e.kind) + " " + e.id);
  EXPECT_EQ(ports, (std::vector<std::string>{"input wave", "output drag"}));
  bool outsideUsesPort = false;
  for (const auto& link : session.document().signals)
    outsideUsesPort |= link.from.text() == "body.drag" && link.to.text() == "position";
  EXPECT_TRUE(outsideUsesPort);
  expectSameResults(runDocument(session.document(), file), before);
}

// Making a component inside a definition puts the new definition beside its instance; the
// top's outputs name the moved elements through both instances.
TEST(MakeComponent, InsideADefinition) {
  const std::string file = modelPath("examples/mass-spring-damper.bgm");
  Session outer(massSpringDamper(), file);
  outer.execute(
      edit::makeComponent({}, elements({"v", "mass", "spring", "damper"}), "Cell", "cell"));
  sim::SimulationResult before = runDocument(outer.document(), file);
  expectUndoRedo(outer,
                 edit::makeComponent({"Cell"}, elements({"spring", "damper"}), "Wall", "wall"));
  EXPECT_EQ(outer.component({"Cell"}).definitions.count("Wall"), 1u);
  EXPECT_EQ(outer.document().definitions.count("Wall"), 0u);
  EXPECT_EQ(outer.document().outputs[0].expr, "cell.wall.spring.q");
  EXPECT_EQ(outer.document().outputs[2].expr, "cell.mass.p^2/(2*m) + cell.wall.spring.q^2*k/2");
  expectSameResults(runDocument(outer.document(), file), before);

  // A definition's ports stay in it.
  EXPECT_TRUE(test::contains(test::inputErrorOf([&] {
                               outer.execute(
                                   edit::makeComponent({"Cell"}, elements({"force"}), "F", "f"));
                             }),
                             "component '#Cell': element 'force': a port of the component"));
}

// Renaming inside a definition: a renamed port keeps its outside bonds, a renamed element
// its outputs at the top; the model runs as before.
TEST(MakeComponent, RenamingInsideADefinitionKeepsTheModel) {
  const std::string file = modelPath("examples/mass-spring-damper.bgm");
  Session session(massSpringDamper(), file);
  session.execute(
      edit::makeComponent({}, elements({"v", "mass", "spring", "damper"}), "Cell", "cell"));
  sim::SimulationResult before = runDocument(session.document(), file);
  expectUndoRedo(session, edit::renameElement({"Cell"}, "force", "drive"));
  EXPECT_EQ(session.document().bonds[0].to.text(), "cell.drive");
  expectUndoRedo(session, edit::renameElement({"Cell"}, "spring", "k1"));
  EXPECT_EQ(session.document().outputs[0].expr, "cell.k1.q");
  EXPECT_EQ(session.component({"Cell"}).elements[2].id, "k1");
  expectSameResults(runDocument(session.document(), file), before);
}

// Refused: a taken name or instance id, an empty selection, unknown elements.
TEST(MakeComponent, RefusesBadNamesAndSelections) {
  Session session(massSpringDamper());
  session.execute(edit::makeComponent({}, elements({"mass"}), "Mass", "body"));
  const std::string before = textOf(session);
  auto errorOf = [&](std::vector<std::string> ids, const std::string& name, const std::string& id) {
    return test::inputErrorOf(
        [&] { session.execute(edit::makeComponent({}, elements(std::move(ids)), name, id)); });
  };
  EXPECT_TRUE(test::contains(errorOf({"spring"}, "Mass", "s"), "definition \"Mass\" already"));
  EXPECT_TRUE(test::contains(errorOf({"spring"}, "Spring", "force"),
                             "element 'force': the id is already used"));
  EXPECT_TRUE(test::contains(errorOf({}, "Spring", "s"), "no elements selected"));
  EXPECT_TRUE(
      test::contains(errorOf({"ghost"}, "Spring", "s"), "element 'ghost': no such element"));
  EXPECT_TRUE(test::contains(errorOf({"spring"}, "#S", "s"), "\"#S\" is not an identifier"));
  EXPECT_EQ(textOf(session), before);
  // The instance may take the id of a selected element.
  session.execute(edit::makeComponent({}, elements({"spring"}), "Spring", "spring"));
  EXPECT_EQ(session.document().findElement("spring")->kind, ElementKind::Component);
}

}  // namespace
}  // namespace ergon::edit_test
