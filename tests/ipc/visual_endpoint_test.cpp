// The visualizer side against a hand-driven raw simulation (POSIX calls only).

#include "ergon/ipc/visual_endpoint.h"

#include <gtest/gtest.h>
#include <poll.h>
#include <sys/stat.h>

#include "ergon/base/error.h"
#include "ipc_test_util.h"

namespace ergon::ipc {
namespace {

using namespace std::chrono_literals;
using test::RawReader;
using test::TempDir;

// A session directory made by hand and a raw simulation listening on it.
class VisualEndpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = base_.path() + "/session";
    ASSERT_EQ(mkdir(dir_.c_str(), 0700), 0);
    ASSERT_EQ(mkfifo((dir_ + "/sim-to-vis").c_str(), 0600), 0);
    ASSERT_EQ(mkfifo((dir_ + "/vis-to-sim").c_str(), 0600), 0);
  }
  void TearDown() override {
    vis_.reset();
    if (in_ >= 0) ::close(in_);
    if (out_ >= 0) ::close(out_);
  }
  // Listens, lets the endpoint connect, opens the writing end.
  void connect() {
    in_ = ::open((dir_ + "/vis-to-sim").c_str(), O_RDONLY | O_NONBLOCK);
    ASSERT_GE(in_, 0);
    reader_.setFd(in_);
    Status s = vis_->connect(dir_, 1s);
    ASSERT_TRUE(s.ok()) << s.message();
    out_ = test::openRetry(dir_ + "/sim-to-vis", O_WRONLY);
    ASSERT_GE(out_, 0);
  }
  // Connects and completes the handshake with joints q1 q2 and returns px py pz.
  void handshake() {
    connect();
    send("HELLO ergon-ipc 1 joints 2 q1 q2 returns 3 px py pz");
    VisualEvent e = vis_->receive(1s);
    ASSERT_EQ(e.kind, VisualEventKind::Handshake) << e.message;
    EXPECT_EQ(e.jointNames, (std::vector<std::string>{"q1", "q2"}));
    EXPECT_EQ(e.returnNames, (std::vector<std::string>{"px", "py", "pz"}));
    ASSERT_TRUE(vis_->accept().ok());
    ASSERT_EQ(reader_.line(), "READY ergon-ipc 1");
  }
  void send(const std::string& line) { ASSERT_TRUE(test::writeRaw(out_, line + "\n")); }
  // Sends a bad line and expects it to be answered with `code` and reported, not acted on.
  void expectRejected(const std::string& line, const char* code, std::uint64_t seq) {
    std::thread writer;
    if (line.size() > 60000)
      writer = std::thread([&] { test::writeRaw(out_, line + "\n"); });
    else
      send(line);
    VisualEvent e = vis_->receive(1s);
    if (writer.joinable()) writer.join();
    EXPECT_EQ(e.kind, VisualEventKind::ProtocolError)
        << line.substr(0, 40) << " -> " << toString(e.kind);
    EXPECT_EQ(toString(e.code), std::string(code)) << line.substr(0, 40) << " -> " << e.message;
    std::string error = reader_.line();
    EXPECT_EQ(error.rfind("ERROR " + std::to_string(seq) + " " + code + " ", 0), 0u)
        << line.substr(0, 40) << " -> " << error;
    EXPECT_TRUE(vis_->connected());
  }
  // Sends a valid STEP and expects it to arrive and be answered.
  void expectStepWorks(std::uint64_t seq) {
    send("STEP " + std::to_string(seq) + " 0.5 1 2");
    VisualEvent e = vis_->receive(1s);
    ASSERT_EQ(e.kind, VisualEventKind::Step) << e.message;
    EXPECT_EQ(e.seq, seq);
    EXPECT_EQ(e.t, 0.5);
    EXPECT_EQ(e.values, (std::vector<double>{1, 2}));
    ASSERT_TRUE(vis_->reply(seq, e.t, {3, 4, 5}).ok());
    EXPECT_EQ(reader_.line(), "REPLY " + std::to_string(seq) + " 0.5 3 4 5");
  }

