// Commands on elements: add, rotate, set a property, edit the fields.

#include <gtest/gtest.h>

#include <memory>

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
  EXPECT_TRUE(test::contains(m, "no property \"K\" (it has C, e, q0, q)"));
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

// Align and distribute: one command each, on the positions; the bend points of a bond whose
// two ends move alike go along; undo and redo give the documents back.
TEST(AlignElements, LinesUpAndSpacesPositions) {
  // a (0, 10), b (50, 40), c (20, 100), j (200, 0), d (190, 5); a bond a -> b bent at (25, 70).
  auto make = [] {
    auto session = std::make_unique<Session>();
    session->execute(edit::addElement({}, element("a", ElementKind::C, {0, 10})));
    session->execute(edit::addElement({}, element("b", ElementKind::I, {50, 40})));
    session->execute(edit::addElement({}, element("c", ElementKind::R, {20, 100})));
    session->execute(edit::addElement({}, element("j", ElementKind::OneJunction, {200, 0})));
    session->execute(edit::addElement({}, element("d", ElementKind::C, {190, 5})));
    model::Bond ab = bond("a", "b");
    ab.points = {{25, 70}};
    session->execute(edit::addBond({}, ab));
    return session;
  };
  auto align = [&](std::vector<std::string> ids, edit::Alignment alignment) {
    auto session = make();
    expectUndoRedo(*session, edit::alignElements({}, std::move(ids), alignment));
    return session;
  };
  auto at = [](const Session& s, const std::string& id) {
    return s.document().findElement(id)->position;
  };

  auto left = align({"a", "b", "c"}, edit::Alignment::Left);
  EXPECT_EQ(at(*left, "a").x, 0);
  EXPECT_EQ(at(*left, "b").x, 0);
  EXPECT_EQ(at(*left, "c").x, 0);
  EXPECT_EQ(at(*left, "b").y, 40);  // the other coordinate stays
  EXPECT_EQ(at(*left, "j").x, 200);
  // a stayed and b moved: the bend point of a -> b stays.
  EXPECT_EQ(left->document().bonds[0].points[0].x, 25);
  EXPECT_EQ(left->undoText(), "Align 3 elements");

  auto middle = align({"a", "b"}, edit::Alignment::Middle);
  EXPECT_EQ(at(*middle, "a").y, 25);
  EXPECT_EQ(at(*middle, "b").y, 25);
  EXPECT_EQ(at(*align({"a", "c"}, edit::Alignment::Right), "a").x, 20);
  EXPECT_EQ(at(*align({"b", "c"}, edit::Alignment::Bottom), "b").y, 100);
  EXPECT_EQ(at(*align({"b", "c"}, edit::Alignment::Top), "c").y, 40);
  EXPECT_EQ(at(*align({"a", "j"}, edit::Alignment::Centre), "a").x, 100);

  // Distributed: the outermost stay, the others evenly between them in their order.
  auto spread = align({"j", "a", "d", "b"}, edit::Alignment::DistributeHorizontally);
  EXPECT_EQ(at(*spread, "a").x, 0);
  EXPECT_NEAR(at(*spread, "b").x, 200.0 / 3, 1e-12);
  EXPECT_NEAR(at(*spread, "d").x, 400.0 / 3, 1e-12);
  EXPECT_EQ(at(*spread, "j").x, 200);
  EXPECT_EQ(spread->undoText(), "Distribute 4 elements");
  auto column = align({"a", "b", "c"}, edit::Alignment::DistributeVertically);
  EXPECT_EQ(at(*column, "a").y, 10);
  EXPECT_EQ(at(*column, "b").y, 55);
  EXPECT_EQ(at(*column, "c").y, 100);
}

// Moved alike (both ends of a bond aligned by the same amount), the bend points go along;
// too few elements are refused with a message, making no step.
TEST(AlignElements, BendPointsFollowAndTooFewAreRefused) {
  Session session;
  session.execute(edit::addElement({}, element("a", ElementKind::C, {0, 10})));
  session.execute(edit::addElement({}, element("b", ElementKind::I, {50, 10})));
  session.execute(edit::addElement({}, element("c", ElementKind::R, {20, 100})));
  model::Bond ab = bond("a", "b");
  ab.points = {{25, 40}};
  session.execute(edit::addBond({}, ab));
  session.execute(edit::alignElements({}, {"a", "b", "c"}, edit::Alignment::Bottom));
  EXPECT_EQ(session.document().bonds[0].points[0].y, 130);
  EXPECT_EQ(session.document().bonds[0].points[0].x, 25);

  const size_t steps = session.historySize();
  EXPECT_TRUE(test::contains(test::inputErrorOf([&] {
                               session.execute(
                                   edit::alignElements({}, {"a"}, edit::Alignment::Left));
                             }),
                             "align needs at least two elements"));
  EXPECT_TRUE(test::contains(
      test::inputErrorOf([&] {
        session.execute(edit::alignElements({}, {"a", "b"}, edit::Alignment::DistributeVertically));
      }),
      "distribute needs at least three elements"));
  EXPECT_TRUE(
      test::contains(test::inputErrorOf([&] {
                       session.execute(edit::alignElements({}, {"a", "zz"}, edit::Alignment::Left));
                     }),
                     "zz"));
  EXPECT_EQ(session.historySize(), steps);
}

}  // namespace
}  // namespace ergon::edit_test
