#pragma once
// Private: a JSON text parsed by simdjson (DOM), read through JsonValue views. It accepts
// exactly the texts nlohmann's parser accepts, with the same values, and refuses the others
// with nlohmann's message and place (json_syntax_checker.h), so that the .bgm reader's
// behaviour does not depend on which parser reads the text.

#include <string>

#include <simdjson.h>

#include "json_value.h"

namespace ergon::model::detail {

/// Spare capacity [bytes] after a text's end that lets JsonDocument read the text in place
/// (simdjson reads up to this far past the end); with less, it parses a padded copy.
constexpr size_t kJsonPadding = simdjson::SIMDJSON_PADDING;

/// One parsed text. Its values are views into the document's memory: keep it alive while
/// they are read.
class JsonDocument {
 public:
  /// Parses `text` (in place when its capacity leaves kJsonPadding bytes after its end); throws
  /// InputError naming `fileName` and the place for a malformed text or one nested deeper than
  /// kMaxJsonDepth.
  JsonDocument(const std::string& text, const std::string& fileName);
  JsonDocument(const JsonDocument&) = delete;
  JsonDocument& operator=(const JsonDocument&) = delete;

  /// The text's value.
  JsonValue root() const { return JsonValue(root_); }

 private:
  // The parsed values (tape and strings); the parser's own buffers (the structural indexes,
  // a padded copy of the text) are freed as soon as the text is parsed.
  simdjson::dom::document document_;
  simdjson::dom::element root_;
};

}  // namespace ergon::model::detail
