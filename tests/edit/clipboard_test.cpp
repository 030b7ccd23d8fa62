// Copy and paste: the fragment text, renaming of clashing ids, undo.

#include <gtest/gtest.h>

#include "edit_test_util.h"
#include "error_checks.h"

namespace ergon::edit_test {
namespace {

using edit::Selection;
using edit::Session;
using model::ElementKind;

// The fragment holds the selected elements, the bonds among them and the parameters they use
// (with those the parameters use).
TEST(Clipboard, CopyHoldsElementsBondsAmongThemAndTheirParameters) {
  model::Component c = massSpringDamper();
  c.parameters.push_back({"c", "1/k", "m/N", ""});
  c.findElement("spring")->properties["C"] = "c";
  std::string text = edit::copyToText(c, elements({"spring", "v", "mass"}));
  model::Component fragment = model::parseComponent(text, "fragment");
  ASSERT_EQ(fragment.elements.size(), 3u);
  EXPECT_EQ(fragment.elements[0].id, "v");  // the component's order
  ASSERT_EQ(fragment.bonds.size(), 2u);
  EXPECT_EQ(fragment.bonds[0].to.text(), "mass");
  EXPECT_EQ(fragment.bonds[1].to.text(), "spring");
  ASSERT_EQ(fragment.parameters.size(), 3u);
  EXPECT_EQ(fragment.parameters[0].name, "m");
  EXPECT_EQ(fragment.parameters[1].name, "k");
  EXPECT_EQ(fragment.parameters[2].name, "c");
  EXPECT_TRUE(fragment.outputs.empty());
}

// Pasting into the same component renames every clashing id and rewrites the bonds.
TEST(Clipboard, PasteRenamesClashingIdsAndMovesByTheOffset) {
  model::Component c = massSpringDamper();
  c.elements.push_back(element("C1", ElementKind::C, {300, 0}, {{"C", 1.0}}));
  c.bonds[2].points = {{180, 100}};
  Session session(c);
  std::string text = edit::copyToText(session.document(), elements({"v", "mass", "spring", "C1"}));
  auto command = edit::paste({}, text, {10, 20});
  edit::Command& ref = *command;
  std::string after = expectUndoRedo(session, std::move(command));
  EXPECT_EQ(edit::pastedElementIds(ref),
            (std::vector<std::string>{"v1", "mass1", "spring1", "C2"}));
  const model::Component& d = session.document();
  ASSERT_EQ(d.elements.size(), 10u);
  EXPECT_EQ(d.findElement("mass1")->position, (model::Point{130, 20}));
  EXPECT_EQ(d.findElement("C2")->position, (model::Point{310, 20}));
  ASSERT_EQ(d.bonds.size(), 6u);
  EXPECT_EQ(d.bonds[4].from.text(), "v1");
  EXPECT_EQ(d.bonds[4].to.text(), "mass1");
  EXPECT_EQ(d.bonds[5].to.text(), "spring1");
  EXPECT_EQ(d.bonds[5].points[0], (model::Point{190, 120}));
  EXPECT_EQ(d.parameters.size(), 5u) << "parameters present already are not added";
  EXPECT_EQ(session.undoText(), "Paste 4 elements");

  // Undo takes everything off again; pasting twice gives the next numbers.
  session.execute(edit::paste({}, text, {0, 0}));
  EXPECT_NE(session.document().findElement("mass2"), nullptr);
  EXPECT_NE(session.document().findElement("C3"), nullptr);
  session.undo();
  EXPECT_EQ(textOf(session), after);
}

// Into an empty document the ids stay and the parameters come along; the copy of the whole
// model is the model.
TEST(Clipboard, PasteIntoAnotherDocument) {
  Session source(massSpringDamper());
  std::string text =
      edit::copyToText(source.document(), elements({"force", "v", "mass", "spring", "damper"}));
  Session target;
  target.execute(edit::paste({}, text, {0, 0}));
  model::Component expected = massSpringDamper();
  model::Component pasted = target.document();
  pasted.outputs = expected.outputs;
  pasted.run = expected.run;
  pasted.name = expected.name;
  pasted.description = expected.description;
  EXPECT_EQ(model::serializeComponent(pasted), model::serializeComponent(expected));
}

// Local definitions go with their instances.
TEST(Clipboard, InstancesTakeTheirLocalDefinitionsAlong) {
  model::Component c;
  auto cell = std::make_shared<model::Component>();
  cell->elements.push_back(element("p", ElementKind::PowerPort));
  c.definitions["Cell"] = cell;
  c.elements.push_back(element("cell", ElementKind::Component, {}, {{"ref", "#Cell"}}));
  std::string text = edit::copyToText(c, elements({"cell"}));
  Session target;
  expectUndoRedo(target, edit::paste({}, text, {0, 0}));
  ASSERT_EQ(target.document().definitions.count("Cell"), 1u);
  EXPECT_EQ(target.document().definitions.at("Cell")->elements[0].id, "p");
}

// Pasting into a nested definition edits that definition only.
TEST(Clipboard, PasteIntoADefinition) {
  model::Component top = massSpringDamper();
  top.definitions["Cell"] = std::make_shared<model::Component>();
  Session session(top);
  std::string text = edit::copyToText(session.document(), elements({"v", "mass"}));
  expectUndoRedo(session, edit::paste({"Cell"}, text, {0, 0}));
  const model::Component& cell = session.component({"Cell"});
  ASSERT_EQ(cell.elements.size(), 2u);
  EXPECT_EQ(cell.elements[1].id, "mass");
  ASSERT_EQ(cell.parameters.size(), 1u);
  EXPECT_EQ(cell.parameters[0].name, "m");
  EXPECT_EQ(session.document().elements.size(), 5u);
}

// Text that is not a fragment is refused before anything happens.
TEST(Clipboard, RefusesTextThatIsNoFragment) {
  EXPECT_TRUE(test::contains(test::inputErrorOf([] {
                               edit::paste({}, "hello", {0, 0});
                             }),
                             "the clipboard"));
  EXPECT_TRUE(test::contains(test::inputErrorOf([] {
                               edit::paste({}, R"({"format": "ergon-bgm", "version": 1})", {0, 0});
                             }),
                             "no elements"));
  const std::string dangling = R"({"format": "ergon-bgm", "version": 1,
      "elements": [{"id": "a", "kind": "0"}], "bonds": [{"from": "a", "to": "b"}]})";
  EXPECT_TRUE(test::contains(test::inputErrorOf([&] {
                               edit::paste({}, dangling, {0, 0});
                             }),
                             "names element 'b', which it does not hold"));
}

