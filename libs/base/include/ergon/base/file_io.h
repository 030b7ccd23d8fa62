#pragma once
// Whole-file reading and atomic writing.

#include <string>

namespace ergon {

/// Reads a whole file; throws InputError naming the path when it cannot be read.
std::string readFile(const std::string& path);

/// Writes `content` to `path` atomically: a temporary file in the same directory is
/// written, flushed to disk and renamed over `path`, so a crash never leaves a partial file.
/// Throws Error naming the path on failure (the old file is then untouched).
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace ergon
