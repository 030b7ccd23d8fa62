#pragma once
// ergon import-urdf: a URDF file to a model (.bgm) and a visual script (.visual), made in
// memory in full before anything is written.

#include <string>
#include <utility>
#include <vector>

#include "ergon/urdf/import_settings.h"
#include "ergon/urdf/urdf_reader.h"

namespace ergon::urdf {

/// What an import writes, all of it checked already.
struct ImportOutput {
  std::string modelFile;  ///< NAME.bgm, NAME the robot's name made a file name
  /// (path relative to the output directory, content): the model, the script, mesh copies.
  std::vector<std::pair<std::string, std::string>> files;
  std::vector<std::string> warnings;
};

/// Reads the URDF at `path` and makes the model and the visual script (see makeModel and
/// makeVisualScript); the mesh files are read. Throws InputError for bad input; writes nothing.
ImportOutput importUrdf(const std::string& path, const ReadOptions& read,
                        const ImportSettings& settings);

/// Writes the files into `dir` (made when missing), each atomically. Warns (in the returned
/// lines) when the mechanics3d library is not found from `dir` as `ergon run` looks for it.
std::vector<std::string> writeImport(const ImportOutput& output, const std::string& dir);

}  // namespace ergon::urdf
