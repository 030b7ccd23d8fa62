// `ergon run --visual` and its API: the robot model's ipc block coupled to ergon-visual
// (offscreen) over the named pipes. The visual tip against Eq. 2 along the whole run, the
// visualizer killed mid-run, the command line.

#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "ergon/dae/model_build.h"
#include "ergon/sim/simulation.h"
#include "ergon/sim/visual_link.h"
#include "visual_image_util.h"
#include "visual_test_util.h"

namespace ergon::visual {
namespace {

const std::string kRobot = std::string(ERGON_VISUAL_REPO_DIR) + "/models/robot-rrp/robot.bgm";

// The column `name` of a table (fails the test when it is missing: then NaN in every row).
std::vector<double> column(const sim::ResultTable& table, const std::string& name) {
  std::vector<double> values;
  for (size_t c = 0; c < table.columns.size(); ++c) {
    if (table.columns[c] != name) continue;
    for (const auto& row : table.rows)
      values.push_back(row[c]);
    return values;
  }
  ADD_FAILURE() << "no column " << name;
  return std::vector<double>(table.rows.size(), std::nan(""));
}

// Children of this process (Linux /proc), e.g. the visualizer a run started.
std::vector<pid_t> childProcesses() {
  std::vector<pid_t> pids;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
    std::ifstream in(task.path() / "children");
    pid_t pid = 0;
    while (in >> pid)
      pids.push_back(pid);
  }
  return pids;
}

// The visualizer peer, which SIGKILLs its process (and any other child of this one) just
// before the exchange at the first output time >= killAt [s].
class KillingPeer : public sim::Exchange {
 public:
  KillingPeer(std::shared_ptr<sim::Exchange> inner, double killAt)
      : inner_(std::move(inner)), killAt_(killAt) {}
  bool begin(const dae::IpcBlock& block, std::string& error) override {
    return inner_->begin(block, error);
  }
  bool exchange(double t, const std::vector<double>& sent, std::vector<double>& received,
                std::string& error) override {
    if (!killed && t >= killAt_) {
      for (pid_t pid : childProcesses())
        kill(pid, SIGKILL);
      killed = true;
    }
    return inner_->exchange(t, sent, received, error);
  }
  void end() override { inner_->end(); }
  bool killed = false;

 private:
  std::shared_ptr<sim::Exchange> inner_;
  double killAt_;
};

sim::VisualLaunch offscreenLaunch() {
  sim::VisualLaunch launch;
  launch.program = ERGON_VISUAL_EXE;
  launch.offscreen = true;
  return launch;
}

TEST(CoupledRun, TheVisualTipFollowsEq2AlongTheWholeRun) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (the suite runs under xvfb-run)";
  dae::BuiltModel model = dae::buildModel(kRobot);
  sim::RunRequest request = sim::defaultRequest(model);
  request.exchanges["visual"] = sim::makeVisualExchange(offscreenLaunch());
  sim::SimulationResult r = sim::simulate(model, request);
  ASSERT_EQ(r.run.status, solver::RunStatus::Finished) << r.run.message;
  ASSERT_EQ(r.table.rows.size(), 2001u);
  const auto t1 = column(r.table, "theta1"), t2 = column(r.table, "theta2"),
             d3 = column(r.table, "d3");
  const auto pxv = column(r.table, "pxv"), pyv = column(r.table, "pyv"),
             pzv = column(r.table, "pzv");
  const auto px = column(r.table, "px");
  double worstEq2 = 0.0, worstModel = 0.0;
  for (size_t k = 0; k < r.table.rows.size(); ++k) {
    const Eigen::Vector3d eq2 = test::tipEq2(t1[k], t2[k], d3[k]);
    const Eigen::Vector3d visual(pxv[k], pyv[k], pzv[k]);
    ASSERT_TRUE(visual.allFinite()) << "sample " << k;
    worstEq2 = std::max(worstEq2, (visual - eq2).cwiseAbs().maxCoeff());
    worstModel = std::max(worstModel, std::abs(pxv[k] - px[k]));
  }
  std::cout << "visual tip vs Eq. 2: " << worstEq2 << " m; vs the model's px: " << worstModel
            << " m\n";
  EXPECT_LE(worstEq2, 1e-9);
  EXPECT_LE(worstModel, 1e-8);
}

