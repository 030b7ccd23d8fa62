#pragma once
// What the bond graph's structure looks like, as one string: every bond's and signal link's
// ends. Equal signatures mean a Bonds change only moved bend points (causality unchanged).

#include <string>

// Core headers with Qt's `signals` macro set aside (Component has a member of that name).
#pragma push_macro("signals")
#undef signals
#include "ergon/model/document.h"
#pragma pop_macro("signals")

namespace ergon::editor {

std::string connectionSignature(const model::Component& component);

}  // namespace ergon::editor
