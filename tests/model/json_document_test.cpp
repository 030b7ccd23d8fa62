// The simdjson-based JSON reading of the .bgm reader against nlohmann's parser (what the reader
// used before, and what the document keeps its values in): the same values (members in file
// order, repeated keys, numbers of each kind), the same texts refused with nlohmann's message
// at nlohmann's place, on hand-written texts, on the fuzz corpus and on every model file of the
// repository.

#include "json_document.h"

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "ergon/base/error.h"
#include "ergon/base/file_io.h"
#include "json_syntax_checker.h"

namespace ergon::model {
namespace {

using Json = nlohmann::ordered_json;

const std::string kFile = "/models/json.bgm";

// The message nlohmann's error gives in a .bgm reader's InputError: for a syntax error the
// place of the byte before the one it counts (1-based: line, then column within the line) and
// its text from "syntax error" on; for another error (a number overflow) its text alone.
std::string expectedMessage(const std::string& text, const nlohmann::json::exception& e) {
  const std::string what = e.what();
  const auto* parseError = dynamic_cast<const nlohmann::json::parse_error*>(&e);
  if (!parseError) return ": malformed JSON: " + what.substr(what.find("] ") + 2);
  const size_t offset =
      std::min<size_t>(parseError->byte == 0 ? 0 : parseError->byte - 1, text.size());
  int line = 1;
  size_t column = 1;
  for (size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return kFile + ":" + std::to_string(line) + ":" + std::to_string(column) +
         ": malformed JSON: " + what.substr(what.find("syntax error"));
}

// nlohmann's kind of each number in two values agree ("7" unsigned, "-7" signed, "7.0" float).
void expectSameNumberKinds(const Json& actual, const Json& expected, const std::string& text) {
  ASSERT_EQ(actual.type(), expected.type()) << text.substr(0, 200);
  if (actual.is_array())
    for (size_t i = 0; i < actual.size(); ++i)
      expectSameNumberKinds(actual[i], expected[i], text);
  if (actual.is_object())
    for (auto it = actual.begin(); it != actual.end(); ++it)
      expectSameNumberKinds(it.value(), expected.at(it.key()), text);
}

// Reads `text` both ways: the same value (with member order and number kinds), or both refuse
// it, JsonDocument with nlohmann's message.
void expectSameAsNlohmann(const std::string& text) {
  std::string expectedError, actualError;
  Json expected, actual;
  try {
    expected = Json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    expectedError = expectedMessage(text, e);
  }
  try {
    actual = detail::JsonDocument(text, kFile).root().toJson();
  } catch (const InputError& e) {
    actualError = e.what();
  }
  if (expectedError.empty()) {
    EXPECT_EQ(actualError, "") << text.substr(0, 200);
    EXPECT_EQ(actual, expected) << text.substr(0, 200);
    EXPECT_EQ(actual.dump(), expected.dump()) << text.substr(0, 200);
    expectSameNumberKinds(actual, expected, text);
  } else if (expectedError.front() == ':') {
    // A number overflow: the file and the line of the number, then nlohmann's text.
    EXPECT_EQ(actualError.substr(0, kFile.size()), kFile) << text.substr(0, 200);
    EXPECT_NE(actualError.find(expectedError), std::string::npos) << actualError;
  } else {
    EXPECT_EQ(actualError, expectedError) << text.substr(0, 200);
  }
}

TEST(JsonDocument, ValuesAsNlohmannReadsThem) {
  for (
      const char* text : {
          "{}",
          "[]",
          "null",
          "true",
          "false",
          "1",
          "-1",
          "0",
          "18446744073709551615",
          "-9223372036854775808",
          "2.5e-3",
          "-0.0",
          "1E2",
          "1e-400",
          "5e-324",
          "\"s\"",
          R"({"b": 1, "a": [1, 2.5, -3, "x", null, false, {"c": []}], "e": {"f": {"g": [[1], [2, 3]]}}})",
          R"({"k": 1, "k": 2, "j": 3, "k": {"z": 4}})",
          R"([{"id": "a", "kind": "1"}, {"id": "b", "kind": "0", "position": [1.0, -2.0]}])",
          R"({"s": "\u00e9\n\t\"\\\/\ud83d\ude00", "empty": "", "arr": [[], {}, [[]]], "\u0000k": 1})",
          " \t\r\n[1]\n ",
          "\"\x7f \xc3\xa9 \xf0\x9f\x98\x80\"",
      })
    expectSameAsNlohmann(text);
}

// Integers beyond 64 bits, which simdjson refuses, are doubles as in nlohmann; a byte order
// mark is skipped as nlohmann skips it.
TEST(JsonDocument, LargeIntegersAndByteOrderMarkAsNlohmannReadsThem) {
  for (const char* text :
       {"18446744073709551616", "-9223372036854775809", "[123456789012345678901234567890, 1]",
        R"({"a": "99999999999999999999", "b": -99999999999999999999999, "c": [2.5, 1e2]})",
        "\xEF\xBB\xBF{\"a\": 1}", "\xEF\xBB\xBF[18446744073709551616]"})
    expectSameAsNlohmann(text);
}

TEST(JsonDocument, ErrorsAsNlohmannReportsThem) {
  for (const char* text : {"",
                           "  ",
                           "{",
                           "[1, 2",
                           "{\"a\" 1}",
                           "{\"a\": }",
                           "[1,]",
                           "{} x",
                           "tru",
                           "[truex]",
                           "\"open",
                           "1e999",
                           "[-1e400]",
                           "1.7976931348623159e308",
                           "{\"a\": 1,}",
                           "[\"\\uD800\"]",
                           "[\"\\udc00\"]",
                           "[\"\\ud800\\u0041\"]",
                           "{\"a\": [1, {\"b\": }]}",
                           "[01]",
                           "[1.]",
                           "[.5]",
                           "[-]",
                           "[1e]",
                           "/* c */ []",
                           "[] // c",
                           "[\"\\x\"]",
                           "[\"a\x01\"]",
                           "[\"\xC0\x80\"]",
                           "[\"\xED\xA0\x80\"]",
                           "[\"\xF4\x90\x80\x80\"]",
                           "\xEF\xBB",
                           "\xEF\xBB\xBF",
                           "[1]\xEF\xBB\xBF",
                           "{\n  \"a\": 1,\n  \"b\": [1, 2,\n  x]\n}",
                           "[1\x0b]"})
    expectSameAsNlohmann(text);
  // nlohmann's input ends at a NUL byte outside strings: what follows is not read.
  expectSameAsNlohmann(std::string("[1]\0", 4));
  expectSameAsNlohmann(std::string("{\"a\": 18446744073709551616} \0 x]", 32));
  expectSameAsNlohmann(std::string("[\"a\0b\"]", 7));
}

// kMaxJsonDepth levels are read; one more is refused at the bracket that opens it (brackets
// inside strings do not count), before a syntax error further on.
TEST(JsonDocument, NestingAtTheBound) {
  const size_t n = detail::kMaxJsonDepth;
  const std::string deepest = std::string(n, '[') + "\"[[[{{{\"" + std::string(n, ']');
  EXPECT_TRUE(detail::JsonDocument(deepest, kFile).root().is_array());
  const std::string objects = [&] {
    std::string t;
    for (size_t k = 0; k < n; ++k)
      t += "{\"a\":";
    return t + "1" + std::string(n, '}');
  }();
  EXPECT_TRUE(detail::JsonDocument(objects, kFile).root().is_object());
  // The outer array is level 1: level n + 1 opens at offset 7 + n - 1, column 7 + n.
  const std::string tooDeep = "[\"[[\", " + std::string(n, '[') + std::string(n, ']') + "] x";
  try {
    detail::JsonDocument document(tooDeep, kFile);
    FAIL() << "JSON nested beyond the limit was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), kFile + ":1:" + std::to_string(7 + n) +
                                         ": JSON objects and arrays nested more than 256 deep");
  }
  // Every way of going one level too deep is refused: an empty array or object, a scalar.
  for (const std::string inner : {"[]", "{}", "[1]", "{\"a\": null}", "[[]]"}) {
    const std::string text = std::string(n, '[') + inner + std::string(n, ']');
    try {
      detail::JsonDocument document(text, kFile);
      FAIL() << "JSON nested beyond the limit was accepted: ..." << inner;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), kFile + ":1:" + std::to_string(n + 1) +
                                           ": JSON objects and arrays nested more than 256 deep");
    }
  }
  EXPECT_TRUE(detail::JsonDocument(std::string(n - 1, '[') + "{}" + std::string(n - 1, ']'), kFile)
                  .root()
                  .is_array());
  // A syntax error before the level too many is reported instead.
  expectSameAsNlohmann("[1 2, " + std::string(n + 10, '['));
}

