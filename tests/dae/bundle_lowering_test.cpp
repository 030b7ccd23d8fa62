// Bundle ports and connections: one connection joins every member (bonds and signals of any
// shape) of two bundles. An oscillator built of two components joined by one connection runs
// as its analytic solution; type errors name both ends; files round-trip.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ergon/model/bgm_file.h"
#include "ergon/model/bundle.h"
#include "error_checks.h"
#include "test_models.h"

namespace ergon::dae::test {
namespace {

using ergon::test::contains;
using ergon::test::inputErrorOf;

// A mass with a bundle "flange" (the force on it comes in as a bond, its position goes out
// as a signal) and a spring with a bundle "end" (it gives the force -k x, from the position
// it takes in). One connection: m x'' = -k x, x(0) = x0, at rest: x = x0 cos(sqrt(k/m) t).
std::string oscillator(
    const std::string& connection = R"({"from": "spring.end", "to": "mass.flange"})",
    const std::string& springMembers =
        R"([{"name": "f", "bond": 1, "direction": "out"},
                               {"name": "x", "signal": 1, "direction": "in"}])") {
  return R"J(
    "parameters": [{"name": "m", "value": 2.0}, {"name": "k", "value": 8.0}, {"name": "x0", "value": 0.1}],
    "definitions": {
      "Mass": {
        "parameters": [{"name": "m", "value": 1.0}, {"name": "x0", "value": 0.0}],
        "elements": [{"id": "flange", "kind": "bundle", "type": "flange",
                      "members": [{"name": "f", "bond": 1, "direction": "in"},
                                  {"name": "x", "signal": 1, "direction": "out"}]},
                     {"id": "v", "kind": "1"}, {"id": "inertia", "kind": "I", "I": "m"},
                     {"id": "position", "kind": "integrator", "x0": "x0"}],
        "bonds": [{"from": "flange.f", "to": "v"}, {"from": "v", "to": "inertia"}],
        "signals": [{"from": "v.f", "to": "position"}, {"from": "position", "to": "flange.x"}]},
      "Spring": {
        "parameters": [{"name": "k", "value": 1.0}],
        "elements": [{"id": "end", "kind": "bundle", "type": "flange", "members": )J" +
         springMembers + R"J(},
                     {"id": "force", "kind": "Se", "inputs": ["x"], "e": "-k*x"}],
        "bonds": [{"from": "force", "to": "end.f"}],
        "signals": [{"from": "end.x", "to": "force.x"}]}},
    "elements": [{"id": "mass", "kind": "component", "ref": "#Mass", "set": {"m": "m", "x0": "x0"}},
                 {"id": "spring", "kind": "component", "ref": "#Spring", "set": {"k": "k"}},
                 {"id": "j", "kind": "0"}, {"id": "free", "kind": "Se", "e": 0.0}],
    "bonds": [{"from": "free", "to": "j"}, {"from": "j", "to": "free2"}],
    "connections": [)J" +
         connection + R"J(],
    "outputs": [{"name": "x", "expr": "mass.position"}, {"name": "xs", "expr": "mass.flange.x"}])J";
}

// The oscillator without the two spare elements used by the error cases.
std::string runnableOscillator() {
  std::string body = oscillator();
  const std::string spare = R"(,
                 {"id": "j", "kind": "0"}, {"id": "free", "kind": "Se", "e": 0.0}],
    "bonds": [{"from": "free", "to": "j"}, {"from": "j", "to": "free2"}],)";
  const size_t at = body.find(spare);
  EXPECT_NE(at, std::string::npos);
  body.replace(at, spare.size(), "],");
  return body;
}

TEST(Bundles, OneConnectionJoinsABondAndASignal) {
  const BuiltModel model = buildInline(runnableOscillator());
  const sim::SimulationResult result = runModel(model, 5.0, 0.1);
  expectCleanRun(result);
  const auto t = column(result.table, "t"), x = column(result.table, "x");
  const auto xs = column(result.table, "xs");
  ASSERT_EQ(t.size(), 51u);
  for (size_t i = 0; i < t.size(); ++i) {
    EXPECT_NEAR(x[i], 0.1 * std::cos(2.0 * t[i]), 1e-8);
    EXPECT_EQ(xs[i], x[i]);
  }
}

// A bond member that nothing connects to outside is free (a zero effort closes it): a second
// flange of the mass left open changes nothing.
TEST(Bundles, UnconnectedBondMembersAreFree) {
  std::string body = runnableOscillator();
  const std::string flange = R"({"id": "v", "kind": "1"})";
  body.replace(
      body.find(flange), flange.size(),
      R"({"id": "back", "kind": "bundle", "members": [{"name": "f", "bond": 1, "direction": "in"}]},
                  {"id": "v", "kind": "1"})");
  const std::string inner = R"({"from": "v", "to": "inertia"})";
  body.replace(body.find(inner), inner.size(), inner + R"(, {"from": "back.f", "to": "v"})");
  const BuiltModel model = buildInline(body);
  const sim::SimulationResult result = runModel(model, 5.0, 0.5);
  expectCleanRun(result);
  const auto t = column(result.table, "t"), x = column(result.table, "x");
  for (size_t i = 0; i < t.size(); ++i)
    EXPECT_NEAR(x[i], 0.1 * std::cos(2.0 * t[i]), 1e-8);
  const FlatModel flat = flattenModel(body);
  bool closed = false;
  for (const auto& e : flat.graph.elements)
    closed = closed || e.path == "mass.back.f.free";
  EXPECT_TRUE(closed);
}

