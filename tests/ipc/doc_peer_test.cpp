// Peers written from docs/protocol.md alone (POSIX calls, strtod/snprintf, none of the
// library's classes), run against the library's endpoints.

#include <dirent.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "ergon/ipc/simulation_endpoint.h"
#include "ergon/ipc/visual_endpoint.h"
#include "ipc_test_util.h"
#include "session_test_util.h"

namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

// --- Encoding (doc section 3) ---------------------------------------------------------------

// A double as %.17g, which reads back exactly (3.1).
std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Splits a line at single spaces (3: exactly one space between fields).
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    std::size_t sp = line.find(' ', start);
    out.push_back(line.substr(start, sp == std::string::npos ? std::string::npos : sp - start));
    if (sp == std::string::npos) return out;
    start = sp + 1;
  }
}

// The number grammar of 3.1, then strtod.
bool toNumber(const std::string& s, double& v) {
  std::size_t i = 0;
  auto digits = [&] {
    std::size_t b = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9')
      ++i;
    return i > b;
  };
  if (i < s.size() && s[i] == '-') ++i;
  if (!digits()) return false;
  if (i < s.size() && s[i] == '.' && (++i, !digits())) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (!digits()) return false;
  }
  if (i != s.size()) return false;
  errno = 0;
  v = std::strtod(s.c_str(), nullptr);
  return errno != ERANGE || std::fabs(v) < 1;  // overflow refused; underflow is a tiny number
}

// --- Pipes (doc sections 2.5 and 7) ---------------------------------------------------------

// Line I/O on the two non-blocking descriptors, every wait a poll() with a timeout.
struct Pipes {
  int in = -1, out = -1;
  std::string buffer;

  ~Pipes() {
    if (in >= 0) close(in);
    if (out >= 0) close(out);
  }
  // The next line without LF; "" with `status` "timeout" or "eof" when none.
  std::string readLine(int timeoutMs, std::string& status) {
    status = "ok";
    for (;;) {
      std::size_t lf = buffer.find('\n');
      if (lf != std::string::npos) {
        std::string line = buffer.substr(0, lf);
        buffer.erase(0, lf + 1);
        return line;
      }
      pollfd p{in, POLLIN, 0};
      if (poll(&p, 1, timeoutMs) <= 0) return status = "timeout", "";
      char chunk[4096];
      ssize_t n = read(in, chunk, sizeof chunk);
      if (n == 0) return status = "eof", "";
      if (n > 0) buffer.append(chunk, static_cast<std::size_t>(n));
    }
  }
  // Writes a whole line (LF added).
  bool writeLine(const std::string& line) {
    std::string data = line + "\n";
    std::size_t done = 0;
    while (done < data.size()) {
      ssize_t n = write(out, data.data() + done, data.size() - done);
      if (n > 0) {
        done += static_cast<std::size_t>(n);
      } else if (n < 0 && errno == EAGAIN) {
        pollfd p{out, POLLOUT, 0};
        if (poll(&p, 1, 1000) <= 0) return false;
      } else {
        return false;  // EPIPE: peer gone
      }
    }
    return true;
  }
};

// open() with O_NONBLOCK|O_NOFOLLOW, retrying ENXIO every 1 ms for up to `ms` (2.5).
int openRetrying(const std::string& path, int flags, int ms) {
  auto deadline = Clock::now() + std::chrono::milliseconds(ms);
  for (;;) {
    int fd = open(path.c_str(), flags | O_NONBLOCK | O_NOFOLLOW | O_CLOEXEC);
    if (fd >= 0 || errno != ENXIO || Clock::now() > deadline) return fd;
    usleep(1000);
  }
}

// The checks of 2.3 on one entry.
bool privateEntry(const std::string& path, bool fifo) {
  struct stat st {};
  if (lstat(path.c_str(), &st) != 0 || S_ISLNK(st.st_mode)) return false;
  if (fifo ? !S_ISFIFO(st.st_mode) : !S_ISDIR(st.st_mode)) return false;
  return st.st_uid == geteuid() && (st.st_mode & 077) == 0;
}

// --- A visualizer from the document ---------------------------------------------------------