// An object of many members with repeated keys is read as nlohmann reads it (a repeated key
// keeps its first place and takes the last value); 100000 members take time linear in their
// number.
TEST(JsonDocument, LargeObjectsWithRepeatedKeys) {
  auto object = [](int members) {
    std::string text = "{";
    for (int k = 0; k < members; ++k)
      text += "\"k" + std::to_string(k % (members / 2)) + "\": " + std::to_string(k) + ",";
    return text + "\"k7\": \"last\"}";
  };
  expectSameAsNlohmann(object(2000));
  const std::string large = object(100000);
  const detail::JsonDocument document(large, kFile);
  const auto members = document.root().members();
  ASSERT_EQ(members.size(), 50000u);
  EXPECT_EQ(members[0].first, "k0");
  EXPECT_EQ(members[0].second.toJson(), 50000);
  EXPECT_EQ(members[7].first, "k7");
  EXPECT_EQ(members[7].second.toJson(), "last");
  size_t keys = 0;
  document.root().forEachKey([&](std::string_view) { return ++keys > 0; });
  EXPECT_EQ(keys, 100001u);
}

// Looking a key up gives its last value; a missing key is not found.
TEST(JsonDocument, FindGivesTheLastValue) {
  const detail::JsonDocument document(R"({"a": 1, "b": [true], "a": "two"})", kFile);
  const detail::JsonValue root = document.root();
  detail::JsonValue a = root;
  ASSERT_TRUE(root.find("a", &a));
  EXPECT_EQ(a.str(), "two");
  EXPECT_TRUE(root.contains("b"));
  EXPECT_FALSE(root.contains("c"));
  EXPECT_EQ(root.size(), 2u);
  EXPECT_EQ(root["b"].items().size(), 1u);
  EXPECT_EQ(root["b"][0].toJson(), true);
}

TEST(JsonDocument, CorpusAndModelsAsNlohmannReadsThem) {
  std::vector<std::filesystem::path> roots = {
      std::filesystem::path(ERGON_MODELS_DIR),
      std::filesystem::path(ERGON_MODELS_DIR) / ".." / "tests" / "fuzz" / "corpus_bgm"};
  int files = 0;
  for (const auto& root : roots) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
      if (!entry.is_regular_file() || entry.path().extension() != ".bgm") continue;
      expectSameAsNlohmann(readFile(entry.path().string()));
      ++files;
    }
  }
  EXPECT_GT(files, 20);
}

}  // namespace
}  // namespace ergon::model
