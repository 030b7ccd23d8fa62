// Hostile input to the build (flattening): chains of 100000 parameters, components nested
// past the limit, and parameters that are not finite. Each builds or fails with an
// InputError naming the file, the component, the parameter and its expression; messages quote
// at most about 200 characters of an expression.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ergon/base/error.h"
#include "ergon/dae/model_build.h"
#include "ergon/model/bgm_file.h"
#include "model_test_util.h"

namespace ergon {
namespace {

using model_test::expectInputError;
using model_test::TempDir;
using model_test::writeText;

// The file name the in-memory documents pretend to come from.
const std::string kFakePath = "/tmp/ergon-build-limits-fake/model.bgm";

// A document from the given top-level fields (JSON text without the braces).
std::string doc(const std::string& body) {
  return R"({"format": "ergon-bgm", "version": 1, )" + body + "}";
}

// Parses `text` as if from kFakePath and builds it.
dae::BuiltModel build(const std::string& text, const dae::BuildOptions& options = {}) {
  model::Component c = model::parseComponent(text, kFakePath);
  return dae::buildModel(c, kFakePath, options);
}

// An effort source driving a resistor: the smallest model, its source set to `e`.
std::string sourceAndResistor(const std::string& e) {
  return R"("elements": [{"id": "s", "kind": "Se", "e": )" + e +
         R"(}, {"id": "r", "kind": "R", "R": 1}], "bonds": [{"from": "s", "to": "r"}])";
}

// Parameters p0 .. p(n-1), each one more than the one it refers to; `next` names the
// parameter that p(k) refers to (-1: none, p(k) = 1).
template <class Next>
std::string parameterChain(int n, Next next) {
  std::string ps = R"("parameters": [)";
  for (int k = 0; k < n; ++k) {
    const int to = next(k);
    ps += (k ? ", " : "") + std::string(R"({"name": "p)") + std::to_string(k) + R"(", "value": )" +
          (to < 0 ? std::string("1") : "\"p" + std::to_string(to) + " + 1\"") + "}";
  }
  return ps + "]";
}

constexpr int kChain = 100000;

// ---------------------------------------------------------------------------------------
// Chains of parameters
// ---------------------------------------------------------------------------------------

// 100000 parameters, each defined by the one before it: evaluated in dependency order
// (without recursion), whichever order the file lists them in.
TEST(BuildLimits, LongParameterChainsAreEvaluated) {
  // In file order: p(k) = p(k-1) + 1, p0 = 1.
  dae::BuiltModel forward =
      build(doc(parameterChain(kChain, [](int k) { return k - 1; }) + ", " +
                sourceAndResistor("\"p" + std::to_string(kChain - 1) + "\"")));
  EXPECT_EQ(forward.flat.parameters.at("p" + std::to_string(kChain - 1)), kChain);
  // Against file order: p(k) = p(k+1) + 1, the last one 1; p0 is evaluated first and needs
  // every other one.
  dae::BuiltModel backward =
      build(doc(parameterChain(kChain, [](int k) { return k + 1 < kChain ? k + 1 : -1; }) + ", " +
                sourceAndResistor("\"p0\"")));
  EXPECT_EQ(backward.flat.parameters.at("p0"), kChain);
  EXPECT_EQ(backward.flat.parameters.at("p50000"), kChain - 50000);
}

// A cycle closed at the end of a 100000-long chain is found and named.
TEST(BuildLimits, CycleThroughALongChainIsNamed) {
  const std::string text =
      doc(parameterChain(kChain, [](int k) { return k == 0 ? kChain - 1 : k - 1; }) + ", " +
          sourceAndResistor("\"p0\""));
  expectInputError([&] { build(text); },
                   {kFakePath, "parameter \"p0\" is defined in terms of itself"});
}

// A chain through "set" overrides of nested instances: each level sets its child's k from
// its own; the deepest value counts the levels.
TEST(BuildLimits, ChainThroughNestedOverrides) {
  const int depth = 60;
  std::string inner =
      R"({"parameters": [{"name": "k", "value": 0}], "elements": [{"id": "s", "kind": "Se", "e": "k"},
      {"id": "r", "kind": "R", "R": 1}], "bonds": [{"from": "s", "to": "r"}]})";
  for (int level = 0; level < depth; ++level)
    inner =
        R"({"parameters": [{"name": "k", "value": 0}], "elements": [{"id": "c", "kind": "component", "ref": "#D",
        "set": {"k": "k + 1"}}], "definitions": {"D": )" +
        inner + "}}";
  const std::string text = R"({"format": "ergon-bgm", "version": 1, )" + inner.substr(1);
  dae::BuiltModel b = build(text);
  std::string path;
  for (int level = 0; level < depth; ++level)
    path += "c.";
  EXPECT_EQ(b.flat.parameters.at(path + "k"), depth);
}

