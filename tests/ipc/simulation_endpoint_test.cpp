// The simulation side against a hand-driven raw visualizer (POSIX calls only, same thread:
// replies are written into the pipe before the exchange that reads them).

#include "ergon/ipc/simulation_endpoint.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>

#include "ergon/base/error.h"
#include "ipc_test_util.h"

namespace ergon::ipc {
namespace {

using namespace std::chrono_literals;
using test::RawReader;
using test::TempDir;

// A simulation endpoint connected to a raw visualizer, handshake done (n = 2, m = 3).
class SimulationEndpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    sim_ = std::make_unique<SimulationEndpoint>(base_.path(), "sim");
    out_ = test::openRetry(sim_->directory() + "/vis-to-sim", O_WRONLY);
    in_ = ::open((sim_->directory() + "/sim-to-vis").c_str(), O_RDONLY | O_NONBLOCK);
    ASSERT_GE(out_, 0);
    ASSERT_GE(in_, 0);
    reader_.setFd(in_);
    ASSERT_TRUE(sim_->open(1s).ok());
    send("READY ergon-ipc 1");
    Status s = sim_->handshake({"q1", "q2"}, {"px", "py", "pz"}, 1s);
    ASSERT_TRUE(s.ok()) << s.message();
    ASSERT_EQ(reader_.line(), "HELLO ergon-ipc 1 joints 2 q1 q2 returns 3 px py pz");
  }
  void TearDown() override {
    sim_.reset();
    ::close(out_);
    ::close(in_);
  }
  void send(const std::string& line) { ASSERT_TRUE(test::writeRaw(out_, line + "\n")); }

  TempDir base_;
  std::unique_ptr<SimulationEndpoint> sim_;
  int out_ = -1, in_ = -1;
  RawReader reader_;
};

TEST_F(SimulationEndpointTest, ExchangeInLockstep) {
  std::vector<double> reply;
  send("REPLY 1 0.5 1 2 3");
  Status s = sim_->exchange(0.5, {0.1, -0.2}, reply, 1s);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(reader_.line(), "STEP 1 0.5 0.1 -0.2");
  EXPECT_EQ(reply, (std::vector<double>{1, 2, 3}));
  send("REPLY 2 0.75 4 5 6");
  ASSERT_TRUE(sim_->exchange(0.75, {0, 0}, reply, 1s).ok());
  EXPECT_EQ(reader_.line(), "STEP 2 0.75 0 0");
  EXPECT_EQ(reply, (std::vector<double>{4, 5, 6}));
  EXPECT_EQ(sim_->lastSeq(), 2u);
}

TEST_F(SimulationEndpointTest, MalformedRepliesGetAnErrorAndAreNotUsed) {
  // Each bad reply (for the STEP about to be sent, seq k) and the code it is answered with.
  struct Case {
    std::string line;
    const char* code;
  };
  std::string tooLong = "REPLY 1 0 " + std::string(70000, '1');
  std::vector<Case> cases = {
      {"REPLY 1 1 1 2", "count"},          {"REPLY 2 2 1 2 3 4", "count"},
      {"REPLY 3 3 1 x 3", "number"},       {"REPLY 4 4 1 nan 3", "non-finite"},
      {"REPLX 5 5 1 2 3", "keyword"},      {"REPLY 7 6 1 2 3", "sequence"},
      {"REPLY 7 0.5 1 2 3", "sequence"},   {tooLong, "too-long"},
      {"READY ergon-ipc 1", "unexpected"}, {"HELLO ergon-ipc 2 joints 0 returns 0", "version"},
      {"REPLY 11 11  1 2 3", "syntax"},
  };
  std::vector<double> reply = {-1, -1, -1};
  for (std::size_t i = 0; i < cases.size(); ++i) {
    double t = static_cast<double>(i + 1);
    // A line longer than the pipe buffer is written by another thread while the exchange reads.
    std::thread writer;
    if (cases[i].line.size() > 60000)
      writer = std::thread([&] { test::writeRaw(out_, cases[i].line + "\n"); });
    else
      send(cases[i].line);
    Status s = sim_->exchange(t, {t, t}, reply, 1s);
    if (writer.joinable()) writer.join();
    EXPECT_EQ(s.code(), StatusCode::ProtocolError)
        << cases[i].line.substr(0, 40) << ": " << s.message();
    EXPECT_NE(s.message().find("at t = " + std::to_string(i + 1) + " s"), std::string::npos)
        << s.message();
    EXPECT_EQ(reply, (std::vector<double>{-1, -1, -1})) << "a bad reply was used";
    EXPECT_EQ(reader_.line().substr(0, 5), "STEP ");
    std::string error = reader_.line();
    EXPECT_EQ(error.substr(0, 6), "ERROR ") << error;
    EXPECT_NE(error.find(std::string(" ") + cases[i].code + " "), std::string::npos)
        << cases[i].line.substr(0, 40) << " -> " << error;
  }
  // The session goes on.
  std::uint64_t k = sim_->lastSeq() + 1;
  send("REPLY " + std::to_string(k) + " 99 7 8 9");
  ASSERT_TRUE(sim_->exchange(99, {0, 0}, reply, 1s).ok());
  EXPECT_EQ(reply, (std::vector<double>{7, 8, 9}));
}