// The connection is symmetric: written the other way round, the same bonds and links.
TEST(Bundles, EitherWayRound) {
  std::string body = runnableOscillator();
  const std::string written = R"({"from": "spring.end", "to": "mass.flange"})";
  body.replace(body.find(written), written.size(),
               R"({"from": "mass.flange", "to": "spring.end"})");
  const sim::SimulationResult result = runModel(buildInline(body), 5.0, 0.5);
  expectCleanRun(result);
  const auto t = column(result.table, "t"), x = column(result.table, "x");
  for (size_t i = 0; i < t.size(); ++i)
    EXPECT_NEAR(x[i], 0.1 * std::cos(2.0 * t[i]), 1e-8);
}

// Every way a connection or a bond can misuse a bundle gets a message naming both ends.
TEST(Bundles, TypeErrorsNameBothEnds) {
  auto errorFor = [](const std::string& body) { return inputErrorOf([&] { flattenModel(body); }); };
  EXPECT_TRUE(contains(errorFor(oscillator(R"({"from": "spring.end", "to": "j"})")),
                       "connection #1 (spring.end -> j): \"j\" is a 0-junction, not a bundle; "
                       "connect it with a bond"));
  EXPECT_TRUE(contains(errorFor(oscillator(R"({"from": "spring.end", "to": "mass.v"})")),
                       "\"mass.v\" is a 1-junction, not a bundle"));
  EXPECT_TRUE(contains(errorFor(oscillator(R"({"from": "spring.end", "to": "mass.nothing"})")),
                       "component \"mass\" has no bundle \"nothing\""));
  EXPECT_TRUE(contains(errorFor(oscillator(R"({"from": "spring.end", "to": "mass.flange"})",
                                           R"([{"name": "f", "bond": 3, "direction": "out"},
                              {"name": "x", "signal": 1, "direction": "in"}])")),
                       "member \"f\" is a 3-bond in spring.end and a 1-bond in mass.flange"));
  EXPECT_TRUE(contains(errorFor(oscillator(R"({"from": "spring.end", "to": "mass.flange"})",
                                           R"([{"name": "f", "bond": 1, "direction": "in"},
                              {"name": "x", "signal": 1, "direction": "in"}])")),
                       "member \"f\": power is positive into both spring.end and mass.flange"));
  EXPECT_TRUE(contains(errorFor(oscillator(R"({"from": "spring.end", "to": "mass.flange"})",
                                           R"([{"name": "f", "bond": 1, "direction": "out"},
                              {"name": "x", "signal": 1, "direction": "out"}])")),
                       "member \"x\": both spring.end and mass.flange give it"));
  EXPECT_TRUE(contains(errorFor(oscillator(R"({"from": "spring.end", "to": "mass.flange"})",
                                           R"([{"name": "f", "bond": 1, "direction": "out"}])")),
                       "member \"x\" of mass.flange is not in spring.end"));
  EXPECT_TRUE(contains(
      errorFor(oscillator(R"({"from": "spring.end", "to": "mass.flange"})",
                          R"([{"name": "f", "bond": 1, "direction": "out"},
                              {"name": "x", "signal": [1, 3], "direction": "in"}])")),
      "member \"x\" is a 1x3 matrix signal in spring.end and a scalar signal in mass.flange"));
  // A bond to a whole bundle.
  std::string body = oscillator();
  body.replace(body.find(R"({"from": "j", "to": "free2"})"), 28,
               R"({"from": "j", "to": "mass.flange"})");
  EXPECT_TRUE(contains(errorFor(body),
                       "bond #2 (j -> mass.flange): \"mass.flange\" is a bundle; "
                       "connect it to another bundle with a connection, or name "
                       "one of its members (f, x)"));
  // Types differ.
  body = runnableOscillator();
  body.replace(body.find(R"("type": "flange")"), 16, R"("type": "frame")");
  EXPECT_TRUE(contains(errorFor(body),
                       "spring.end is a \"flange\" bundle and mass.flange a \"frame\" bundle"));
}

// Malformed members are refused when the file is read, naming the element and the member.
TEST(Bundles, MalformedMembersAreRefusedOnLoad) {
  auto loadError = [](const std::string& members) {
    return inputErrorOf([&] {
      parseModel(R"("elements": [{"id": "a", "kind": "bundle", "members": )" + members + "}]");
    });
  };
  EXPECT_TRUE(contains(loadError(R"([{"name": "t", "bond": 3, "signal": 1, "direction": "in"}])"),
                       "element 'a': bundle member \"t\": give either \"bond\""));
  EXPECT_TRUE(contains(loadError(R"([{"name": "t", "bond": 0, "direction": "in"}])"),
                       "\"bond\" must be a size"));
  EXPECT_TRUE(contains(loadError(R"([{"name": "t", "bond": 1, "direction": "up"}])"),
                       "\"direction\" must be \"in\" or \"out\""));
  EXPECT_TRUE(contains(loadError(R"([{"name": "t", "bond": 1, "direction": "in"},
                                     {"name": "t", "signal": 1, "direction": "in"}])"),
                       "bundle member \"t\": the name is used twice"));
  EXPECT_TRUE(contains(loadError("[]"), "a bundle needs \"members\""));
}

// A model with bundles and connections saves in canonical form and reads back to the same
// bytes.
TEST(Bundles, FilesRoundTrip) {
  const model::Component c = parseModel(runnableOscillator());
  const std::string once = model::serializeComponent(c);
  const std::string twice = model::serializeComponent(model::parseComponent(once, "/tmp/x.bgm"));
  EXPECT_EQ(once, twice);
  EXPECT_NE(once.find("\"connections\""), std::string::npos);
  const auto members = model::bundleMembers(*c.definitions.at("Mass")->findElement("flange"));
  ASSERT_EQ(members.size(), 2u);
  EXPECT_TRUE(members[0].isBond && members[0].in);
  EXPECT_FALSE(members[1].isBond || members[1].in);
}

}  // namespace
}  // namespace ergon::dae::test
