// Commands on elements: add, rotate, set a property, edit the fields.

#include <gtest/gtest.h>

#include "edit_test_util.h"
#include "error_checks.h"

namespace ergon::edit_test {
namespace {

using edit::Session;
using model::ElementKind;

// Empty or taken ids become fresh ones from the kind's name; addedElementId tells which.
TEST(AddElement, GivesFreshIdsFromTheKindsName) {
  Session session;
  auto add = [&](const std::string& id, ElementKind kind) {
    auto command = edit::addElement({}, element(id, kind));
    edit::Command& ref = *command;
    session.execute(std::move(command));
    return edit::addedElementId(ref);
  };
  EXPECT_EQ(add("", ElementKind::C), "C1");
  EXPECT_EQ(add("", ElementKind::C), "C2");
  EXPECT_EQ(add("C1", ElementKind::C), "C3");
  EXPECT_EQ(add("spring", ElementKind::C), "spring");
  EXPECT_EQ(add("spring", ElementKind::I), "I1");
  EXPECT_EQ(add("", ElementKind::ZeroJunction), "zero1");
  EXPECT_EQ(add("", ElementKind::OneJunction), "one1");
  EXPECT_EQ(add("", ElementKind::Gain), "gain1");
  // Undo and redo give the same ids back.
  const std::string after = textOf(session);
  while (session.canUndo())
    session.undo();
  EXPECT_TRUE(session.document().elements.empty());
  while (session.canRedo())
    session.redo();
  EXPECT_EQ(textOf(session), after);
}

// Fields the file format would refuse are refused, naming the element.
TEST(AddElement, RefusesFieldsTheFormatRefuses) {
  Session session;
  auto errorOf = [&](model::Element e) {
    return test::inputErrorOf([&] { session.execute(edit::addElement({}, std::move(e))); });
  };
  std::string m = errorOf(element("spring", ElementKind::C, {}, {{"K", 1.0}}));
  EXPECT_TRUE(test::contains(m, "element 'spring'"));
  EXPECT_TRUE(test::contains(m, "no property \"K\" (it has C, e, q0)"));
  EXPECT_TRUE(
      test::contains(errorOf(element("3x", ElementKind::C)), "\"3x\" is not an identifier"));
  EXPECT_TRUE(test::contains(errorOf(element("a.b", ElementKind::C)), "not an identifier"));
  EXPECT_TRUE(test::contains(errorOf(element("cell", ElementKind::Component)),
                             "element 'cell': a component instance needs \"ref\""));
  model::Element big = element("big", ElementKind::C);
  big.dim = 0;
  EXPECT_TRUE(test::contains(errorOf(big), "element 'big': \"dim\""));
  model::Element twice = element("f", ElementKind::Se, {}, {{"e", "u"}});
  twice.inputs = {"u", "u"};
  EXPECT_TRUE(test::contains(errorOf(twice), "element 'f': input \"u\" is named twice"));
  model::Element object = element("o", ElementKind::R, {}, {{"R", model::Value::object()}});
  EXPECT_TRUE(test::contains(errorOf(object), "element 'o': \"R\" must be a number"));
  EXPECT_EQ(session.historySize(), 0u);
}

// A property is set, changed and removed, each step undone exactly.
TEST(SetElementProperty, SetsChangesAndRemoves) {
  Session session(massSpringDamper());
  std::string text = expectUndoRedo(session, edit::setElementProperty({}, "spring", "q0", 0.5));
  EXPECT_NE(text.find("\"q0\": 0.5"), std::string::npos);
  expectUndoRedo(session, edit::setElementProperty({}, "spring", "C", "2/k"));
  EXPECT_EQ(session.document().findElement("spring")->properties.at("C"), "2/k");
  text = expectUndoRedo(session, edit::setElementProperty({}, "spring", "q0", nullptr));
  EXPECT_EQ(text.find("q0"), std::string::npos);
  EXPECT_EQ(session.undoText(), "Set q0 of 'spring'");

  std::string m = test::inputErrorOf(
      [&] { session.execute(edit::setElementProperty({}, "spring", "I", 1.0)); });
  EXPECT_TRUE(test::contains(m, "element 'spring': a C has no property \"I\""));
  m = test::inputErrorOf(
      [&] { session.execute(edit::setElementProperty({}, "nobody", "C", 1.0)); });
  EXPECT_TRUE(test::contains(m, "element 'nobody': no such element"));
}

// editElement replaces everything but the id and the kind.
TEST(EditElement, ReplacesAllButIdAndKind) {
  Session session(massSpringDamper());
  model::Element e = element("ignored", ElementKind::R, {5, 6}, {{"e", "u"}});
  e.label = "Se: u";
  e.inputs = {"u"};
  e.dim = 2;
  expectUndoRedo(session, edit::editElement({}, "force", e));
  const model::Element& force = *session.document().findElement("force");
  EXPECT_EQ(force.id, "force");
  EXPECT_EQ(force.kind, ElementKind::Se);
  EXPECT_EQ(force.label, "Se: u");
  EXPECT_EQ(force.dim, 2);
  EXPECT_EQ(force.inputs, std::vector<std::string>{"u"});
  EXPECT_EQ(force.position, (model::Point{5, 6}));
  EXPECT_EQ(force.properties.at("e"), "u");

  // The new fields are checked against the element's own kind.
  model::Element bad = element("", ElementKind::Se, {}, {{"R", 1.0}});
  EXPECT_TRUE(test::contains(
      test::inputErrorOf([&] { session.execute(edit::editElement({}, "force", bad)); }),
      "element 'force': a Se has no property \"R\""));
}

// Rotation adds clockwise degrees, kept in [0, 360); undo restores the old angles.
TEST(RotateElements, AddsDegreesAndWrapsAround) {
  Session session(massSpringDamper());
  const std::string before = textOf(session);
  expectUndoRedo(session, edit::rotateElements({}, {"mass", "spring"}, 90));
  EXPECT_EQ(session.document().findElement("mass")->rotation, 90.0);
  EXPECT_EQ(session.undoText(), "Rotate 2 elements");
  session.execute(edit::rotateElements({}, {"mass"}, -180));
  EXPECT_EQ(session.document().findElement("mass")->rotation, 270.0);
  session.execute(edit::rotateElements({}, {"mass"}, 90));
  session.execute(edit::rotateElements({}, {"spring"}, 270));
  EXPECT_EQ(textOf(session), before) << "a full turn writes no rotation";
  while (session.canUndo())
    session.undo();
  EXPECT_EQ(textOf(session), before);
}

}  // namespace
}  // namespace ergon::edit_test