// Answers the handshake and every STEP with the arm's tip; one deliberately bad REPLY (a
// missing value) at step `badAt`, whose ERROR it checks. Returns "" or what went wrong.
std::string docVisualizer(const std::string& dir, int badAt) {
  signal(SIGPIPE, SIG_IGN);
  if (!privateEntry(dir, false) || !privateEntry(dir + "/sim-to-vis", true) ||
      !privateEntry(dir + "/vis-to-sim", true))
    return "unsafe directory";
  Pipes p;
  p.out = openRetrying(dir + "/vis-to-sim", O_WRONLY, 5000);
  p.in = open((dir + "/sim-to-vis").c_str(), O_RDONLY | O_NONBLOCK | O_NOFOLLOW | O_CLOEXEC);
  if (p.in < 0 || p.out < 0) return "open failed";
  std::size_t n = 0, m = 0;
  bool expectError = false;
  for (;;) {
    std::string status, line = p.readLine(5000, status);
    if (status != "ok") return "read: " + status;
    std::vector<std::string> f = fields(line);
    if (f[0] == "HELLO") {
      // HELLO ergon-ipc 1 joints <n> <names> returns <m> <names>
      if (f.size() < 6 || f[1] != "ergon-ipc" || f[2] != "1" || f[3] != "joints")
        return "bad HELLO " + line;
      n = std::stoul(f[4]);
      if (f.size() < 7 + n || f[5 + n] != "returns") return "bad HELLO " + line;
      m = std::stoul(f[6 + n]);
      if (f.size() != 7 + n + m || m != 3 || f[7 + n] != "px") return "bad HELLO " + line;
      p.writeLine("READY ergon-ipc 1");
    } else if (f[0] == "STEP") {
      // STEP <seq> <t> <v>*n, answered with REPLY <seq> <t> px py pz
      if (expectError) return "no ERROR after the bad REPLY";
      std::vector<double> q(n);
      double t = 0;
      if (f.size() != 3 + n || !toNumber(f[2], t)) return "bad STEP " + line;
      for (std::size_t i = 0; i < n; ++i)
        if (!toNumber(f[3 + i], q[i])) return "bad STEP " + line;
      std::vector<double> tip = ergon::ipc::test::armTip(q);
      std::string reply = "REPLY " + f[1] + " " + num(t) + " " + num(tip[0]) + " " + num(tip[1]);
      if (std::stoi(f[1]) == badAt) {
        expectError = true;
      } else {
        reply += " " + num(tip[2]);
      }
      p.writeLine(reply);
    } else if (f[0] == "ERROR") {
      // ERROR <seq> <code> <text>: expected only for the bad REPLY, and never answered.
      if (!expectError || f.size() < 3 || std::stoi(f[1]) != badAt || f[2] != "count")
        return "unexpected " + line;
      expectError = false;
    } else if (line == "BYE") {
      p.writeLine("BYE");
      return "";
    } else {
      return "unexpected " + line;
    }
  }
}

TEST(DocPeer, VisualizerFromTheDocumentAgainstTheLibrarySimulation) {
  ergon::ipc::test::TempDir base;
  ergon::ipc::SimulationEndpoint sim(base.path());
  std::string result = "not run";
  std::thread visual([&] { result = docVisualizer(sim.directory(), 7); });
  ASSERT_TRUE(sim.open(5s).ok());
  ergon::ipc::Status s = sim.handshake({"q1", "q2"}, {"px", "py", "pz"}, 5s);
  ASSERT_TRUE(s.ok()) << s.message();
  std::vector<double> reply;
  for (int k = 1; k <= 200; ++k) {
    std::vector<double> q = {0.01 * k, std::sqrt(2.0) * k};
    s = sim.exchange(k / 3.0, q, reply, 2s);
    if (k == 7) {
      // The bad REPLY: refused and not used.
      EXPECT_EQ(s.code(), ergon::ipc::StatusCode::ProtocolError) << s.message();
      continue;
    }
    ASSERT_TRUE(s.ok()) << k << ": " << s.message();
    EXPECT_EQ(reply, ergon::ipc::test::armTip(q)) << k;  // exact: %.17g round trip
  }
  EXPECT_TRUE(sim.goodbye(2s).ok());
  visual.join();
  EXPECT_EQ(result, "");
}

// --- A simulation from the document ---------------------------------------------------------

