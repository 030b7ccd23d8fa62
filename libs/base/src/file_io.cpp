#include "ergon/base/file_io.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include "ergon/base/error.h"
#include "file_io_detail.h"

namespace ergon {

namespace {

using detail::SaveTemporary;

constexpr int kMaxSymlinkHops = 40;          // as the kernel's own limit
constexpr char kTemporaryInfix[] = ".tmp-";  // FILE.tmp-XXXXXX, as mkstemp's template made
constexpr std::size_t kTemporarySuffix = 6;  // the X's

// A descriptor closed at the end of its scope.
class Fd {
 public:
  explicit Fd(int fd = -1) : fd_(fd) {}
  ~Fd() { reset(); }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }
  bool valid() const { return fd_ >= 0; }
  void reset(int fd = -1) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = fd;
  }
  /// Gives up the descriptor without closing it.
  void release() { fd_ = -1; }

 private:
  int fd_;
};

// The text of the current errno.
std::string errnoText() {
  return std::strerror(errno);
}

// True for a letter or digit (the alphabet of mkstemp's X's).
bool isAlphanumeric(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
}

// Follows symbolic links from `path` to the file a save must replace (which need not exist
// yet), so that a save through a link writes the link's target and keeps the link.
std::string resolveSymlinks(const std::string& path) {
  std::string current = path;
  for (int hop = 0; hop < kMaxSymlinkHops; ++hop) {
    // Not a link (or not there): this is the file.
    struct stat st {};
    if (::lstat(current.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return current;

    // The link's text, relative to the link's directory unless absolute.
    std::vector<char> buffer(static_cast<std::size_t>(st.st_size > 0 ? st.st_size : 255) + 1);
    ssize_t n = 0;
    for (;;) {
      n = ::readlink(current.c_str(), buffer.data(), buffer.size());
      if (n < 0)
        throw Error(path + ": cannot read the symbolic link " + current + ": " + errnoText());
      if (static_cast<std::size_t>(n) < buffer.size()) break;
      buffer.resize(2 * buffer.size());
    }
    const std::string link(buffer.data(), static_cast<std::size_t>(n));
    if (link.empty()) return current;
    const std::size_t slash = current.rfind('/');
    current = (link.front() == '/' || slash == std::string::npos)
                  ? link
                  : current.substr(0, slash + 1) + link;
  }
  throw Error(path + ": too many levels of symbolic links");
}

// Splits `path` into its directory ("." when it has none) and its last component.
void splitPath(const std::string& path, std::string& directory, std::string& name) {
  const std::size_t slash = path.rfind('/');
  if (slash == std::string::npos) {
    directory = ".";
    name = path;
  } else {
    directory = slash == 0 ? "/" : path.substr(0, slash);
    name = path.substr(slash + 1);
  }
}

// A fresh temporary name for `name`: name.tmp-XXXXXX with random letters and digits.
std::string temporaryName(const std::string& name) {
  static const char kAlphabet[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  unsigned char random[kTemporarySuffix];
  if (::getrandom(random, sizeof random, GRND_NONBLOCK) != static_cast<ssize_t>(sizeof random)) {
    // No entropy yet: the clock and the pid are unique enough (EEXIST makes us try again).
    auto mix = static_cast<unsigned long long>(
                   std::chrono::steady_clock::now().time_since_epoch().count()) ^
               (static_cast<unsigned long long>(::getpid()) << 32);
    for (unsigned char& r : random) {
      r = static_cast<unsigned char>(mix);
      mix = mix * 6364136223846793005ULL + 1442695040888963407ULL;
    }
  }
  std::string out = name + kTemporaryInfix;
  for (unsigned char r : random)
    out += kAlphabet[r % (sizeof kAlphabet - 1)];
  return out;
}

// Writes all of `content` to `fd`; throws Error naming `path`.
void writeAll(int fd, std::string_view content, const std::string& path) {
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw Error(path + ": write failed: " + errnoText());
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
}

// Gives the unnamed file `fd` the name `name` in `dirFd`: directly with AT_EMPTY_PATH (needs
// CAP_DAC_READ_SEARCH), else through /proc/self/fd. False with errno set when it cannot.
bool linkUnnamed(int fd, int dirFd, const std::string& name) {
  if (::linkat(fd, "", dirFd, name.c_str(), AT_EMPTY_PATH) == 0) return true;
  if (errno == EEXIST) return false;
  const std::string proc = "/proc/self/fd/" + std::to_string(fd);
  return ::linkat(AT_FDCWD, proc.c_str(), dirFd, name.c_str(), AT_SYMLINK_FOLLOW) == 0;
}

// Takes the exclusive lock of the temporary `fd` (held until it is closed).
void lockFile(int fd) {
  while (::flock(fd, LOCK_EX) != 0 && errno == EINTR) {
  }
}

// True when `name` in `dirFd` is the file open as `fd` (same device and inode).
bool namesFile(int dirFd, const std::string& name, int fd) {
  struct stat opened {};
  struct stat named {};
  return ::fstat(fd, &opened) == 0 &&
         ::fstatat(dirFd, name.c_str(), &named, AT_SYMLINK_NOFOLLOW) == 0 &&
         named.st_dev == opened.st_dev && named.st_ino == opened.st_ino;
}

// Removes the stale save temporaries of `name` in the open directory `dirFd` (see
// detail::removeStaleSaveTemporaries).
int removeStale(int dirFd, const std::string& name) {
  // The candidates, by name (a second descriptor: closedir closes the one it is given).
  std::vector<std::string> candidates;
  const int listFd = ::openat(dirFd, ".", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (listFd < 0) return 0;
  DIR* dir = ::fdopendir(listFd);
  if (dir == nullptr) {
    ::close(listFd);
    return 0;
  }
  while (const dirent* entry = ::readdir(dir))
    if (detail::isSaveTemporaryName(entry->d_name, name)) candidates.emplace_back(entry->d_name);
  ::closedir(dir);

  // A candidate goes when it is a regular file of ours with one link that no save holds
  // locked, and the name still names the file inspected.
  int removed = 0;
  for (const std::string& candidate : candidates) {
    Fd fd(::openat(dirFd, candidate.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC));
    if (!fd.valid()) continue;
    struct stat opened {};
    if (::fstat(fd.get(), &opened) != 0 || !S_ISREG(opened.st_mode) ||
        opened.st_uid != ::geteuid() || opened.st_nlink != 1)
      continue;
    if (::flock(fd.get(), LOCK_EX | LOCK_NB) != 0 || !namesFile(dirFd, candidate, fd.get()))
      continue;
    if (::unlinkat(dirFd, candidate.c_str(), 0) == 0) ++removed;
  }
  return removed;
}

}  // namespace

std::string moduleBesideProgram(const std::string& file) {
  std::error_code ec;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return file;
  const std::filesystem::path dir = program.parent_path();
  const std::filesystem::path inLib = dir.parent_path() / "lib" / file;
  if (std::filesystem::exists(inLib, ec)) return inLib.string();
  return (dir / file).string();
}

std::string readFile(const std::string& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
    throw InputError(path + ": is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file: " + std::strerror(errno));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(path + ": read error");
  return buffer.str();
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  detail::writeFileAtomically(path, content, SaveTemporary::Unnamed);
}

namespace detail {

bool isSaveTemporaryName(std::string_view entry, std::string_view fileName) {
  // fileName, the infix, then exactly six letters or digits.
  const std::string_view infix = kTemporaryInfix;
  if (entry.size() != fileName.size() + infix.size() + kTemporarySuffix) return false;
  if (entry.substr(0, fileName.size()) != fileName) return false;
  if (entry.substr(fileName.size(), infix.size()) != infix) return false;
  for (char c : entry.substr(fileName.size() + infix.size()))
    if (!isAlphanumeric(c)) return false;
  return true;
}

int removeStaleSaveTemporaries(const std::string& directory, const std::string& fileName) {
  const Fd dirFd(::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  return dirFd.valid() ? removeStale(dirFd.get(), fileName) : 0;
}

void writeFileAtomically(const std::string& path, const std::string& content,
                         SaveTemporary temporary) {
  AtomicFileWriter writer(path, temporary);
  writer.write(content);
  writer.commit();
}

}  // namespace detail

// What an AtomicFileWriter holds between its pieces.
struct AtomicFileWriter::State {
  std::string path;      ///< as given
  bool special = false;  ///< written straight into a device or FIFO (no replacement)
  Fd dirFd;              ///< the directory of the file to replace
  std::string name;      ///< the file's name in it
  bool exists = false;   ///< whether the file was there
  Fd fd;                 ///< the temporary (or the special file)
  std::string named;     ///< the temporary's name while it has one
  bool done = false;     ///< committed (or failed past the point of return)
};

AtomicFileWriter::AtomicFileWriter(const std::string& path)
    : AtomicFileWriter(path, SaveTemporary::Unnamed) {}

AtomicFileWriter::AtomicFileWriter(const std::string& path, SaveTemporary temporary)
    : state_(std::make_unique<State>()) {
  State& st = *state_;
  st.path = path;
  // A special file (a device such as /dev/null, a FIFO) is written into, not replaced:
  // replacing it by a regular file would break it, and it has no atomic replacement anyway.
  struct stat followed {};
  if (::stat(path.c_str(), &followed) == 0 && !S_ISREG(followed.st_mode) &&
      !S_ISDIR(followed.st_mode)) {
    st.fd.reset(::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC));
    if (!st.fd.valid()) throw Error(path + ": cannot open: " + errnoText());
    st.special = true;
    return;
  }

  // The file to replace is the end of the chain of symbolic links; its directory holds the
  // temporary, so that the final rename stays on one file system.
  std::string directory;
  splitPath(resolveSymlinks(path), directory, st.name);
  if (st.name.empty() || st.name == "." || st.name == "..") throw Error(path + ": not a file name");
  st.dirFd.reset(::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (!st.dirFd.valid())
    throw Error(path + ": cannot open the directory " + directory + ": " + errnoText());

  // What the new file keeps of the old one: its mode, owner and group.
  struct stat old {};
  st.exists = ::fstatat(st.dirFd.get(), st.name.c_str(), &old, AT_SYMLINK_NOFOLLOW) == 0;
  if (st.exists && S_ISDIR(old.st_mode))
    throw Error(path + ": cannot replace file: is a directory");

  // Leftovers of earlier saves that were killed between naming their temporary and the rename.
  removeStale(st.dirFd.get(), st.name);

  // The temporary: unnamed where the file system can (nothing to leave behind if we die), else
  // named. Either is locked while it is ours, so that no other save takes it for stale. A new
  // file gets 0666 less the umask, as any created file. (The unnamed one is readable too, so
  // that its content can be copied should it not get a name.)
  if (temporary == SaveTemporary::Unnamed) {
    st.fd.reset(::openat(st.dirFd.get(), ".", O_TMPFILE | O_RDWR | O_CLOEXEC, 0666));
    if (!st.fd.valid() && errno != EOPNOTSUPP && errno != EISDIR && errno != EINVAL)
      throw Error(path + ": cannot create temporary file: " + errnoText());
  }
  if (st.fd.valid()) {
    lockFile(st.fd.get());
  } else {
    openNamedTemporary();
  }

  // Owner, group (best effort: only root may give a file away) and mode of the old file.
  if (st.exists) {
    if ((old.st_uid != ::geteuid() || old.st_gid != ::getegid()) &&
        ::fchown(st.fd.get(), old.st_uid, old.st_gid) != 0)
      (void)::fchown(st.fd.get(), static_cast<uid_t>(-1), old.st_gid);
    if (::fchmod(st.fd.get(), old.st_mode & 07777) != 0) {
      abandon();
      throw Error(path + ": cannot keep the file's mode: " + errnoText());
    }
  }
}

AtomicFileWriter::~AtomicFileWriter() {
  abandon();
}

void AtomicFileWriter::openNamedTemporary() {
  // A named one is locked at once and checked to be still there under its name (another
  // save's clean-up may have found it in the moment before the lock); else another name.
  State& st = *state_;
  for (int attempt = 0; attempt < 100 && !st.fd.valid(); ++attempt) {
    st.named = temporaryName(st.name);
    st.fd.reset(::openat(st.dirFd.get(), st.named.c_str(),
                         O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666));
    if (!st.fd.valid() && errno != EEXIST) {
      st.named.clear();
      throw Error(st.path + ": cannot create temporary file: " + errnoText());
    }
    if (st.fd.valid()) {
      lockFile(st.fd.get());
      if (!namesFile(st.dirFd.get(), st.named, st.fd.get())) st.fd.reset();
    }
  }
  if (!st.fd.valid()) {
    st.named.clear();
    throw Error(st.path + ": cannot create temporary file: too many name clashes");
  }
}

void AtomicFileWriter::write(std::string_view data) {
  State& st = *state_;
  if (st.done) throw Error(st.path + ": written after it was committed");
  try {
    writeAll(st.fd.get(), data, st.path);
  } catch (...) {
    abandon();
    throw;
  }
}

void AtomicFileWriter::commit() {
  State& st = *state_;
  if (st.done) return;
  if (st.special) {
    st.done = true;
    return;
  }
  try {
    // The content on disk before any name shows it.
    if (::fsync(st.fd.get()) != 0) throw Error(st.path + ": cannot flush file: " + errnoText());

    // An unnamed temporary of a new file becomes the file at once; otherwise it gets a name
    // beside the file first (linkat cannot replace). Where linking fails (no /proc), its
    // content is copied into a named temporary.
    if (st.named.empty()) {
      if (!st.exists && linkUnnamed(st.fd.get(), st.dirFd.get(), st.name)) {
        ::fsync(st.dirFd.get());
        st.done = true;
        return;
      }
      for (int attempt = 0; attempt < 100; ++attempt) {
        const std::string candidate = temporaryName(st.name);
        if (linkUnnamed(st.fd.get(), st.dirFd.get(), candidate)) {
          st.named = candidate;
          break;
        }
        if (errno != EEXIST) break;
      }
      if (st.named.empty()) copyToNamedTemporary();
    }

    // The rename replaces the file in one step: readers see the old bytes or the new ones.
    if (::renameat(st.dirFd.get(), st.named.c_str(), st.dirFd.get(), st.name.c_str()) != 0)
      throw Error(st.path + ": cannot replace file: " + errnoText());
    st.named.clear();
    ::fsync(st.dirFd.get());
    st.done = true;
  } catch (...) {
    abandon();
    throw;
  }
}

void AtomicFileWriter::copyToNamedTemporary() {
  // The unnamed file's content, read back, into a fresh named temporary with its mode.
  State& st = *state_;
  Fd unnamed(st.fd.get());
  st.fd.release();
  struct stat mode {};
  ::fstat(unnamed.get(), &mode);
  openNamedTemporary();
  ::fchmod(st.fd.get(), mode.st_mode & 07777);
  std::vector<char> buffer(std::size_t{1} << 20);
  for (off_t at = 0;;) {
    const ssize_t n = ::pread(unnamed.get(), buffer.data(), buffer.size(), at);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw Error(st.path + ": cannot read the temporary back: " + errnoText());
    if (n == 0) break;
    writeAll(st.fd.get(), std::string_view(buffer.data(), static_cast<std::size_t>(n)), st.path);
    at += n;
  }
  if (::fsync(st.fd.get()) != 0) throw Error(st.path + ": cannot flush file: " + errnoText());
}

void AtomicFileWriter::abandon() noexcept {
  // A named temporary goes; an unnamed one vanishes with its descriptor; the file stays.
  if (!state_ || state_->done) return;
  State& st = *state_;
  if (!st.named.empty()) ::unlinkat(st.dirFd.get(), st.named.c_str(), 0);
  st.named.clear();
  st.fd.reset();
  st.done = true;
}

}  // namespace ergon
