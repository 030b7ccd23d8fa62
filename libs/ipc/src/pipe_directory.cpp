// Creation, stale-cleaning and removal of the private session directory.

#include "ergon/ipc/pipe_directory.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <random>
#include <vector>

#include "ergon/base/error.h"
#include "ergon/ipc/session_owner.h"
#include "posix_util.h"

namespace ergon::ipc {

namespace {

using detail::errnoText;
using detail::UniqueFd;

// Throws InputError "<path>: <what>".
[[noreturn]] void refuse(const std::string& path, const std::string& what) {
  throw InputError("ipc directory " + path + ": " + what);
}

// Throws InputError "<path>: <what>: strerror(errno)".
[[noreturn]] void refuseErrno(const std::string& path, const std::string& what) {
  int err = errno;
  refuse(path, what + ": " + errnoText(err));
}

// A unique session name "<pid>-<8 hex digits>".
std::string uniqueSession() {
  std::random_device device;
  unsigned value = device();
  char hex[9];
  static const char digits[] = "0123456789abcdef";
  for (int i = 7; i >= 0; --i) {
    hex[i] = digits[value & 0xfu];
    value >>= 4;
  }
  hex[8] = '\0';
  return std::to_string(getpid()) + "-" + hex;
}

// Removes the entries of the locked directory `dirFd` (files and FIFOs only) and then the
// directory at `path`, provided it is still the same directory. Returns false when it holds
// something unexpected (a subdirectory) and was left alone.
bool removeContents(int dirFd, const std::string& path) {
  // List the entries through a duplicate descriptor (closedir closes it).
  int listFd = fcntl(dirFd, F_DUPFD_CLOEXEC, 0);
  if (listFd < 0) return false;
  DIR* dir = fdopendir(listFd);
  if (!dir) {
    ::close(listFd);
    return false;
  }
  std::vector<std::string> names;
  bool onlyFiles = true;
  while (dirent* entry = readdir(dir)) {
    std::string name = entry->d_name;
    if (name == "." || name == "..") continue;
    struct stat st {};
    if (fstatat(dirFd, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISDIR(st.st_mode))
      onlyFiles = false;
    names.push_back(name);
  }
  closedir(dir);
  if (!onlyFiles) return false;

  // Unlink the entries (a symlink is removed itself, never followed).
  for (const auto& name : names)
    unlinkat(dirFd, name.c_str(), 0);

  // Remove the directory itself if the path still names it.
  struct stat atPath {
  }, held{};
  if (lstat(path.c_str(), &atPath) != 0 || fstat(dirFd, &held) != 0) return true;
  if (atPath.st_dev != held.st_dev || atPath.st_ino != held.st_ino) return true;
  return rmdir(path.c_str()) == 0 || errno == ENOENT;
}

// Opens the session directory at `path` without following a symlink and checks that it is a
// directory owned by this user. Throws InputError otherwise; returns an invalid fd if absent.
UniqueFd openOwnDirectory(const std::string& path) {
  struct stat st {};
  if (lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return UniqueFd();
    refuseErrno(path, "cannot inspect");
  }
  if (S_ISLNK(st.st_mode)) refuse(path, "is a symbolic link; refusing to follow it");
  if (!S_ISDIR(st.st_mode)) refuse(path, "exists and is not a directory");
  if (st.st_uid != geteuid())
    refuse(path, "is owned by another user (uid " + std::to_string(st.st_uid) + ")");
  UniqueFd fd(open(path.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
  if (!fd.valid()) {
    if (errno == ENOENT) return UniqueFd();
    refuseErrno(path, "cannot open");
  }
  return fd;
}

// Writes "<pid>\n" into a new owner file of `dirFd`, mode 0600.
void writeOwnerFile(int dirFd, const std::string& path) {
  UniqueFd fd(openat(dirFd, PipeDirectory::kOwnerFile,
                     O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600));
  if (!fd.valid()) refuseErrno(path, "cannot create the owner file");
  fchmod(fd.get(), 0600);
  std::string text = std::to_string(getpid()) + "\n";
  if (write(fd.get(), text.data(), text.size()) != static_cast<ssize_t>(text.size()))
    refuseErrno(path, "cannot write the owner file");
}

// Creates the FIFO `name` in `dirFd`, mode 0600 whatever the umask.
void makeFifo(int dirFd, const char* name, const std::string& path) {
  if (mkfifoat(dirFd, name, 0600) != 0)
    refuseErrno(path, std::string("cannot create the FIFO ") + name);
  if (fchmodat(dirFd, name, 0600, 0) != 0)
    refuseErrno(path, std::string("cannot chmod the FIFO ") + name);
}

}  // namespace

PipeDirectory::PipeDirectory(PipeDirectory&& other) noexcept
    : path_(std::move(other.path_)), fd_(other.fd_) {
  other.path_.clear();
  other.fd_ = -1;
}

PipeDirectory& PipeDirectory::operator=(PipeDirectory&& other) noexcept {
  if (this != &other) {
    remove();
    path_ = std::move(other.path_);
    fd_ = other.fd_;
    other.path_.clear();
    other.fd_ = -1;
  }
  return *this;
}

PipeDirectory::~PipeDirectory() {
  remove();
}

std::string PipeDirectory::defaultBaseDirectory() {
  // $XDG_RUNTIME_DIR if it is a private directory of ours, else /tmp.
  const char* xdg = std::getenv("XDG_RUNTIME_DIR");
  if (xdg && xdg[0] == '/') {
    struct stat st {};
    if (stat(xdg, &st) == 0 && S_ISDIR(st.st_mode) && st.st_uid == geteuid() &&
        (st.st_mode & 077) == 0)
      return xdg;
  }
  return "/tmp";
}

std::string PipeDirectory::directoryName(const std::string& session) {
  // Check the session name, then prefix it with the uid.
  bool ok = !session.empty() && session.size() <= 64 && session != "." && session != "..";
  for (char c : session)
    ok = ok && ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                c == '_' || c == '-' || c == '.');
  if (!ok)
    throw InputError("ipc session name '" + session +
                     "' is not 1 to 64 characters out of letters, digits, '_', '-', '.'");
  return kNamePrefix + std::to_string(geteuid()) + "-" + session;
}

bool PipeDirectory::isStale(const std::string& path) {
  // Stale: a directory of ours whose lock can be taken (its owner is dead).
  UniqueFd fd;
  try {
    fd = openOwnDirectory(path);
  } catch (const InputError&) {
    return false;
  }
  if (!fd.valid()) return false;
  return flock(fd.get(), LOCK_EX | LOCK_NB) == 0;
}

int PipeDirectory::removeStale(const std::string& baseDirectory) {
  // Scan the base directory for "ergon-ipc-<uid>-*" entries.
  DIR* dir = opendir(baseDirectory.c_str());
  if (!dir) return 0;
  std::string prefix = kNamePrefix + std::to_string(geteuid()) + "-";
  std::vector<std::string> candidates;
  while (dirent* entry = readdir(dir)) {
    std::string name = entry->d_name;
    if (name.compare(0, prefix.size(), prefix) == 0) candidates.push_back(name);
  }
  closedir(dir);

  // Remove each one whose lock can be taken; anything odd is left alone.
  int removed = 0;
  for (const auto& name : candidates) {
    std::string path = baseDirectory + "/" + name;
    try {
      UniqueFd fd = openOwnDirectory(path);
      if (!fd.valid() || flock(fd.get(), LOCK_EX | LOCK_NB) != 0) continue;
      if (removeContents(fd.get(), path)) ++removed;
    } catch (const InputError&) {
      continue;
    }
  }
  return removed;
}

PipeDirectory PipeDirectory::create(const std::string& baseDirectory, const std::string& session) {
  // The base directory must exist; stale sessions in it go first.
  std::string base = baseDirectory.empty() ? defaultBaseDirectory() : baseDirectory;
  while (base.size() > 1 && base.back() == '/')
    base.pop_back();
  struct stat baseStat {};
  if (stat(base.c_str(), &baseStat) != 0 || !S_ISDIR(baseStat.st_mode))
    refuse(base, "the base directory does not exist");
  removeStale(base);
  std::string path = base + "/" + directoryName(session.empty() ? uniqueSession() : session);

  // A few attempts, in case a concurrent cleaner removes the directory while we make it.
  for (int attempt = 0; attempt < 5; ++attempt) {
    // An existing entry: a symlink or foreign entry is refused, a stale one is cleaned.
    UniqueFd existing = openOwnDirectory(path);
    if (existing.valid()) {
      if (flock(existing.get(), LOCK_EX | LOCK_NB) != 0) {
        long pid = sessionOwnerPid(existing.get());
        refuse(path, "is in use by a running process" +
                         (pid > 0 ? " (pid " + std::to_string(pid) + ")" : std::string()));
      }
      if (!removeContents(existing.get(), path))
        refuse(path, "is stale but holds unexpected entries; remove it by hand");
      existing.reset();
    }

    // Make the directory and take its lock.
    if (mkdir(path.c_str(), 0700) != 0) {
      if (errno == EEXIST) continue;
      refuseErrno(path, "cannot create");
    }
    UniqueFd fd(open(path.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
    if (!fd.valid()) continue;
    if (flock(fd.get(), LOCK_EX | LOCK_NB) != 0) continue;

    // The locked directory must still be the one at the path, ours and private.
    struct stat held {
    }, atPath{};
    if (fstat(fd.get(), &held) != 0 || lstat(path.c_str(), &atPath) != 0 ||
        held.st_dev != atPath.st_dev || held.st_ino != atPath.st_ino)
      continue;
    if (held.st_uid != geteuid()) refuse(path, "was created with another owner");
    if (fchmod(fd.get(), 0700) != 0) refuseErrno(path, "cannot chmod");

    // The owner file and the two FIFOs; on failure the half-made directory goes again.
    PipeDirectory result;
    result.path_ = path;
    result.fd_ = fd.release();
    writeOwnerFile(result.fd_, path);
    makeFifo(result.fd_, kToVisual, path);
    makeFifo(result.fd_, kToSimulation, path);
    return result;
  }
  refuse(path, "could not be created (another process keeps interfering)");
}

void PipeDirectory::remove() noexcept {
  // Unlink the known entries, then the directory if the path still names it; drop the lock.
  if (fd_ < 0) return;
  unlinkat(fd_, kToVisual, 0);
  unlinkat(fd_, kToSimulation, 0);
  unlinkat(fd_, kOwnerFile, 0);
  struct stat held {
  }, atPath{};
  if (fstat(fd_, &held) == 0 && lstat(path_.c_str(), &atPath) == 0 &&
      held.st_dev == atPath.st_dev && held.st_ino == atPath.st_ino)
    rmdir(path_.c_str());
  ::close(fd_);
  fd_ = -1;
  path_.clear();
}

}  // namespace ergon::ipc