TEST(CoupledRun, AVisualizerKilledMidRunLeavesItsColumnsEmptyAndTheRunGoesOn) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (the suite runs under xvfb-run)";
  dae::BuiltModel model = dae::buildModel(kRobot);
  sim::RunRequest request = sim::defaultRequest(model);
  // At t = 5 s the visualizer is killed (SIGKILL), before the exchange of that sample.
  auto peer = std::make_shared<KillingPeer>(sim::makeVisualExchange(offscreenLaunch()), 5.0);
  request.exchanges["visual"] = peer;
  sim::SimulationResult r = sim::simulate(model, request);
  ASSERT_TRUE(peer->killed);
  ASSERT_EQ(r.run.status, solver::RunStatus::Finished) << r.run.message;
  ASSERT_EQ(r.table.rows.size(), 2001u);
  const auto t = column(r.table, "t"), pxv = column(r.table, "pxv"), px = column(r.table, "px");
  for (size_t k = 0; k < t.size(); ++k) {
    if (t[k] < 4.9) {
      EXPECT_TRUE(std::isfinite(pxv[k])) << "t = " << t[k];
    }
    if (t[k] > 5.1) {
      EXPECT_TRUE(std::isnan(pxv[k])) << "t = " << t[k];
    }
    EXPECT_TRUE(std::isfinite(px[k]));
  }
  std::string notes;
  for (const auto& n : r.notes)
    notes += n + "\n";
  EXPECT_NE(notes.find("ipc block 'visual' at t = 5"), std::string::npos) << notes;
  EXPECT_NE(notes.find("the run goes on and its outputs are empty from then on"), std::string::npos)
      << notes;
}

TEST(CoupledRun, ErgonRunVisualWritesTheVisualColumns) {
  if (!displayAvailable()) GTEST_SKIP() << "no X display (the suite runs under xvfb-run)";
  test::ScratchDir dir("coupled-run");
  const std::string csv = dir.file("robot.csv");
  const std::string snapshot = dir.file("at-10.png");
  const std::string command = std::string(ERGON_BIN_DIR) + "/ergon run " + kRobot +
                              " --visual --offscreen --trail --snapshot " + snapshot +
                              " --snapshot-at 10 -q -o " + csv + " 2> " + dir.file("stderr.txt");
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header, "t,theta1,theta2,d3,tau1,tau2,F3,px,py,pz,ex,ey,ez,pxv,pyv,pzv");
  int rows = 0, complete = 0;
  while (std::getline(in, line)) {
    ++rows;
    complete += line.find(",,") == std::string::npos && line.back() != ',';
  }
  EXPECT_EQ(rows, 2001);
  EXPECT_EQ(complete, 2001);
  ASSERT_TRUE(std::filesystem::exists(snapshot)) << "no snapshot at t = 10 s";
  // --trail: the tip's path over the first half of the run is drawn.
  const int trail = test::trailPixels(test::readPng(snapshot));
  std::cout << "[ info ] trail-coloured pixels in the snapshot at t = 10 s: " << trail << "\n";
  EXPECT_GT(trail, 200);
}

TEST(CoupledRun, WithoutVisualTheVisualColumnsAreLeftOutWithANote) {
  test::ScratchDir dir("coupled-run");
  const std::string csv = dir.file("robot.csv");
  const std::string err = dir.file("stderr.txt");
  const std::string command =
      std::string(ERGON_BIN_DIR) + "/ergon run " + kRobot + " -o " + csv + " 2> " + err;
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream in(csv), notes(err);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t,theta1,theta2,d3,tau1,tau2,F3,px,py,pz,ex,ey,ez");
  std::stringstream text;
  text << notes.rdbuf();
  EXPECT_NE(text.str().find(
                "outputs pxv, pyv, pzv need ipc block 'visual' connected (ergon run --visual)"),
            std::string::npos)
      << text.str();
}

