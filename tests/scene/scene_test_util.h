#pragma once
// Helpers shared by the scene tests: scratch directories, error messages.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "error_checks.h"
#include "ergon/base/error.h"
#include "ergon/geometry/primitives.h"
#include "ergon/geometry/stl_writer.h"

namespace ergon::scene::test {

using ::ergon::test::contains;
using ::ergon::test::inputErrorOf;

/// A directory in the temporary directory, unique to this process and `name` (ctest runs test
/// cases in parallel processes), removed with its content when the object goes.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("ergon-scene-" + std::to_string(::getpid()) + "-" + name)) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
    path_ = std::filesystem::canonical(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// Writes `text` to `path` as it is, creating the parent directories.
inline void writeText(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

/// Writes a box of sides `ax`, `ay`, `az` (in the file's units) as a binary STL at `path`.
inline void writeBoxStl(const std::filesystem::path& path, double ax = 0.01, double ay = 0.02,
                        double az = 0.03) {
  std::filesystem::create_directories(path.parent_path());
  geometry::writeBinaryStl(geometry::makeBox(ax, ay, az), path.string(), "test box");
}



}  // namespace ergon::scene::test
