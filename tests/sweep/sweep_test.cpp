// Sweeps through the library: each run of a mass-spring-damper against the analytic response
// for its stiffness, the summary against the runs' files, a failing run amid good ones, one
// and two threads giving the same files, and --resume after a sweep stopped halfway.

#include "ergon/sweep/sweep.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "ergon/base/error.h"
#include "ergon/base/file_io.h"
#include "ergon/sweep/csv_compare.h"
#include "ergon/sweep/sweep_directory.h"
#include "ergon/sweep/thread_sweep.h"
#include "error_checks.h"
#include "model_run.h"
#include "sweep_files.h"
#include "temp_dir.h"

namespace ergon::sweep {
namespace {

const std::string kMsd = test::modelPath("examples/mass-spring-damper.bgm");

// A sweep of the mass-spring-damper over `plan`, over [0, tEnd].
SweepSetup msdSetup(SweepPlan plan, double tEnd = 10.0) {
  SweepSetup setup;
  setup.modelFile = kMsd;
  setup.plan = std::move(plan);
  setup.keepForListings = false;  // as ergon run builds without --all
  setup.request = [tEnd](const dae::BuiltModel& model) {
    sim::RunRequest request = sim::defaultRequest(model);
    request.solver.tEnd = tEnd;
    return request;
  };
  return setup;
}

// x(t) of m x'' + b x' + k x = F0 from rest (underdamped), m = 1, b = 0.4, F0 = 2.
double analyticX(double k, double t) {
  const double m = 1.0, b = 0.4, f0 = 2.0;
  const double w0 = std::sqrt(k / m), zeta = b / (2.0 * std::sqrt(k * m));
  const double wd = w0 * std::sqrt(1.0 - zeta * zeta);
  return f0 / k *
         (1.0 - std::exp(-zeta * w0 * t) * (std::cos(wd * t) + zeta * w0 / wd * std::sin(wd * t)));
}

// The table in a CSV text.
sim::ResultTable tableOf(const std::string& csv, const test::TempDir& dir) {
  const std::string path = dir.file("table.csv");
  writeFileAtomically(path, csv);
  return readCsvTable(path);
}

TEST(Sweep, EachRunFollowsTheAnalyticResponseOfItsStiffness) {
  const Sweep sweep(msdSetup(gridPlan({parseVariation("k=1:4:7")})));
  ASSERT_EQ(sweep.runCount(), 7);
  ASSERT_EQ(sweep.columns(), (std::vector<std::string>{"x", "velocity", "energy"}));
  test::TempDir dir;
  for (int i = 0; i < sweep.runCount(); ++i) {
    const RunRecord r = sweep.run(i);
    ASSERT_EQ(r.status, "ok") << r.message;
    const double k = 1.0 + 0.5 * i;
    const sim::ResultTable table = tableOf(r.csv, dir);
    double worst = 0.0, lo = 1e9, hi = -1e9;
    for (const auto& row : table.rows) {
      worst = std::max(worst, std::fabs(row[1] - analyticX(k, row[0])));
      lo = std::min(lo, row[1]);
      hi = std::max(hi, row[1]);
    }
    EXPECT_LT(worst, 1e-5) << "k = " << k;
    // The summary's statistics are those of the file.
    EXPECT_EQ(r.finals[0], table.rows.back()[1]);
    EXPECT_EQ(r.mins[0], lo);
    EXPECT_EQ(r.maxs[0], hi);
    EXPECT_NEAR(r.finals[0], analyticX(k, 10.0), 1e-5);
  }
}

TEST(Sweep, AFailingRunIsARowAndTheOthersGoOn) {
  // m = 0 leaves the mass equation without a finite residual: the solver fails at once.
  const Sweep sweep(msdSetup(gridPlan({parseVariation("m=0:2:3")}), 2.0));
  test::TempDir dir;
  const SweepDirectory out(dir.file("sweep"));
  const std::vector<std::string> rows = runOnThreads(sweep, out, 2, false, {});
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_TRUE(test::contains(rows[0], "1,0,failed,")) << rows[0];
  EXPECT_TRUE(test::contains(rows[0], "solver failed")) << rows[0];
  EXPECT_TRUE(test::contains(rows[1], "2,1,ok,")) << rows[1];
  EXPECT_TRUE(test::contains(rows[2], "3,2,ok,")) << rows[2];
  EXPECT_TRUE(rowFailed(sweep, 0, rows[0]));
  EXPECT_FALSE(rowFailed(sweep, 1, rows[1]));
  // The summary: the header, then the rows in run order.
  const std::string summary = readFile(out.summaryFile());
  EXPECT_EQ(summary, summaryText(sweep, rows));
  EXPECT_EQ(summary.substr(0, summary.find('\n')),
            "run,m,status,steps,x_final,x_min,x_max,velocity_final,velocity_min,velocity_max,"
            "energy_final,energy_min,energy_max,message");
}

TEST(Sweep, OneAndTwoThreadsWriteTheSameFiles) {
  const Sweep sweep(msdSetup(
      samplePlan({parseSampling("k=uniform(1,4)"), parseSampling("b=normal(0.4,0.05)")}, 8, 3),
      5.0));
  test::TempDir dir;
  runOnThreads(sweep, SweepDirectory(dir.file("one")), 1, false, {});
  runOnThreads(sweep, SweepDirectory(dir.file("two")), 2, false, {});
  const auto one = test::sweepFiles(dir.file("one")), two = test::sweepFiles(dir.file("two"));
  EXPECT_EQ(one.size(), 17u);  // 8 CSVs, 8 rows, the summary
  EXPECT_TRUE(one == two);
}

TEST(Sweep, ResumeRunsOnlyWhatIsMissing) {
  const Sweep sweep(msdSetup(gridPlan({parseVariation("k=1:4:6")}), 3.0));
  test::TempDir dir;
  const SweepDirectory out(dir.file("sweep"));
  runOnThreads(sweep, out, 2, false, {});
  const auto complete = test::sweepFiles(out.path());
  // As if stopped halfway: the last three runs' files gone, a temporary left, summary gone.
  for (int i = 3; i < 6; ++i) {
    std::filesystem::remove(out.runFile(i));
    std::filesystem::remove(out.rowFile(i));
  }
  std::filesystem::remove(out.summaryFile());
  // A complete run is not run again: its file, marked, stays as it is.
  writeFileAtomically(out.runFile(0), "marked\n");
  std::vector<SweepProgress> seen;
  runOnThreads(sweep, out, 2, true, [&](const SweepProgress& p) { seen.push_back(p); });
  auto resumed = test::sweepFiles(out.path());
  EXPECT_EQ(resumed["runs/run-000001.csv"], "marked\n");
  resumed["runs/run-000001.csv"] = complete.at("runs/run-000001.csv");
  EXPECT_TRUE(resumed == complete);
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.front().done, 3);  // the three complete ones, counted at the start
  EXPECT_EQ(seen.back().done, 6);
  EXPECT_EQ(seen.back().failed, 0);
  // Another sweep in the same directory is refused.
  const Sweep other(msdSetup(gridPlan({parseVariation("k=2:5:6")}), 3.0));
  EXPECT_TRUE(test::contains(test::inputErrorOf([&] { runOnThreads(other, out, 1, true, {}); }),
                             "is not of this sweep"));
}

TEST(Sweep, BadNamesAndDirectoriesAreRefused) {
  EXPECT_TRUE(test::contains(
      test::inputErrorOf([] { Sweep s(msdSetup(gridPlan({parseVariation("kk=1:2:2")}))); }),
      "no parameter \"kk\" to vary (parameters: F0, b, k, m, t0)"));
  test::TempDir dir;
  writeFileAtomically(dir.file("file"), "x");
  EXPECT_TRUE(test::contains(test::inputErrorOf([&] { SweepDirectory d(dir.file("file/sub")); }),
                             "cannot create the directory"));
}

TEST(Sweep, ProgressLine) {
  SweepProgress p;
  p.done = 12;
  p.total = 100;
  p.failed = 1;
  p.remaining = 33.2;
  EXPECT_EQ(progressText(p), "12/100 runs, 1 failed, about 34 s left");
  p.remaining = -1;
  EXPECT_EQ(progressText(p), "12/100 runs, 1 failed");
}

}  // namespace
}  // namespace ergon::sweep
