// The SAX tree builder against ordered_json::parse: the same trees (members in file order,
// repeated keys, nesting, numbers of each kind) and the same errors, on hand-written texts,
// on the fuzz corpus and on every model file of the repository.

#include "json_tree_builder.h"

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "ergon/base/file_io.h"

namespace ergon::model {
namespace {

using Json = nlohmann::ordered_json;

// Parses `text` both ways; the trees (with their member order) or the error texts agree.
void expectSameAsLibrary(const std::string& text) {
  std::string expectedError, actualError;
  Json expected, actual;
  try {
    expected = Json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    expectedError = e.what();
  }
  try {
    actual = detail::parseJsonTree(text);
  } catch (const nlohmann::json::exception& e) {
    actualError = e.what();
  }
  EXPECT_EQ(actualError, expectedError) << text.substr(0, 200);
  if (expectedError.empty()) {
    EXPECT_EQ(actual, expected) << text.substr(0, 200);
    EXPECT_EQ(actual.dump(), expected.dump()) << text.substr(0, 200);
  }
}

TEST(JsonTreeBuilder, TreesAsTheLibraryBuildsThem) {
  for (const char* text : {
           "{}", "[]", "null", "true", "1", "-1", "18446744073709551615", "2.5e-3", "\"s\"",
           R"({"b": 1, "a": [1, 2.5, -3, "x", null, false, {"c": []}], "e": {"f": {"g": [[1], [2, 3]]}}})",
           R"({"k": 1, "k": 2, "j": 3, "k": {"z": 4}})",
           R"([{"id": "a", "kind": "1"}, {"id": "b", "kind": "0", "position": [1.0, -2.0]}])",
           R"({"s": "\u00e9\n\t\"\\", "empty": "", "arr": [[], {}, [[]]]})",
       })
    expectSameAsLibrary(text);
}

TEST(JsonTreeBuilder, ErrorsAsTheLibraryReportsThem) {
  for (const char* text : {"", "{", "[1, 2", "{\"a\" 1}", "{\"a\": }", "[1,]", "{} x", "tru",
                           "\"open", "1e999", "{\"a\": 1,}", "[\"\\uD800\"]", "{\"a\": [1, {\"b\": }]}"})
    expectSameAsLibrary(text);
}

TEST(JsonTreeBuilder, CorpusAndModelsAsTheLibraryReadsThem) {
  std::vector<std::filesystem::path> roots = {std::filesystem::path(ERGON_MODELS_DIR),
                                              std::filesystem::path(ERGON_MODELS_DIR) / ".." / "tests" / "fuzz" / "corpus_bgm"};
  int files = 0;
  for (const auto& root : roots)
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
      if (!entry.is_regular_file() || entry.path().extension() != ".bgm") continue;
      expectSameAsLibrary(readFile(entry.path().string()));
      ++files;
    }
  EXPECT_GT(files, 20);
}

}  // namespace
}  // namespace ergon::model
