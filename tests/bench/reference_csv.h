#pragma once
// The reference programs' output (chain_ida_reference, robot_mujoco_benchmark): their CSV text
// written whole to a file, or to standard output when no file is named. Header-only and free
// of the Ergon libraries, which the references do not link.

#include <cstdio>
#include <stdexcept>
#include <string>

namespace ergon::bench {

/// Writes `csv` to `file` ("" for standard output); throws std::runtime_error naming the file
/// when it cannot be written or closed.
inline void writeReferenceCsv(const std::string& csv, const std::string& file) {
  std::FILE* out = file.empty() ? stdout : std::fopen(file.c_str(), "wb");
  if (!out) throw std::runtime_error("cannot write " + file);
  const bool written = std::fwrite(csv.data(), 1, csv.size(), out) == csv.size();
  const bool closed = out == stdout ? std::fflush(out) == 0 : std::fclose(out) == 0;
  if (!written || !closed)
    throw std::runtime_error("cannot write " + (file.empty() ? "stdout" : file));
}

}  // namespace ergon::bench
