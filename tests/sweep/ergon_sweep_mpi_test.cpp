// ergon-sweep-mpi under mpirun with 2 and 3 ranks (oversubscribed) writes the same files as
// ergon sweep on threads (and with --hdf5 their values), a failing run included, with rank 0
// making runs too and the workers holding their next run ahead; with more ranks than runs and
// with one rank the files are ergon run's; --resume makes only the runs that are missing;
// bad input stops every rank with one message.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "ergon/base/file_io.h"
#include "ergon_process.h"
#include "error_checks.h"
#include "hdf5_sweep_read.h"
#include "model_run.h"
#include "sweep_files.h"
#include "sweep_run_check.h"

namespace ergon::test {
namespace {

// mpirun -n `ranks` ergon-sweep-mpi ARGS (as root too), its status and output; `ranks` 0
// starts the program without mpirun (MPI's singleton: no launcher says which rank it is).
// `program` replaces ergon-sweep-mpi (a script that starts it).
ProcessResult mpiSweep(int ranks, const std::vector<std::string>& args, const TempDir& scratch,
                       const std::string& program = ERGON_BIN_DIR "/ergon-sweep-mpi") {
  std::string command =
      "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
      "OMPI_MCA_rmaps_base_oversubscribe=1 ";
  if (ranks > 0) command += "mpirun --oversubscribe -n " + std::to_string(ranks) + " ";
  command += shellQuote(program);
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

// How many runs the end line says rank 0 made itself, of how many to make ("5 of 12 runs made
// there"); {-1, -1} when it says none.
std::pair<int, int> runsMadeByRankZero(const std::string& err) {
  const size_t made = err.find(" runs made there");
  if (made == std::string::npos) return {-1, -1};
  const size_t totalAt = err.rfind(' ', made - 1) + 1;
  const size_t of = err.rfind(" of ", totalAt);
  const size_t ownAt = err.rfind(' ', of - 1) + 1;
  return {std::stoi(err.substr(ownAt, of - ownAt)), std::stoi(err.substr(totalAt, made - totalAt))};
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
    // Rank 0 runs runs too (it starts on them before MPI is up).
    const auto [own, total] = runsMadeByRankZero(r.err);
    EXPECT_EQ(total, 15) << r.err;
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

TEST(ErgonSweepMpi, MoreRanksThanRunsAndOneRankWriteTheFilesOfErgonRun) {
  TempDir dir;
  const std::string model = modelPath("examples/mass-spring-damper.bgm");
  // Two runs, m = 0 failing: on 3 ranks a worker has nothing to do; on 1 rank (with mpirun,
  // and without: rank 0 is known only once MPI is up) there are no workers and rank 0 makes
  // every run.
  for (int ranks : {3, 1, 0}) {
    const std::string out = dir.file("mpi" + std::to_string(ranks));
    const ProcessResult r =
        mpiSweep(ranks, {model, "--vary", "m=0:1:2", "--t-end", "4", "--out", out}, dir);
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_TRUE(contains(r.err, "2 runs, 1 failed")) << r.err;
    EXPECT_EQ(contains(r.err, "on 3 ranks"), ranks == 3) << r.err;
    EXPECT_EQ(expectRunsAsErgonRun(model, out, {"--t-end", "4"}), 2) << ranks << " ranks";
  }
}

TEST(ErgonSweepMpi, AWorkerTheLauncherDoesNotPlaceGetsTheRunKeptForIt) {
  // Rank 0 keeps run 1 for rank 1 and run 2 for rank 2 to start on before MPI is up; here
  // they do not know their rank before MPI is up, so rank 0 hands those runs out first.
  TempDir dir;
  const std::string model = modelPath("examples/mass-spring-damper.bgm");
  const std::string unplaced = dir.file("unplaced.sh");
  writeFileAtomically(
      unplaced,
      "#!/bin/sh\n[ \"$OMPI_COMM_WORLD_RANK\" = 0 ] || unset OMPI_COMM_WORLD_RANK\nexec " +
          shellQuote(ERGON_BIN_DIR "/ergon-sweep-mpi") + " \"$@\"\n");
  std::filesystem::permissions(unplaced, std::filesystem::perms::owner_all);
  const std::string out = dir.file("mpi");
  const ProcessResult r =
      mpiSweep(3, {model, "--vary", "m=0:2:3", "--vary", "k=1:2:2", "--t-end", "3", "--out", out},
               dir, unplaced);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "6 runs, 2 failed on 3 ranks")) << r.err;
  EXPECT_EQ(expectRunsAsErgonRun(model, out, {"--t-end", "3"}), 6);
}

TEST(ErgonSweepMpi, ResumeMakesOnlyTheMissingRuns) {
  TempDir dir;
  const std::string model = modelPath("examples/mass-spring-damper.bgm");
  const std::vector<std::string> sweep = {model,     "--vary",  "m=0:2:3", "--vary",
                                          "k=1:2:2", "--t-end", "3"};
  std::vector<std::string> threads = {"sweep"};
  threads.insert(threads.end(), sweep.begin(), sweep.end());
  threads.insert(threads.end(), {"--out", dir.file("full"), "-q"});
  ASSERT_EQ(runErgon(threads).status, 1);  // m = 0 fails
  const auto full = sweepFiles(dir.file("full"));
  // A sweep stopped before runs 2 and 5 (the failing run 1 among those done) and its summary;
  // the runs that are there dated long ago, so that a file written again would show.
  namespace fs = std::filesystem;
  const std::string cut = dir.file("cut");
  fs::copy(dir.file("full"), cut, fs::copy_options::recursive);
  fs::remove(cut + "/summary.csv");
  for (const char* run : {"run-000002", "run-000005"}) {
    ASSERT_TRUE(fs::remove(cut + "/runs/" + run + ".csv"));
    ASSERT_TRUE(fs::remove(cut + "/runs/" + run + ".row"));
  }
  const fs::file_time_type longAgo = fs::last_write_time(cut + "/runs") - std::chrono::hours(24);
  for (const auto& e : fs::directory_iterator(cut + "/runs"))
    fs::last_write_time(e.path(), longAgo);
  std::vector<std::string> args = sweep;
  args.insert(args.end(), {"--out", cut, "--resume"});
  const ProcessResult r = mpiSweep(2, args, dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "6 runs, 2 failed on 2 ranks")) << r.err;  // m = 0 twice
  EXPECT_EQ(runsMadeByRankZero(r.err).second, 2) << r.err;               // the two missing runs
  EXPECT_TRUE(sweepFiles(cut) == full);
  for (const auto& e : fs::directory_iterator(cut + "/runs")) {
    const std::string name = e.path().filename().string();
    const bool made = name.rfind("run-000002.", 0) == 0 || name.rfind("run-000005.", 0) == 0;
    EXPECT_EQ(fs::last_write_time(e.path()) == longAgo, !made) << name;
  }
  EXPECT_EQ(expectRunsAsErgonRun(model, cut, {"--t-end", "3"}), 6);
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
