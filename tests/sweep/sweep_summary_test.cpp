// Reading a sweep directory back: summary lines split with the message last (quoted when it
// holds commas or quotes, as Sweep::summaryRow writes it), numbers and run files by row, and
// directories that hold no sweep.

#include "ergon/sweep/sweep_summary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "ergon/base/error.h"
#include "ergon/base/file_io.h"
#include "error_checks.h"
#include "temp_dir.h"

namespace ergon::sweep {
namespace {

TEST(SweepSummary, SplitsTheMessageLastAndUnquotesIt) {
  EXPECT_EQ(splitSummaryLine("1,0.5,ok,12,3,\n", 6),
            (std::vector<std::string>{"1", "0.5", "ok", "12", "3", ""}));
  EXPECT_EQ(
      splitSummaryLine("2,0,failed,,,\"at t = 1, the \"\"solver\"\" failed\"\n", 6),
      (std::vector<std::string>{"2", "0", "failed", "", "", "at t = 1, the \"solver\" failed"}));
  // Too few fields: fewer come back (the caller names the line).
  EXPECT_EQ(splitSummaryLine("3,1", 6).size(), 2u);
}

TEST(SweepSummary, ReadsRowsNumbersAndRunFiles) {
  test::TempDir dir;
  std::filesystem::create_directories(dir.file("s/runs"));
  writeFileAtomically(dir.file("s/summary.csv"),
                      "run,k,status,steps,x_final,x_min,x_max,message\n"
                      "1,1,ok,10,0.5,0,0.7,\n"
                      "2,2,error,,,,,\"the values of k, b change the model's columns\"\n");
  writeFileAtomically(dir.file("s/runs/run-000001.csv"), "t,x\n0,0\n1,0.5\n");
  const SweepSummary s = readSweepSummary(dir.file("s"));
  EXPECT_EQ(s.varied, std::vector<std::string>{"k"});
  ASSERT_EQ(s.rows.size(), 2u);
  EXPECT_EQ(s.rows[1].back(), "the values of k, b change the model's columns");
  EXPECT_EQ(s.number(0, 4), 0.5);
  EXPECT_TRUE(std::isnan(s.number(1, 4)));
  EXPECT_EQ(s.column("x_max"), 6);
  EXPECT_EQ(s.column("y"), -1);
  EXPECT_TRUE(s.hasRun(0));
  EXPECT_FALSE(s.hasRun(1));
  EXPECT_EQ(s.runTable(0).rows.back()[1], 0.5);
}

TEST(SweepSummary, ADirectoryWithoutASweepIsRefusedByName) {
  test::TempDir dir;
  EXPECT_TRUE(test::contains(test::inputErrorOf([&] { readSweepSummary(dir.path()); }),
                             "summary.csv: no summary here, nor a sweep.h5"));
  writeFileAtomically(dir.file("summary.csv"), "run,k,status,message\n1,2\n");
  EXPECT_TRUE(test::contains(test::inputErrorOf([&] { readSweepSummary(dir.path()); }),
                             "summary.csv:2: not a line of this summary"));
  writeFileAtomically(dir.file("summary.csv"), "t,x\n0,1\n");
  EXPECT_TRUE(test::contains(test::inputErrorOf([&] { readSweepSummary(dir.path()); }),
                             "summary.csv:1: not a sweep's summary"));
}

}  // namespace
}  // namespace ergon::sweep
