#pragma once
// Private: the diagnosis of a malformed JSON text. The .bgm reader parses with simdjson
// (json_document.h); when simdjson refuses a text, this reads it once more with nlohmann's SAX
// parser, building nothing, so that the error is reported with nlohmann's message and place as
// it always has been (file:line:column of the offending character). Texts nested deeper than
// kMaxJsonDepth are refused at the place where the level too many opens.

#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace ergon::model::detail {

/// Deepest nesting of objects and arrays a .bgm text may have. A .bgm file needs two levels per
/// level of definitions (at most 64, see bgm_file.cpp) and six more inside.
constexpr size_t kMaxJsonDepth = 256;

/// Throws InputError "FILE:LINE:COLUMN: malformed JSON: ..." (or "JSON objects and arrays
/// nested more than 256 deep") when `text` is not one JSON value as nlohmann reads it (no
/// comments; a UTF-8 byte order mark is skipped); returns when it is.
void checkJsonSyntax(const std::string& text, const std::string& fileName);

/// The SAX handler behind checkJsonSyntax: keeps nothing but the nesting depth, and stops the
/// parse at the first object or array deeper than kMaxJsonDepth.
class JsonSyntaxChecker {
 public:
  using Json = nlohmann::ordered_json;

  bool null() { return true; }
  bool boolean(bool) { return true; }
  bool number_integer(Json::number_integer_t) { return true; }
  bool number_unsigned(Json::number_unsigned_t) { return true; }
  bool number_float(Json::number_float_t, const Json::string_t&) { return true; }
  bool string(Json::string_t&) { return true; }
  bool binary(Json::binary_t&) { return true; }
  bool key(Json::string_t&) { return true; }
  bool start_object(std::size_t) { return open(); }
  bool end_object() { return close(); }
  bool start_array(std::size_t) { return open(); }
  bool end_array() { return close(); }
  /// As the library's own tree builder: the error is thrown as it is.
  template <class Exception>
  bool parse_error(std::size_t, const std::string&, const Exception& ex) {
    throw ex;
  }

  /// Whether an object or array went deeper than the limit (the parse stopped there).
  bool tooDeep() const { return tooDeep_; }

 private:
  // One level deeper; false (which stops the parse) beyond the limit.
  bool open() {
    if (depth_ >= kMaxJsonDepth) {
      tooDeep_ = true;
      return false;
    }
    ++depth_;
    return true;
  }
  bool close() {
    --depth_;
    return true;
  }

  size_t depth_ = 0;  ///< objects and arrays open
  bool tooDeep_ = false;
};

}  // namespace ergon::model::detail