// A two-instance document: "l" (bundle "b") joined to "r" (bundle "a") by a connection with a
// bend point, and a third instance "x" joined to nothing.
model::Component connectedInstances() {
  auto bundle = [](const std::string& id) {
    return element(
        id, ElementKind::Bundle, {},
        {{"members", model::Value::parse(R"([{"name": "f", "bond": 1, "direction": "in"}])")}});
  };
  auto left = std::make_shared<model::Component>();
  left->elements = {bundle("b")};
  auto right = std::make_shared<model::Component>();
  right->elements = {bundle("a")};
  model::Component c;
  c.definitions["L"] = left;
  c.definitions["R"] = right;
  c.elements = {element("l", ElementKind::Component, {0, 0}, {{"ref", "#L"}}),
                element("r", ElementKind::Component, {200, 0}, {{"ref", "#R"}}),
                element("x", ElementKind::Component, {200, 200}, {{"ref", "#R"}})};
  c.connections.push_back({{"l", "b"}, {"r", "a"}, {{100, 40}}});
  return c;
}

// Connections between bundles go along when both their ends are copied, renamed with them.
TEST(Clipboard, ConnectionsAmongTheSelectionGoAlong) {
  model::Component c = connectedInstances();
  model::Component one = model::parseComponent(edit::copyToText(c, elements({"l", "x"})), "f");
  EXPECT_TRUE(one.connections.empty()) << "r is not copied";
  const std::string text = edit::copyToText(c, elements({"l", "r"}));
  model::Component both = model::parseComponent(text, "fragment");
  ASSERT_EQ(both.connections.size(), 1u);
  EXPECT_EQ(both.definitions.size(), 2u);

  Session session(c);
  auto command = edit::paste({}, text, {0, 100});
  edit::Command& ref = *command;
  expectUndoRedo(session, std::move(command));
  EXPECT_EQ(edit::pastedElementIds(ref), (std::vector<std::string>{"l1", "r1"}));
  const model::Component& d = session.document();
  ASSERT_EQ(d.connections.size(), 2u);
  EXPECT_EQ(d.connections[1].from.text(), "l1.b");
  EXPECT_EQ(d.connections[1].to.text(), "r1.a");
  ASSERT_EQ(d.connections[1].points.size(), 1u);
  EXPECT_EQ(d.connections[1].points[0], (model::Point{100, 140}));
  EXPECT_EQ(d.connections[0].from.text(), "l.b") << "the original stays";
  EXPECT_EQ(session.undoText(), "Paste 2 elements");
}

// A fragment whose connection names an element it does not hold is refused.
TEST(Clipboard, RefusesAConnectionToAnElementNotCopied) {
  const std::string text = R"({"format": "ergon-bgm", "version": 1,
      "elements": [{"id": "a", "kind": "0"}], "connections": [{"from": "a.b", "to": "z.c"}]})";
  EXPECT_TRUE(test::contains(test::inputErrorOf([&] {
                               edit::paste({}, text, {0, 0});
                             }),
                             "names element 'z', which it does not hold"));
}

// Pasting at a point puts the middle of the copied elements' box there, in whole grid steps.
TEST(Clipboard, PasteAtAPointCentresTheFragmentThere) {
  Session session(massSpringDamper());
  const model::Component& c = session.document();
  const std::string text = edit::copyToText(c, elements({"force", "mass", "damper"}));
  // force (0, 100), mass (120, 0), damper (120, 200): their box's middle is (60, 100).
  session.execute(edit::pasteAt({}, text, {507, 296}));
  EXPECT_EQ(session.document().findElement("mass1")->position, (model::Point{567, 196}));
  EXPECT_EQ(session.document().findElement("force1")->position, (model::Point{447, 296}));
  session.undo();
  // With a grid of 20 the move (447, 196) becomes (440, 200).
  session.execute(edit::pasteAt({}, text, {507, 296}, 20.0));
  EXPECT_EQ(session.document().findElement("force1")->position, (model::Point{440, 300}));
  EXPECT_EQ(session.document().findElement("damper1")->position, (model::Point{560, 400}));
}

}  // namespace
}  // namespace ergon::edit_test
