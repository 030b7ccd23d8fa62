#pragma once
// Reading visual scripts (docs/visual-script.md) into a Scene. A script is data only: it runs
// nothing and names no file but its STL meshes, which must lie inside the mesh root.

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <string>

#include "ergon/scene/scene.h"

namespace ergon::scene {

/// Largest script accepted [bytes].
inline constexpr std::size_t kMaxScriptBytes = std::size_t{1} << 20;

/// How a script is read.
struct ScriptOptions {
  /// Directory every mesh file must lie in, after resolving `..` and symbolic links. Empty:
  /// the script's own directory. A program may widen it to an ancestor (e.g. the repository,
  /// so that models/robot-rrp/robot.visual can name ../../stl/robot-rrp/*.stl). A relative
  /// root is taken from the current directory.
  std::filesystem::path meshRoot;
};

/// Reads the script at `path`; mesh paths are relative to the script's directory.
/// Throws InputError "path:line: problem" for every syntax or content error (a mesh path that
/// is absolute, escapes the mesh root, is not an .stl file or does not exist included), and
/// "path: problem" when the file cannot be read or is larger than kMaxScriptBytes.
/// Does not read the meshes (see partMesh).
Scene parseScript(const std::string& path, const ScriptOptions& options = {});

/// Parses script text held in memory; `nameForMessages` names it in errors and `baseDir` is the
/// directory that mesh paths are relative to (and the default mesh root).
Scene parseScriptText(const std::string& text, const std::string& nameForMessages,
                      const std::filesystem::path& baseDir, const ScriptOptions& options = {});

/// The script line that draws `part` (parsed from a script: Part::statement) at `scale` (each
/// factor > 0, along the part's own x, y, z): its words as written, its comment dropped, its
/// `scale` clause replaced (or added at the end) by `scale S` when the three factors are
/// equal, else `scale SX SY SZ`, each number in the shortest text that reads back as exactly
/// it. E.g. `part block file block.stl link 1 scale 0.001` for a part in millimetres.
std::string partStatementWithScale(const Part& part, const Eigen::Vector3d& scale);

}  // namespace ergon::scene
