#include "json_tree_builder.h"

#include <algorithm>

namespace ergon::model::detail {

nlohmann::ordered_json parseJsonTree(const std::string& text) {
  nlohmann::ordered_json root;
  JsonTreeBuilder builder(root);
  nlohmann::ordered_json::sax_parse(text, &builder);
  return root;
}

// A new frame (or a deeper one used before, emptied) for an object or array.
bool JsonTreeBuilder::open(bool object) {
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
  if (f.object) f.members.emplace_back(std::move(f.key), std::move(v));
  else f.items.push_back(std::move(v));
  return true;
}

// The object at its full size. A repeated key keeps its first place and takes the last value,
// as in the library's own tree builder.
bool JsonTreeBuilder::end_object() {
  Frame& f = frames_[--depth_];
  Json object(Json::value_t::object);
  auto& members = *object.get_ptr<Json::object_t*>();
  members.reserve(f.members.size());
  for (auto& member : f.members) {
    const std::string& key = member.first;
    auto same = std::find_if(members.begin(), members.end(), [&](const auto& m) { return m.first == key; });
    if (same != members.end()) same->second = std::move(member.second);
    else members.emplace_back(std::move(member.first), std::move(member.second));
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
  for (auto& v : f.items) items.push_back(std::move(v));
  f.items.clear();
  return value(std::move(array));
}

}  // namespace ergon::model::detail
