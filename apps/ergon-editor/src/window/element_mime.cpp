#include "window/element_mime.h"

#include "ergon/base/error.h"
#include "ergon/model/bgm_file.h"

namespace ergon::editor {

namespace {
// Identifier standing in for an empty id while the element travels through the file format.
constexpr const char* kPlaceholderId = "dragged_element";
}  // namespace

QByteArray elementToJson(const model::Element& element) {
  // Serialize a one-element document with the canonical writer and keep its element object.
  model::Component holder;
  holder.elements.push_back(element);
  if (holder.elements.front().id.empty()) holder.elements.front().id = kPlaceholderId;
  const auto document = nlohmann::ordered_json::parse(model::serializeComponent(holder));
  return QByteArray::fromStdString(document.at("elements").at(0).dump());
}

std::optional<model::Element> elementFromJson(const QByteArray& json, QString* error) {
  // Wrap the object in a minimal document and read it with the file reader, which checks it.
  try {
    nlohmann::ordered_json document;
    document["format"] = model::kFormatName;
    document["version"] = model::kFormatVersion;
    document["elements"] =
        nlohmann::ordered_json::array({nlohmann::ordered_json::parse(json.toStdString())});
    model::Component holder = model::parseComponent(document.dump(), "dropped element");
    if (holder.elements.size() != 1) throw InputError("dropped element: not one element");
    model::Element element = holder.elements.front();
    element.id.clear();
    return element;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return std::nullopt;
  }
}

}  // namespace ergon::editor
