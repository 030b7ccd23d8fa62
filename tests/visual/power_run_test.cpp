// Power view in a coupled run: `ergon run --visual --visual-power tau1,tau2,F3` on a copy of
// the robot (models/robot-rrp/robot.bgm) whose ipc block also sends the drives' efforts
// (drive1.e ... as tau1, tau2, F3) and rates (drive1.f ... as w1, w2, v3). The power
// ergon-visual prints at each snapshot is checked against effort x rate computed here: the
// effort from the run's CSV (the model's outputs tau1, tau2, F3), the rate from the
// derivative of the paper's Eq. 3 (the trajectory the flow sources prescribe); with the
// rates sent, to rounding; without, to the bound of the backward difference quotient. The
// colour bar's range is the largest |power| up to that time, from the same products. The
// snapshot where power flows has red links that a run without power view does not have; a
// power name the ipc block does not send is refused at HELLO, naming it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "ergon/model/bgm_file.h"
#include "visual_image_util.h"
#include "visual_test_util.h"

namespace ergon::visual {
namespace {

namespace fs = std::filesystem;

// Eq. 3's amplitudes (θ1, θ2 [rad], d3 [m]) and angular frequency [rad/s]:
// q_j = a_j sin(ω t), so q_j' = a_j ω cos(ω t) and |q_j''| <= |a_j| ω².
const double kAmplitude[3] = {-160.0 * test::kPi / 180.0, -30.0 * test::kPi / 180.0, -0.150};
constexpr double kOmega = test::kPi / 10.0;
// The robot's output step [s] and its run's tolerances (models/robot-rrp/robot.bgm).
constexpr double kStep = 0.01;
constexpr double kRtol = 1e-10, kAtol = 1e-11;
const std::vector<std::string> kEfforts = {"tau1", "tau2", "F3"};

double rateEq3(int j, double t) {
  return kAmplitude[j] * kOmega * std::cos(kOmega * t);
}

// The robot with an ipc block that also sends each drive's effort (and, with `rates`, its
// rate), as `name`.bgm; its script the repository's robot.visual (by absolute path, so that
// the copy runs from `dir`).
std::string writeRobotWithEfforts(const test::ScratchDir& dir, const std::string& name,
                                  bool withRates) {
  const fs::path robot = fs::path(test::repositoryDir()) / "models/robot-rrp";
  model::Component doc = model::loadComponentFile((robot / "robot.bgm").string());
  const char* drives[3] = {"drive1", "drive2", "drive3"};
  const char* rates[3] = {"w1", "w2", "v3"};
  bool found = false;
  for (model::Element& e : doc.elements) {
    if (e.id != "visual") continue;
    found = true;
    e.properties["script"] = (robot / "robot.visual").string();
    for (int j = 0; j < 3; ++j) {
      e.inputs.push_back(kEfforts[static_cast<size_t>(j)]);
      doc.signals.push_back({{drives[j], "e"}, {"visual", kEfforts[static_cast<size_t>(j)]}, {}});
    }
    for (int j = 0; j < 3 && withRates; ++j) {
      e.inputs.push_back(rates[j]);
      doc.signals.push_back({{drives[j], "f"}, {"visual", rates[j]}, {}});
    }
  }
  EXPECT_TRUE(found) << "the robot has no ipc block 'visual'";
  const std::string file = dir.file(name + ".bgm");
  model::saveComponentFile(doc, file);
  ::setenv("ERGON_LIBRARY_PATH", (test::repositoryDir() + "/models/library").c_str(), 1);
  return file;
}

// `ergon run MODEL --visual --offscreen` to 6 s with `more` arguments, the CSV NAME.csv:
// {status, output}.
std::pair<int, std::string> runCoupled(const test::ScratchDir& dir, const std::string& model,
                                       const std::string& name,
                                       const std::vector<std::string>& more) {
  std::vector<std::string> command = {std::string(ERGON_BIN_DIR) + "/ergon",
                                      "run",
                                      model,
                                      "--t-end",
                                      "6",
                                      "--out",
                                      dir.file(name + ".csv"),
                                      "--visual",
                                      "--offscreen"};
  command.insert(command.end(), more.begin(), more.end());
  return test::runProgram(command, dir.file(name + ".txt"));
}

// Red-tinted pixels (the power view's delivering end) above the text and left of the colour
// bar (which stands right of 0.88 of the width).
int redPixels(const test::Image& image) {
  int n = 0;
  for (int y = test::kTextRows; y < image.height; ++y)
    for (int x = 0; x < image.width * 85 / 100; ++x) {
      const unsigned char* p = image.at(x, y);
      n += p[0] > p[2] + 80 && p[0] > p[1] + 60;
    }
  return n;
}

TEST(PowerRun, TheCoupledRobotShowsEachDrivesEffortTimesRate) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (the suite runs under xvfb-run)";
  test::ScratchDir dir("power-run");
  const std::string model = writeRobotWithEfforts(dir, "with-rates", true);
  const std::string effortsOnly = writeRobotWithEfforts(dir, "efforts-only", false);
  const std::vector<std::string> snapshots = {"--snapshot-at", "2,5"};
  auto withSnapshots = [&](const std::string& png, std::vector<std::string> args) {
    args.insert(args.end(), {"--snapshot", dir.file(png)});
    args.insert(args.end(), snapshots.begin(), snapshots.end());
    return args;
  };
  const auto [exactStatus, exact] = runCoupled(
      dir, model, "exact",
      withSnapshots("exact.png",
                    {"--visual-power", "tau1,tau2,F3", "--visual-power-rates", "w1,w2,v3"}));
  ASSERT_EQ(exactStatus, 0) << exact;
  const auto [quotientStatus, quotient] =
      runCoupled(dir, effortsOnly, "quotient",
                 withSnapshots("quotient.png", {"--visual-power", "tau1,tau2,F3"}));
  ASSERT_EQ(quotientStatus, 0) << quotient;
  // The same motion without power view: the repository's robot, which sends the joints only.
  const std::string robot = test::repositoryDir() + "/models/robot-rrp/robot.bgm";
  const auto [plainStatus, plain] = runCoupled(dir, robot, "plain", withSnapshots("plain.png", {}));
  ASSERT_EQ(plainStatus, 0) << plain;
  EXPECT_EQ(plain.find("power at"), std::string::npos) << plain;

