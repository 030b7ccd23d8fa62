#pragma once
// What the bond graph's structure looks like, as one string: every bond's and signal link's
// ends. Equal signatures mean a Bonds change only moved bend points (causality unchanged).

#include <string>

#include "ergon/model/document.h"

namespace ergon::editor {

std::string connectionSignature(const model::Component& component);

}  // namespace ergon::editor