TEST_F(SimulationEndpointTest, StaleRepliesAreAnsweredAndSkipped) {
  std::vector<double> reply;
  send("REPLY 1 0 1 2 3");
  ASSERT_TRUE(sim_->exchange(0, {0, 0}, reply, 1s).ok());
  // A duplicate reply to step 1 and a late error about it precede the reply to step 2.
  send("REPLY 1 0 1 2 3");
  send("ERROR 1 internal late");
  send("REPLY 2 0.1 4 5 6");
  Status s = sim_->exchange(0.1, {0, 0}, reply, 1s);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(reply, (std::vector<double>{4, 5, 6}));
  reader_.line();
  reader_.line();
  EXPECT_EQ(reader_.line().substr(0, 17), "ERROR 1 sequence ");
}

TEST_F(SimulationEndpointTest, ErrorFromTheVisualizerFailsThatStepOnly) {
  std::vector<double> reply = {0, 0, 0};
  send("ERROR 1 internal inverse kinematics failed");
  Status s = sim_->exchange(0.25, {0, 0}, reply, 1s);
  EXPECT_EQ(s.code(), StatusCode::PeerError);
  EXPECT_NE(s.message().find("internal: inverse kinematics failed"), std::string::npos)
      << s.message();
  // No error is answered with an error.
  EXPECT_EQ(reader_.line().substr(0, 6), "STEP 1");
  EXPECT_EQ(reader_.line(200), "<timeout>");
  send("REPLY 2 0.5 1 1 1");
  EXPECT_TRUE(sim_->exchange(0.5, {0, 0}, reply, 1s).ok());
}

TEST_F(SimulationEndpointTest, NoReplyTimesOutWithAClearMessage) {
  std::vector<double> reply;
  auto start = std::chrono::steady_clock::now();
  Status s = sim_->exchange(0.125, {0, 0}, reply, 150ms);
  auto elapsed = std::chrono::steady_clock::now() - start;
  EXPECT_EQ(s.code(), StatusCode::Timeout);
  EXPECT_NE(s.message().find("visualizer stopped answering at t = 0.125 s"), std::string::npos)
      << s.message();
  EXPECT_GE(elapsed, 150ms);
  EXPECT_LT(elapsed, 1s);
  // A late reply is skipped as stale by the next exchange.
  send("REPLY 1 0.125 1 2 3");
  send("REPLY 2 0.25 4 5 6");
  ASSERT_TRUE(sim_->exchange(0.25, {0, 0}, reply, 1s).ok());
  EXPECT_EQ(reply, (std::vector<double>{4, 5, 6}));
}