// Creates the directory as in 2.2 (including the lock), steps the library visualizer through
// 100 STEPs, sends a few malformed lines expecting the ERRORs of section 5, says goodbye and
// cleans up as in 2.4. Returns "" or what went wrong.
std::string docSimulation(const std::string& base, std::string& dirOut, int readyFd) {
  signal(SIGPIPE, SIG_IGN);
  // 2.1/2.2: <base>/ergon-ipc-<uid>-<session>, 0700, locked; owner.pid; two FIFOs 0600.
  std::string dir = base + "/ergon-ipc-" + std::to_string(geteuid()) + "-docpeer";
  if (mkdir(dir.c_str(), 0700) != 0) return "mkdir";
  int dfd = open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (dfd < 0 || flock(dfd, LOCK_EX | LOCK_NB) != 0 || fchmod(dfd, 0700) != 0) return "lock";
  int pidFd = openat(dfd, "owner.pid", O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW, 0600);
  std::string pid = std::to_string(getpid()) + "\n";
  if (pidFd < 0 || write(pidFd, pid.data(), pid.size()) < 0) return "owner.pid";
  close(pidFd);
  if (mkfifoat(dfd, "sim-to-vis", 0600) != 0 || mkfifoat(dfd, "vis-to-sim", 0600) != 0)
    return "mkfifo";
  fchmodat(dfd, "sim-to-vis", 0600, 0);
  fchmodat(dfd, "vis-to-sim", 0600, 0);
  dirOut = dir;

  // 2.5: read end first, then tell the visualizer; write end once it is there.
  Pipes p;
  p.in = openat(dfd, "vis-to-sim", O_RDONLY | O_NONBLOCK | O_NOFOLLOW | O_CLOEXEC);
  (void)!write(readyFd, "x", 1);
  p.out = openRetrying(dir + "/sim-to-vis", O_WRONLY, 5000);
  if (p.in < 0 || p.out < 0) return "open";

  std::string status, line;
  auto expect = [&](const std::string& prefix) {
    line = p.readLine(2000, status);
    return status == "ok" && line.compare(0, prefix.size(), prefix) == 0;
  };
  // 4.1: HELLO, READY.
  p.writeLine("HELLO ergon-ipc 1 joints 2 q1 q2 returns 3 px py pz");
  if (!expect("READY ergon-ipc 1")) return "no READY: " + status + " " + line;
  // STEP k, REPLY k with the time copied exactly and the tip of the arm.
  for (int k = 1; k <= 100; ++k) {
    double t = k * 0.1, q1 = std::sin(k * 1.0), q2 = 1.0 / k;
    p.writeLine("STEP " + std::to_string(k) + " " + num(t) + " " + num(q1) + " " + num(q2));
    if (!expect("REPLY " + std::to_string(k) + " ")) return "no REPLY: " + status + " " + line;
    std::vector<std::string> f = fields(line);
    double rt = 0, r[3] = {};
    if (f.size() != 6 || !toNumber(f[2], rt) || rt != t) return "bad REPLY time: " + line;
    for (int i = 0; i < 3; ++i)
      if (!toNumber(f[3 + i], r[i])) return "bad REPLY value: " + line;
    std::vector<double> tip = ergon::ipc::test::armTip({q1, q2});
    if (r[0] != tip[0] || r[1] != tip[1] || r[2] != tip[2]) return "wrong tip: " + line;
  }
  // Section 5: malformed lines get the documented codes (and the session goes on).
  const char* bad[][2] = {{"STEP 101 1 nan 0", "ERROR 101 non-finite"},
                          {"STEP 101 1 0", "ERROR 101 count"},
                          {"STEP 100 1 0 0", "ERROR 100 sequence"},
                          {"JUMP 1", "ERROR 0 keyword"},
                          {"STEP 102 1 0  0", "ERROR 0 syntax"}};
  for (auto& b : bad) {
    p.writeLine(b[0]);
    if (!expect(std::string(b[1]) + " "))
      return std::string("no ") + b[1] + ": " + status + " " + line;
  }
  p.writeLine("STEP 103 1 0 0");
  if (!expect("REPLY 103 1 0.9 0 0.1")) return "no REPLY after errors: " + line;
  // 4.1: BYE, BYE.
  p.writeLine("BYE");
  if (!expect("BYE")) return "no BYE: " + status + " " + line;
  // 2.4: unlink the entries and the directory, drop the lock.
  unlinkat(dfd, "sim-to-vis", 0);
  unlinkat(dfd, "vis-to-sim", 0);
  unlinkat(dfd, "owner.pid", 0);
  rmdir(dir.c_str());
  close(dfd);
  return "";
}

TEST(DocPeer, SimulationFromTheDocumentAgainstTheLibraryVisualizer) {
  ergon::ipc::test::TempDir base;
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  std::string dir, result = "not run";
  std::thread simulation([&] { result = docSimulation(base.path(), dir, ready[1]); });
  char c;
  ASSERT_EQ(read(ready[0], &c, 1), 1);
  int exitCode = ergon::ipc::test::runVisualizer(dir, 5s);
  simulation.join();
  EXPECT_EQ(result, "");
  EXPECT_EQ(exitCode, ergon::ipc::test::kVisualOk);
  struct stat st {};
  EXPECT_NE(lstat(dir.c_str(), &st), 0);
  close(ready[0]);
  close(ready[1]);
}

}  // namespace
