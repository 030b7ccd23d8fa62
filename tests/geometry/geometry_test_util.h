#pragma once
// Helpers shared by the geometry tests: scratch files, error messages, relative errors.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "error_checks.h"
#include "ergon/base/error.h"

namespace ergon::geometry::test {

using ::ergon::test::contains;
using ::ergon::test::inputErrorOf;

/// A file in the temporary directory, unique to this process (ctest runs each test case in
/// its own process, possibly in parallel), removed when the object goes.
class ScratchFile {
 public:
  explicit ScratchFile(const std::string& name)
      : path_((std::filesystem::temp_directory_path() /
               ("ergon-geometry-" + std::to_string(::getpid()) + "-" + name))
                  .string()) {}
  ~ScratchFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// Writes `bytes` to `path` as they are.
inline void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}



/// |got - want| / |want|.
inline double relativeError(double got, double want) {
  return std::abs(got - want) / std::abs(want);
}

}  // namespace ergon::geometry::test