// ---------------------------------------------------------------------------------------
// Nesting of components
// ---------------------------------------------------------------------------------------

// Instances nest at most 64 deep: a chain of files, each using the next, is refused at the
// 65th level with the file and the instance path, and so is a chain of 100000 definitions; a
// file that uses itself is refused at once.
TEST(BuildLimits, ComponentsNestAtMost64Deep) {
  TempDir dir;
  const int files = 100;
  for (int k = 0; k < files; ++k) {
    const std::string next = k + 1 < files ? R"({"id": "c", "kind": "component", "ref": "f)" +
                                                 std::to_string(k + 1) + R"(.bgm"}, )"
                                           : "";
    writeText(dir.file("f" + std::to_string(k) + ".bgm"),
              doc(R"("elements": [)" + next + R"({"id": "j", "kind": "0"}])"));
  }
  std::string path = "c";
  for (int level = 1; level < 65; ++level)
    path += ".c";
  const std::string message =
      expectInputError([&] { dae::buildModel(dir.file("f0.bgm")); },
                       {dir.file("f65.bgm"), "components nested more than 64 deep"});
  EXPECT_NE(message.find(path.substr(path.size() - 50)), std::string::npos) << message;
  // 100000 definitions side by side, each using the next (a #Name sees its siblings).
  std::string definitions;
  for (int k = 0; k < kChain; ++k)
    definitions +=
        (k ? ", " : "") + std::string("\"D") + std::to_string(k) + R"(": {"elements": [)" +
        (k + 1 < kChain
             ? R"({"id": "c", "kind": "component", "ref": "#D)" + std::to_string(k + 1) + "\"}, "
             : std::string()) +
        R"({"id": "j", "kind": "0"}]})";
  const std::string chained =
      doc(R"("elements": [{"id": "c", "kind": "component", "ref": "#D0"}], "definitions": {)" +
          definitions + "}");
  expectInputError([&] { build(chained); }, {kFakePath, "components nested more than 64 deep"});
  writeText(dir.file("self.bgm"),
            doc(R"("elements": [{"id": "c", "kind": "component", "ref": "self.bgm"}])"));
  expectInputError([&] { dae::buildModel(dir.file("self.bgm")); },
                   {"element 'c'", "contains itself"});
}

// ---------------------------------------------------------------------------------------
// Parameters that are not finite
// ---------------------------------------------------------------------------------------

// 0/0, 1/0, an overflow and sqrt(-1): each refused naming the file, the parameter and its
// expression, whether or not anything uses the parameter.
TEST(BuildLimits, NonFiniteParametersAreRefused) {
  const struct {
    const char* text;
    const char* value;
  } cases[] = {{"0/0", "NaN"},
               {"1/0", "+inf"},
               {"1e308*10", "+inf"},
               {"sqrt(-1)", "NaN"},
               {"-exp(1000)", "-inf"}};
  for (const auto& c : cases) {
    const std::string text = doc(R"("parameters": [{"name": "k", "value": ")" +
                                 std::string(c.text) + R"("}], )" + sourceAndResistor("1"));
    expectInputError([&] { build(text); }, {kFakePath + ": parameter \"k\" = \"" + c.text +
                                            "\" is not finite (" + c.value + ")"});
  }
  // Through another parameter: the first one that is not finite is named.
  expectInputError(
      [&] {
        build(doc(
            R"("parameters": [{"name": "a", "value": 0}, {"name": "b", "value": "1/a"}, {"name": "c", "value": "b + 1"}], )" +
            sourceAndResistor("\"c\"")));
      },
      {"parameter \"b\" = \"1/a\" is not finite (+inf)"});
}

// Vector and matrix entries name their place.
TEST(BuildLimits, NonFiniteEntriesNameTheirPlace) {
  expectInputError(
      [&] {
        build(doc(R"J("parameters": [{"name": "v", "value": [1, "2", "log(0)"]}], )J" +
                  sourceAndResistor("1")));
      },
      {"parameter \"v\" entry 3 = \"log(0)\" is not finite (-inf)"});
  expectInputError(
      [&] {
        build(doc(R"("parameters": [{"name": "M", "value": [[1, 0], ["0/0", 1]]}], )" +
                  sourceAndResistor("1")));
      },
      {"parameter \"M\" row 2, column 1 = \"0/0\" is not finite (NaN)"});
}

