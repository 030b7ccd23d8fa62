#pragma once
// Private: a read-only view of one value in a parsed JSON text (a simdjson DOM element), with
// the meaning nlohmann::ordered_json gives the same text: in an object whose key repeats, the
// key keeps its first place and takes its last value; a number without fraction or exponent
// is an unsigned integer when it has no sign, a signed one when it has (except "-0": the tape
// keeps no sign of a zero, so it reads as the unsigned 0; its value and its text are the same).

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <simdjson.h>
#include <nlohmann/json.hpp>

namespace ergon::model::detail {

/// A value of a JsonDocument; valid while the document lives. Copying a view copies no data.
class JsonValue {
 public:
  using Json = nlohmann::ordered_json;

  explicit JsonValue(simdjson::dom::element e) : e_(e) {}

  bool is_object() const { return type() == simdjson::dom::element_type::OBJECT; }
  bool is_array() const { return type() == simdjson::dom::element_type::ARRAY; }
  bool is_string() const { return type() == simdjson::dom::element_type::STRING; }
  bool is_number() const { return is_number_integer() || type() == Type::DOUBLE; }
  bool is_number_integer() const { return type() == Type::INT64 || type() == Type::UINT64; }
  /// An integer without a sign (as nlohmann tells "7" from "-7"; "0" and "-0" are both read
  /// as 0, which this calls unsigned).
  bool is_number_unsigned() const {
    return type() == Type::UINT64 || (type() == Type::INT64 && int64() >= 0);
  }

  /// The string (is_string() must hold).
  std::string_view stringView() const;
  std::string str() const { return std::string(stringView()); }
  /// The number as a double (is_number() must hold).
  double number() const;
  /// The integer of a signed one, or of an unsigned one up to INT64_MAX (is_number_integer()
  /// and !(is_number_unsigned() && the value > INT64_MAX) must hold).
  int64_t int64() const;
  /// The integer of an unsigned one (is_number_unsigned() must hold).
  uint64_t uint64() const;

  /// Members of an array, or of an object (counting repeated keys once).
  size_t size() const;
  bool empty() const { return size() == 0; }
  /// The index-th item of an array (index < size()).
  JsonValue operator[](size_t index) const;
  /// The items of an array, in order.
  std::vector<JsonValue> items() const;

  /// Whether an object has the key.
  bool contains(std::string_view key) const { return find(key, nullptr); }
  /// The (last) value of the key in an object (contains(key) must hold).
  JsonValue operator[](std::string_view key) const;
  /// Finds the last value of the key in an object; false when the object has no such key.
  bool find(std::string_view key, JsonValue* value) const;
  /// Calls `f(key)` for each key of an object in file order, a repeated key each time; stops at
  /// the first key for which it returns false.
  template <class F>
  void forEachKey(const F& f) const {
    simdjson::dom::object o;
    if (e_.get_object().get(o) != simdjson::SUCCESS) return;
    for (simdjson::dom::key_value_pair member : o)
      if (!f(member.key)) return;
  }
  /// Calls `f(key, value)` for each member of an object in file order, a repeated key each
  /// time (so that the last call of a key has its value).
  template <class F>
  void forEachMember(const F& f) const {
    simdjson::dom::object o;
    if (e_.get_object().get(o) != simdjson::SUCCESS) return;
    for (simdjson::dom::key_value_pair member : o)
      f(member.key, JsonValue(member.value));
  }
  /// The members of an object as nlohmann keeps them: each key once, in the place of its first
  /// appearance, with its last value.
  std::vector<std::pair<std::string_view, JsonValue>> members() const;

  /// The value as nlohmann would have read it (for property values kept in the document).
  Json toJson() const;
  /// Its JSON text as nlohmann dumps it.
  std::string dump() const { return toJson().dump(); }

 private:
  using Type = simdjson::dom::element_type;
  Type type() const { return e_.type(); }

  simdjson::dom::element e_;
};

}  // namespace ergon::model::detail
