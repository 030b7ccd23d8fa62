// Bonds and signal links: adding with checks, reversing, bend points.

#include <gtest/gtest.h>

#include "edit_test_util.h"
#include "error_checks.h"

namespace ergon::edit_test {
namespace {

using edit::Session;
using model::ElementKind;

// A document with one element of each port shape.
model::Component shapes() {
  model::Component c;
  c.elements = {element("j", ElementKind::OneJunction),
                element("k", ElementKind::ZeroJunction),
                element("c", ElementKind::C, {}, {{"C", 1.0}}),
                element("tf", ElementKind::TF, {}, {{"m", 2.0}}),
                element("g", ElementKind::Gain, {}, {{"k", 1.0}}),
                element("cell", ElementKind::Component, {}, {{"ref", "#Cell"}}),
                element("port", ElementKind::PowerPort)};
  return c;
}

// Valid bonds are added and undone; junctions take any number.
TEST(AddBond, AddsValidBonds) {
  Session session(shapes());
  expectUndoRedo(session, edit::addBond({}, bond("j", "c")));
  expectUndoRedo(session, edit::addBond({}, bond("j", "tf.p1")));
  expectUndoRedo(session, edit::addBond({}, bond("tf.p2", "k")));
  expectUndoRedo(session, edit::addBond({}, bond("k", "cell.left")));
  expectUndoRedo(session, edit::addBond({}, bond("port", "j")));
  EXPECT_EQ(session.document().bonds.size(), 5u);
  EXPECT_EQ(session.document().bonds[3].to.text(), "cell.left");
}

// Each refused bond names the element at fault and leaves the document as it was.
TEST(AddBond, RefusesBondsTheModelCannotHave) {
  Session session(shapes());
  session.execute(edit::addBond({}, bond("j", "c")));
  session.execute(edit::addBond({}, bond("j", "tf.p1")));
  session.execute(edit::addBond({}, bond("k", "cell.left")));
  session.execute(edit::addBond({}, bond("port", "j")));
  const std::string before = textOf(session);
  auto errorOf = [&](const std::string& from, const std::string& to) {
    return test::inputErrorOf([&] { session.execute(edit::addBond({}, bond(from, to))); });
  };
  EXPECT_TRUE(
      test::contains(errorOf("j", "ghost"), "element 'ghost': bond j -> ghost: no such element"));
  EXPECT_TRUE(
      test::contains(errorOf("k", "c"), "element 'c': port p already has a bond (bond j -> c)"));
  EXPECT_TRUE(test::contains(errorOf("k", "c.p"), "element 'c': port p already has a bond"));
  EXPECT_TRUE(test::contains(errorOf("k", "tf"),
                             "element 'tf': bond k -> tf: TF has ports p1, p2; name one"));
  EXPECT_TRUE(test::contains(errorOf("k", "tf.p3"), "TF has ports p1, p2, not \"p3\""));
  EXPECT_TRUE(test::contains(errorOf("k", "tf.p1"), "element 'tf': port p1 already has a bond"));
  EXPECT_TRUE(test::contains(errorOf("k", "j.x"),
                             "element 'j': bond k -> j.x: the ports of a 1 have no names"));
  EXPECT_TRUE(test::contains(errorOf("k", "g"),
                             "element 'g': bond k -> g: a gain block has no power port"));
  EXPECT_TRUE(test::contains(errorOf("k", "cell"),
                             "element 'cell': bond k -> cell: name the instance's power port"));
  EXPECT_TRUE(
      test::contains(errorOf("j", "cell.left"), "element 'cell': port left already has a bond"));
  EXPECT_TRUE(test::contains(errorOf("k", "port"), "element 'port': the port already has a bond"));
  EXPECT_TRUE(
      test::contains(errorOf("k", "k"), "element 'k': bond k -> k connects the element to itself"));
  EXPECT_EQ(textOf(session), before);
  EXPECT_EQ(session.historySize(), 4u);
}

// Reversing swaps the ends and the order of the bend points; twice is the original.
TEST(ReverseBond, SwapsEndsAndBendPoints) {
  model::Component c = massSpringDamper();
  c.bonds[1].points = {{1, 2}, {3, 4}};
  Session session(c);
  const std::string before = textOf(session);
  expectUndoRedo(session, edit::reverseBond({}, 1));
  EXPECT_EQ(session.document().bonds[1].from.text(), "mass");
  EXPECT_EQ(session.document().bonds[1].to.text(), "v");
  EXPECT_EQ(session.document().bonds[1].points[0], (model::Point{3, 4}));
  session.execute(edit::reverseBond({}, 1));
  EXPECT_EQ(textOf(session), before);
  EXPECT_TRUE(test::contains(test::inputErrorOf([&] { session.execute(edit::reverseBond({}, 4)); }),
                             "there is no bond #5"));
}

// Bend points of bonds and links are set and restored.
TEST(SetPoints, SetsBendPointsOfBondsAndLinks) {
  Session session(model::loadComponentFile(modelPath("examples/signal-blocks.bgm")));
  std::string text = expectUndoRedo(session, edit::setBondPoints({}, 0, {{10, 20}, {30.5, 40}}));
  EXPECT_NE(text.find("[30.5, 40.0]"), std::string::npos);
  expectUndoRedo(session, edit::setSignalPoints({}, 2, {{1, 1}}));
  EXPECT_EQ(session.document().signals[2].points.size(), 1u);
  expectUndoRedo(session, edit::setBondPoints({}, 0, {}));
  EXPECT_TRUE(session.document().bonds[0].points.empty());
  EXPECT_TRUE(test::contains(
      test::inputErrorOf([&] { session.execute(edit::setSignalPoints({}, -1, {})); }),
      "there is no signal link #0"));
}

// Signal links go to real inputs, one link per input.
TEST(AddSignal, ChecksTheDestinationInput) {
  model::Component c = model::loadComponentFile(modelPath("examples/signal-blocks.bgm"));
  c.elements.push_back(element("g2", ElementKind::Gain, {}, {{"k", 2.0}}));
  c.elements.push_back(element("s3", ElementKind::Sum, {}, {{"signs", "++"}}));
  Session session(c);
  expectUndoRedo(session, edit::addSignal({}, signal("mass.p", "g2")));
  expectUndoRedo(session, edit::addSignal({}, signal("g2", "s3.in2")));
  auto errorOf = [&](const std::string& from, const std::string& to) {
    return test::inputErrorOf([&] { session.execute(edit::addSignal({}, signal(from, to))); });
  };
  EXPECT_TRUE(test::contains(
      errorOf("wave", "g2.in"),
      "element 'g2': signal wave -> g2.in: input \"in\" already has a signal (from mass.p)"));
  EXPECT_TRUE(
      test::contains(errorOf("wave", "s3.in3"),
                     "element 's3': signal wave -> s3.in3: \"in3\" is not an input of sum 's3'"));
  EXPECT_TRUE(test::contains(errorOf("wave", "force.v"), "\"v\" is not an input of Se 'force'"));
  EXPECT_TRUE(test::contains(errorOf("wave", "mass"), "\"mass\" is not an input of I 'mass'"));
  EXPECT_TRUE(test::contains(errorOf("ghost", "s3.in1"),
                             "element 'ghost': signal ghost -> s3.in1: no such element"));
  EXPECT_TRUE(test::contains(errorOf("wave", "net.drive"), "input \"drive\" already has a signal"));
  EXPECT_EQ(session.historySize(), 2u);
}

}  // namespace
}  // namespace ergon::edit_test
