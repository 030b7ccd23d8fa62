#include "ergon/urdf/urdf_import.h"

#include <filesystem>

#include "ergon/base/error.h"
#include "ergon/base/file_io.h"
#include "ergon/model/bgm_file.h"
#include "ergon/model/component_library.h"
#include "ergon/urdf/bgm_writer.h"
#include "ergon/urdf/joint_motion.h"
#include "ergon/urdf/names.h"
#include "ergon/urdf/visual_writer.h"

namespace ergon::urdf {

ImportOutput importUrdf(const std::string& path, const ReadOptions& read,
                        const ImportSettings& settings) {
  const Robot robot = readUrdf(path, read);
  const std::vector<JointMotion> motions = jointMotions(robot, settings.motions);
  ImportOutput out;
  out.warnings = robot.warnings;
  const std::string base = fileNameOf(robot.name);
  out.modelFile = base + ".bgm";
  // The scene first: the model's ipc block sends the script's joints.
  const VisualScript script = makeVisualScript(robot, settings);
  out.warnings.insert(out.warnings.end(), script.warnings.begin(), script.warnings.end());
  const model::Component model = makeModel(
      robot, settings, motions, VisualCoupling{base + ".visual", script.joints, script.tips});
  out.files.emplace_back(out.modelFile, model::serializeComponent(model));
  out.files.emplace_back(base + ".visual", script.text);
  for (const auto& [from, to] : script.meshes)
    out.files.emplace_back(to, readFile(from));
  return out;
}

std::vector<std::string> writeImport(const ImportOutput& output, const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const auto& [name, content] : output.files) {
    const fs::path target = fs::path(dir) / name;
    fs::create_directories(target.parent_path(), ec);
    if (ec)
      throw InputError(target.parent_path().string() +
                       ": cannot create the directory: " + ec.message());
    writeFileAtomically(target.string(), content);
  }
  // Is the library where ergon run looks for it?
  std::vector<std::string> notes;
  const std::string modelPath = (fs::path(dir) / output.modelFile).string();
  bool found = false;
  for (const auto& d : model::ComponentLibrary().libraryDirsFor(modelPath))
    found = found || fs::is_regular_file(fs::path(d) / "mechanics3d" / "body.bgm", ec);
  if (!found)
    notes.push_back(modelPath +
                    ": the mechanics3d library is not found from here; set ERGON_LIBRARY_PATH to "
                    "the models/library directory before ergon run");
  return notes;
}

}  // namespace ergon::urdf
