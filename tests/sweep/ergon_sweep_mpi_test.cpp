// ergon-sweep-mpi under mpirun with 2 and 3 ranks (oversubscribed) writes the same files as
// ergon sweep on threads (and with --hdf5 their values), a failing run included, with rank 0
// making runs too; bad input stops every rank with one message.

#include <gtest/gtest.h>

#include <string>

#include "ergon/base/file_io.h"
#include "ergon_process.h"
#include "error_checks.h"
#include "hdf5_sweep_read.h"
#include "model_run.h"
#include "sweep_files.h"

namespace ergon::test {
namespace {

// mpirun -n `ranks` ergon-sweep-mpi ARGS (as root too), its status and output.
ProcessResult mpiSweep(int ranks, const std::vector<std::string>& args, const TempDir& scratch) {
  std::string command =
      "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
      "OMPI_MCA_rmaps_base_oversubscribe=1 "
      "mpirun --oversubscribe -n " +
      std::to_string(ranks) + " " + shellQuote(ERGON_BIN_DIR "/ergon-sweep-mpi");
  for (const auto& a : args)
    command += " " + shellQuote(a);
  command += " </dev/null >" + shellQuote(scratch.file("mpi.out")) + " 2>" +
             shellQuote(scratch.file("mpi.err"));
  const int raw = std::system(command.c_str());
  ProcessResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = readFile(scratch.file("mpi.out"));
  r.err = readFile(scratch.file("mpi.err"));
  return r;
}

TEST(ErgonSweepMpi, TwoAndThreeRanksWriteTheFilesOfAThreadSweep) {
  TempDir dir;
  const std::string model = modelPath("examples/mass-spring-damper.bgm");
  // m = 0 fails: a failing run amid good ones.
  const std::vector<std::string> sweep = {model,     "--vary",  "m=0:2:5", "--vary",
                                          "k=1:3:3", "--t-end", "4"};
  std::vector<std::string> threads = {"sweep"};
  threads.insert(threads.end(), sweep.begin(), sweep.end());
  threads.insert(threads.end(), {"--out", dir.file("threads"), "--jobs", "2", "-q"});
  const ProcessResult t = runErgon(threads);
  ASSERT_EQ(t.status, 1) << t.err;  // one run failed
  const auto expected = sweepFiles(dir.file("threads"));
  ASSERT_EQ(expected.size(), 31u);  // 15 rows, 15 CSVs (a failed run keeps its samples), summary
  for (int ranks : {2, 3}) {
    const std::string out = dir.file("mpi" + std::to_string(ranks));
    std::vector<std::string> args = sweep;
    args.insert(args.end(), {"--out", out});
    const ProcessResult r = mpiSweep(ranks, args, dir);
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_TRUE(contains(r.err, "15 runs, 3 failed on " + std::to_string(ranks) + " ranks"))
        << r.err;
    // Rank 0 runs runs too (it takes the first as the others start asking).
    const size_t made = r.err.find(" of 15 runs made there");
    ASSERT_NE(made, std::string::npos) << r.err;
    const size_t countAt = r.err.rfind(' ', made - 1) + 1;
    const int own = std::stoi(r.err.substr(countAt, made - countAt));
    EXPECT_GE(own, 1) << r.err;
    EXPECT_LE(own, 15) << r.err;
    EXPECT_TRUE(sweepFiles(out) == expected) << ranks << " ranks";
  }
  // With --hdf5, rank 0 writes the one file, with the values of the thread sweep's files.
  std::vector<std::string> args = sweep;
  args.insert(args.end(), {"--out", dir.file("mpi-h5"), "--hdf5"});
  const ProcessResult r = mpiSweep(2, args, dir);
  EXPECT_EQ(r.status, 1) << r.err;
  expectHdf5AsCsv(dir.file("mpi-h5/sweep.h5"), dir.file("threads"));
}

TEST(ErgonSweepMpi, SampledRobotRunsAsOnThreads) {
  TempDir dir;
  const std::vector<std::string> sweep = {modelPath("robot-rrp/robot.bgm"),
                                          "--sample",
                                          "theta2_amp=uniform(0.1,0.5)",
                                          "--runs",
                                          "5",
                                          "--seed",
                                          "5",
                                          "--t-end",
                                          "1"};
  std::vector<std::string> threads = {"sweep"};
  threads.insert(threads.end(), sweep.begin(), sweep.end());
  threads.insert(threads.end(), {"--out", dir.file("threads"), "-q"});
  ASSERT_EQ(runErgon(threads).status, 0);
  std::vector<std::string> args = sweep;
  args.insert(args.end(), {"--out", dir.file("mpi"), "-q"});
  const ProcessResult r = mpiSweep(3, args, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(sweepFiles(dir.file("mpi")) == sweepFiles(dir.file("threads")));
}

TEST(ErgonSweepMpi, BadInputStopsEveryRankWithOneMessage) {
  TempDir dir;
  const ProcessResult r = mpiSweep(
      2,
      {modelPath("examples/mass-spring-damper.bgm"), "--out", dir.file("s"), "--vary", "kk=1:2:2"},
      dir);
  EXPECT_NE(r.status, 0);
  EXPECT_TRUE(contains(r.err, "ergon-sweep-mpi: ")) << r.err;
  EXPECT_TRUE(contains(r.err, "no parameter \"kk\" to vary")) << r.err;
  EXPECT_EQ(r.err.find("rank 1"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace ergon::test
