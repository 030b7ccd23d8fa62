#include "json_document.h"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <string_view>
#include <system_error>

#include "ergon/base/error.h"
#include "json_syntax_checker.h"

namespace ergon::model::detail {

namespace {

// The UTF-8 byte order mark, which nlohmann skips at the start of a text and simdjson does not.
constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";

// Whether an integer token (no fraction, no exponent) fits the 64-bit integer simdjson reads
// it into: signed when it starts with '-', unsigned otherwise.
bool fitsInteger(std::string_view token) {
  const char* first = token.data();
  const char* last = token.data() + token.size();
  if (token.front() == '-') {
    int64_t i = 0;
    return std::from_chars(first, last, i).ec == std::errc();
  }
  uint64_t u = 0;
  return std::from_chars(first, last, u).ec == std::errc();
}

// `text` (JSON that nlohmann reads) as simdjson reads it to the same value: each integer too
// large for 64 bits written as the double nlohmann reads it as (correctly rounded, the
// shortest text that gives it back, with an exponent or a fraction), since simdjson refuses
// such integers; and the text cut at a NUL byte outside strings, where nlohmann's input ends.
std::string asSimdjsonReadsIt(std::string_view text) {
  std::string out;
  out.reserve(text.size() + 64);
  size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    // A string, copied as it is (its escapes included).
    if (c == '"') {
      size_t end = i + 1;
      while (end < text.size() && text[end] != '"')
        end += text[end] == '\\' ? 2 : 1;
      end = std::min(end + 1, text.size());
      out.append(text.substr(i, end - i));
      i = end;
      continue;
    }
    if (c == '\0') break;
    if (c != '-' && (c < '0' || c > '9')) {
      out.push_back(c);
      ++i;
      continue;
    }
    // A number: its token, rewritten when it is an integer beyond 64 bits.
    size_t end = i + 1;
    bool integer = true;
    while (end < text.size() &&
           std::string_view("0123456789+-.eE").find(text[end]) != std::string_view::npos) {
      if (std::string_view(".eE").find(text[end]) != std::string_view::npos) integer = false;
      ++end;
    }
    const std::string_view token = text.substr(i, end - i);
    double value = 0;
    if (integer && !fitsInteger(token) &&
        std::from_chars(token.data(), token.data() + token.size(), value).ec == std::errc()) {
      char buffer[32];
      const auto written = std::to_chars(buffer, buffer + sizeof buffer, value);
      std::string_view shortest(buffer, static_cast<size_t>(written.ptr - buffer));
      out.append(shortest);
      if (shortest.find_first_of(".e") == std::string_view::npos) out.append(".0");
    } else {
      out.append(token);
    }
    i = end;
  }
  return out;
}

// The deepest nesting of objects and arrays in a parsed document, from simdjson's tape (one
// 64-bit word a value, its type in the top byte, numbers taking a second word; see simdjson's
// doc/tape.md). simdjson's own depth limit does not count an empty array or object as a level,
// nlohmann's does.
size_t nestingDepth(const simdjson::dom::document& doc) {
  const uint64_t* tape = doc.tape.get();
  const size_t end = static_cast<size_t>(tape[0] & 0x00FFFFFFFFFFFFFFull);  // past the root
  size_t depth = 0, deepest = 0;
  for (size_t i = 1; i + 1 < end; ++i) {
    switch (static_cast<char>(tape[i] >> 56)) {
      case '[':
      case '{':
        deepest = std::max(deepest, ++depth);
        break;
      case ']':
      case '}':
        --depth;
        break;
      case 'l':
      case 'u':
      case 'd':
        ++i;  // the number's second word
        break;
      default:
        break;
    }
  }
  return deepest;
}

}  // namespace

JsonDocument::JsonDocument(const std::string& text, const std::string& fileName) {
  // simdjson with the nesting limit; the byte order mark is not part of the value.
  std::string_view body = text;
  if (body.substr(0, kByteOrderMark.size()) == kByteOrderMark)
    body.remove_prefix(kByteOrderMark.size());
  // simdjson counts the levels that hold a value: one more than kMaxJsonDepth lets through
  // every text within the limit, and the few beyond it that end in an empty array or object
  // at level kMaxJsonDepth + 1, which the tape tells.
  // `padded`: the text's buffer has simdjson's padding after it, so no copy is needed.
  // The parser is local: its structural indexes (4 bytes a token) and any padded copy of
  // the text go before the document's values are read into a model.
  auto parse = [&](std::string_view json, bool padded) {
    simdjson::dom::parser parser;
    if (parser.allocate(std::max<size_t>(json.size(), simdjson::dom::MINIMAL_DOCUMENT_CAPACITY),
                        kMaxJsonDepth + 1) != simdjson::SUCCESS)
      return simdjson::MEMALLOC;
    simdjson::error_code e =
        parser.parse_into_document(document_, json.data(), json.size(), !padded).get(root_);
    if (e == simdjson::SUCCESS && nestingDepth(document_) > kMaxJsonDepth)
      e = simdjson::DEPTH_ERROR;
    return e;
  };
  simdjson::error_code error = parse(body, text.capacity() - text.size() >= kJsonPadding);
  if (error == simdjson::SUCCESS) return;

  // Refused: nlohmann's message and place, as the reader has always given them.
  checkJsonSyntax(text, fileName);

  // nlohmann reads it: an integer beyond 64 bits (a double there) or a NUL byte after the
  // value (the end of nlohmann's input) is all that can differ.
  const std::string rewritten = asSimdjsonReadsIt(body);
  error = parse(rewritten, false);  // the parser keeps its own copy of the text
  if (error == simdjson::SUCCESS) return;
  throw InputError(fileName + ": malformed JSON: " + simdjson::error_message(error));
}

}  // namespace ergon::model::detail
