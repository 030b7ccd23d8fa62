#pragma once
// Reading and writing .bgm files (JSON). See docs/file-format.md.

#include <string>

#include "ergon/model/document.h"

namespace ergon::model {

/// Parses a document from text; `fileName` is used in error messages.
/// Throws InputError naming the file, the component path, the element and the line where known.
Component parseComponent(const std::string& text, const std::string& fileName);

/// Canonical text of a document: 2-space indented JSON, keys in a fixed order, final newline.
/// parse then serialize reproduces a canonical file byte for byte.
std::string serializeComponent(const Component& component);

/// Reads and parses a file.
Component loadComponentFile(const std::string& path);

/// Writes a file atomically (temporary file, then rename).
void saveComponentFile(const Component& component, const std::string& path);

}  // namespace ergon::model
