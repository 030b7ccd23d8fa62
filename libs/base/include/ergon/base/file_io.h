#pragma once
// Whole-file reading and atomic writing.

#include <string>

namespace ergon {

/// Reads a whole file; throws InputError naming the path when it cannot be read.
std::string readFile(const std::string& path);

/// Writes `content` to `path` atomically: whatever happens (the process killed at any moment
/// included), the file holds either its old bytes or the new ones, and no temporary file
/// stays behind once the next save of the same file has run (docs/reliability.md).
///
/// The content goes into an unnamed temporary file (O_TMPFILE) in the file's directory,
/// flushed to disk, then linked under a temporary name beside the file and renamed over it (a
/// new file is linked under its own name directly). Where the file system has no unnamed
/// files, a named temporary `FILE.tmp-XXXXXX` is used from the start. A temporary is locked
/// (flock) while its save runs; every save first removes the temporaries of its file whose
/// lock is free, i.e. those of saves that were killed.
///
/// A symbolic link is followed: its target is replaced and the link stays. An existing file
/// keeps its mode (and, where permitted, its owner and group); a new one gets 0666 less the
/// umask. A special file that exists (a device such as /dev/null, a FIFO) is written into
/// rather than replaced (not atomically: it has no atomic replacement). Throws Error naming
/// the path on failure (the old file is then untouched).
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace ergon
