#include "json_syntax_checker.h"

#include <algorithm>

#include "ergon/base/error.h"

namespace ergon::model::detail {

namespace {

// The 0-based offset of the first '{' or '[' at nesting level `depth` + 1 (outside strings),
// or the end of the text. Only asked after the parser stopped there, so the text before it is
// well-formed JSON.
size_t offsetBeyondDepth(const std::string& text, size_t depth) {
  size_t level = 0;
  bool inString = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '{' || c == '[') {
      if (++level > depth) return i;
    } else if ((c == '}' || c == ']') && level > 0) {
      --level;
    }
  }
  return text.size();
}

// 1-based line of a 0-based byte offset.
int lineAt(const std::string& text, size_t offset) {
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(offset), '\n'));
}

}  // namespace

void checkJsonSyntax(const std::string& text, const std::string& fileName) {
  // "file:line:column" of a 0-based byte offset.
  auto place = [&](size_t offset) {
    offset = std::min(offset, text.size());
    size_t lineStart = text.rfind('\n', offset == 0 ? 0 : offset - 1);
    size_t column = lineStart == std::string::npos || offset == 0 ? offset + 1 : offset - lineStart;
    return fileName + ":" + std::to_string(lineAt(text, offset)) + ":" + std::to_string(column);
  };
  try {
    JsonSyntaxChecker checker;
    nlohmann::ordered_json::sax_parse(text, &checker);
    // The checker stopped the parse at a level too deep: where that level opens.
    if (checker.tooDeep())
      throw InputError(place(offsetBeyondDepth(text, kMaxJsonDepth)) +
                       ": JSON objects and arrays nested more than " +
                       std::to_string(kMaxJsonDepth) + " deep");
  } catch (const nlohmann::json::parse_error& e) {
    // The library counts bytes from 1.
    std::string what = e.what();
    size_t cut = what.find("syntax error");
    throw InputError(place(e.byte == 0 ? 0 : e.byte - 1) +
                     ": malformed JSON: " + (cut == std::string::npos ? what : what.substr(cut)));
  } catch (const nlohmann::json::exception& e) {
    // Other JSON errors (a number too large for a double): name the file and the number.
    std::string what = e.what();
    size_t cut = what.find("] ");
    std::string detail = cut == std::string::npos ? what : what.substr(cut + 2);
    size_t quote = detail.find('\'');
    int line = 0;
    if (quote != std::string::npos) {
      size_t end = detail.find('\'', quote + 1);
      size_t at = text.find(detail.substr(quote + 1, end - quote - 1));
      if (at != std::string::npos) line = lineAt(text, at);
    }
    throw InputError(fileName + (line > 0 ? ":" + std::to_string(line) : std::string()) +
                     ": malformed JSON: " + detail);
  }
}

}  // namespace ergon::model::detail
