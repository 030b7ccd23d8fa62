#include "ergon/base/file_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "ergon/base/error.h"

namespace ergon {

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
  // Temporary file beside the target so that rename() stays on one file system.
  std::string tmpl = path + ".tmp-XXXXXX";
  int fd = mkstemp(tmpl.data());
  if (fd < 0) throw Error(path + ": cannot create temporary file: " + std::strerror(errno));
  fchmod(fd, 0644);

  // Write everything, then flush to disk before the rename makes it visible.
  const char* data = content.data();
  size_t left = content.size();
  while (left > 0) {
    ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      std::string reason = std::strerror(errno);
      ::close(fd);
      ::unlink(tmpl.c_str());
      throw Error(path + ": write failed: " + reason);
    }
    data += n;
    left -= static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    std::string reason = std::strerror(errno);
    ::unlink(tmpl.c_str());
    throw Error(path + ": cannot flush file: " + reason);
  }
  if (std::rename(tmpl.c_str(), path.c_str()) != 0) {
    std::string reason = std::strerror(errno);
    ::unlink(tmpl.c_str());
    throw Error(path + ": cannot replace file: " + reason);
  }
}

}  // namespace ergon