TEST_F(SimulationEndpointTest, VisualizerGoodbyeEndsTheSession) {
  std::vector<double> reply;
  std::string dir = sim_->directory();
  send("BYE");
  Status s = sim_->exchange(1.5, {0, 0}, reply, 1s);
  EXPECT_EQ(s.code(), StatusCode::PeerClosed);
  EXPECT_NE(s.message().find("visualizer said goodbye at t = 1.5 s"), std::string::npos);
  reader_.line();
  EXPECT_EQ(reader_.line(), "BYE");
  // Later calls return at once; the directory is gone.
  auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(sim_->exchange(2, {0, 0}, reply, 1s).code(), StatusCode::NotConnected);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 50ms);
  struct stat st {};
  EXPECT_NE(lstat(dir.c_str(), &st), 0);
}

TEST_F(SimulationEndpointTest, VisualizerClosingIsPeerGone) {
  std::vector<double> reply;
  ::close(out_);
  out_ = -1;
  Status s = sim_->exchange(3, {0, 0}, reply, 1s);
  EXPECT_EQ(s.code(), StatusCode::PeerGone);
  EXPECT_NE(s.message().find("visualizer gone at t = 3 s"), std::string::npos) << s.message();
}

TEST_F(SimulationEndpointTest, OrderlyGoodbye) {
  std::string dir = sim_->directory();
  send("BYE");
  Status s = sim_->goodbye(1s);
  EXPECT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(reader_.line(), "BYE");
  struct stat st {};
  EXPECT_NE(lstat(dir.c_str(), &st), 0);
}

TEST_F(SimulationEndpointTest, MisuseThrows) {
  std::vector<double> reply;
  EXPECT_THROW(sim_->exchange(0, {1, 2, 3}, reply, 1s), InternalError);
  EXPECT_THROW(sim_->exchange(0, {1, NAN}, reply, 1s), InternalError);
}

TEST(SimulationEndpoint, OpenWithoutVisualizerTimesOut) {
  TempDir base;
  SimulationEndpoint sim(base.path());
  auto start = std::chrono::steady_clock::now();
  Status s = sim.open(100ms);
  auto elapsed = std::chrono::steady_clock::now() - start;
  EXPECT_EQ(s.code(), StatusCode::Timeout);
  EXPECT_NE(s.message().find("no visualizer connected"), std::string::npos);
  EXPECT_LT(elapsed, 600ms);
  std::vector<double> reply;
  EXPECT_EQ(sim.exchange(0, {}, reply, 100ms).code(), StatusCode::NotConnected);
}

TEST(SimulationEndpoint, HandshakeRefusedAndBadNames) {
  TempDir base;
  SimulationEndpoint sim(base.path());
  int out = test::openRetry(sim.directory() + "/vis-to-sim", O_WRONLY);
  int in = ::open((sim.directory() + "/sim-to-vis").c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_TRUE(sim.open(1s).ok());
  EXPECT_THROW(sim.handshake({"a b"}, {}, 1s), InputError);
  EXPECT_THROW(sim.handshake({"a", "a"}, {}, 1s), InputError);
  ASSERT_TRUE(test::writeRaw(out, "ERROR 0 unsupported cannot compute 'tension'\n"));
  Status s = sim.handshake({"q"}, {"px", "tension"}, 1s);
  EXPECT_EQ(s.code(), StatusCode::PeerError);
  EXPECT_NE(s.message().find("refused the handshake: unsupported: cannot compute 'tension'"),
            std::string::npos)
      << s.message();
  EXPECT_FALSE(sim.ready());
  ::close(out);
  ::close(in);
}

TEST(SimulationEndpoint, HandshakeTimesOut) {
  TempDir base;
  SimulationEndpoint sim(base.path());
  int out = test::openRetry(sim.directory() + "/vis-to-sim", O_WRONLY);
  int in = ::open((sim.directory() + "/sim-to-vis").c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_TRUE(sim.open(1s).ok());
  Status s = sim.handshake({"q"}, {"px"}, 100ms);
  EXPECT_EQ(s.code(), StatusCode::Timeout);
  EXPECT_NE(s.message().find("stopped answering during the handshake"), std::string::npos);
  ::close(out);
  ::close(in);
}

}  // namespace
}  // namespace ergon::ipc
