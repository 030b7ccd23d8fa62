#include "json_tree_builder.h"

#include <algorithm>
#include <string_view>
#include <unordered_map>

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

}  // namespace

nlohmann::ordered_json parseJsonTree(const std::string& text) {
  nlohmann::ordered_json root;
  JsonTreeBuilder builder(root);
  nlohmann::ordered_json::sax_parse(text, &builder);
  // The builder stopped the parse at a level too deep: where that level opens.
  if (builder.tooDeep()) throw JsonTooDeep(offsetBeyondDepth(text, kMaxJsonDepth));
  return root;
}

// A new frame (or a deeper one used before, emptied) for an object or array; false (which
// stops the parse) beyond the nesting limit.
bool JsonTreeBuilder::open(bool object) {
  if (depth_ >= kMaxJsonDepth) {
    tooDeep_ = true;
    return false;
  }
  if (frames_.size() == depth_) frames_.emplace_back();
  Frame& f = frames_[depth_++];
  f.object = object;
  f.members.clear();
  f.items.clear();
  return true;
}

// A finished value goes into the innermost open object or array, or becomes the root.
bool JsonTreeBuilder::value(Json v) {
  if (depth_ == 0) {
    root_ = std::move(v);
    return true;
  }
  Frame& f = frames_[depth_ - 1];
  if (f.object)
    f.members.emplace_back(std::move(f.key), std::move(v));
  else
    f.items.push_back(std::move(v));
  return true;
}

// The object at its full size. A repeated key keeps its first place and takes the last value,
// as in the library's own tree builder. Repeated keys are found by a scan in small objects
// and through a hash map in large ones, so that an object of many members is built in time
// linear in their number.
bool JsonTreeBuilder::end_object() {
  Frame& f = frames_[--depth_];
  Json object(Json::value_t::object);
  auto& members = *object.get_ptr<Json::object_t*>();
  members.reserve(f.members.size());  // no reallocation below: the map's views stay valid
  constexpr size_t kScanned = 16;
  std::unordered_map<std::string_view, size_t> placeOf;
  for (auto& member : f.members) {
    const std::string& key = member.first;
    size_t place = members.size();
    if (members.size() <= kScanned) {
      auto same = std::find_if(members.begin(), members.end(),
                               [&](const auto& m) { return m.first == key; });
      place = static_cast<size_t>(same - members.begin());
    } else {
      // The map takes over the members scanned so far the first time it is needed.
      if (placeOf.empty())
        for (size_t k = 0; k < members.size(); ++k)
          placeOf.emplace(members.begin()[static_cast<long>(k)].first, k);
      auto known = placeOf.find(key);
      if (known != placeOf.end()) place = known->second;
    }
    if (place < members.size()) {
      members.begin()[static_cast<long>(place)].second = std::move(member.second);
      continue;
    }
    members.emplace_back(std::move(member.first), std::move(member.second));
    if (!placeOf.empty()) placeOf.emplace(members.back().first, place);
  }
  f.members.clear();
  return value(std::move(object));
}

// The array at its full size.
bool JsonTreeBuilder::end_array() {
  Frame& f = frames_[--depth_];
  Json array(Json::value_t::array);
  auto& items = *array.get_ptr<Json::array_t*>();
  items.reserve(f.items.size());
  for (auto& v : f.items)
    items.push_back(std::move(v));
  f.items.clear();
  return value(std::move(array));
}

}  // namespace ergon::model::detail
