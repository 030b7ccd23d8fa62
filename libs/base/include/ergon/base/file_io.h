#pragma once
// Whole-file reading and atomic writing.

#include <memory>
#include <string>
#include <string_view>

namespace ergon {

/// Reads a whole file; throws InputError naming the path when it cannot be read.
std::string readFile(const std::string& path);

/// Where the running program's loadable module `file` is: <program dir>/../lib/FILE when that
/// exists (the build and install layout), else <program dir>/FILE.
std::string moduleBesideProgram(const std::string& file);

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

namespace detail {
enum class SaveTemporary : int;
}

/// A file written atomically in pieces (a run's CSV as its rows come): the content goes into
/// the temporary as it is written, and commit() puts it in place as writeFileAtomically does
/// (which is this writer with one piece). Destroyed without commit(), or after a failure, it
/// leaves the file as it was and no temporary. Throws Error naming the path on failure.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(const std::string& path);
  /// With the kind of temporary given (tests; see file_io_detail.h).
  AtomicFileWriter(const std::string& path, detail::SaveTemporary temporary);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  /// Appends `data` to the new content.
  void write(std::string_view data);
  /// Puts the new content in place of the file.
  void commit();

 private:
  struct State;
  void openNamedTemporary();
  void copyToNamedTemporary();
  void abandon() noexcept;
  std::unique_ptr<State> state_;
};

}  // namespace ergon
