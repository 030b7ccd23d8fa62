// Connections between bundles added by the editor's command: the robot's six frame
// connections, made one by one on the shipped model stripped of them, give the shipped file
// back; every refusal names both ends and leaves the document as it was.

#include <gtest/gtest.h>

#include "edit_test_util.h"
#include "error_checks.h"

namespace ergon::edit_test {
namespace {

using edit::Session;

// The shipped robot, its library, and the robot without its connections.
const std::string kRobot = modelPath("robot-rrp/robot.bgm");
edit::InstanceResolver robotResolver() {
  return edit::libraryResolver(kRobot, {modelPath("library")});
}
model::Component robotWithoutConnections() {
  model::Component c = model::loadComponentFile(kRobot);
  c.connections.clear();
  return c;
}

model::Connection connection(const std::string& from, const std::string& to) {
  return {endpoint(from), endpoint(to), {}};
}

// Each connection of the shipped robot is one undo step; together they give the file back.
TEST(AddConnection, RebuildsTheRobotsFrames) {
  const model::Component shipped = model::loadComponentFile(kRobot);
  ASSERT_EQ(shipped.connections.size(), 6u);
  Session session(robotWithoutConnections(), kRobot);
  for (const model::Connection& k : shipped.connections) {
    expectUndoRedo(session, edit::addConnection({}, k, robotResolver()));
  }
  EXPECT_EQ(session.historySize(), 6u);
  EXPECT_EQ(textOf(session), model::serializeComponent(shipped));
  // Written the other way round, a connection is accepted too (which end is "from" does not
  // matter).
  Session reversed(robotWithoutConnections(), kRobot);
  expectUndoRedo(reversed,
                 edit::addConnection({}, connection("joint1.a", "base.frame"), robotResolver()));
}

// A connection's bend points are set in one step; a connection that is not there is named.
TEST(AddConnection, BendPoints) {
  Session session(model::loadComponentFile(kRobot), kRobot);
  const std::string after =
      expectUndoRedo(session, edit::setConnectionPoints({}, 1, {{200.0, 40.0}, {220.0, 40.0}}));
  EXPECT_EQ(session.document().connections[1].points.size(), 2u);
  EXPECT_EQ(session.document().connections[1].points[1].x, 220.0);
  EXPECT_TRUE(test::contains(
      test::inputErrorOf([&] { session.execute(edit::setConnectionPoints({}, 8, {})); }),
      "there is no connection #9"));
  EXPECT_EQ(textOf(session), after);
}

// Type, member and direction errors are the build's, naming both ends; a second connection
// on a frame and ends that are not bundles are refused too. Nothing changes on a refusal.
TEST(AddConnection, RefusesWhatTheBuildRefuses) {
  Session session(robotWithoutConnections(), kRobot);
  session.execute(edit::addConnection({}, connection("base.frame", "joint1.a"), robotResolver()));
  const std::string before = textOf(session);
  const size_t history = session.historySize();
  auto errorOf = [&](const std::string& from, const std::string& to) {
    return test::inputErrorOf(
        [&] { session.execute(edit::addConnection({}, connection(from, to), robotResolver())); });
  };
  // Two sides that both give the pose, and two that both take it.
  EXPECT_TRUE(test::contains(errorOf("link1.b", "joint2.b"),
                             "connection link1.b -> joint2.b: member \"x\": both link1.b and "
                             "joint2.b give it"));
  EXPECT_TRUE(test::contains(errorOf("joint2.a", "link2.a"),
                             "connection joint2.a -> link2.a: member \"x\": both joint2.a and "
                             "link2.a take it in"));
  // Power positive into both bodies.
  EXPECT_TRUE(test::contains(errorOf("link1.a", "link2.b"),
                             "member \"v\": power is positive into both link1.a and link2.b"));
  // A power port and a plain element are not bundles.
  EXPECT_TRUE(test::contains(errorOf("joint1.drive", "link1.a"),
                             "element 'joint1': connection joint1.drive -> link1.a: "
                             "\"joint1.drive\" is a power port, not a bundle; connect it with "
                             "a bond"));
  EXPECT_TRUE(test::contains(errorOf("link1.a", "drive1"),
                             "\"drive1\" is a Sf, not a bundle; connect it with a bond"));
  EXPECT_TRUE(test::contains(errorOf("link1.a", "link2.nothing"),
                             "component \"link2\" has no bundle \"nothing\""));
  // A frame takes one connection.
  EXPECT_TRUE(test::contains(errorOf("joint1.a", "link2.b"),
                             "joint1.a is connected already (connection base.frame -> joint1.a)"));
  EXPECT_TRUE(test::contains(errorOf("link1.a", "link1.a"), "both ends are the same bundle"));
  EXPECT_EQ(textOf(session), before);
  EXPECT_EQ(session.historySize(), history);
}

// Bundles of different types are not connected, and an instance that does not resolve is named.
TEST(AddConnection, RefusesOtherTypesAndUnresolvedInstances) {
  model::Component c = robotWithoutConnections();
  auto flange = std::make_shared<model::Component>();
  model::Element end = element("end", model::ElementKind::Bundle);
  end.properties["type"] = "flange";
  end.properties["members"] = model::Value::parse(
      R"([{"name": "v", "bond": 3, "direction": "out"}, {"name": "w", "bond": 3, "direction": "out"},
          {"name": "x", "signal": 3, "direction": "in"}, {"name": "R", "signal": [3, 3], "direction": "in"}])");
  flange->elements.push_back(end);
  c.definitions["Flange"] = flange;
  c.elements.push_back(element("shaft", model::ElementKind::Component, {}, {{"ref", "#Flange"}}));
  c.elements.push_back(element("ghost", model::ElementKind::Component, {}, {{"ref", "#Nowhere"}}));
  Session session(c, kRobot);
  auto errorOf = [&](const std::string& from, const std::string& to) {
    return test::inputErrorOf(
        [&] { session.execute(edit::addConnection({}, connection(from, to), robotResolver())); });
  };
  EXPECT_TRUE(test::contains(errorOf("link1.b", "shaft.end"),
                             "link1.b is a \"frame\" bundle and shaft.end a \"flange\" bundle"));
  EXPECT_TRUE(test::contains(errorOf("link1.b", "ghost.a"),
                             "element 'ghost': connection link1.b -> ghost.a: "));
  EXPECT_TRUE(test::contains(errorOf("link1.b", "ghost.a"), "Nowhere"));
  EXPECT_EQ(session.historySize(), 0u);
}

}  // namespace
}  // namespace ergon::edit_test