// In an instance: its own parameter names the component path; a "set" override names the
// instance in its parent; a numeric override (--set) names the parameter.
TEST(BuildLimits, NonFiniteParametersOfInstances) {
  auto model = [](const std::string& set, const std::string& own) {
    return doc(
        R"("parameters": [{"name": "z", "value": 0}], "elements": [{"id": "s", "kind": "Se", "e": 1},
        {"id": "cell", "kind": "component", "ref": "#R")" +
        set + R"(}], "bonds": [{"from": "s", "to": "cell.p"}],
        "definitions": {"R": {"parameters": [{"name": "r", "value": )" +
        own + R"(}],
          "elements": [{"id": "p", "kind": "port"}, {"id": "res", "kind": "R", "R": "r"}],
          "bonds": [{"from": "p", "to": "res"}]}})");
  };
  EXPECT_NO_THROW(build(model("", "2")));
  expectInputError(
      [&] { build(model("", "\"2/0\"")); },
      {kFakePath + ": component 'cell': parameter \"r\" = \"2/0\" is not finite (+inf)"});
  expectInputError([&] { build(model(R"(, "set": {"r": "1/z"})", "2")); },
                   {kFakePath + ": element 'cell': set \"r\" = \"1/z\" is not finite (+inf)"});
  dae::BuildOptions options;
  options.overrides["cell.r"] = INFINITY;
  expectInputError([&] { build(model("", "2"), options); },
                   {kFakePath + ": component 'cell': --set cell.r: +inf is not finite"});
  options.overrides["cell.r"] = NAN;
  expectInputError([&] { build(model("", "2"), options); }, {"--set cell.r: NaN is not finite"});
}

// Element values and start values that fold to a constant must be finite too.
TEST(BuildLimits, NonFiniteConstantValuesAreRefused) {
  expectInputError([&] { build(doc(sourceAndResistor("\"1/0\""))); },
                   {kFakePath + ": element 's': e = \"1/0\" is not finite (+inf)"});
  expectInputError(
      [&] {
        build(doc(
            R"("elements": [{"id": "s", "kind": "Se", "e": 1}, {"id": "c", "kind": "C", "C": 1, "q0": "0/0"}],
        "bonds": [{"from": "s", "to": "c"}])"));
      },
      {"element 'c': q0 = \"0/0\" is not finite (NaN)"});
}

// ---------------------------------------------------------------------------------------
// Long expressions in messages
// ---------------------------------------------------------------------------------------

// A nesting error deep inside a 500 KB expression quotes about 200 characters around the
// place, with its position.
TEST(BuildLimits, MessagesQuoteAWindowOfTheExpression) {
  // 100 groups of 1000 terms: 300 KB of text, a tree 1100 deep (within the parser's limit).
  std::string group = "(k1";
  for (int k = 1; k < 1000; ++k)
    group += "+k1";
  group += ")";
  std::string sum;
  for (int k = 0; k < 100; ++k)
    sum += group + "+";
  const std::string expression = sum + std::string(300, '(') + "1" + std::string(300, ')');
  const std::string text =
      doc(R"("parameters": [{"name": "k1", "value": 1}, {"name": "k", "value": ")" + expression +
          R"("}], )" + sourceAndResistor("1"));
  // The 200th parenthesis goes one level too deep: the error is just inside it.
  const int position = static_cast<int>(sum.size()) + 200;
  const std::string message = expectInputError(
      [&] { build(text); },
      {kFakePath + ": parameter \"k\" \"...",
       "...\": at character " + std::to_string(position + 1) + ": expression nested too deeply"});
  EXPECT_LT(message.size(), 400u);
  // The window is the 200 characters centred on the position: parentheses only.
  EXPECT_NE(message.find("\"..." + std::string(200, '(') + "...\""), std::string::npos) << message;
  // A long expression whose error is an unknown name: its start, and the name.
  const std::string unknown =
      doc(R"("parameters": [{"name": "k1", "value": 1}, {"name": "k", "value": ")" + sum +
          R"(qq"}], )" + sourceAndResistor("1"));
  const std::string second =
      expectInputError([&] { build(unknown); },
                       {"unknown name 'qq'", "at character " + std::to_string(sum.size() + 1)});
  EXPECT_LT(second.size(), 400u);
}

}  // namespace
}  // namespace ergon