  // The oracle: the CSV's efforts times Eq. 3's rates; the largest |power| up to each time.
  auto columns = test::csvColumns(dir.file("exact.csv"));
  const std::vector<double>& t = columns["t"];
  ASSERT_EQ(t.size(), 601u);
  double worstExact = 0.0, worstQuotient = 0.0;
  for (const auto& [at, row] : {std::pair<std::string, size_t>{"2", 200}, {"5", 500}}) {
    ASSERT_NEAR(t[row], std::stod(at), 1e-12);
    const std::vector<double> shown = test::printedPower(exact, at, kEfforts);
    const std::vector<double> estimated = test::printedPower(quotient, at, kEfforts);
    ASSERT_EQ(shown.size(), 4u) << exact;
    ASSERT_EQ(estimated.size(), 4u) << quotient;
    double largest = 0.0;
    for (size_t k = 0; k <= row; ++k)
      for (int j = 0; j < 3; ++j)
        largest = std::max(largest, std::abs(columns[kEfforts[j]][k] * rateEq3(j, t[k])));
    for (int j = 0; j < 3; ++j) {
      const double effort = columns[kEfforts[static_cast<size_t>(j)]][row];
      const double power = effort * rateEq3(j, t[row]);
      // Sent rates: the flow source's value, Eq. 3's derivative to rounding.
      const double exactError = std::abs(shown[static_cast<size_t>(j)] - power);
      EXPECT_LE(exactError, 1e-12 * std::abs(power) + 1e-15) << "joint " << j + 1 << " t " << at;
      worstExact = std::max(worstExact, exactError);
      // Difference quotients: (q(t) - q(t - h)) / h - q'(t) = -h/2 q''(ξ), |q''| <= |a| ω²,
      // and the integration error of both samples over h.
      const double q = kAmplitude[j] * std::sin(kOmega * t[row]);
      const double rateBound = 0.5 * kStep * std::abs(kAmplitude[j]) * kOmega * kOmega +
                               2.0 * (kRtol * std::abs(q) + kAtol) / kStep;
      const double quotientError = std::abs(estimated[static_cast<size_t>(j)] - power);
      EXPECT_LE(quotientError, std::abs(effort) * rateBound) << "joint " << j + 1 << " t " << at;
      worstQuotient = std::max(worstQuotient, quotientError);
    }
    // The colour bar: the largest |power| so far (printed to 6 digits).
    EXPECT_NEAR(shown[3], largest, 1e-5 * largest) << exact;
  }
  std::cout << "[ info ] power view: sent rates within " << worstExact
            << " W, difference quotients within " << worstQuotient << " W of effort x rate\n";

  // Where power flows (t = 2 s: the prismatic drive delivers the most, its link at the red
  // end) the links are red; where none does (t = 5 s, every rate 0) no more than without.
  const test::Image flowing = test::readPng(dir.file("exact-1.png"));
  const test::Image still = test::readPng(dir.file("exact-2.png"));
  const test::Image plainFlowing = test::readPng(dir.file("plain-1.png"));
  const test::Image plainStill = test::readPng(dir.file("plain-2.png"));
  const int total = flowing.width * (flowing.height - test::kTextRows);
  std::cout << "[ info ] red pixels: power view t = 2 s " << redPixels(flowing) << ", t = 5 s "
            << redPixels(still) << "; without " << redPixels(plainFlowing) << ", "
            << redPixels(plainStill) << "\n";
  // The prismatic link alone covers some 1600 pixels at that pose.
  EXPECT_GT(redPixels(flowing), redPixels(plainFlowing) + total / 1000);
  EXPECT_LE(redPixels(still), redPixels(plainStill) + total / 1000);
}

TEST(PowerRun, APowerNameTheBlockDoesNotSendIsRefusedAtHello) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (the suite runs under xvfb-run)";
  test::ScratchDir dir("power-refused");
  const std::string model = writeRobotWithEfforts(dir, "robot", true);
  // ergon-visual refuses the handshake naming the value; the run goes on without it.
  const auto [status, output] =
      runCoupled(dir, model, "refused", {"--visual-power", "tau1,tau2,tau9"});
  EXPECT_EQ(status, 0) << output;
  const std::string named =
      "--power: the simulation sends no value 'tau9' (its HELLO names theta1, theta2, d3, tau1, "
      "tau2, F3, w1, w2, v3)";
  EXPECT_NE(output.find("ergon-visual: refused the handshake: " + named), std::string::npos)
      << output;
  EXPECT_NE(output.find("visualizer refused the handshake: unsupported: " + named),
            std::string::npos)
      << output;
  // Without power view the efforts are values no joint of the script has: refused as before.
  const auto [plainStatus, plain] = runCoupled(dir, model, "plain", {});
  EXPECT_EQ(plainStatus, 0) << plain;
  EXPECT_NE(plain.find("has no joint 'tau1'"), std::string::npos) << plain;
}

}  // namespace
}  // namespace ergon::visual
