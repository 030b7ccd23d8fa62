#include "json_value.h"

#include <algorithm>
#include <unordered_map>

#include "ergon/base/error.h"

namespace ergon::model::detail {

namespace {

// The object or array of an element of that type (taken out of simdjson's result at once: a
// reference into the result would outlive it in a range-for).
simdjson::dom::object objectOf(simdjson::dom::element e) {
  simdjson::dom::object o;
  ERGON_ASSERT(e.get_object().get(o) == simdjson::SUCCESS);
  return o;
}
simdjson::dom::array arrayOf(simdjson::dom::element e) {
  simdjson::dom::array a;
  ERGON_ASSERT(e.get_array().get(a) == simdjson::SUCCESS);
  return a;
}

}  // namespace

// Scalars: the caller has checked the type.
std::string_view JsonValue::stringView() const {
  ERGON_ASSERT(is_string());
  return e_.get_string().value_unsafe();
}

double JsonValue::number() const {
  ERGON_ASSERT(is_number());
  if (type() == Type::INT64) return static_cast<double>(int64());
  if (type() == Type::UINT64) return static_cast<double>(uint64());
  return e_.get_double().value_unsafe();
}

int64_t JsonValue::int64() const {
  ERGON_ASSERT(type() == Type::INT64);
  return e_.get_int64().value_unsafe();
}

uint64_t JsonValue::uint64() const {
  ERGON_ASSERT(is_number_unsigned());
  if (type() == Type::INT64) return static_cast<uint64_t>(int64());
  return e_.get_uint64().value_unsafe();
}

// Arrays.
size_t JsonValue::size() const {
  if (is_array()) return arrayOf(e_).size();
  if (is_object()) return members().size();
  return 0;
}

JsonValue JsonValue::operator[](size_t index) const {
  simdjson::dom::element item;
  ERGON_ASSERT(arrayOf(e_).at(index).get(item) == simdjson::SUCCESS);
  return JsonValue(item);
}

std::vector<JsonValue> JsonValue::items() const {
  std::vector<JsonValue> items;
  if (!is_array()) return items;
  simdjson::dom::array a = arrayOf(e_);
  items.reserve(a.size());
  for (simdjson::dom::element x : a)
    items.emplace_back(x);
  return items;
}

// Objects: the last value of a key wins, as in nlohmann's tree.
bool JsonValue::find(std::string_view key, JsonValue* value) const {
  if (!is_object()) return false;
  bool found = false;
  for (simdjson::dom::key_value_pair member : objectOf(e_)) {
    // The length and the first byte tell most keys apart without a call to memcmp.
    if (member.key.size() != key.size() || (!key.empty() && member.key[0] != key[0]) ||
        member.key != key)
      continue;
    found = true;
    if (value) *value = JsonValue(member.value);
  }
  return found;
}

JsonValue JsonValue::operator[](std::string_view key) const {
  JsonValue value = *this;
  ERGON_ASSERT(find(key, &value));
  return value;
}

// Repeated keys are found by a scan in small objects and through a hash map in large ones, so
// that an object of many members is read in time linear in their number.
std::vector<std::pair<std::string_view, JsonValue>> JsonValue::members() const {
  std::vector<std::pair<std::string_view, JsonValue>> members;
  if (!is_object()) return members;
  constexpr size_t kScanned = 16;
  std::unordered_map<std::string_view, size_t> placeOf;
  for (simdjson::dom::key_value_pair member : objectOf(e_)) {
    size_t place = members.size();
    if (members.size() <= kScanned) {
      auto same = std::find_if(members.begin(), members.end(),
                               [&](const auto& m) { return m.first == member.key; });
      place = static_cast<size_t>(same - members.begin());
    } else {
      // The map takes over the members scanned so far the first time it is needed.
      if (placeOf.empty())
        for (size_t k = 0; k < members.size(); ++k)
          placeOf.emplace(members[k].first, k);
      auto known = placeOf.find(member.key);
      if (known != placeOf.end()) place = known->second;
    }
    if (place < members.size()) {
      members[place].second = JsonValue(member.value);
      continue;
    }
    members.emplace_back(member.key, JsonValue(member.value));
    if (!placeOf.empty()) placeOf.emplace(member.key, place);
  }
  return members;
}

// The nlohmann value of the same text.
JsonValue::Json JsonValue::toJson() const {
  switch (type()) {
    case Type::OBJECT: {
      Json object = Json::object();
      for (const auto& [key, value] : members())
        object[std::string(key)] = value.toJson();
      return object;
    }
    case Type::ARRAY: {
      Json array = Json::array();
      for (simdjson::dom::element x : arrayOf(e_))
        array.push_back(JsonValue(x).toJson());
      return array;
    }
    case Type::STRING:
      return Json(str());
    case Type::INT64:
    case Type::UINT64:
      if (is_number_unsigned()) return Json(static_cast<Json::number_unsigned_t>(uint64()));
      return Json(static_cast<Json::number_integer_t>(int64()));
    case Type::DOUBLE:
      return Json(number());
    case Type::BOOL:
      return Json(e_.get_bool().value_unsafe());
    case Type::NULL_VALUE:
      return Json(nullptr);
  }
  return Json();
}

}  // namespace ergon::model::detail
