#pragma once
// Every file of a sweep directory, for comparing two sweeps byte for byte.

#include <filesystem>
#include <map>
#include <string>

#include "ergon/base/file_io.h"

namespace ergon::test {

/// Every regular file under `dir` by its path below it ("runs/run-000001.csv"), with its bytes.
inline std::map<std::string, std::string> sweepFiles(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file())
      files[std::filesystem::relative(e.path(), dir).string()] = readFile(e.path().string());
  return files;
}

}  // namespace ergon::test
