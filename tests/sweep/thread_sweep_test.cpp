// Sweeps set up and run on threads (sweepOnThreads): the jobs beyond the first start on runs
// built on their own while the first makes the shared build. Which runs they take (worked out
// by hand), their files against the same runs served by the shared build and built on their
// own, --jobs 1, 2 and 3 giving the same files for the robot and the mass-spring-damper, the
// verification taking the head start's build, a failing run and bad input.

#include "ergon/sweep/thread_sweep.h"

#include <gtest/gtest.h>

#include <atomic>

#include "ergon/sweep/sweep_directory.h"
#include "error_checks.h"
#include "model_run.h"
#include "sweep_files.h"
#include "temp_dir.h"

namespace ergon::sweep {
namespace {

const std::string kRobot = test::modelPath("robot-rrp/robot.bgm");
const std::string kMsd = test::modelPath("examples/mass-spring-damper.bgm");

// A sweep of `file` over `plan` and [0, tEnd] s, as ergon sweep sets it up without --all.
SweepSetup setupOf(const std::string& file, SweepPlan plan, double tEnd, bool share = true) {
  SweepSetup setup;
  setup.modelFile = file;
  setup.plan = std::move(plan);
  setup.keepForListings = false;
  setup.shareBuild = share;
  setup.request = [tEnd](const dae::BuiltModel& model) {
    sim::RunRequest request = sim::defaultRequest(model);
    request.solver.tEnd = tEnd;
    return request;
  };
  return setup;
}

// The files of a sweep of `setup` on `jobs` threads (sweepOnThreads) in `dir`; its note.
std::map<std::string, std::string> filesOn(const SweepSetup& setup, int jobs,
                                           const std::string& dir, std::string* note = nullptr) {
  const ThreadSweep s = sweepOnThreads(
      setup, jobs, false, [&](const Sweep&) { return std::make_unique<SweepDirectory>(dir); }, {});
  EXPECT_EQ(s.rows.size(), setup.plan.values.size());
  if (note) *note = s.sweep->buildNote();
  return test::sweepFiles(dir);
}

// k = 2, 3, 4, 5: the base value is 3 (of 3 and 4, both 0.5 from the middle 3.5, the first),
// so the run farthest from it is k = 5 (run 4); then the first runs in order.
TEST(ThreadSweep, HeadStartIsTheFarthestRunThenTheFirst) {
  const SweepSetup setup = setupOf(kMsd, gridPlan({parseVariation("k=2:5:4")}), 1.0);
  EXPECT_TRUE(headStartRuns(setup, 1).runs.empty());
  const HeadStart two = headStartRuns(setup, 2);
  EXPECT_EQ(two.runs, std::vector<int>({3}));
  EXPECT_EQ(two.probe, 3);
  EXPECT_EQ(headStartRuns(setup, 3).runs, std::vector<int>({3, 0}));
  EXPECT_EQ(headStartRuns(setup, 9).runs, std::vector<int>({3, 0, 1}));  // one left for the base
  // Without the shared build there is no verification to hand the build to.
  EXPECT_EQ(
      headStartRuns(setupOf(kMsd, gridPlan({parseVariation("k=2:5:4")}), 1.0, false), 2).probe, -1);
}

// A run the head start builds on its own gives the run the shared build serves, byte for
// byte, and the summary line alike.
void expectHeadStartAsServed(const SweepSetup& setup) {
  const Sweep sweep(setup);
  const HeadStart head = headStartRuns(setup, 3);
  ASSERT_EQ(head.runs.size(), 2u);
  for (int i : head.runs) {
    ASSERT_TRUE(sweep.sharesBuild(i)) << "run " << i + 1 << ": " << sweep.buildNote();
    const RunRecord served = sweep.run(i);
    const RunRecord alone = sweep.adopt(runBuiltAlone(setup, i, i == head.probe));
    EXPECT_EQ(served.status, "ok") << served.message;
    EXPECT_EQ(alone.csv, served.csv) << "run " << i + 1;
    EXPECT_EQ(sweep.summaryRow(alone), sweep.summaryRow(served)) << "run " << i + 1;
  }
}

TEST(ThreadSweep, HeadStartRunsAreTheServedRunsOfTheRobot) {
  expectHeadStartAsServed(setupOf(kRobot, gridPlan({parseVariation("g=9.7:9.9:5")}), 1.0));
}

TEST(ThreadSweep, HeadStartRunsAreTheServedRunsOfTheMassSpringDamper) {
  expectHeadStartAsServed(
      setupOf(kMsd, gridPlan({parseVariation("k=2:5:4"), parseVariation("b=0.3:0.6:2")}), 4.0));
}

// --jobs 1 (every run served), 2 and 3 (head starts) and a sweep that builds every run on its
// own write the same files.
void expectSameFilesOnAnyJobs(const SweepSetup& setup) {
  test::TempDir dir;
  std::string note;
  const auto one = filesOn(setup, 1, dir.file("one"));
  const auto two = filesOn(setup, 2, dir.file("two"), &note);
  EXPECT_NE(note.find("built on their own while it was made: run "), std::string::npos) << note;
  const auto three = filesOn(setup, 3, dir.file("three"), &note);
  EXPECT_NE(note.find("built on their own while it was made: runs "), std::string::npos) << note;
  SweepSetup aloneSetup = setup;
  aloneSetup.shareBuild = false;
  const auto alone = filesOn(aloneSetup, 2, dir.file("alone"), &note);
  EXPECT_EQ(note, "");
  EXPECT_EQ(one.size(), 2 * setup.plan.values.size() + 1);  // CSVs, rows, the summary
  EXPECT_TRUE(one == two);
  EXPECT_TRUE(one == three);
  EXPECT_TRUE(one == alone);
}

TEST(ThreadSweep, RobotFilesAreAlikeOnAnyNumberOfJobs) {
  expectSameFilesOnAnyJobs(setupOf(kRobot, gridPlan({parseVariation("g=9.7:9.9:6")}), 1.0));
}

TEST(ThreadSweep, MassSpringDamperFilesAreAlikeOnAnyNumberOfJobs) {
  expectSameFilesOnAnyJobs(setupOf(
      kMsd,
      samplePlan({parseSampling("k=uniform(1,4)"), parseSampling("b=normal(0.4,0.05)")}, 7, 3),
      5.0));
}

// The verification compares the shared build's model for the farthest run with the head
// start's build of it (listable), once; when it finds a difference every run is built on its
// own, and the files are still those of runs built on their own.
TEST(ThreadSweep, TheVerificationTakesTheHeadStartsBuild) {
  const SweepPlan plan = gridPlan({parseVariation("k=2:5:4")});
  for (const bool fail : {false, true}) {
    SweepSetup setup = setupOf(kMsd, plan, 3.0);
    std::atomic<int> compared{0};
    setup.difference = [&](const dae::BuiltModel& served, const dae::BuiltModel& fresh) {
      ++compared;
      EXPECT_TRUE(fresh.listable);
      EXPECT_EQ(served.flat.parameters.at("k"), 5.0);
      EXPECT_EQ(fresh.flat.parameters.at("k"), 5.0);
      const std::string d = modelDifference(served, fresh);
      EXPECT_EQ(d, "");
      return fail ? std::string("a constant differs") : d;
    };
    test::TempDir dir;
    std::string note;
    const auto two = filesOn(setup, 2, dir.file("two"), &note);
    EXPECT_EQ(compared.load(), 1);
    if (fail)
      EXPECT_EQ(note,
                "every run is built on its own: a place of the build keeps no recipe (run 4: a "
                "constant differs)");
    else
      EXPECT_EQ(note, "one build serves 4 of 4 runs (built on their own while it was made: run 4)");
    SweepSetup alone = setupOf(kMsd, plan, 3.0, false);
    EXPECT_TRUE(two == filesOn(alone, 1, dir.file("alone")));
  }
}

// A failing run (m = 0: the solver fails at once; the head start's farthest run) is a row amid the
// good ones, as on one job; a name the model has no parameter for is refused while the head start
// runs.
TEST(ThreadSweep, AFailingRunAndBadInputWithAHeadStart) {
  const SweepSetup setup = setupOf(kMsd, gridPlan({parseVariation("m=0:2:3")}), 2.0);
  EXPECT_EQ(headStartRuns(setup, 2).runs, std::vector<int>({0}));
  test::TempDir dir;
  const auto two = filesOn(setup, 2, dir.file("two"));
  EXPECT_TRUE(two == filesOn(setup, 1, dir.file("one")));
  EXPECT_TRUE(test::contains(two.at("summary.csv"), "\n1,0,failed,"));
  EXPECT_TRUE(test::contains(two.at("summary.csv"), "\n2,1,ok,"));
  EXPECT_TRUE(test::contains(two.at("summary.csv"), "\n3,2,ok,"));
  const SweepSetup bad = setupOf(kMsd, gridPlan({parseVariation("kk=1:2:3")}), 1.0);
  EXPECT_TRUE(test::contains(test::inputErrorOf([&] { filesOn(bad, 3, dir.file("bad")); }),
                             "no parameter \"kk\" to vary"));
}

}  // namespace
}  // namespace ergon::sweep
