// Tests of libs/base/src/file_io.cpp: readFile and writeFileAtomically (kept beside the
// model tests, whose saving goes through it).

#include "ergon/base/file_io.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <set>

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
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename().string());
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
  const std::string content("line1\r\nnul\0byte\n\xff", 19);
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

// A new file gets the content, mode 0644, and nothing else appears in the directory.
TEST(WriteFileAtomically, WritesANewFile) {
  TempDir dir;
  const std::string content("hello\0world\n", 12);
  writeFileAtomically(dir.file("new.bgm"), content);
  EXPECT_EQ(readText(dir.file("new.bgm")), content);
  EXPECT_EQ(listing(dir.path()), std::set<std::string>{"new.bgm"});
  struct stat st {};
  ASSERT_EQ(::stat(dir.file("new.bgm").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
}

// An empty and a large content are written whole.
TEST(WriteFileAtomically, WritesEmptyAndLargeContent) {
  TempDir dir;
  writeFileAtomically(dir.file("empty"), "");
  EXPECT_TRUE(fs::exists(dir.file("empty")));
  EXPECT_EQ(fs::file_size(dir.file("empty")), 0u);
  std::string big(5 * 1024 * 1024 + 7, 'x');
  for (size_t i = 0; i < big.size(); i += 4099) big[i] = static_cast<char>('a' + i % 26);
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
  for (int i = 0; i < 50; ++i) writeFileAtomically(dir.file("f.txt"), "version " + std::to_string(i));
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
  expectErrorNaming([&] { writeFileAtomically(dir.file("model.bgm"), "new"); }, dir.file("model.bgm"));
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
  expectErrorNaming([&] { writeFileAtomically(sub + "/model.bgm", "new content\n"); }, sub + "/model.bgm");
  ::chmod(sub.c_str(), 0700);
  EXPECT_EQ(readText(sub + "/model.bgm"), "old content\n");
  EXPECT_EQ(listing(sub), std::set<std::string>{"model.bgm"});
}

}  // namespace
}  // namespace ergon