  TempDir base_;
  std::string dir_;
  std::unique_ptr<VisualEndpoint> vis_ = std::make_unique<VisualEndpoint>();
  int in_ = -1, out_ = -1;
  RawReader reader_;
};

TEST_F(VisualEndpointTest, HandshakeStepsAndGoodbye) {
  handshake();
  expectStepWorks(1);
  expectStepWorks(2);
  expectStepWorks(5);  // gaps are allowed
  send("BYE");
  VisualEvent e = vis_->receive(1s);
  EXPECT_EQ(e.kind, VisualEventKind::Goodbye);
  EXPECT_EQ(reader_.line(), "BYE");
  EXPECT_FALSE(vis_->connected());
}

TEST_F(VisualEndpointTest, EveryMalformedStepIsAnsweredAndNotActedOn) {
  handshake();
  expectStepWorks(1);
  expectRejected("STP 2 0 1 2", "keyword", 0);
  expectRejected("STEP 2 0 1", "count", 2);
  expectRejected("STEP 3 0 1 2 3", "count", 3);
  expectRejected("STEP 4 0 1 x", "number", 4);
  expectRejected("STEP x 0 1 2", "number", 0);
  expectRejected("STEP 5 0 nan 2", "non-finite", 5);
  expectRejected("STEP 6 inf 1 2", "non-finite", 6);
  expectRejected("STEP 7 0 1 2 ", "syntax", 0);
  expectRejected("STEP 8 " + std::string(70000, '1'), "too-long", 0);
  expectStepWorks(10);
  expectRejected("STEP 10 0.5 1 2", "sequence", 10);  // repeated
  expectRejected("STEP 9 0.5 1 2", "sequence", 9);    // going back
  expectRejected("STEP 0 0.5 1 2", "sequence", 0);
  expectRejected("HELLO ergon-ipc 1 joints 0 returns 0", "unexpected", 0);
  expectRejected("REPLY 11 0 1 2 3", "unexpected", 11);
  expectRejected("READY ergon-ipc 1", "unexpected", 0);
  expectStepWorks(11);
}

TEST_F(VisualEndpointTest, BeforeTheHandshake) {
  connect();
  expectRejected("STEP 1 0 1 2", "unexpected", 1);
  expectRejected("HELLO ergon-ipc 2 joints 0 returns 0", "version", 0);
  expectRejected("HELLO ergon-ipc 1 joints 2 q1 returns 0", "count", 0);
  expectRejected("HELLO ergon-ipc 1 joints 1 q! returns 0", "name", 0);
  send("HELLO ergon-ipc 1 joints 2 q1 q2 returns 3 px py pz");
  ASSERT_EQ(vis_->receive(1s).kind, VisualEventKind::Handshake);
  // A STEP while the HELLO is not yet accepted.
  expectRejected("STEP 1 0 1 2", "unexpected", 1);
  ASSERT_TRUE(vis_->accept().ok());
  EXPECT_EQ(reader_.line(), "READY ergon-ipc 1");
  expectStepWorks(2);
}

TEST_F(VisualEndpointTest, RefusingTheHandshake) {
  connect();
  send("HELLO ergon-ipc 1 joints 1 q returns 2 px tension");
  VisualEvent e = vis_->receive(1s);
  ASSERT_EQ(e.kind, VisualEventKind::Handshake);
  ASSERT_TRUE(vis_->replyError(0, ErrorCode::Unsupported, "cannot compute 'tension'").ok());
  EXPECT_EQ(reader_.line(), "ERROR 0 unsupported cannot compute 'tension'");
  // A new HELLO may follow.
  send("HELLO ergon-ipc 1 joints 1 q returns 1 px");
  EXPECT_EQ(vis_->receive(1s).kind, VisualEventKind::Handshake);
}

