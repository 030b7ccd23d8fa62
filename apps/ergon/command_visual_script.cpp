// ergon visual-script: the visual script of a model built from the mechanics3d frame library,
// its kinematics and shapes read from the model itself (docs/urdf.md, "The scene from a
// model"). Parses its own arguments (like import-urdf).

#include <iostream>
#include <string>

#include "command_line.h"
#include "ergon/base/error.h"
#include "ergon/model/bgm_file.h"
#include "ergon/urdf/model_scene.h"

namespace ergon::cli {

namespace {

constexpr const char* kUsage =
    "usage: ergon visual-script MODEL.bgm -o FILE.visual [--tip INSTANCE.PORT]\n"
    "Writes the visual script of a model built from the mechanics3d frame library (world, body,\n"
    "revolute, prismatic, fixed, branch): the chain from the world to the tip, its joints at\n"
    "the home pose (every joint 0) from the joints' axes and the frames' offsets, limits from\n"
    "the parameters JOINT_lower and JOINT_upper, and a part for every body whose 'shape'\n"
    "parameter names one ('box X Y Z', 'cylinder RADIUS LENGTH', 'sphere RADIUS' or 'FILE.stl';\n"
    "placed by shape_r, shape_R, coloured by colour; STL files are copied to meshes/ beside\n"
    "FILE.visual). Joints are named after the ipc block inputs their q reaches. The tip is the\n"
    "origin of INSTANCE.PORT (a frame that gives a pose, e.g. link3.b), else of the chain's end.\n";

}  // namespace

int visualScriptCommand(int argc, char** argv) {
  std::string input, out;
  urdf::ModelSceneOptions options;
  // The arguments: one model file and the options.
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw InputError(a + " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (a == "-o" || a == "--out") {
      out = value();
    } else if (a == "--tip") {
      options.tip = value();
    } else if (!a.empty() && a[0] == '-') {
      throw InputError("visual-script: unknown option " + a + " (try: ergon visual-script --help)");
    } else if (input.empty()) {
      input = a;
    } else {
      throw InputError("visual-script: one model file only (\"" + a + "\")");
    }
  }
  if (input.empty() || out.empty())
    throw InputError(std::string("visual-script needs MODEL.bgm and -o FILE.visual\n") + kUsage);

  // Everything is made and checked before anything is written.
  const model::Component document = model::loadComponentFile(input);
  const urdf::VisualScript script = urdf::modelVisualScript(document, input, options);
  for (const auto& w : script.warnings)
    std::cerr << "ergon: warning: " << w << "\n";
  urdf::writeVisualScript(script, out);
  std::cerr << "ergon: wrote " << out << " (" << script.joints.size() << " joint(s), "
            << script.meshes.size() << " mesh file(s))\n";
  return 0;
}

}  // namespace ergon::cli
