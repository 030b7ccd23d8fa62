// docs/protocol.md kept to the letter by the programs: the timeouts of the reference
// implementation are the documented defaults, and `ergon run --visual --visualizer PROGRAM`
// couples a peer written from the document alone (a Python script), whose faulty replies
// cost only their own samples (section 6: the session goes on).

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "command_line.h"
#include "ergon/sim/visual_link.h"
#include "visual_test_util.h"

namespace ergon::visual::test {
namespace {

const std::string kRobot = repositoryDir() + "/models/robot-rrp/robot.bgm";

// The whole text of `path`.
std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The default column of the row of section 6's timeout table that starts with `wait`.
std::string documentedDefault(const std::string& wait) {
  const std::string doc = readText(repositoryDir() + "/docs/protocol.md");
  const std::size_t row = doc.find("| " + wait + " |");
  if (row == std::string::npos) return "(no row '" + wait + "')";
  const std::size_t end = doc.find('\n', row);
  const std::string line = doc.substr(row, end - row);
  // | wait | side | default |: the third cell.
  const std::size_t cell = line.find('|', line.find('|', 1) + 1);
  std::string value = line.substr(cell + 1, line.find('|', cell + 1) - cell - 1);
  while (!value.empty() && value.front() == ' ')
    value.erase(value.begin());
  while (!value.empty() && value.back() == ' ')
    value.pop_back();
  return value;
}

// "20 s" for 20000 ms.
std::string seconds(std::chrono::milliseconds ms) {
  std::ostringstream out;
  out << static_cast<double>(ms.count()) / 1000.0 << " s";
  return out.str();
}

TEST(ProtocolConformance, TheTimeoutsAreTheDocumentedDefaults) {
  const sim::VisualLaunch launch;
  EXPECT_EQ(documentedDefault("visualizer opens its end (2.5 step 4)"),
            seconds(launch.connectTimeout));
  EXPECT_EQ(documentedDefault("READY after HELLO"), seconds(launch.connectTimeout));
  EXPECT_EQ(documentedDefault("REPLY after STEP (whole round trip)"), seconds(launch.replyTimeout));
  const Options options = parseCommandLine({"robot.visual"});
  EXPECT_EQ(documentedDefault("simulation listens (2.5 step 2)"),
            seconds(std::chrono::milliseconds(static_cast<long>(options.connectTimeout * 1000))));
}

// A visualizer written from docs/protocol.md alone: opens the pipes as in 2.5, answers HELLO
// with READY and STEP k with REPLY k t k 0 0 (px = seq), except every fifth STEP, which gets
// one value too many (a faulty visualizer); answers BYE and ends.
const char* const kFaultyPeer = R"(#!/usr/bin/env python3
import errno, os, sys, time
d = sys.argv[sys.argv.index('--pipe') + 1]
deadline = time.time() + 10
while True:
    try:
        out = os.open(os.path.join(d, 'vis-to-sim'), os.O_WRONLY | os.O_NONBLOCK)
        break
    except OSError as e:
        if e.errno != errno.ENXIO or time.time() > deadline:
            sys.exit(2)
        time.sleep(0.001)
inp = os.fdopen(os.open(os.path.join(d, 'sim-to-vis'), os.O_RDONLY), 'rb')
def send(line):
    os.write(out, (line + '\n').encode())
m = 0
for raw in inp:
    f = raw.decode().rstrip('\n').split(' ')
    if f[0] == 'HELLO':
        m = int(f[f.index('returns') + 1])
        send('READY ergon-ipc 1')
    elif f[0] == 'STEP':
        values = [f[1]] + ['0'] * (m - 1)
        if int(f[1]) % 5 == 0:
            values.append('7')
        send('REPLY %s %s %s' % (f[1], f[2], ' '.join(values)))
    elif f[0] == 'BYE':
        send('BYE')
        break
)";

TEST(ProtocolConformance, AnotherVisualizerProgramAndItsBadRepliesCostOnlyTheirSamples) {
  ScratchDir dir("faulty-peer");
  const std::string peer = dir.file("faulty-peer.py");
  std::ofstream(peer) << kFaultyPeer;
  ASSERT_EQ(chmod(peer.c_str(), 0700), 0);
  const std::string csv = dir.file("run.csv"), err = dir.file("stderr.txt");
  const std::string command = std::string(ERGON_BIN_DIR) + "/ergon run " + kRobot +
                              " --t-end 0.1 --visual --offscreen --visualizer " + peer + " -o " +
                              csv + " 2> " + err;
  ASSERT_EQ(std::system(command.c_str()), 0) << command << "\n" << readText(err);

  // Every row is there; pxv is the STEP's seq (row k: seq k + 1) except every fifth, empty.
  std::istringstream rows(readText(csv));
  std::string header, line;
  std::getline(rows, header);
  ASSERT_EQ(header, "t,theta1,theta2,d3,tau1,tau2,F3,px,py,pz,ex,ey,ez,pxv,pyv,pzv");
  int k = 0, empty = 0;
  while (std::getline(rows, line)) {
    const std::size_t pxv = [&] {
      std::size_t at = 0;
      for (int c = 0; c < 13; ++c)
        at = line.find(',', at) + 1;
      return at;
    }();
    const std::string cell = line.substr(pxv, line.find(',', pxv) - pxv);
    const int seq = k + 1;
    if (seq % 5 == 0) {
      EXPECT_EQ(cell, "") << "row " << k << ": " << line;
      ++empty;
    } else {
      EXPECT_EQ(cell, std::to_string(seq)) << "row " << k << ": " << line;
    }
    ++k;
  }
  EXPECT_EQ(k, 11);
  EXPECT_EQ(empty, 2);
  // One note with the first bad reply and its time, one with the count.
  const std::string notes = readText(err);
  EXPECT_NE(notes.find("ipc block 'visual' at t = 0.04 s: visualizer sent an invalid reply"),
            std::string::npos)
      << notes;
  EXPECT_NE(notes.find("that sample's outputs are empty and the session goes on"),
            std::string::npos)
      << notes;
  EXPECT_NE(notes.find("2 samples from t = 0.04 s got no valid answer"), std::string::npos)
      << notes;
}

TEST(ProtocolConformance, VisualizerAndSpeedOptionsAreChecked) {
  ScratchDir dir("options");
  const std::string err = dir.file("stderr.txt");
  // Each bad command line: exit status 2 and a message naming the option.
  const std::vector<std::pair<std::string, std::string>> cases{
      {"--speed 2", "go with --visual"},
      {"--visualizer x", "go with --visual"},
      {"--visual --speed 0.05", "--speed \"0.05\": give a factor from 0.1 to 10, or max"},
      {"--visual --speed 11", "--speed \"11\": give a factor from 0.1 to 10, or max"},
      {"--visual --speed fast", "--speed: \"fast\" is not a number"},
      {"--visual --speed", "--speed needs a value"},
      {"--visual --visualizer", "--visualizer needs a value"},
  };
  for (const auto& [options, message] : cases) {
    const std::string command =
        std::string(ERGON_BIN_DIR) + "/ergon run " + kRobot + " " + options + " 2> " + err;
    const int status = std::system(command.c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << options << ": " << status;
    EXPECT_NE(readText(err).find(message), std::string::npos) << options << ": " << readText(err);
  }
}

}  // namespace
}  // namespace ergon::visual::test
