// Names inside expressions: token-aware renaming and collection.

#include "../../libs/edit/src/expression_names.h"

#include <gtest/gtest.h>

namespace ergon::edit {
namespace {

TEST(ExpressionNames, RenamesLeadingNamesOnly) {
  EXPECT_EQ(renameReferences("m.p + mm.p + a.m.p + m", "m", "mass"),
            "mass.p + mm.p + a.m.p + mass");
  EXPECT_EQ(renameReferences("e.f*1e3 + 2.e1 + exp(e)", "e", "x"), "x.f*1e3 + 2.e1 + exp(x)");
  EXPECT_EQ(renameReferences("m(1) + m", "m", "n"), "m(1) + n");
  auto parameter = [](const std::string& n) { return n == "k"; };
  EXPECT_EQ(renameReferences("k.q*k", "k", "spring", parameter), "spring.q*k");
  EXPECT_EQ(renameReferences("", "k", "x"), "");
  model::Value matrix = model::Value::array({model::Value::array({"a", 1.0}), "a.b"});
  EXPECT_EQ(renameValueReferences(matrix, "a", "z").dump(), R"([["z",1.0],"z.b"])");
}

TEST(ExpressionNames, RenamesDottedNames) {
  EXPECT_EQ(renameReferences("cell.spring.q + cell.springs.q + a.cell.spring.q + cell.spring",
                             "cell.spring", "cell.wall.spring"),
            "cell.wall.spring.q + cell.springs.q + a.cell.spring.q + cell.wall.spring");
}

TEST(ExpressionNames, CollectsHeadsOfNamesButNotFunctions) {
  std::set<std::string> names;
  collectNames(model::Value::array({"sin(w*t) + 1/k", "spring.q^2", 3.0}), names);
  EXPECT_EQ(names, (std::set<std::string>{"k", "spring", "t", "w"}));
}

TEST(ExpressionNames, ParametersUsedIncludeThoseTheyUse) {
  model::Component c;
  c.parameters = {
      {"a", 1.0, "", ""}, {"b", "2*a", "", ""}, {"c", "b + 1", "", ""}, {"d", 4.0, "", ""}};
  model::Element e;
  e.id = "x";
  e.kind = model::ElementKind::C;
  e.properties["C"] = "1/c";
  auto used = parametersUsedBy(c, {e});
  ASSERT_EQ(used.size(), 3u);
  EXPECT_EQ(used[0].name, "a");
  EXPECT_EQ(used[2].name, "c");
}

}  // namespace
}  // namespace ergon::edit
