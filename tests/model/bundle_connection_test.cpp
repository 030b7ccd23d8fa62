// The checks of a connection between two bundles (model/bundle_connection.h), on a component
// written in the test: which way each member goes follows the rule of docs/file-format.md
// ("a bond from the side whose member is out to the side whose member is in, a signal from
// the side that gives it to the side that takes it; a bundle of the component itself is seen
// from inside"), and refusals name the element they are about.

#include "ergon/model/bundle_connection.h"

#include <gtest/gtest.h>

#include "ergon/model/bgm_file.h"

namespace ergon::model_test {
namespace {

using model::Component;
using model::ConnectionEnd;
using model::Endpoint;

// A mass (force in as a bond, position out as a signal), a spring (the other way round), a
// shaft of another bundle type and the component's own bundle "outer" (force in from outside,
// position out to it).
Component document() {
  return model::parseComponent(R"({"format": "ergon-bgm", "version": 1,
    "definitions": {
      "Mass": {"elements": [{"id": "flange", "kind": "bundle", "type": "flange", "members": [
          {"name": "f", "bond": 1, "direction": "in"}, {"name": "x", "signal": 1, "direction": "out"}]}]},
      "Spring": {"elements": [{"id": "end", "kind": "bundle", "type": "flange", "members": [
          {"name": "f", "bond": 1, "direction": "out"}, {"name": "x", "signal": 1, "direction": "in"}]}]},
      "Shaft": {"elements": [{"id": "end", "kind": "bundle", "type": "shaft", "members": [
          {"name": "f", "bond": 1, "direction": "out"}, {"name": "x", "signal": 1, "direction": "in"}]},
          {"id": "p", "kind": "port"}]}},
    "elements": [
      {"id": "outer", "kind": "bundle", "type": "flange", "members": [
          {"name": "f", "bond": 1, "direction": "in"}, {"name": "x", "signal": 1, "direction": "out"}]},
      {"id": "mass", "kind": "component", "ref": "#Mass"},
      {"id": "spring", "kind": "component", "ref": "#Spring"},
      {"id": "shaft", "kind": "component", "ref": "#Shaft"},
      {"id": "j", "kind": "1"}]})",
                               "/tmp/bundle-connection.bgm");
}

// The test's own resolution: "#Name" is a definition of the document.
const Component& componentOf(const Component& top, const model::Element& instance) {
  return *top.definitions.at(instance.properties.at("ref").get<std::string>().substr(1));
}

ConnectionEnd endOf(const Component& c, const std::string& element, const std::string& port) {
  return model::connectionEnd(
      c, Endpoint{element, port},
      [&](const model::Element& e) -> const Component& { return componentOf(c, e); });
}

// The element a refused end or pair names, and that its message contains `part`.
template <class F>
std::string refusal(F&& f, const std::string& part) {
  try {
    f();
  } catch (const model::ConnectionError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    return e.element();
  }
  ADD_FAILURE() << "not refused: " << part;
  return "(none)";
}

// Between two instances: the force from the spring (out) to the mass (in), the position from
// the mass (gives it) to the spring (takes it); either way round.
TEST(BundleConnection, MembersGoFromTheSideThatGives) {
  const Component c = document();
  const ConnectionEnd spring = endOf(c, "spring", "end"), mass = endOf(c, "mass", "flange");
  EXPECT_FALSE(spring.own);
  EXPECT_EQ(spring.member("f").text(), "spring.end.f");
  const auto joined = model::joinedMembers(spring, mass);
  ASSERT_EQ(joined.size(), 2u);
  EXPECT_EQ(joined[0].member->name, "f");
  EXPECT_TRUE(joined[0].fromA);
  EXPECT_EQ(joined[1].member->name, "x");
  EXPECT_FALSE(joined[1].fromA);
  const auto reversed = model::joinedMembers(mass, spring);
  EXPECT_FALSE(reversed[0].fromA);
  EXPECT_TRUE(reversed[1].fromA);
}

// The component's own bundle is seen from inside: its force comes in from outside, so inside
// it goes out of "outer" into the mass; the mass's position goes out through "outer".
TEST(BundleConnection, AnOwnBundleIsSeenFromInside) {
  const Component c = document();
  const ConnectionEnd outer = endOf(c, "outer", ""), mass = endOf(c, "mass", "flange");
  EXPECT_TRUE(outer.own);
  EXPECT_EQ(outer.member("x").text(), "outer.x");
  const auto joined = model::joinedMembers(outer, mass);
  ASSERT_EQ(joined.size(), 2u);
  EXPECT_TRUE(joined[0].fromA);   // f: outer -> mass.flange
  EXPECT_FALSE(joined[1].fromA);  // x: mass.flange -> outer
  // The spring's bundle has the directions of "outer" seen from outside: both would give x.
  const ConnectionEnd spring = endOf(c, "spring", "end");
  EXPECT_EQ(refusal([&] { model::joinedMembers(outer, spring); },
                    "member \"f\": power is positive into both outer and spring.end"),
            "");
}

// Ends that are no bundle name their element; pairs that do not fit name both ends.
TEST(BundleConnection, RefusalsNameWhatTheyAreAbout) {
  const Component c = document();
  EXPECT_EQ(
      refusal([&] { endOf(c, "mass", "nothing"); }, "component \"mass\" has no bundle \"nothing\""),
      "mass");
  EXPECT_EQ(refusal([&] { endOf(c, "shaft", "p"); },
                    "\"shaft.p\" is a power port, not a bundle; connect it with a bond"),
            "shaft");
  EXPECT_EQ(refusal([&] { endOf(c, "j", ""); },
                    "\"j\" is a 1-junction, not a bundle; connect it with a bond"),
            "j");
  EXPECT_EQ(refusal([&] { endOf(c, "outer", "f"); },
                    "a connection joins a whole bundle; write \"outer\", not a member"),
            "outer");
  EXPECT_EQ(refusal([&] { endOf(c, "mass", ""); }, "\"mass\" is a component; name one"), "mass");
  EXPECT_EQ(refusal([&] { endOf(c, "ghost", ""); }, "no element \"ghost\""), "");
  const ConnectionEnd shaft = endOf(c, "shaft", "end"), mass = endOf(c, "mass", "flange");
  EXPECT_EQ(refusal([&] { model::joinedMembers(mass, shaft); },
                    "mass.flange is a \"flange\" bundle and shaft.end a \"shaft\" bundle"),
            "");
}

}  // namespace
}  // namespace ergon::model_test
