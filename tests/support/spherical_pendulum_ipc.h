#pragma once
// The ipc block that sends the spherical pendulum's quaternion to a visualizer (the example
// has none of its own), for the tests of ball joints in the scene and in a coupled run.

#include <string>
#include <vector>

#include "ergon/model/document.h"

namespace ergon::test {

/// Adds to `doc` an ipc block `visual` whose inputs `inputs` take the entries of instance
/// `ball`'s output quat (in order), returning the tip px, py, pz.
inline void addQuaternionIpcBlock(model::Component& doc, const std::vector<std::string>& inputs) {
  model::Element visual;
  visual.id = "visual";
  visual.kind = model::ElementKind::Ipc;
  visual.inputs = inputs;
  visual.properties["returns"] = model::Value::array({"px", "py", "pz"});
  doc.elements.push_back(visual);
  for (size_t k = 0; k < inputs.size(); ++k) {
    model::SignalLink link;
    link.from = {"ball", "quat[" + std::to_string(k + 1) + "]"};
    link.to = {"visual", inputs[k]};
    doc.signals.push_back(link);
  }
}

}  // namespace ergon::test
