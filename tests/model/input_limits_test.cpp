// Hostile input to the .bgm reader: JSON nested far too deep, definitions nested past their
// limit, very many definitions, names long enough to swamp a message, unusual valid JSON. Each
// is refused (or read) with a clear message naming the file and the place, never by a crash or
// a hang.

#include <gtest/gtest.h>

#include <string>

#include "ergon/base/error.h"
#include "ergon/model/bgm_file.h"
#include "model_test_util.h"

namespace ergon::model {
namespace {

using model_test::expectInputError;

// The file name the in-memory documents pretend to come from.
const std::string kFile = "/models/hostile.bgm";

// The text of `count` copies of `piece`.
std::string repeat(const std::string& piece, size_t count) {
  std::string out;
  out.reserve(piece.size() * count);
  for (size_t k = 0; k < count; ++k)
    out += piece;
  return out;
}

// A document with `depth` definitions nested in one another (#D#D...#D), the innermost
// holding one element; `elementKey` is put into that element.
std::string nestedDefinitions(size_t depth, const std::string& elementKey = "") {
  return R"({"format": "ergon-bgm", "version": 1, )" + repeat(R"("definitions": {"D": {)", depth) +
         R"("elements": [{"id": "x", "kind": "0")" + elementKey + "}]" + repeat("}}", depth) + "}";
}

// ---------------------------------------------------------------------------------------
// JSON nesting (the bound itself, and large objects: json_document_test.cpp)
// ---------------------------------------------------------------------------------------

// A value nested 100000 deep: refused with the file, line and column where the nesting goes
// too deep.
TEST(InputLimits, DeeplyNestedJsonNamesTheLineAndColumn) {
  const std::string text =
      "{\"format\": \"ergon-bgm\", \"version\": 1,\n\"parameters\": [{\"name\": \"k\", "
      "\"value\": " +
      repeat("[", 100000) + "1" + repeat("]", 100000) + "}]}";
  // The document is level 1, "parameters" 2, the parameter 3: the value's 254th bracket is
  // level 257, at column 39 + 253 of line 2.
  const std::string message = expectInputError(
      [&] { parseComponent(text, kFile); }, {kFile + ":2:" + std::to_string(39 + 253) + ": ",
                                             "JSON objects and arrays nested more than 256 deep"});
  EXPECT_LT(message.size(), 200u);
}

// ---------------------------------------------------------------------------------------
// Definitions
// ---------------------------------------------------------------------------------------

// Definitions nested 100000 deep stop at the JSON limit, at once.
TEST(InputLimits, DefinitionsNestedVeryDeepAreRefused) {
  expectInputError([&] { parseComponent(nestedDefinitions(100000), kFile); },
                   {kFile + ":1:", "nested more than 256 deep"});
}

// Definitions may nest 64 deep (as component instances may); the 65th level is refused,
// naming the component that holds it.
TEST(InputLimits, DefinitionsNestAtMost64Deep) {
  Component top = parseComponent(nestedDefinitions(64), kFile);
  const Component* c = &top;
  for (int k = 0; k < 64; ++k)
    c = c->definitions.at("D").get();
  ASSERT_EQ(c->elements.size(), 1u);
  EXPECT_EQ(c->elements[0].id, "x");
  // The 64th definition holds definitions of its own: component '#D' 64 times.
  expectInputError(
      [&] { parseComponent(nestedDefinitions(65), kFile); },
      {kFile + ": component '" + repeat("#D", 64) + "': definitions nested more than 64 deep"});
  // An error inside the deepest allowed definition still names its path.
  expectInputError(
      [&] { parseComponent(nestedDefinitions(64, R"(, "bogus": 1)"), kFile); },
      {"component '" + repeat("#D", 64) + "'", "element 'x'", "unknown field \"bogus\""});
}

// 100000 definitions side by side are read in one pass over the text (each key is searched
// from the previous one), and an error in the last one names its line.
TEST(InputLimits, ManyDefinitionsAreReadInOnePass) {
  const int n = 100000;
  std::string text = "{\"format\": \"ergon-bgm\", \"version\": 1, \"definitions\": {\n";
  for (int k = 0; k < n; ++k) {
    text += "\"D" + std::to_string(k) + "\": {\"elements\": [{\"id\": \"x\", \"kind\": \"0\"";
    text += k + 1 == n ? ", \"bogus\": 1}]}\n" : "}]},\n";
  }
  text += "}}";
  // The last definition is on line n + 1.
  expectInputError([&] { parseComponent(text, kFile); },
                   {kFile + ":" + std::to_string(n + 1) + ": ",
                    "component '#D" + std::to_string(n - 1) + "'", "unknown field \"bogus\""});
}

// ---------------------------------------------------------------------------------------
// Long names in messages
// ---------------------------------------------------------------------------------------

// Names, keys and endpoints a message quotes are cut to about 200 characters.
TEST(InputLimits, LongNamesAreQuotedInPart) {
  const std::string longName(100000, 'n');
  const std::string head = R"({"format": "ergon-bgm", "version": 1, )";
  const std::string badParameter =
      head + R"("parameters": [{"name": "1)" + longName + R"(", "value": 1}]})";
  std::string message = expectInputError([&] { parseComponent(badParameter, kFile); },
                                         {"parameter name \"1nnnn", "...\" is not an identifier"});
  EXPECT_LT(message.size(), 400u);
  const std::string badKey = head + R"("elements": [{"id": ")" + longName + R"(", "kind": "0", ")" +
                             longName + R"(": 1}]})";
  message = expectInputError([&] { parseComponent(badKey, kFile); },
                             {"element 'nnnn", "unknown field \"nnnn"});
  EXPECT_LT(message.size(), 1000u);
  const std::string badEndpoint =
      head + R"("bonds": [{"from": "1)" + longName + R"(", "to": "x"}]})";
  message = expectInputError([&] { parseComponent(badEndpoint, kFile); }, {"is not an endpoint"});
  EXPECT_LT(message.size(), 400u);
}

// ---------------------------------------------------------------------------------------
// Unusual but valid JSON
// ---------------------------------------------------------------------------------------

// What JSON allows and nlohmann reads is read the same: a UTF-8 byte order mark is skipped, an
// integer beyond 64 bits is the nearest double (2^64 exactly), a repeated key keeps its last
// value, and the text ends at a NUL byte after the document.
TEST(InputLimits, UnusualValidJsonIsReadAsNlohmannReadsIt) {
  const std::string text = std::string("\xEF\xBB\xBF") +
                           R"({"format": "ergon-bgm", "version": 1, "elements": [)"
                           R"({"id": "c", "kind": "C", "C": 1, "C": 18446744073709551616,)"
                           R"( "position": [1, 2], "position": [-0.5, 3e-400]}]})" +
                           std::string("\0 not read", 10);
  const Component c = parseComponent(text, kFile);
  ASSERT_EQ(c.elements.size(), 1u);
  const Element& e = c.elements[0];
  ASSERT_TRUE(e.properties.at("C").is_number_float());
  EXPECT_EQ(e.properties.at("C").get<double>(), 18446744073709551616.0);
  EXPECT_EQ(e.position.x, -0.5);
  EXPECT_EQ(e.position.y, 0.0);
  // The canonical text has the double and no trace of the mark or of what followed the NUL.
  const std::string canonical = serializeComponent(c);
  EXPECT_NE(canonical.find("\"C\": 1.8446744073709552e+19"), std::string::npos) << canonical;
  EXPECT_EQ(canonical.rfind("{", 0), 0u);
  EXPECT_EQ(canonical.find("not read"), std::string::npos);
}

}  // namespace
}  // namespace ergon::model
