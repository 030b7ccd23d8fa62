// The private session directory: permissions, symlinks, stale directories, removal.

#include "ergon/ipc/pipe_directory.h"

#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/stat.h>

#include <fstream>

#include "ergon/base/error.h"
#include "ipc_test_util.h"

namespace ergon::ipc {
namespace {

using test::TempDir;

// The st_mode of `path`, not following a link.
mode_t modeOf(const std::string& path) {
  struct stat st {};
  EXPECT_EQ(lstat(path.c_str(), &st), 0) << path;
  return st.st_mode;
}

bool exists(const std::string& path) {
  struct stat st {};
  return lstat(path.c_str(), &st) == 0;
}

// The pid of a process that has exited and been reaped (dead for sure).
pid_t deadPid() {
  pid_t pid = fork();
  if (pid == 0) _exit(0);
  waitpid(pid, nullptr, 0);
  return pid;
}

// Makes what a crashed simulation leaves behind: directory, owner.pid of a dead process, FIFOs.
std::string makeCrashedDirectory(const std::string& base, const std::string& session) {
  std::string path = base + "/" + PipeDirectory::directoryName(session);
  EXPECT_EQ(mkdir(path.c_str(), 0700), 0);
  std::ofstream(path + "/owner.pid") << deadPid() << "\n";
  EXPECT_EQ(mkfifo((path + "/sim-to-vis").c_str(), 0600), 0);
  EXPECT_EQ(mkfifo((path + "/vis-to-sim").c_str(), 0600), 0);
  return path;
}

TEST(PipeDirectory, PermissionsAndLayout) {
  TempDir base;
  umask(0);  // a careless umask must not widen the permissions
  std::string path;
  {
    PipeDirectory dir = PipeDirectory::create(base.path(), "perm");
    umask(022);
    path = dir.path();
    EXPECT_EQ(path, base.path() + "/ergon-ipc-" + std::to_string(geteuid()) + "-perm");
    EXPECT_TRUE(S_ISDIR(modeOf(path)));
    EXPECT_EQ(modeOf(path) & 07777, 0700u);
    for (const char* fifo : {PipeDirectory::kToVisual, PipeDirectory::kToSimulation}) {
      EXPECT_TRUE(S_ISFIFO(modeOf(path + "/" + fifo))) << fifo;
      EXPECT_EQ(modeOf(path + "/" + fifo) & 07777, 0600u) << fifo;
    }
    EXPECT_EQ(modeOf(path + "/owner.pid") & 07777, 0600u);
    std::ifstream pidFile(path + "/owner.pid");
    long pid = 0;
    pidFile >> pid;
    EXPECT_EQ(pid, getpid());
  }
  // Removed at the end.
  EXPECT_FALSE(exists(path));
}

TEST(PipeDirectory, DefaultSessionNamesAreUnique) {
  TempDir base;
  PipeDirectory a = PipeDirectory::create(base.path());
  PipeDirectory b = PipeDirectory::create(base.path());
  EXPECT_NE(a.path(), b.path());
  EXPECT_NE(a.path().find("ergon-ipc-" + std::to_string(geteuid()) + "-" +
                          std::to_string(getpid()) + "-"),
            std::string::npos);
}

TEST(PipeDirectory, SymlinkAtThePathIsRefusedNotFollowed) {
  TempDir base, target;
  std::string path = base.path() + "/" + PipeDirectory::directoryName("evil");
  ASSERT_EQ(symlink(target.path().c_str(), path.c_str()), 0);
  try {
    PipeDirectory::create(base.path(), "evil");
    FAIL() << "a symlink was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("symbolic link"), std::string::npos) << e.what();
  }
  // Nothing was made in the link's target, and the link is still there.
  EXPECT_TRUE(std::filesystem::is_empty(target.path()));
  EXPECT_TRUE(S_ISLNK(modeOf(path)));
  // A symlink to a dangling target as well.
  std::string dangling = base.path() + "/" + PipeDirectory::directoryName("dangling");
  ASSERT_EQ(symlink((target.path() + "/nothing").c_str(), dangling.c_str()), 0);
  EXPECT_THROW(PipeDirectory::create(base.path(), "dangling"), InputError);
  EXPECT_FALSE(exists(target.path() + "/nothing"));
}

TEST(PipeDirectory, RegularFileAtThePathIsRefused) {
  TempDir base;
  std::ofstream(base.path() + "/" + PipeDirectory::directoryName("file")) << "x";
  EXPECT_THROW(PipeDirectory::create(base.path(), "file"), InputError);
}

TEST(PipeDirectory, BadSessionNameIsRefused) {
  TempDir base;
  EXPECT_THROW(PipeDirectory::create(base.path(), "../x"), InputError);
  EXPECT_THROW(PipeDirectory::create(base.path(), ".."), InputError);
  EXPECT_THROW(PipeDirectory::create(base.path(), std::string(65, 'a')), InputError);
}

TEST(PipeDirectory, StaleDirectoryOfADeadProcessIsCleaned) {
  TempDir base;
  std::string path = makeCrashedDirectory(base.path(), "crashed");
  EXPECT_TRUE(PipeDirectory::isStale(path));
  // The same session name can be used again: the stale directory is replaced.
  PipeDirectory dir = PipeDirectory::create(base.path(), "crashed");
  EXPECT_EQ(dir.path(), path);
  std::ifstream pidFile(path + "/owner.pid");
  long pid = 0;
  pidFile >> pid;
  EXPECT_EQ(pid, getpid());
  EXPECT_FALSE(PipeDirectory::isStale(path));
}

TEST(PipeDirectory, StaleDirectoriesAreSweptOnStart) {
  TempDir base;
  std::string a = makeCrashedDirectory(base.path(), "old-a");
  std::string b = makeCrashedDirectory(base.path(), "old-b");
  std::string other = base.path() + "/unrelated";
  ASSERT_EQ(mkdir(other.c_str(), 0700), 0);
  PipeDirectory dir = PipeDirectory::create(base.path(), "new");
  EXPECT_FALSE(exists(a));
  EXPECT_FALSE(exists(b));
  EXPECT_TRUE(exists(other));  // not ours to judge
  EXPECT_TRUE(exists(dir.path()));
}

TEST(PipeDirectory, DirectoryInUseIsRefusedAndKept) {
  TempDir base;
  PipeDirectory live = PipeDirectory::create(base.path(), "live");
  EXPECT_FALSE(PipeDirectory::isStale(live.path()));
  try {
    PipeDirectory::create(base.path(), "live");
    FAIL() << "a live directory was taken over";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pid " + std::to_string(getpid())), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(PipeDirectory::removeStale(base.path()), 0);
  EXPECT_TRUE(exists(live.path() + "/sim-to-vis"));
}

TEST(PipeDirectory, CrashedOwnerProcessIsCleaned) {
  // A child creates a directory and is killed with SIGKILL: the directory stays behind, stale.
  TempDir base;
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  test::Child child([&] {
    PipeDirectory dir = PipeDirectory::create(base.path(), "killed");
    (void)!write(ready[1], "x", 1);
    pause();
  });
  char c;
  ASSERT_EQ(read(ready[0], &c, 1), 1);
  std::string path = base.path() + "/" + PipeDirectory::directoryName("killed");
  EXPECT_FALSE(PipeDirectory::isStale(path));
  kill(child.pid(), SIGKILL);
  child.wait();
  EXPECT_TRUE(exists(path));
  EXPECT_TRUE(PipeDirectory::isStale(path));
  EXPECT_EQ(PipeDirectory::removeStale(base.path()), 1);
  EXPECT_FALSE(exists(path));
  close(ready[0]);
  close(ready[1]);
}

TEST(PipeDirectory, MoveAndExplicitRemove) {
  TempDir base;
  PipeDirectory a = PipeDirectory::create(base.path(), "move");
  std::string path = a.path();
  PipeDirectory b = std::move(a);
  EXPECT_TRUE(a.path().empty());
  EXPECT_EQ(b.path(), path);
  b.remove();
  b.remove();
  EXPECT_FALSE(exists(path));
}

TEST(PipeDirectory, DefaultBaseIsXdgRuntimeDirWhenPrivate) {
  TempDir xdg;
  const char* old = std::getenv("XDG_RUNTIME_DIR");
  std::string saved = old ? old : "";
  ASSERT_EQ(chmod(xdg.path().c_str(), 0700), 0);
  setenv("XDG_RUNTIME_DIR", xdg.path().c_str(), 1);
  EXPECT_EQ(PipeDirectory::defaultBaseDirectory(), xdg.path());
  ASSERT_EQ(chmod(xdg.path().c_str(), 0755), 0);
  EXPECT_EQ(PipeDirectory::defaultBaseDirectory(), "/tmp");
  setenv("XDG_RUNTIME_DIR", "relative/path", 1);
  EXPECT_EQ(PipeDirectory::defaultBaseDirectory(), "/tmp");
  if (old)
    setenv("XDG_RUNTIME_DIR", saved.c_str(), 1);
  else
    unsetenv("XDG_RUNTIME_DIR");
}

}  // namespace
}  // namespace ergon::ipc