TEST_F(VisualEndpointTest, ErrorsFromTheSimulationAreReportedNotAnswered) {
  handshake();
  send("ERROR 3 count REPLY 3 has 2 values");
  VisualEvent e = vis_->receive(1s);
  EXPECT_EQ(e.kind, VisualEventKind::PeerError);
  EXPECT_EQ(e.code, ErrorCode::Count);
  EXPECT_EQ(e.seq, 3u);
  send("ERROR 3 bogus-code text");  // malformed, but an ERROR: still not answered
  EXPECT_EQ(vis_->receive(1s).kind, VisualEventKind::ProtocolError);
  EXPECT_EQ(reader_.line(200), "<timeout>");
}

TEST_F(VisualEndpointTest, StepFailureIsReportedWithReplyError) {
  handshake();
  send("STEP 1 0 1 2");
  ASSERT_EQ(vis_->receive(1s).kind, VisualEventKind::Step);
  ASSERT_TRUE(vis_->replyError(1, ErrorCode::Internal, "kinematics failed").ok());
  EXPECT_EQ(reader_.line(), "ERROR 1 internal kinematics failed");
  expectStepWorks(2);
}

TEST_F(VisualEndpointTest, TimeoutIsNotAnError) {
  handshake();
  auto start = std::chrono::steady_clock::now();
  VisualEvent e = vis_->receive(50ms);
  EXPECT_EQ(e.kind, VisualEventKind::Timeout);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 500ms);
  EXPECT_TRUE(vis_->connected());
  expectStepWorks(1);
}

TEST_F(VisualEndpointTest, SimulationClosingIsDisconnected) {
  handshake();
  ::close(out_);
  out_ = -1;
  VisualEvent e = vis_->receive(1s);
  EXPECT_EQ(e.kind, VisualEventKind::Disconnected);
  EXPECT_NE(e.message.find("disconnected"), std::string::npos);
  EXPECT_FALSE(vis_->connected());
  EXPECT_EQ(vis_->receive(1s).kind, VisualEventKind::Disconnected);
}

TEST_F(VisualEndpointTest, MisuseThrows) {
  handshake();
  EXPECT_THROW(vis_->accept(), InternalError);
  EXPECT_THROW(vis_->reply(1, 0, {1, 2, 3}), InternalError);  // no STEP pending
  send("STEP 1 0 1 2");
  ASSERT_EQ(vis_->receive(1s).kind, VisualEventKind::Step);
  EXPECT_THROW(vis_->reply(2, 0, {1, 2, 3}), InternalError);
  EXPECT_THROW(vis_->reply(1, 0, {1, 2}), InternalError);
}

TEST_F(VisualEndpointTest, ConnectWithoutSimulationTimesOut) {
  auto start = std::chrono::steady_clock::now();
  Status s = vis_->connect(dir_, 100ms);
  EXPECT_EQ(s.code(), StatusCode::Timeout);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 600ms);
  EXPECT_EQ(vis_->connect(base_.path() + "/nothing", 100ms).code(), StatusCode::SystemError);
}

