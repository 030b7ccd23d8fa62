// Unknowns' names made from their parts: the written form of docs/file-format.md and of the
// equation listing ("path.variable", "path.variable[k]", "der(...)", "der2(...)"), the
// element path, and the table storing each path and variable once.

#include <gtest/gtest.h>

#include <string>

#include "ergon/dae/equation_system.h"
#include "ergon/dae/unknown_names.h"

namespace ergon::dae::test {
namespace {

// Scalars, vector entries, an empty path and derivatives, each against its written form.
TEST(UnknownNames, NamesAreWrittenFromTheirParts) {
  UnknownNames names;
  Unknown q = names.unknown("cell1.spring", "q");
  Unknown p2 = names.unknown("link2.body.Irot", "p", 2);
  Unknown x = names.unknown("", "x");
  EXPECT_EQ(names.name(q), "cell1.spring.q");
  EXPECT_EQ(names.name(p2), "link2.body.Irot.p[2]");
  EXPECT_EQ(names.name(x), "x");
  EXPECT_EQ(std::string(names.element(p2)), "link2.body.Irot");
  EXPECT_EQ(std::string(names.element(x)), "");
  p2.order = 1;
  EXPECT_EQ(names.name(p2), "der(link2.body.Irot.p[2])");
  q.order = 3;
  EXPECT_EQ(names.name(q), "der3(cell1.spring.q)");
}

// A path repeated by the next unknown is one entry; variables are entered once however
// often they recur; every unknown keeps its own path when paths alternate.
TEST(UnknownNames, PathsAndVariablesAreStoredOnce) {
  EquationSystem s;
  s.addUnknown("a.b", "e", UnknownRole::Effort);
  s.addUnknown("a.b", "f", UnknownRole::Flow);
  s.addUnknown("c", "e", UnknownRole::Effort, 1.5, true, 3);
  s.addUnknown("a.b", "f", UnknownRole::Flow);
  EXPECT_EQ(s.names->pathCount(), 3u);
  EXPECT_EQ(s.unknowns[0].variable, s.unknowns[2].variable);
  EXPECT_EQ(s.unknowns[0].element, s.unknowns[1].element);
  EXPECT_EQ(s.nameOf(0), "a.b.e");
  EXPECT_EQ(s.nameOf(1), "a.b.f");
  EXPECT_EQ(s.nameOf(2), "c.e[3]");
  EXPECT_EQ(s.nameOf(3), "a.b.f");
  EXPECT_EQ(std::string(s.unknownElement(2)), "c");
  EXPECT_EQ(s.unknowns[2].start, 1.5);
  EXPECT_TRUE(s.unknowns[2].fixedStart);
  EXPECT_EQ(s.unknowns[2].role, UnknownRole::Effort);
}

}  // namespace
}  // namespace ergon::dae::test
