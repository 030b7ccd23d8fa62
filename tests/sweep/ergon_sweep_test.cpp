// The ergon sweep and ergon compare commands: every run file of a grid and of a sampled sweep
// (of the robot and of an example) is byte for byte what ergon run --set writes for the same
// values, the summary's final, min and max are those of the run files, --jobs 1 and 2 write the
// same files, a sweep killed halfway resumes to the files of a full one, bad input (and ergon
// sweep started as one of several MPI ranks) is an error message, and compare prints the
// metrics of a circle against the shifted circle.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "ergon/base/file_io.h"
#include "ergon/sweep/csv_compare.h"
#include "ergon_process.h"
#include "error_checks.h"
#include "model_run.h"
#include "sweep_files.h"
#include "sweep_run_check.h"

namespace ergon::test {
namespace {

TEST(ErgonSweep, GridRunsAreTheFilesOfErgonRun) {
  TempDir dir;
  const std::string model = modelPath("examples/mass-spring-damper.bgm");
  const ProcessResult r = runErgon({"sweep", model, "--out", dir.file("s"), "--vary", "k=1:4:3",
                                    "--vary", "b=0.1:0.3:2", "--t-end", "5", "--jobs", "2", "-q"});
  ASSERT_EQ(r.status, 0) << r.err;
  expectRunsAsErgonRun(model, dir.file("s"), {"--t-end", "5"});
}

// A summary field as a number: NaN when empty.
double summaryNumber(const std::string& field) {
  return field.empty() ? std::numeric_limits<double>::quiet_NaN() : std::stod(field);
}

// Whether two values are the same number, NaN (a missing value) equal to NaN.
bool sameValue(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || a == b;
}

// Checks every run's <column>_final, _min and _max in DIR/summary.csv against its run file:
// the last row's value, and the smallest and largest of the values that are there.
void expectSummaryOfTheRunFiles(const std::string& dir) {
  std::stringstream summary(readFile(dir + "/summary.csv"));
  std::string header;
  std::getline(summary, header);
  const std::vector<std::string> names = sweep::splitCsvLine(header);
  int runs = 0;
  for (std::string line; std::getline(summary, line); ++runs) {
    const std::vector<std::string> f = sweep::splitCsvLine(line);
    ASSERT_EQ(f.size(), names.size()) << line;
    char file[32];
    std::snprintf(file, sizeof file, "/runs/run-%06d.csv", std::stoi(f[0]));
    const sim::ResultTable table = sweep::readCsvTable(dir + file);
    ASSERT_FALSE(table.rows.empty()) << file;
    for (size_t c = 1; c < table.columns.size(); ++c) {
      const std::string& column = table.columns[c];
      double lowest = std::numeric_limits<double>::quiet_NaN(), highest = lowest;
      for (const auto& row : table.rows) {
        const double v = row[c];
        if (std::isnan(v)) continue;
        if (std::isnan(lowest) || v < lowest) lowest = v;
        if (std::isnan(highest) || v > highest) highest = v;
      }
      auto field = [&](const std::string& suffix) {
        const auto at = std::find(names.begin(), names.end(), column + suffix);
        EXPECT_NE(at, names.end()) << column + suffix;
        return at == names.end() ? std::string("missing") : f[at - names.begin()];
      };
      EXPECT_TRUE(sameValue(summaryNumber(field("_final")), table.rows.back()[c]))
          << file << " " << column;
      EXPECT_TRUE(sameValue(summaryNumber(field("_min")), lowest)) << file << " " << column;
      EXPECT_TRUE(sameValue(summaryNumber(field("_max")), highest)) << file << " " << column;
    }
  }
  EXPECT_GT(runs, 0);
}

TEST(ErgonSweep, RobotGridRunsAreTheFilesOfErgonRunAndTheSummaryTheirs) {
  TempDir dir;
  const std::string model = modelPath("robot-rrp/robot.bgm");
  const ProcessResult r =
      runErgon({"sweep", model, "--out", dir.file("s"), "--vary", "g=9.7:9.9:3", "--vary",
                "theta1_amp=0.3:0.5:2", "--t-end", "2", "--jobs", "2", "-q"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(sweepFiles(dir.file("s")).size(), 13u);  // 6 CSVs, 6 rows, the summary
  expectRunsAsErgonRun(model, dir.file("s"), {"--t-end", "2"});
  expectSummaryOfTheRunFiles(dir.file("s"));
}

TEST(ErgonSweep, SampledExampleRunsAreTheFilesOfErgonRun) {
  TempDir dir;
  const std::string model = modelPath("examples/mass-spring-damper.bgm");
  const ProcessResult r = runErgon({"sweep", model, "--out", dir.file("s"), "--sample",
                                    "k=uniform(1,4)", "--sample", "b=normal(0.2,0.02)", "--runs",
                                    "5", "--seed", "3", "--t-end", "5", "--jobs", "2", "-q"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(sweepFiles(dir.file("s")).size(), 11u);  // 5 CSVs, 5 rows, the summary
  expectRunsAsErgonRun(model, dir.file("s"), {"--t-end", "5"});
  expectSummaryOfTheRunFiles(dir.file("s"));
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

// build/bin/ergon with `args` started in the background (its output discarded); its pid.
pid_t startErgon(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {ERGON_BIN_DIR "/ergon"};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> raw;
  for (auto& a : argv)
    raw.push_back(a.data());
  raw.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int failed = posix_spawn(&pid, raw[0], &actions, nullptr, raw.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return failed ? -1 : pid;
}

// Waits until `path` exists while process `pid` runs (at most two minutes), then kills the
// process (SIGKILL) and reaps it. False when the process ended first or the time ran out.
bool killOnceThere(const std::string& path, pid_t pid) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::minutes(2);
  bool there = false;
  while (std::chrono::steady_clock::now() < until) {
    there = std::filesystem::exists(path);
    if (there) break;
    if (waitpid(pid, nullptr, WNOHANG) == pid) return std::filesystem::exists(path);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  return there;
}

TEST(ErgonSweep, ResumeAfterTheSweepWasKilledHalfway) {
  TempDir dir;
  const std::string model = modelPath("robot-rrp/robot.bgm");
  std::vector<std::string> args = {"sweep",  model, "--vary", "omega=0.5:1.5:12", "--t-end", "3",
                                   "--jobs", "2",   "-q"};
  auto withOut = [&](const std::string& out, std::vector<std::string> more) {
    std::vector<std::string> a = args;
    a.insert(a.end(), {"--out", dir.file(out)});
    a.insert(a.end(), more.begin(), more.end());
    return a;
  };
  ASSERT_EQ(runErgon(withOut("full", {})).status, 0);
  // Killed (SIGKILL) as soon as its third run is complete: whatever it had finished is
  // complete, and the rest is missing.
  const pid_t pid = startErgon(withOut("killed", {}));
  ASSERT_GT(pid, 0);
  const bool third = killOnceThere(dir.file("killed/runs/run-000003.row"), pid);
  ASSERT_TRUE(third) << "the sweep ended or hung before its third run was complete";
  int rows = 0;
  for (const auto& [name, bytes] : sweepFiles(dir.file("killed")))
    if (name.size() > 4 && name.compare(name.size() - 4, 4, ".row") == 0) ++rows;
  EXPECT_GE(rows, 1);
  EXPECT_LT(rows, 12) << "the sweep was complete before it was killed: nothing to resume";
  EXPECT_FALSE(std::filesystem::exists(dir.file("killed/summary.csv")));
  const ProcessResult r = runErgon(withOut("killed", {"--resume"}));
  ASSERT_EQ(r.status, 0) << r.err;
  // The resumed sweep has every file of the full one, byte for byte, and no temporaries.
  const auto full = sweepFiles(dir.file("full"));
  EXPECT_EQ(full.size(), 25u);
  EXPECT_TRUE(full == sweepFiles(dir.file("killed")));
}

// Sets an environment variable for the processes this test starts, and unsets it after.
class ScopedEnvironment {
 public:
  ScopedEnvironment(std::string name, const std::string& value) : name_(std::move(name)) {
    setenv(name_.c_str(), value.c_str(), 1);
  }
  ~ScopedEnvironment() { unsetenv(name_.c_str()); }
  ScopedEnvironment(const ScopedEnvironment&) = delete;
  ScopedEnvironment& operator=(const ScopedEnvironment&) = delete;

 private:
  std::string name_;
};

TEST(ErgonSweep, RefusedAsOneOfSeveralMpiRanks) {
  TempDir dir;
  const std::string model = modelPath("examples/mass-spring-damper.bgm");
  auto sweepInto = [&](const std::string& out) {
    return runErgon(
        {"sweep", model, "--out", dir.file(out), "--vary", "k=1:2:2", "--t-end", "1", "-q"});
  };
  // What mpirun -n 2 (Open MPI) and an MPICH or Slurm launch with 3 ranks tell each process.
  for (const auto& [name, ranks] :
       {std::pair<std::string, std::string>{"OMPI_COMM_WORLD_SIZE", "2"}, {"PMI_SIZE", "3"}}) {
    const ScopedEnvironment mpi(name, ranks);
    const ProcessResult r = sweepInto(name);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "one of " + ranks + " MPI ranks (" + name + "=" + ranks + ")"))
        << r.err;
    EXPECT_TRUE(contains(r.err, "ergon-sweep-mpi")) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file(name))) << "nothing is written";
  }
  // One rank (mpirun -n 1) is a sweep like any other.
  const ScopedEnvironment one("OMPI_COMM_WORLD_SIZE", "1");
  const ProcessResult r = sweepInto("one");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir.file("one/summary.csv")));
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

// The number after "KEY": in `json` (NaN when it is not there).
double jsonNumber(const std::string& json, const std::string& key) {
  const size_t at = json.find("\"" + key + "\": ");
  if (at == std::string::npos) return std::numeric_limits<double>::quiet_NaN();
  return std::strtod(json.c_str() + at + key.size() + 4, nullptr);
}

TEST(ErgonCompare, PrintsJson) {
  // A circle of radius r in the plane z = 0.1 against the same circle shifted by d along x,
  // sampled at the same angles. Pointwise, every pair is d apart (rms and max d). Hausdorff:
  // a point of either circle is at least | |p - c'| - r | from the other circle, which is d at
  // the angles 0 and pi, and at most d from its partner sample: d. Fréchet: at least the
  // Hausdorff distance, at most the pointwise coupling's d: d.
  const double r = 0.3, d = 0.05;
  const int n = 360;
  std::string a = "t,x,y,z\n", b = a;
  char line[160];
  for (int i = 0; i <= n; ++i) {
    const double t = i / static_cast<double>(n), phi = 2 * M_PI * t;
    const double x = r * std::cos(phi), y = r * std::sin(phi);
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,0.1\n", t, x, y);
    a += line;
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,0.1\n", t, x + d, y);
    b += line;
  }
  TempDir dir;
  writeFileAtomically(dir.file("a.csv"), a);
  writeFileAtomically(dir.file("b.csv"), b);
  const ProcessResult p = runErgon({"compare", dir.file("a.csv"), dir.file("b.csv"), "--columns",
                                    "x", "--path", "x,y,z", "--json"});
  ASSERT_EQ(p.status, 0) << p.err;
  // {"columns": {"x": {"max": d, "rms": d}}, "path": {"rms": d, "max": d, "hausdorff": d,
  // "frechet": d}}, each to the rounding of the samples' text.
  const size_t pathAt = p.out.find("\"path\": {");
  ASSERT_NE(pathAt, std::string::npos) << p.out;
  EXPECT_EQ(p.out.rfind("{\"columns\": {\"x\": {", 0), 0u) << p.out;
  const std::string columns = p.out.substr(0, pathAt), path = p.out.substr(pathAt);
  EXPECT_NEAR(jsonNumber(columns, "max"), d, 1e-15) << p.out;
  EXPECT_NEAR(jsonNumber(columns, "rms"), d, 1e-15) << p.out;
  for (const char* metric : {"rms", "max", "hausdorff", "frechet"})
    EXPECT_NEAR(jsonNumber(path, metric), d, 1e-12) << metric << ": " << p.out;
}

}  // namespace
}  // namespace ergon::test
