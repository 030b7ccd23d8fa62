#pragma once
// The private directory holding the two FIFOs of a session (docs/protocol.md, "Files").

#include <string>

namespace ergon::ipc {

/// Creates, owns and removes the session directory of the simulation side:
///
///     <base>/ergon-ipc-<uid>-<session>/     mode 0700, locked with flock() while in use
///         owner.pid                         mode 0600, "<pid>\n" of the owning process
///         sim-to-vis                        FIFO 0600, simulation -> visualizer
///         vis-to-sim                        FIFO 0600, visualizer -> simulation
///
/// A directory left behind by a crashed process (nobody holds its lock) is stale and is removed
/// before a new one is made; symbolic links are never followed. Not copyable; movable.
class PipeDirectory {
 public:
  /// Name of the FIFO written by the simulation and read by the visualizer.
  static constexpr const char* kToVisual = "sim-to-vis";
  /// Name of the FIFO written by the visualizer and read by the simulation.
  static constexpr const char* kToSimulation = "vis-to-sim";
  /// Name of the file holding the owner's pid.
  static constexpr const char* kOwnerFile = "owner.pid";
  /// Prefix of every session directory name (followed by "<uid>-<session>").
  static constexpr const char* kNamePrefix = "ergon-ipc-";

  /// No directory.
  PipeDirectory() = default;
  /// Creates the directory `<baseDirectory>/ergon-ipc-<uid>-<session>` with its FIFOs and
  /// takes its lock. An empty `baseDirectory` means defaultBaseDirectory(); an empty `session`
  /// means a unique "<pid>-<random>". Stale session directories of this user in the base
  /// directory are removed first. Throws InputError naming the path when the path is a
  /// symbolic link, not a directory, owned by another user, in use by a live process, or when
  /// a system call fails.
  static PipeDirectory create(const std::string& baseDirectory = "",
                              const std::string& session = "");

  /// Takes over the directory (and its lock) of `other`, which is left empty.
  PipeDirectory(PipeDirectory&& other) noexcept;
  /// Removes this directory, then takes over the one of `other`.
  PipeDirectory& operator=(PipeDirectory&& other) noexcept;
  PipeDirectory(const PipeDirectory&) = delete;
  PipeDirectory& operator=(const PipeDirectory&) = delete;
  /// Removes the directory (see remove()).
  ~PipeDirectory();

  /// The directory path (empty when none); the visualizer gets it on its command line.
  const std::string& path() const { return path_; }
  /// A descriptor of the directory, for openat() (-1 when none).
  int fd() const { return fd_; }
  /// Removes the FIFOs, the pid file and the directory and releases the lock. Idempotent.
  void remove() noexcept;

  /// $XDG_RUNTIME_DIR when it is set, absolute, a directory owned by this user and private
  /// (no group/other permissions); /tmp otherwise.
  static std::string defaultBaseDirectory();
  /// "ergon-ipc-<uid>-<session>". Throws InputError when `session` is not 1 to 64 characters
  /// out of letters, digits, '_', '-' and '.' (or is "." or "..").
  static std::string directoryName(const std::string& session);
  /// Removes the stale session directories of this user in `baseDirectory` (those whose lock
  /// nobody holds). Returns how many were removed; entries it cannot judge are left alone.
  static int removeStale(const std::string& baseDirectory);
  /// True when `path` is a session directory of this user that nobody holds (a crashed owner).
  static bool isStale(const std::string& path);

 private:
  std::string path_;
  int fd_ = -1;  // open directory, holding the flock()
};

}  // namespace ergon::ipc
