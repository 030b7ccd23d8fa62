// The robot's top level reads like the paper's Fig. 2a (issue: structured connectors): at most
// 20 connections in all (frame connections, bonds and signal links), every body joined to its
// joints by frame connections only (no bond or signal link touches a body), and no link
// carrying one entry of a vector or matrix (the first round's robot had 27 links copying
// R11..R33).

#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <set>
#include <string>

#include "ergon/model/bgm_file.h"
#include "robot_helpers.h"

namespace ergon::robot_test {
namespace {

TEST(RobotDiagram, TopLevelReadsLikeThePapersFigure) {
  const model::Component robot = model::loadComponentFile(modelPath("robot-rrp/robot.bgm"));
  const std::size_t all = robot.connections.size() + robot.bonds.size() + robot.signals.size();
  EXPECT_LE(all, 20u);

  // The bodies: instances of the library's body component.
  std::set<std::string> bodies;
  for (const model::Element& e : robot.elements) {
    const auto ref = e.properties.find("ref");
    if (ref != e.properties.end() && ref->second.is_string() &&
        ref->second.get<std::string>() == "library:mechanics3d/body.bgm")
      bodies.insert(e.id);
  }
  ASSERT_EQ(bodies.size(), 3u);
  // Each body meets the chain through frame connections: at its frame a, and at b but for the
  // last link (the tip).
  std::map<std::string, int> frameEnds;
  for (const model::Connection& c : robot.connections)
    for (const model::Endpoint* end : {&c.from, &c.to})
      if (bodies.count(end->element) != 0) ++frameEnds[end->element];
  EXPECT_EQ(frameEnds["link1"], 2);
  EXPECT_EQ(frameEnds["link2"], 2);
  EXPECT_EQ(frameEnds["link3"], 1);
  for (const model::Bond& b : robot.bonds) {
    EXPECT_EQ(bodies.count(b.from.element) + bodies.count(b.to.element), 0u) << b.from.text();
  }
  // No link names an entry: no port `R12`-like, no indexed member.
  const std::regex entry(R"(^R[1-3][1-3]$|\[)");
  for (const model::SignalLink& s : robot.signals) {
    EXPECT_EQ(bodies.count(s.from.element) + bodies.count(s.to.element), 0u) << s.from.text();
    EXPECT_FALSE(std::regex_search(s.from.port, entry)) << s.from.text();
    EXPECT_FALSE(std::regex_search(s.to.port, entry)) << s.to.text();
  }
}

}  // namespace
}  // namespace ergon::robot_test
