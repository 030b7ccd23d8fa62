// Tests of the atomic save of libs/base/src/file_io.cpp beyond its public behaviour (which
// tests/model/file_io_test.cpp covers): saves killed at random moments, with either kind of
// temporary; the named temporary used where the file system has no O_TMPFILE; which
// leftovers the next save removes and which it leaves alone.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <set>
#include <string>
#include <thread>

#include "ergon/base/error.h"
#include "ergon/base/file_io.h"
#include "file_io_detail.h"
#include "temp_dir.h"

namespace ergon {
namespace {

namespace fs = std::filesystem;
using detail::SaveTemporary;

using ergon::test::TempDir;

// The bytes of a file (empty when it is missing).
std::string bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Names of the entries of a directory.
std::set<std::string> listing(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir))
    names.insert(entry.path().filename().string());
  return names;
}

// Permission bits of a file.
unsigned modeOf(const std::string& path) {
  struct stat st {};
  EXPECT_EQ(::stat(path.c_str(), &st), 0) << path;
  return st.st_mode & 07777;
}

// A content of `size` bytes that differs from every other `tag`'s at every position, so that
// any mixture or truncation of two contents equals neither.
std::string content(char tag, std::size_t size) {
  std::string s(size, tag);
  for (std::size_t i = 0; i < size; i += 97)
    s[i] = static_cast<char>(tag + 1 + (i / 97) % 7 * 16);
  return s;
}

// ---------------------------------------------------------------------------------------
// Saves killed at random moments
// ---------------------------------------------------------------------------------------

