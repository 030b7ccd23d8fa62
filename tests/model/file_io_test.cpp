// Tests of libs/base/src/file_io.cpp: readFile and writeFileAtomically (kept beside the
// model tests, whose saving goes through it). Saves killed at random moments and the kinds of
// temporary are tested in tests/base/atomic_save_test.cpp.

#include "ergon/base/file_io.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <set>
#include <thread>

#include "ergon/base/error.h"
#include "model_test_util.h"

namespace ergon {
namespace {

namespace fs = std::filesystem;
using model_test::readText;
using model_test::TempDir;
using model_test::writeText;

// Names of the entries of a directory.
std::set<std::string> listing(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir))
    names.insert(entry.path().filename().string());
  return names;
}

// Runs `f`, expects an ergon::Error whose message contains `part`.
template <typename F>
void expectErrorNaming(F f, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no exception";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------------------------------
// readFile
// ---------------------------------------------------------------------------------------

// readFile returns the bytes exactly, NUL bytes and CRLF included.
TEST(ReadFile, ReturnsTheBytesExactly) {
  TempDir dir;
  const std::string content("line1\r\nnul\0byte\n\xff", 17);
  writeText(dir.file("f.bin"), content);
  EXPECT_EQ(readFile(dir.file("f.bin")), content);
  writeText(dir.file("empty"), "");
  EXPECT_EQ(readFile(dir.file("empty")), "");
}

// A missing file is an InputError naming the path.
TEST(ReadFile, MissingFileIsAnInputErrorNamingThePath) {
  TempDir dir;
  try {
    readFile(dir.file("absent.txt"));
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(dir.file("absent.txt")), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------------------------------
// writeFileAtomically
// ---------------------------------------------------------------------------------------

// The permission bits of a file (following links).
unsigned modeOf(const std::string& path) {
  struct stat st {};
  EXPECT_EQ(::stat(path.c_str(), &st), 0) << path;
  return st.st_mode & 07777;
}

// The process's umask (set and restored).
unsigned currentUmask() {
  const mode_t mask = ::umask(022);
  ::umask(mask);
  return mask;
}

// A new file gets the content, mode 0666 less the umask (0644 under the usual 022), and
// nothing else appears in the directory.
TEST(WriteFileAtomically, WritesANewFile) {
  TempDir dir;
  const std::string content("hello\0world\n", 12);
  writeFileAtomically(dir.file("new.bgm"), content);
  EXPECT_EQ(readText(dir.file("new.bgm")), content);
  EXPECT_EQ(listing(dir.path()), std::set<std::string>{"new.bgm"});
  EXPECT_EQ(modeOf(dir.file("new.bgm")), 0666u & ~currentUmask());
}

// An existing file keeps its mode: private, executable, read-only alike.
TEST(WriteFileAtomically, KeepsTheModeOfAnExistingFile) {
  TempDir dir;
  for (unsigned mode : {0600u, 0755u, 0444u, 0640u}) {
    const std::string file = dir.file("m" + std::to_string(mode));
    writeText(file, "old");
    ASSERT_EQ(::chmod(file.c_str(), mode), 0);
    writeFileAtomically(file, "new");
    EXPECT_EQ(readText(file), "new");
    EXPECT_EQ(modeOf(file), mode);
  }
}

// An existing file keeps its owner and group (only root may give a file away: skipped
// otherwise).
TEST(WriteFileAtomically, KeepsTheOwnerOfAnExistingFile) {
  if (::geteuid() != 0) GTEST_SKIP() << "only root can make a file another user's";
  TempDir dir;
  const std::string file = dir.file("theirs.bgm");
  writeText(file, "old");
  ASSERT_EQ(::chown(file.c_str(), 4321, 4322), 0);
  writeFileAtomically(file, "new");
  struct stat st {};
  ASSERT_EQ(::stat(file.c_str(), &st), 0);
  EXPECT_EQ(st.st_uid, 4321u);
  EXPECT_EQ(st.st_gid, 4322u);
  EXPECT_EQ(readText(file), "new");
}

// A save through a symbolic link writes the link's target (relative to the link's directory,
// through a chain of links, or absolute) and leaves the link a link with the same text.
TEST(WriteFileAtomically, WritesThroughSymbolicLinksToTheirTarget) {
  TempDir dir;
  writeText(dir.file("real/model.bgm"), "old");
  ASSERT_EQ(::chmod(dir.file("real/model.bgm").c_str(), 0600), 0);
  ASSERT_EQ(::symlink("real/model.bgm", dir.file("link.bgm").c_str()), 0);
  ASSERT_EQ(::symlink("link.bgm", dir.file("chain.bgm").c_str()), 0);
  ASSERT_EQ(::symlink(dir.file("real/model.bgm").c_str(), dir.file("absolute.bgm").c_str()), 0);

  writeFileAtomically(dir.file("link.bgm"), "through the link");
  EXPECT_EQ(readText(dir.file("real/model.bgm")), "through the link");
  writeFileAtomically(dir.file("chain.bgm"), "through the chain");
  EXPECT_EQ(readText(dir.file("real/model.bgm")), "through the chain");
  writeFileAtomically(dir.file("absolute.bgm"), "through the absolute link");
  EXPECT_EQ(readText(dir.file("real/model.bgm")), "through the absolute link");

  EXPECT_TRUE(fs::is_symlink(dir.file("link.bgm")));
  EXPECT_EQ(fs::read_symlink(dir.file("link.bgm")), "real/model.bgm");
  EXPECT_EQ(fs::read_symlink(dir.file("chain.bgm")), "link.bgm");
  EXPECT_EQ(modeOf(dir.file("real/model.bgm")), 0600u);
  EXPECT_EQ(listing(dir.file("real")), std::set<std::string>{"model.bgm"});
  EXPECT_EQ(listing(dir.path()),
            (std::set<std::string>{"real", "link.bgm", "chain.bgm", "absolute.bgm"}));
}

// A dangling link: the save creates its target and keeps the link.
TEST(WriteFileAtomically, ADanglingLinkGetsItsTargetCreated) {
  TempDir dir;
  ASSERT_EQ(::symlink("new.bgm", dir.file("link.bgm").c_str()), 0);
  writeFileAtomically(dir.file("link.bgm"), "created");
  EXPECT_EQ(readText(dir.file("new.bgm")), "created");
  EXPECT_TRUE(fs::is_symlink(dir.file("link.bgm")));
}

// A loop of links: Error naming the path, nothing created.
TEST(WriteFileAtomically, ALoopOfLinksIsAnErrorNamingThePath) {
  TempDir dir;
  ASSERT_EQ(::symlink("b.bgm", dir.file("a.bgm").c_str()), 0);
  ASSERT_EQ(::symlink("a.bgm", dir.file("b.bgm").c_str()), 0);
  expectErrorNaming([&] { writeFileAtomically(dir.file("a.bgm"), "x"); }, dir.file("a.bgm"));
  EXPECT_EQ(listing(dir.path()), (std::set<std::string>{"a.bgm", "b.bgm"}));
}

// A FIFO (like a device such as /dev/null) is written into, not replaced by a regular file.
TEST(WriteFileAtomically, AFifoIsWrittenIntoNotReplaced) {
  TempDir dir;
  const std::string fifo = dir.file("pipe.csv");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = readText(fifo); });
  writeFileAtomically(fifo, "t,x\n0,1\n");
  reader.join();
  EXPECT_EQ(received, "t,x\n0,1\n");
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  EXPECT_EQ(listing(dir.path()), std::set<std::string>{"pipe.csv"});
}

// A temporary left by a killed save (FILE.tmp-XXXXXX, nobody holding it) goes at the next
// save of that file; other files' are not touched. (tests/base kills real saves.)
TEST(WriteFileAtomically, TheNextSaveRemovesATemporaryAKilledSaveLeft) {
  TempDir dir;
  writeText(dir.file("model.bgm"), "old");
  writeText(dir.file("model.bgm.tmp-a1B2c3"), std::string(100000, 'x'));
  writeText(dir.file("other.bgm.tmp-a1B2c3"), "another file's");
  writeFileAtomically(dir.file("model.bgm"), "new");
  EXPECT_EQ(readText(dir.file("model.bgm")), "new");
  EXPECT_EQ(listing(dir.path()), (std::set<std::string>{"model.bgm", "other.bgm.tmp-a1B2c3"}));
}

// An empty and a large content are written whole.
TEST(WriteFileAtomically, WritesEmptyAndLargeContent) {
  TempDir dir;
  writeFileAtomically(dir.file("empty"), "");
  EXPECT_TRUE(fs::exists(dir.file("empty")));
  EXPECT_EQ(fs::file_size(dir.file("empty")), 0u);
  std::string big(5 * 1024 * 1024 + 7, 'x');
  for (size_t i = 0; i < big.size(); i += 4099)
    big[i] = static_cast<char>('a' + i % 26);
  writeFileAtomically(dir.file("big"), big);
  EXPECT_EQ(readText(dir.file("big")), big);
}

// An existing file is replaced (shorter content: no stale tail), and no temporary remains.
TEST(WriteFileAtomically, ReplacesAnExistingFile) {
  TempDir dir;
  writeText(dir.file("model.bgm"), "old content that is rather long\n");
  writeText(dir.file("neighbour.txt"), "unrelated");
  writeFileAtomically(dir.file("model.bgm"), "new\n");
  EXPECT_EQ(readText(dir.file("model.bgm")), "new\n");
  EXPECT_EQ(readText(dir.file("neighbour.txt")), "unrelated");
  EXPECT_EQ(listing(dir.path()), (std::set<std::string>{"model.bgm", "neighbour.txt"}));
}

// Many writes in a row leave exactly one file: no temporary files accumulate.
TEST(WriteFileAtomically, LeavesNoTemporaryFilesBehind) {
  TempDir dir;
  for (int i = 0; i < 50; ++i)
    writeFileAtomically(dir.file("f.txt"), "version " + std::to_string(i));
  EXPECT_EQ(readText(dir.file("f.txt")), "version 49");
  EXPECT_EQ(listing(dir.path()), std::set<std::string>{"f.txt"});
}

// A missing directory: Error naming the path, and nothing is created anywhere.
TEST(WriteFileAtomically, MissingDirectoryThrowsErrorNamingThePath) {
  TempDir dir;
  writeText(dir.file("old.bgm"), "old");
  const std::string target = dir.file("no/such/dir/model.bgm");
  expectErrorNaming([&] { writeFileAtomically(target, "new"); }, target);
  EXPECT_FALSE(fs::exists(dir.file("no")));
  EXPECT_EQ(readText(dir.file("old.bgm")), "old");
  EXPECT_EQ(listing(dir.path()), std::set<std::string>{"old.bgm"});
}

// A target that cannot be replaced (a non-empty directory of that name): Error naming the
// path, the directory and its content untouched, the temporary file removed.
TEST(WriteFileAtomically, UnreplaceableTargetFailsCleanly) {
  TempDir dir;
  writeText(dir.file("model.bgm/inside.txt"), "keep");
  expectErrorNaming([&] { writeFileAtomically(dir.file("model.bgm"), "new"); },
                    dir.file("model.bgm"));
  EXPECT_TRUE(fs::is_directory(dir.file("model.bgm")));
  EXPECT_EQ(readText(dir.file("model.bgm/inside.txt")), "keep");
  EXPECT_EQ(listing(dir.path()), std::set<std::string>{"model.bgm"});
}

// A read-only directory: Error naming the path, the old file intact, no temporary left.
// Skipped as root, which ignores permissions.
TEST(WriteFileAtomically, ReadOnlyDirectoryFailsWithTheOldFileIntact) {
  if (::geteuid() == 0) GTEST_SKIP() << "running as root: permissions are not enforced";
  TempDir dir;
  const std::string sub = dir.file("ro");
  writeText(sub + "/model.bgm", "old content\n");
  ASSERT_EQ(::chmod(sub.c_str(), 0500), 0);
  expectErrorNaming([&] { writeFileAtomically(sub + "/model.bgm", "new content\n"); },
                    sub + "/model.bgm");
  ::chmod(sub.c_str(), 0700);
  EXPECT_EQ(readText(sub + "/model.bgm"), "old content\n");
  EXPECT_EQ(listing(sub), std::set<std::string>{"model.bgm"});
}

}  // namespace
}  // namespace ergon