TEST_F(VisualEndpointTest, UnsafeDirectoriesAreRefused) {
  in_ = ::open((dir_ + "/vis-to-sim").c_str(), O_RDONLY | O_NONBLOCK);
  // A directory open to others.
  ASSERT_EQ(chmod(dir_.c_str(), 0755), 0);
  Status s = vis_->connect(dir_, 100ms);
  EXPECT_EQ(s.code(), StatusCode::Unsafe);
  EXPECT_NE(s.message().find("0755"), std::string::npos) << s.message();
  ASSERT_EQ(chmod(dir_.c_str(), 0700), 0);
  // A symlink to the directory.
  std::string link = base_.path() + "/link";
  ASSERT_EQ(symlink(dir_.c_str(), link.c_str()), 0);
  EXPECT_EQ(vis_->connect(link, 100ms).code(), StatusCode::Unsafe);
  // A FIFO readable by others.
  ASSERT_EQ(chmod((dir_ + "/sim-to-vis").c_str(), 0644), 0);
  EXPECT_EQ(vis_->connect(dir_, 100ms).code(), StatusCode::Unsafe);
  ASSERT_EQ(chmod((dir_ + "/sim-to-vis").c_str(), 0600), 0);
  // A FIFO replaced by a symlink to another FIFO.
  std::string other = base_.path() + "/other";
  ASSERT_EQ(mkfifo(other.c_str(), 0600), 0);
  ASSERT_EQ(unlink((dir_ + "/vis-to-sim").c_str()), 0);
  ASSERT_EQ(symlink(other.c_str(), (dir_ + "/vis-to-sim").c_str()), 0);
  s = vis_->connect(dir_, 100ms);
  EXPECT_EQ(s.code(), StatusCode::Unsafe);
  EXPECT_NE(s.message().find("symbolic link"), std::string::npos) << s.message();
  // A regular file instead of a FIFO.
  ASSERT_EQ(unlink((dir_ + "/vis-to-sim").c_str()), 0);
  ::close(::open((dir_ + "/vis-to-sim").c_str(), O_CREAT | O_WRONLY, 0600));
  EXPECT_EQ(vis_->connect(dir_, 100ms).code(), StatusCode::Unsafe);
  EXPECT_FALSE(vis_->connected());
}

// "link/" names the directory the link points to for lstat() and O_NOFOLLOW: the trailing
// slash must not get a symbolic link past the check; on the real directory it is harmless.
TEST_F(VisualEndpointTest, ATrailingSlashDoesNotHideASymlink) {
  const std::string link = base_.path() + "/link";
  ASSERT_EQ(symlink(dir_.c_str(), link.c_str()), 0);
  in_ = ::open((dir_ + "/vis-to-sim").c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(in_, 0);
  for (const std::string& path : {link + "/", link + "//"}) {
    const Status s = vis_->connect(path, 100ms);
    EXPECT_EQ(s.code(), StatusCode::Unsafe) << path << ": " << s.message();
    EXPECT_NE(s.message().find("symbolic link"), std::string::npos) << s.message();
  }
  const Status s = vis_->connect(dir_ + "/", 1s);
  EXPECT_TRUE(s.ok()) << s.message();
}

// Section 2.3: every check happens before any FIFO is opened. With sim-to-vis open to others,
// the visualizer refuses without ever opening vis-to-sim: the simulation's reading end never
// saw a writer (Linux reports POLLHUP on a FIFO only after a writer has come and gone).
TEST_F(VisualEndpointTest, AnUnsafeFifoIsRefusedBeforeEitherIsOpened) {
  in_ = ::open((dir_ + "/vis-to-sim").c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(in_, 0);
  ASSERT_EQ(chmod((dir_ + "/sim-to-vis").c_str(), 0644), 0);
  const Status s = vis_->connect(dir_, 500ms);
  EXPECT_EQ(s.code(), StatusCode::Unsafe) << s.message();
  EXPECT_NE(s.message().find("sim-to-vis"), std::string::npos) << s.message();
  pollfd p{in_, POLLIN, 0};
  ASSERT_GE(::poll(&p, 1, 0), 0);
  EXPECT_EQ(p.revents & POLLHUP, 0) << "vis-to-sim was opened for writing before the check";
  // The same with a symbolic link in place of sim-to-vis.
  ASSERT_EQ(unlink((dir_ + "/sim-to-vis").c_str()), 0);
  const std::string other = base_.path() + "/other";
  ASSERT_EQ(mkfifo(other.c_str(), 0600), 0);
  ASSERT_EQ(symlink(other.c_str(), (dir_ + "/sim-to-vis").c_str()), 0);
  EXPECT_EQ(vis_->connect(dir_, 500ms).code(), StatusCode::Unsafe);
  ASSERT_GE(::poll(&p, 1, 0), 0);
  EXPECT_EQ(p.revents & POLLHUP, 0) << "vis-to-sim was opened for writing before the check";
}

}  // namespace
}  // namespace ergon::ipc