// 100 times: a child process saves two 4 MB contents in turn without end (through the given
// kind of temporary); it is SIGKILLed at a random moment (seeded) within about five saves.
// After each kill the file holds one of the two contents whole, keeps its mode 0600, and the
// directory holds nothing but the file and at most the one named temporary of the killed
// save; after the next save nothing but the file.
void killSavesAtRandom(SaveTemporary temporary, unsigned seed) {
  TempDir dir;
  const std::string target = dir.file("model.bgm");
  const std::string a = content('a', 4 << 20), b = content('p', 4 << 20);
  writeFileAtomically(target, a);
  ASSERT_EQ(::chmod(target.c_str(), 0600), 0);

  // How long one save takes here, to spread the kills over a few saves.
  const auto start = std::chrono::steady_clock::now();
  detail::writeFileAtomically(target, b, temporary);
  detail::writeFileAtomically(target, a, temporary);
  const auto save =
      std::max<long>(1000, static_cast<long>(std::chrono::duration_cast<std::chrono::microseconds>(
                                                 std::chrono::steady_clock::now() - start)
                                                 .count() /
                                             2));

  std::mt19937 rng(seed);
  std::uniform_int_distribution<long> delay(0, 5 * save);
  int leftovers = 0, holdingA = 0;
  for (int kill = 0; kill < 100; ++kill) {
    // The child: says it is running, then saves b, a, b, ... until it is killed.
    int ready[2];
    ASSERT_EQ(::pipe(ready), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      ::close(ready[0]);
      (void)!::write(ready[1], "x", 1);
      try {
        for (unsigned k = 0;; ++k)
          detail::writeFileAtomically(target, k % 2 ? a : b, temporary);
      } catch (...) {
        ::_exit(3);
      }
    }
    ::close(ready[1]);
    char byte = 0;
    ASSERT_EQ(::read(ready[0], &byte, 1), 1);
    ::close(ready[0]);

    // The kill, at a random moment; the child must not have died otherwise.
    std::this_thread::sleep_for(std::chrono::microseconds(delay(rng)));
    ASSERT_EQ(::kill(child, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the saving child failed";

    // The file: one content whole, the mode kept.
    const std::string now = bytesOf(target);
    ASSERT_TRUE(now == a || now == b)
        << "kill " << kill << ": the file holds " << now.size() << " bytes of neither content";
    holdingA += now == a;
    EXPECT_EQ(modeOf(target), 0600u) << "kill " << kill;

    // Beside it at most the named temporary of the killed save.
    std::set<std::string> names = listing(dir.path());
    names.erase("model.bgm");
    ASSERT_LE(names.size(), 1u) << "kill " << kill;
    for (const std::string& name : names)
      EXPECT_TRUE(detail::isSaveTemporaryName(name, "model.bgm")) << name;
    leftovers += static_cast<int>(names.size());

    // The next save removes it.
    detail::writeFileAtomically(target, a, temporary);
    ASSERT_EQ(listing(dir.path()), std::set<std::string>{"model.bgm"}) << "kill " << kill;
    ASSERT_EQ(bytesOf(target), a);
  }
  std::cout << "[ info ] 100 kills (one save: " << save / 1000.0 << " ms): " << holdingA
            << " left the first content, " << 100 - holdingA << " the second; " << leftovers
            << " left a named temporary, removed by the next save\n";
}

TEST(AtomicSave, KilledSavesWithAnUnnamedTemporaryLeaveOldOrNewBytesAndNothingElse) {
  killSavesAtRandom(SaveTemporary::Unnamed, 20240611u);
}

TEST(AtomicSave, KilledSavesWithANamedTemporaryLeaveOldOrNewBytesAndTheNextSaveCleansUp) {
  killSavesAtRandom(SaveTemporary::Named, 20240612u);
}

// ---------------------------------------------------------------------------------------
// The named temporary (file systems without O_TMPFILE)
// ---------------------------------------------------------------------------------------

// With a named temporary a save replaces the file, keeps its mode, writes through a link and
// leaves nothing else.
TEST(AtomicSave, ANamedTemporarySaveKeepsModeAndLinkAndLeavesNothing) {
  TempDir dir;
  const std::string target = dir.file("model.bgm");
  detail::writeFileAtomically(target, "old\n", SaveTemporary::Named);
  ASSERT_EQ(::chmod(target.c_str(), 0640), 0);
  ASSERT_EQ(::symlink("model.bgm", dir.file("link.bgm").c_str()), 0);
  detail::writeFileAtomically(dir.file("link.bgm"), "new\n", SaveTemporary::Named);
  EXPECT_EQ(bytesOf(target), "new\n");
  EXPECT_EQ(modeOf(target), 0640u);
  EXPECT_TRUE(fs::is_symlink(dir.file("link.bgm")));
  EXPECT_EQ(listing(dir.path()), (std::set<std::string>{"link.bgm", "model.bgm"}));
}

// ---------------------------------------------------------------------------------------
// Stale temporaries
// ---------------------------------------------------------------------------------------

// The names of a file's save temporaries: the file's name, ".tmp-", six letters or digits.
TEST(AtomicSave, SaveTemporaryNames) {
  EXPECT_TRUE(detail::isSaveTemporaryName("model.bgm.tmp-Ab12Cd", "model.bgm"));
  EXPECT_TRUE(detail::isSaveTemporaryName("model.bgm.tmp-XXXXXX", "model.bgm"));
  EXPECT_FALSE(detail::isSaveTemporaryName("model.bgm.tmp-Ab12C", "model.bgm"));
  EXPECT_FALSE(detail::isSaveTemporaryName("model.bgm.tmp-Ab12Cde", "model.bgm"));
  EXPECT_FALSE(detail::isSaveTemporaryName("model.bgm.tmp-Ab!2Cd", "model.bgm"));
  EXPECT_FALSE(detail::isSaveTemporaryName("other.bgm.tmp-Ab12Cd", "model.bgm"));
  EXPECT_FALSE(detail::isSaveTemporaryName("model.bgm", "model.bgm"));
  EXPECT_FALSE(detail::isSaveTemporaryName("model.bgm.tmp-Ab12Cd", "model"));
}

// What a save killed between naming its temporary and the rename leaves (an unlocked
// temporary) goes at the next save; a temporary another save holds locked stays, and so do
// entries that only look alike: other names, a link, a directory, a file with a second link.
TEST(AtomicSave, TheNextSaveRemovesOnlyStaleTemporaries) {
  TempDir dir;
  const std::string target = dir.file("model.bgm");
  std::ofstream(target) << "old";
  std::ofstream(dir.file("model.bgm.tmp-Stale1")) << "half a save";
  std::ofstream(dir.file("model.bgm.tmp-Stale2")) << "";
  std::ofstream(dir.file("model.bgm.tmp-Held01")) << "a save in progress";
  std::ofstream(dir.file("model.bgm.tmp-Short")) << "not ours";
  std::ofstream(dir.file("other.bgm.tmp-Stale3")) << "another file's";
  std::ofstream(dir.file("model.bgm.tmp-Linked")) << "two links";
  ASSERT_EQ(::link(dir.file("model.bgm.tmp-Linked").c_str(), dir.file("keep.bgm").c_str()), 0);
  ASSERT_EQ(::symlink("model.bgm", dir.file("model.bgm.tmp-Symlnk").c_str()), 0);
  fs::create_directory(dir.file("model.bgm.tmp-Direct"));
  const int held = ::open(dir.file("model.bgm.tmp-Held01").c_str(), O_RDONLY | O_CLOEXEC);
  ASSERT_GE(held, 0);
  ASSERT_EQ(::flock(held, LOCK_EX), 0);

  writeFileAtomically(target, "new");
  EXPECT_EQ(bytesOf(target), "new");
  EXPECT_EQ(listing(dir.path()),
            (std::set<std::string>{"model.bgm", "model.bgm.tmp-Held01", "model.bgm.tmp-Short",
                                   "other.bgm.tmp-Stale3", "model.bgm.tmp-Linked", "keep.bgm",
                                   "model.bgm.tmp-Symlnk", "model.bgm.tmp-Direct"}));

  // Once its save has ended (the lock is free), the held one goes too.
  ::close(held);
  EXPECT_EQ(detail::removeStaleSaveTemporaries(dir.path(), "model.bgm"), 1);
  EXPECT_FALSE(fs::exists(dir.file("model.bgm.tmp-Held01")));
}

// Two processes saving the same file at once never take each other's temporary for stale:
// every save succeeds and the file ends as one of them wrote it.
TEST(AtomicSave, ConcurrentSavesOfOneFileAllSucceed) {
  TempDir dir;
  const std::string target = dir.file("model.bgm");
  const std::string a = content('a', 1 << 20), b = content('p', 1 << 20);
  writeFileAtomically(target, a);
  pid_t children[2];
  for (int c = 0; c < 2; ++c) {
    children[c] = ::fork();
    ASSERT_GE(children[c], 0);
    if (children[c] == 0) {
      try {
        for (int k = 0; k < 40; ++k)
          detail::writeFileAtomically(target, c ? b : a,
                                      k % 2 ? SaveTemporary::Named : SaveTemporary::Unnamed);
      } catch (...) {
        ::_exit(3);
      }
      ::_exit(0);
    }
  }
  for (pid_t child : children) {
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "a save failed";
  }
  const std::string now = bytesOf(target);
  EXPECT_TRUE(now == a || now == b);
  EXPECT_EQ(listing(dir.path()), std::set<std::string>{"model.bgm"});
}

}  // namespace
}  // namespace ergon