// Limit violations recorded: the robot with its ipc block asking for "limits" as well and an
// output of it, d3 driven to ±0.25 m past its ±0.2 m limits (--set d3_amp=-0.25). The column
// is 1 exactly where |0.25 sin(pi t / 10)| > 0.2 (Eq. 3), else 0.
TEST(CoupledRun, LimitViolationsAreAColumn) {
  test::ScratchDir dir("coupled-limits");
  std::ifstream in(kRobot);
  std::string model((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto replace = [&model](const std::string& from, const std::string& to) {
    const std::size_t at = model.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    model.replace(at, from.size(), to);
  };
  replace("\"returns\": [\"px\", \"py\", \"pz\"]",
          "\"returns\": [\"px\", \"py\", \"pz\", \"limits\"]");
  replace("\"script\": \"robot.visual\"", "\"script\": \"" + test::robotScript() + "\"");
  replace("\"expr\": \"visual.pz\",\n      \"unit\": \"m\"\n    }",
          "\"expr\": \"visual.pz\",\n      \"unit\": \"m\"\n    },\n    {\"name\": \"outside\", "
          "\"expr\": \"visual.limits\"}");
  const std::string bgm = dir.file("robot-limits.bgm"), csv = dir.file("run.csv");
  std::ofstream(bgm) << model;
  const std::string command = "ERGON_LIBRARY_PATH=" + test::repositoryDir() + "/models/library " +
                              std::string(ERGON_BIN_DIR) + "/ergon run " + bgm +
                              " --set d3_amp=-0.25 --visual --offscreen -o " + csv + " 2> " +
                              dir.file("err.txt");
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream rows(csv);
  std::string header, line;
  std::getline(rows, header);
  ASSERT_EQ(header.substr(header.rfind(',') + 1), "outside") << header;
  int n = 0, outside = 0;
  while (std::getline(rows, line)) {
    const double t = std::stod(line.substr(0, line.find(',')));
    const double value = std::stod(line.substr(line.rfind(',') + 1));
    const double d3 = std::abs(0.25 * std::sin(3.14159265358979323846 * t / 10.0));
    ++n;
    if (std::abs(d3 - 0.2) < 1e-6) continue;  // on the limit: rounding decides
    EXPECT_EQ(value, d3 > 0.2 ? 1.0 : 0.0) << "t = " << t;
    outside += value > 0.0;
  }
  std::cout << "[ info ] " << outside << " of " << n << " samples with d3 outside its limits\n";
  EXPECT_EQ(n, 2001);
  EXPECT_GT(outside, 700);
}

TEST(CoupledRun, AMissingVisualizerIsANoteNotAFailure) {
  dae::BuiltModel model = dae::buildModel(kRobot);
  sim::RunRequest request = sim::defaultRequest(model);
  request.solver.tEnd = 0.1;
  sim::VisualLaunch launch = offscreenLaunch();
  launch.program = "/nonexistent/ergon-visual";
  launch.connectTimeout = std::chrono::milliseconds(2000);
  request.exchanges["visual"] = sim::makeVisualExchange(launch);
  sim::SimulationResult r = sim::simulate(model, request);
  ASSERT_EQ(r.run.status, solver::RunStatus::Finished) << r.run.message;
  EXPECT_EQ(r.table.rows.size(), 11u);
  std::string notes;
  for (const auto& n : r.notes)
    notes += n + "\n";
  EXPECT_NE(notes.find("ipc block 'visual'"), std::string::npos) << notes;
  EXPECT_NE(notes.find("the run goes on without it"), std::string::npos) << notes;
}

}  // namespace
}  // namespace ergon::visual
