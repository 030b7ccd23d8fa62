#pragma once
// Private: reads JSON text into an nlohmann::ordered_json tree through the library's SAX
// interface. The same tree and the same parse errors as ordered_json::parse, but each object
// and array is built once at its full size, so a member key is never copied when its object
// grows (ordered_json keeps an object's members in a vector). Texts nested deeper than
// kMaxJsonDepth are refused (JsonTooDeep), so that nothing that walks the tree later can be
// driven into a deep recursion.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace ergon::model::detail {

/// Deepest nesting of objects and arrays that parseJsonTree accepts. A .bgm file needs two
/// levels per level of definitions (at most 64, see bgm_file.cpp) and six more inside.
constexpr size_t kMaxJsonDepth = 256;

/// Thrown by parseJsonTree for a text nested deeper than kMaxJsonDepth.
class JsonTooDeep : public std::runtime_error {
 public:
  explicit JsonTooDeep(size_t byte)
      : std::runtime_error("objects and arrays nested more than " + std::to_string(kMaxJsonDepth) +
                           " deep"),
        byte_(byte) {}
  /// 0-based offset of the '{' or '[' that opens one level too many.
  size_t byte() const { return byte_; }

 private:
  size_t byte_;
};

/// The JSON text `text` as a tree; throws what ordered_json::parse(text) throws, or
/// JsonTooDeep for a text nested deeper than kMaxJsonDepth (the library's own parser and this
/// builder keep their stacks on the heap, but a tree that deep is no model).
nlohmann::ordered_json parseJsonTree(const std::string& text);

/// The SAX handler behind parseJsonTree: collects the members of each open object or array
/// and builds it at its end.
class JsonTreeBuilder {
 public:
  using Json = nlohmann::ordered_json;

  explicit JsonTreeBuilder(Json& root) : root_(root) {}

  bool null() { return value(Json(nullptr)); }
  bool boolean(bool v) { return value(Json(v)); }
  bool number_integer(Json::number_integer_t v) { return value(Json(v)); }
  bool number_unsigned(Json::number_unsigned_t v) { return value(Json(v)); }
  bool number_float(Json::number_float_t v, const Json::string_t&) { return value(Json(v)); }
  bool string(Json::string_t& v) { return value(Json(std::move(v))); }
  bool binary(Json::binary_t& v) { return value(Json::binary(std::move(v))); }
  /// Whether an object or array went deeper than the limit (the parse stopped there).
  bool tooDeep() const { return tooDeep_; }

  bool start_object(std::size_t) { return open(true); }
  bool key(Json::string_t& k) {
    frames_[depth_ - 1].key = std::move(k);
    return true;
  }
  bool end_object();
  bool start_array(std::size_t) { return open(false); }
  bool end_array();
  /// As the library's own tree builder: the error is thrown as it is.
  template <class Exception>
  bool parse_error(std::size_t, const std::string&, const Exception& ex) {
    throw ex;
  }

 private:
  // One open object or array: its members so far.
  struct Frame {
    bool object = false;
    std::string key;                                    ///< the key of the next member
    std::vector<std::pair<std::string, Json>> members;  ///< object
    std::vector<Json> items;                            ///< array
  };

  bool open(bool object);
  bool value(Json v);

  Json& root_;
  std::vector<Frame> frames_;  ///< frames_[0, depth_) are open; deeper ones keep their capacity
  size_t depth_ = 0;
  bool tooDeep_ = false;
};

}  // namespace ergon::model::detail
