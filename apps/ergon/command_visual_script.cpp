// ergon visual-script: the visual script of a model built from the mechanics3d frame library,
// its kinematics and shapes read from the model itself (docs/urdf.md, "The scene from a
// model").

#include <iostream>
#include <string>

#include "command_line.h"
#include "ergon/model/bgm_file.h"
#include "ergon/urdf/model_scene.h"

namespace ergon::cli {

int visualScriptCommand(const CommandLine& cl) {
  urdf::ModelSceneOptions options;
  options.tip = cl.tip;
  // Everything is made and checked before anything is written.
  const model::Component document = model::loadComponentFile(cl.model);
  const urdf::VisualScript script = urdf::modelVisualScript(document, cl.model, options);
  for (const auto& w : script.warnings)
    std::cerr << "ergon: warning: " << w << "\n";
  urdf::writeVisualScript(script, cl.out);
  if (!cl.quiet)
    std::cerr << "ergon: wrote " << cl.out << " (" << script.joints.size() << " joint(s), "
              << script.meshes.size() << " mesh file(s))\n";
  return 0;
}

}  // namespace ergon::cli
