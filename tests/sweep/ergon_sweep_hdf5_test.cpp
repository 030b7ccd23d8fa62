// ergon sweep --hdf5: the one HDF5 file holds, read back with the HDF5 API, the values of the
// CSV files the same sweep writes without it (a failing run and a sampled robot sweep
// included); nothing else is written; --resume with --hdf5 is refused.

#include <gtest/gtest.h>

#include <filesystem>

#include "ergon_process.h"
#include "error_checks.h"
#include "hdf5_sweep_read.h"
#include "model_run.h"
#include "sweep_files.h"

namespace ergon::test {
namespace {

// ergon sweep ARGS --out DIR, once as CSV files and once with --hdf5; the exit statuses.
std::pair<int, int> sweepBoth(std::vector<std::string> args, const std::string& csvDir,
                              const std::string& h5Dir) {
  args.insert(args.begin(), "sweep");
  std::vector<std::string> csv = args, h5 = args;
  csv.insert(csv.end(), {"--out", csvDir});
  h5.insert(h5.end(), {"--out", h5Dir, "--hdf5"});
  const ProcessResult a = runErgon(csv), b = runErgon(h5);
  EXPECT_TRUE(a.err.empty() || a.status != 2) << a.err;
  EXPECT_TRUE(b.err.empty() || b.status != 2) << b.err;
  return {a.status, b.status};
}

TEST(ErgonSweepHdf5, GridWithAFailingRunHoldsTheValuesOfTheCsvFiles) {
  TempDir dir;
  const std::string model = modelPath("examples/mass-spring-damper.bgm");
  // m = 0 fails at once (its CSV holds what was sampled): a failing run amid good ones.
  const auto [csv, h5] = sweepBoth(
      {model, "--vary", "m=0:2:3", "--vary", "k=1:4:2", "--t-end", "3", "--jobs", "2", "-q"},
      dir.file("csv"), dir.file("h5"));
  EXPECT_EQ(csv, 1);
  EXPECT_EQ(h5, 1);
  // One file and nothing else.
  const auto files = sweepFiles(dir.file("h5"));
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files.begin()->first, "sweep.h5");
  expectHdf5AsCsv(dir.file("h5/sweep.h5"), dir.file("csv"));
}

TEST(ErgonSweepHdf5, SampledRobotSweepHoldsTheValuesOfTheCsvFiles) {
  TempDir dir;
  const auto [csv, h5] =
      sweepBoth({modelPath("robot-rrp/robot.bgm"), "--sample", "theta1_amp=uniform(0.2,0.6)",
                 "--runs", "3", "--seed", "5", "--t-end", "1", "--jobs", "2", "-q"},
                dir.file("csv"), dir.file("h5"));
  EXPECT_EQ(csv, 0);
  EXPECT_EQ(h5, 0);
  expectHdf5AsCsv(dir.file("h5/sweep.h5"), dir.file("csv"));
}

TEST(ErgonSweepHdf5, ResumeIsRefused) {
  TempDir dir;
  const ProcessResult r = runErgon({"sweep", modelPath("examples/mass-spring-damper.bgm"), "--out",
                                    dir.file("s"), "--vary", "k=1:2:2", "--hdf5", "--resume"});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "--resume does not go with --hdf5")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("s")));
}

}  // namespace
}  // namespace ergon::test
