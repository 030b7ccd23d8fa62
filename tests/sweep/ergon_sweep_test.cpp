// The ergon sweep and ergon compare commands: every run file of a grid and of a sampled sweep
// is byte for byte what ergon run --set writes for the same values, --jobs 1 and 2 write the
// same files, bad input is an error message, and compare prints its metrics.

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <sstream>

#include "ergon/base/file_io.h"
#include "ergon/sweep/csv_compare.h"
#include "ergon_process.h"
#include "error_checks.h"
#include "model_run.h"
#include "sweep_files.h"

namespace ergon::test {
namespace {

// Checks every run of the sweep in DIR against ergon run MODEL --set NAME=VALUE ... (values
// from the summary, in their exact text), with `extra` run options.
void expectRunsAsErgonRun(const std::string& model, const std::string& dir,
                          const std::vector<std::string>& extra) {
  std::stringstream summary(readFile(dir + "/summary.csv"));
  std::string header;
  std::getline(summary, header);
  const std::vector<std::string> names = sweep::splitCsvLine(header);
  const size_t statusAt = std::find(names.begin(), names.end(), "status") - names.begin();
  TempDir scratch;
  int runs = 0;
  for (std::string line; std::getline(summary, line); ++runs) {
    const std::vector<std::string> f = sweep::splitCsvLine(line);
    std::vector<std::string> args = {"run", model, "-q", "-o", scratch.file("one.csv")};
    for (size_t k = 1; k < statusAt; ++k) {
      args.push_back("--set");
      args.push_back(names[k] + "=" + f[k]);
    }
    args.insert(args.end(), extra.begin(), extra.end());
    const ProcessResult r = runErgon(args);
    ASSERT_EQ(r.status, 0) << r.err;
    char file[32];
    std::snprintf(file, sizeof file, "/runs/run-%06d.csv", std::stoi(f[0]));
    EXPECT_EQ(readFile(dir + file), readFile(scratch.file("one.csv"))) << line;
  }
  EXPECT_GT(runs, 0);
}

TEST(ErgonSweep, GridRunsAreTheFilesOfErgonRun) {
  TempDir dir;
  const std::string model = modelPath("examples/mass-spring-damper.bgm");
  const ProcessResult r = runErgon({"sweep", model, "--out", dir.file("s"), "--vary", "k=1:4:3",
                                    "--vary", "b=0.1:0.3:2", "--t-end", "5", "--jobs", "2", "-q"});
  ASSERT_EQ(r.status, 0) << r.err;
  expectRunsAsErgonRun(model, dir.file("s"), {"--t-end", "5"});
}

TEST(ErgonSweep, SampledRobotRunsAreTheFilesOfErgonRunOnAnyNumberOfJobs) {
  TempDir dir;
  const std::string model = modelPath("robot-rrp/robot.bgm");
  const std::vector<std::string> common = {"sweep",    model,
                                           "--sample", "theta1_amp=uniform(0.2,0.6)",
                                           "--sample", "omega=normal(1,0.1)",
                                           "--runs",   "4",
                                           "--seed",   "11",
                                           "--t-end",  "2",
                                           "-q"};
  auto sweepWith = [&](const std::string& out, const std::string& jobs) {
    std::vector<std::string> args = common;
    args.insert(args.end(), {"--out", dir.file(out), "--jobs", jobs});
    const ProcessResult r = runErgon(args);
    ASSERT_EQ(r.status, 0) << r.err;
  };
  sweepWith("one", "1");
  sweepWith("two", "2");
  EXPECT_TRUE(sweepFiles(dir.file("one")) == sweepFiles(dir.file("two")));
  expectRunsAsErgonRun(model, dir.file("one"), {"--t-end", "2"});
}

TEST(ErgonSweep, ResumeAfterTheSweepWasKilledHalfway) {
  TempDir dir;
  const std::string model = modelPath("robot-rrp/robot.bgm");
  std::vector<std::string> args = {"sweep",  model, "--vary", "omega=0.5:1.5:10", "--t-end", "3",
                                   "--jobs", "2",   "-q"};
  auto withOut = [&](const std::string& out, std::vector<std::string> more) {
    std::vector<std::string> a = args;
    a.insert(a.end(), {"--out", dir.file(out)});
    a.insert(a.end(), more.begin(), more.end());
    return a;
  };
  ASSERT_EQ(runErgon(withOut("full", {})).status, 0);
  // Killed (SIGKILL) at some point of the sweep: whatever it had finished is complete.
  std::string command = "timeout -s KILL 0.6 " + shellQuote(ERGON_BIN_DIR "/ergon");
  for (const auto& a : withOut("killed", {}))
    command += " " + shellQuote(a);
  std::system((command + " >/dev/null 2>&1").c_str());
  const ProcessResult r = runErgon(withOut("killed", {"--resume"}));
  ASSERT_EQ(r.status, 0) << r.err;
  // The resumed sweep has every file of the full one, byte for byte, and no temporaries.
  const auto full = sweepFiles(dir.file("full"));
  EXPECT_EQ(full.size(), 21u);
  EXPECT_TRUE(full == sweepFiles(dir.file("killed")));
}

TEST(ErgonSweep, BadInputIsAMessage) {
  TempDir dir;
  const std::string model = modelPath("examples/mass-spring-damper.bgm");
  const std::string out = dir.file("s");
  auto err = [&](std::vector<std::string> args) {
    const ProcessResult r = runErgon(args);
    EXPECT_EQ(r.status, 2) << r.err;
    return r.err;
  };
  EXPECT_TRUE(
      contains(err({"sweep", model, "--out", out, "--vary", "kk=1:2:2"}), "no parameter \"kk\""));
  EXPECT_TRUE(contains(err({"sweep", model, "--out", out, "--vary", "k=1:2"}), "--vary \"k=1:2\""));
  EXPECT_TRUE(contains(err({"sweep", model, "--out", out, "--vary", "k=1:2:0"}), "N = 0"));
  EXPECT_TRUE(
      contains(err({"sweep", model, "--out", out, "--sample", "k=beta(1,2)", "--runs", "2"}),
               "unknown distribution \"beta\""));
  EXPECT_TRUE(contains(err({"sweep", model, "--vary", "k=1:2:2"}), "needs --out DIR"));
  writeFileAtomically(dir.file("file"), "x");
  EXPECT_TRUE(contains(err({"sweep", model, "--out", dir.file("file/sub"), "--vary", "k=1:2:2"}),
                       "cannot create the directory"));
  EXPECT_TRUE(contains(err({"sweep", model, "--out", out, "--vary", "k=1:2:2", "--sample",
                            "b=uniform(0,1)", "--runs", "2"}),
                       "do not go together"));
  EXPECT_TRUE(contains(err({"sweep", model, "--out", out, "--vary", "k=1:2:2", "--jobs", "0"}),
                       "--jobs \"0\""));
  EXPECT_TRUE(contains(err({"compare", dir.file("none.csv")}), "two CSV files"));
}

TEST(ErgonCompare, PrintsJson) {
  TempDir dir;
  writeFileAtomically(dir.file("a.csv"), "t,x,y,z\n0,0,0,0\n1,1,0,0\n");
  writeFileAtomically(dir.file("b.csv"), "t,x,y,z\n0,0,3,4\n1,1,3,4\n");
  const ProcessResult r = runErgon({"compare", dir.file("a.csv"), dir.file("b.csv"), "--columns",
                                    "y", "--path", "x,y,z", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out,
            "{\"columns\": {\"y\": {\"max\": 3, \"rms\": 3}}, \"path\": {\"rms\": 5, \"max\": 5, "
            "\"hausdorff\": 5, \"frechet\": 5}}\n");
}

}  // namespace
}  // namespace ergon::test
