#pragma once
// Drag and drop of elements: the library dock drags a model::Element as JSON (the file
// format's element object) under its own mime type; the canvas drop decodes it.

#include <QByteArray>
#include <QString>
#include <optional>

#include "ergon/model/document.h"

namespace ergon::editor {

/// Mime type of a dragged element (its .bgm JSON object).
inline constexpr const char* kElementMimeType = "application/x-ergon-element+json";

/// The element as the JSON object the file format writes for it.
QByteArray elementToJson(const model::Element& element);
/// Inverse of elementToJson; empty when the data is not an element (the reason in `error`).
/// The decoded element's id is cleared, so that placing it chooses a fresh one.
std::optional<model::Element> elementFromJson(const QByteArray& json, QString* error = nullptr);

}  // namespace ergon::editor
