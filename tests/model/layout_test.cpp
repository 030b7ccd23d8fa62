// Tests of the .bgm format's "layout" object (libs/model/src/bgm_file.cpp): how the editor
// draws a document's lines, kept in its file. The expected texts are written out here, in the
// canonical form docs/file-format.md defines, not taken from the writer.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "ergon/base/error.h"
#include "ergon/model/bgm_file.h"
#include "model_test_util.h"

namespace ergon::model {
namespace {

using model_test::expectInputError;
using model_test::readText;
using model_test::TempDir;
using model_test::writeText;

// A small canonical document; `layout` is inserted after "run" (its place in the key order).
std::string documentText(const std::string& layout) {
  return "{\n"
         "  \"format\": \"ergon-bgm\",\n"
         "  \"version\": 1,\n"
         "  \"name\": \"two\",\n"
         "  \"elements\": [\n"
         "    {\n"
         "      \"id\": \"f\",\n"
         "      \"kind\": \"Se\",\n"
         "      \"e\": 1.0,\n"
         "      \"position\": [0.0, 0.0]\n"
         "    },\n"
         "    {\n"
         "      \"id\": \"r\",\n"
         "      \"kind\": \"R\",\n"
         "      \"R\": 2.0,\n"
         "      \"position\": [100.0, 40.0]\n"
         "    }\n"
         "  ],\n"
         "  \"bonds\": [\n"
         "    {\n"
         "      \"from\": \"f\",\n"
         "      \"to\": \"r\",\n"
         "      \"points\": [\n"
         "        [50.0, 0.0]\n"
         "      ]\n"
         "    }\n"
         "  ],\n"
         "  \"run\": {\n"
         "    \"t_end\": 1.0,\n"
         "    \"step\": 0.1,\n"
         "    \"rtol\": 1e-06,\n"
         "    \"atol\": 1e-08\n"
         "  }" +
         layout + "\n}\n";
}

const std::string kOrthogonal =
    ",\n"
    "  \"layout\": {\n"
    "    \"routing\": \"orthogonal\"\n"
    "  }";

TEST(Layout, AFileWithoutItIsStraightAndWritesBackUnchanged) {
  const std::string text = documentText("");
  const Component c = parseComponent(text, "old.bgm");
  EXPECT_EQ(c.layout.routing, Routing::Straight);
  EXPECT_EQ(serializeComponent(c), text);
}

TEST(Layout, OrthogonalRoutingReadsAndWritesBackByteForByte) {
  const std::string text = documentText(kOrthogonal);
  const Component c = parseComponent(text, "routed.bgm");
  EXPECT_EQ(c.layout.routing, Routing::Orthogonal);
  EXPECT_EQ(serializeComponent(c), text);
}

TEST(Layout, SavedToAFileAndLoadedAgain) {
  TempDir dir;
  const std::string path = (std::filesystem::path(dir.path()) / "routed.bgm").string();
  Component c = parseComponent(documentText(""), "new.bgm");
  c.layout.routing = Routing::Orthogonal;
  saveComponentFile(c, path);
  EXPECT_EQ(readText(path), documentText(kOrthogonal));
  EXPECT_EQ(loadComponentFile(path).layout.routing, Routing::Orthogonal);

  // Back to straight: the file is the old one again, without a "layout" object.
  c.layout.routing = Routing::Straight;
  saveComponentFile(c, path);
  EXPECT_EQ(readText(path), documentText(""));
}

TEST(Layout, StraightWrittenOutIsTheDefaultAndLeftOutOfTheCanonicalForm) {
  const std::string text = documentText(",\n  \"layout\": {\"routing\": \"straight\"}");
  const Component c = parseComponent(text, "explicit.bgm");
  EXPECT_EQ(c.layout.routing, Routing::Straight);
  EXPECT_EQ(serializeComponent(c), documentText(""));
  // An empty object is the default too.
  EXPECT_EQ(parseComponent(documentText(",\n  \"layout\": {}"), "empty.bgm").layout.routing,
            Routing::Straight);
}

TEST(Layout, AnUnknownRoutingIsRefusedNamingTheFileAndTheValue) {
  const std::string text = documentText(",\n  \"layout\": {\"routing\": \"diagonal\"}");
  expectInputError([&] { parseComponent(text, "models/bad.bgm"); },
                   {"models/bad.bgm", "\"layout\"", "\"routing\"", "\"diagonal\"", "\"straight\"",
                    "\"orthogonal\""});
}

TEST(Layout, AnUnknownKeyOrAWrongTypeIsRefused) {
  expectInputError(
      [&] { parseComponent(documentText(",\n  \"layout\": {\"grid\": 10}"), "keys.bgm"); },
      {"keys.bgm", "unknown field \"grid\" in \"layout\""});
  expectInputError(
      [&] { parseComponent(documentText(",\n  \"layout\": \"orthogonal\""), "type.bgm"); },
      {"type.bgm", "\"layout\" must be a JSON object"});
  expectInputError(
      [&] { parseComponent(documentText(",\n  \"layout\": {\"routing\": 1}"), "value.bgm"); },
      {"value.bgm", "\"routing\" must be a string"});
}

TEST(Layout, ADefinitionHasNone) {
  // The layout is the document's: inside a definition it is an unknown field.
  const std::string text =
      documentText(",\n  \"definitions\": {\"Cell\": {\"layout\": {\"routing\": \"orthogonal\"}}}");
  expectInputError([&] { parseComponent(text, "defs.bgm"); },
                   {"defs.bgm", "unknown field \"layout\" in definition \"Cell\""});
}

}  // namespace
}  // namespace ergon::model
