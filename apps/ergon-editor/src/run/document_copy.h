#pragma once
// A copy of a document that shares nothing with the original, so that a worker thread can
// build it while the editor goes on changing the original.

#include "ergon/model/document.h"

namespace ergon::editor {

/// `document` with its nested definitions copied too (Component copies share them).
model::Component deepCopy(const model::Component& document);

}  // namespace ergon::editor
