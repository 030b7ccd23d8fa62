// One build for many runs (SharedBuild): the model a run is made from, for many values,
// against the model built afresh with those values (dae::buildModel, as ergon run --set
// builds): every solved equation, output, start value and switching point, each constant bit
// for bit. Values that change a decision of the build are refused, and a sweep then builds
// those runs on their own, its files the same as a sweep that builds every run.

#include "ergon/sweep/shared_build.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstring>

#include "ergon/sweep/sweep.h"
#include "model_run.h"

namespace ergon::sweep {
namespace {

const std::string kRobot = test::modelPath("robot-rrp/robot.bgm");
const std::string kMsd = test::modelPath("examples/mass-spring-damper.bgm");
const std::string kChain = test::modelPath("examples/hierarchical-chain.bgm");

// The model built afresh for `names` = `values`, kept for listings (its solved equations).
dae::BuiltModel fresh(const std::string& file, const std::vector<std::string>& names,
                      const std::vector<double>& values) {
  dae::BuildOptions options;
  for (size_t k = 0; k < names.size(); ++k)
    options.overrides[names[k]] = values[k];
  return dae::buildModel(file, options);
}

// The unknowns a built model integrates (its differential ones), by name.
std::vector<std::string> statesOf(const dae::BuiltModel& m) {
  std::vector<std::string> states;
  for (int i = 0; i < m.dae->size(); ++i)
    if (m.dae->differentialIds()[static_cast<size_t>(i)] != 0.0)
      states.push_back(m.solvedSystem.nameOf(i));
  return states;
}

// Every value in `runs` that the shared build serves gives the fresh build's model; returns
// how many it served.
int servedAlike(const SharedBuild& shared, const std::string& file,
                const std::vector<std::string>& names,
                const std::vector<std::vector<double>>& runs) {
  int served = 0;
  for (const auto& values : runs) {
    if (!shared.check(values).empty()) continue;
    ++served;
    EXPECT_EQ(modelDifference(*shared.modelFor(values, true), fresh(file, names, values)), "")
        << names[0] << " = " << values[0];
  }
  return served;
}

TEST(SharedBuild, RobotGravityGridIsTheFreshBuildBitForBit) {
  const SharedBuild shared(kRobot, {}, {"g"}, {9.8});
  ASSERT_EQ(shared.refused(), "");
  std::vector<std::vector<double>> runs;
  for (int i = 0; i < 24; ++i)
    runs.push_back({9.7 + 0.2 * i / 23});
  for (double g : {0.5, 3.7, 9.81, 24.0})
    runs.push_back({g});
  EXPECT_EQ(servedAlike(shared, kRobot, {"g"}, runs), static_cast<int>(runs.size()));
  // No gravity drops the gravity terms: that run is refused.
  EXPECT_NE(shared.check({0.0}), "");
}

TEST(SharedBuild, MassSpringDamperStiffnessAndDampingAreTheFreshBuild) {
  const std::vector<std::string> names{"k", "b"};
  const SharedBuild shared(kMsd, {}, names, {2.75, 0.45});
  ASSERT_EQ(shared.refused(), "");
  std::vector<std::vector<double>> runs;
  for (double k : {1.5, 2.0, 3.3, 4.0, 17.0})
    for (double b : {0.1, 0.2, 0.7, 3.0, -0.45})
      runs.push_back({k, b});
  // Each pair keeps the decisions (none has b = 1/k, a constant the arena would merge).
  EXPECT_EQ(servedAlike(shared, kMsd, names, runs), static_cast<int>(runs.size()));
  // k = 1 makes the compliance 1/k a factor 1, b = 0 drops the damper's term, b = 1 is a
  // factor 1, and b = 0.5 at k = 2 is the constant 1/k: decisions the base build took
  // otherwise.
  EXPECT_NE(shared.check({1.0, 0.45}), "");
  EXPECT_NE(shared.check({2.75, 0.0}), "");
  EXPECT_NE(shared.check({2.75, 1.0}), "");
  EXPECT_NE(shared.check({2.0, 0.5}), "");
}

TEST(SharedBuild, ChainDamperRoundingResidueIsADecision) {
  // At b = 4 merging coefficients leaves a residue that cancels exactly; at 4.4 it does not
  // (docs/sweeps.md): built at 4.4, the build cannot serve b = 4.
  const SharedBuild shared(kChain, {}, {"cell1.b"}, {4.4});
  ASSERT_EQ(shared.refused(), "");
  EXPECT_NE(shared.check({4.0}), "");
  const int served =
      servedAlike(shared, kChain, {"cell1.b"}, {{4.2}, {4.4}, {4.6}, {5.3}, {7.9}, {4.0}});
  EXPECT_GE(served, 1);
  EXPECT_EQ(modelDifference(*shared.modelFor({4.4}, true), fresh(kChain, {"cell1.b"}, {4.4})), "");
}

// A served run's compiled tapes (the base build's, copied with the constant slots that have
// a recipe rewritten) against the tapes a fresh build compiles for its values: the same
// instructions, every constant slot bit for bit; and the rewrite does change slots (the
// varied parameters reach the tapes, so the comparison is not one of the base's tapes; a
// motion parameter of the robot reaches only the residual's).
void expectTapesOfFreshBuild(const SharedBuild& shared, const std::string& file,
                             const std::vector<std::string>& names,
                             const std::vector<double>& values) {
  ASSERT_EQ(shared.check(values), "");
  const auto served = shared.modelFor(values);
  const dae::BuiltModel built = fresh(file, names, values);
  EXPECT_EQ(tapeDifference(*served->dae, *built.dae), "") << names[0] << " = " << values[0];
  using TapeOf = const expr::Tape& (dae::CompiledDae::*)() const;
  int changed = 0;
  for (TapeOf tape : {&dae::CompiledDae::residualTape, &dae::CompiledDae::jacobianTape}) {
    const std::vector<double> mine = ((*served->dae).*tape)().constants();
    const std::vector<double> theirs = ((*built.dae).*tape)().constants();
    const std::vector<double> base = ((*shared.base().dae).*tape)().constants();
    ASSERT_EQ(mine.size(), theirs.size());
    ASSERT_EQ(mine.size(), base.size());
    for (size_t k = 0; k < mine.size(); ++k) {
      EXPECT_EQ(std::memcmp(&mine[k], &theirs[k], sizeof(double)), 0)
          << "slot " << k << ": " << mine[k] << " against " << theirs[k];
      changed += mine[k] != base[k] ? 1 : 0;
    }
  }
  EXPECT_GT(changed, 0);
}

TEST(SharedBuild, RobotGravityTapesAreTheFreshBuildsSlotForSlot) {
  const SharedBuild shared(kRobot, {}, {"g"}, {9.8});
  ASSERT_EQ(shared.refused(), "");
  EXPECT_FALSE(shared.base().dae->residualTape().recipeSlots().empty());
  EXPECT_FALSE(shared.base().dae->jacobianTape().recipeSlots().empty());
  for (double g : {9.7, 9.8869565217391312, 3.7, 24.0})
    expectTapesOfFreshBuild(shared, kRobot, {"g"}, {g});
}

TEST(SharedBuild, MassSpringDamperTapesAreTheFreshBuildsSlotForSlot) {
  const std::vector<std::string> names{"k", "b"};
  const SharedBuild shared(kMsd, {}, names, {2.75, 0.45});
  ASSERT_EQ(shared.refused(), "");
  EXPECT_FALSE(shared.base().dae->jacobianTape().recipeSlots().empty());
  for (const auto& values : std::vector<std::vector<double>>{
           {1.5, 0.1}, {3.3, 0.7}, {17.0, 3.0}, {2.75, -0.45}, {4.0, 0.2}})
    expectTapesOfFreshBuild(shared, kMsd, names, values);
}

TEST(SharedBuild, RobotMotionParametersAreServedWhereTheDummyChoiceStands) {
  // The dummy derivatives are chosen from partial derivatives that hold omega and the
  // amplitudes: a guard chooses them again for a run's values (the levels' tapes with their
  // constant slots rewritten) and serves the run when the choice is the same.
  const std::vector<std::pair<std::string, double>> motion{{"omega", 0.3141592653589793},
                                                           {"theta1_amp", -2.792526803190927},
                                                           {"theta2_amp", -0.5235987755982988},
                                                           {"d3_amp", -0.15}};
  for (const auto& [name, value] : motion) {
    const SharedBuild shared(kRobot, {}, {name}, {value});
    ASSERT_EQ(shared.refused(), "") << name;
    std::vector<std::vector<double>> runs;
    for (double f : {0.5, 0.8, 1.3, 2.0})
      runs.push_back({value * f});
    EXPECT_EQ(servedAlike(shared, kRobot, {name}, runs), static_cast<int>(runs.size())) << name;
    expectTapesOfFreshBuild(shared, kRobot, {name}, {value * 1.3});
  }
}

TEST(SharedBuild, ADifferentDummyChoiceIsBuiltOnItsOwn) {
  // Two inertias on one speed: the constraint p1 / J1 = p2 / J2 differentiated, the dummy
  // derivative is the momentum whose column 1 / J is the larger (pivoting), so J1 below J2
  // and J1 above it choose differently.
  const std::string file = test::modelPath("examples/rigid-inertias.bgm");
  const SharedBuild shared(file, {}, {"J1"}, {0.5});
  ASSERT_EQ(shared.refused(), "");
  EXPECT_EQ(servedAlike(shared, file, {"J1"}, {{0.3}, {0.7}, {1.2}}), 3);
  const std::string refused = shared.check({3.0});
  EXPECT_NE(refused.find("dummy derivatives"), std::string::npos) << refused;
  // The oracle: built afresh, the two values integrate other unknowns (differential ones).
  EXPECT_NE(statesOf(fresh(file, {"J1"}, {0.5})), statesOf(fresh(file, {"J1"}, {3.0})));
}

TEST(SharedBuild, BaseValuesAvoidZeroAndOne) {
  EXPECT_EQ(baseValues({{0.0}, {1.0}, {2.0}}), (std::vector<double>{2.0}));
  EXPECT_EQ(baseValues({{-1.0}, {0.0}, {1.0}, {0.5}}), (std::vector<double>{0.5}));
  EXPECT_EQ(baseValues({{1.5, 0.0}, {2.5, 1.0}, {3.5, 3.0}}), (std::vector<double>{2.5, 3.0}));
}

// A sweep of `file` over [0, 3] s with the common overrides `overrides`.
SweepSetup sweepSetup(const std::string& file, SweepPlan plan, bool share,
                      const std::map<std::string, double>& overrides = {}) {
  SweepSetup setup;
  setup.modelFile = file;
  setup.overrides = overrides;
  setup.plan = std::move(plan);
  setup.keepForListings = false;
  setup.shareBuild = share;
  setup.request = [](const dae::BuiltModel& model) {
    sim::RunRequest request = sim::defaultRequest(model);
    request.solver.tEnd = 3.0;
    return request;
  };
  return setup;
}

TEST(SharedBuild, SweepFilesAreThoseOfRunsBuiltOnTheirOwn) {
  const SweepPlan plan = gridPlan({parseVariation("b=0:1:5"), parseVariation("k=2:6:3")});
  const Sweep shared(sweepSetup(kMsd, plan, true));
  const Sweep alone(sweepSetup(kMsd, plan, false));
  EXPECT_NE(shared.buildNote().find("one build serves"), std::string::npos) << shared.buildNote();
  int served = 0;
  for (int i = 0; i < shared.runCount(); ++i) {
    served += shared.sharesBuild(i) ? 1 : 0;
    EXPECT_FALSE(alone.sharesBuild(i));
    const RunRecord a = shared.run(i), b = alone.run(i);
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.csv, b.csv) << "run " << i + 1;
    EXPECT_EQ(shared.summaryRow(a), alone.summaryRow(b));
  }
  // Built on their own: b = 0 and b = 1 (three runs each: a term dropped, a factor 1), and
  // b = 1/k (b = 0.25 at k = 4, b = 0.5 at k = 2: the arena would merge the two constants).
  EXPECT_FALSE(shared.sharesBuild(0));
  EXPECT_EQ(served, 15 - 8);
}

// A verification that finds a difference (given here by the comparison: a place of the
// build that forgot its recipe would give one) makes every run built on its own, also the
// runs made from the shared build while the verification was still going on.
TEST(SharedBuild, AFailedVerificationBuildsEveryRunOnItsOwn) {
  const SweepPlan plan = gridPlan({parseVariation("k=2:6:3")});
  SweepSetup failing = sweepSetup(kMsd, plan, true);
  std::atomic<int> compared{0};
  failing.difference = [&](const dae::BuiltModel& served, const dae::BuiltModel& fresh) {
    ++compared;
    EXPECT_EQ(modelDifference(served, fresh), "");
    return std::string("a constant differs");
  };
  const Sweep shared(std::move(failing));
  const Sweep alone(sweepSetup(kMsd, plan, false));
  // The runs first, while the verification may still be going on.
  for (int i = 0; i < shared.runCount(); ++i) {
    const RunRecord a = shared.run(i), b = alone.run(i);
    EXPECT_EQ(a.status, "ok") << a.message;
    EXPECT_EQ(a.csv, b.csv) << "run " << i + 1;
    EXPECT_FALSE(shared.sharesBuild(i)) << "run " << i + 1;
  }
  EXPECT_EQ(compared.load(), 1);
  EXPECT_EQ(shared.buildNote(),
            "every run is built on its own: a place of the build keeps no recipe (run 1: a "
            "constant differs)");
}

// The Cartesian pendulum released at 1.2 rad: its runs choose their states anew as the bob
// swings (dynamic state selection), so the choice's levels hold the varied gravity.
const std::string kPendulum = test::modelPath("examples/cartesian-pendulum.bgm");
const std::map<std::string, double> kFromAHighAngle = {{"theta0", 1.2}};

// Start values made from a varied parameter (the pendulum's x0 = L sin(theta0) and y0 =
// -L cos(theta0), fixed by the rod's constraint for one of them: a constrained start) are
// served: each run's starts, guesses, constrained starts and tapes are the fresh build's. The
// dummy derivative is chosen at the start point: below 45 degrees the bob's x, above it its
// y (the larger coordinate of the rod's gradient), so a start across it is built on its own.
TEST(SharedBuild, StartValuesMadeFromAVariedParameterAreServed) {
  const SharedBuild shared(kPendulum, {}, {"theta0"}, {0.45});
  ASSERT_EQ(shared.refused(), "");
  const std::vector<std::vector<double>> runs{{0.1}, {0.2}, {0.3}, {0.6}, {0.7}};
  EXPECT_EQ(servedAlike(shared, kPendulum, {"theta0"}, runs), static_cast<int>(runs.size()));
  EXPECT_NE(shared.check({1.0}).find("the index reduction's choice of dummy derivatives"),
            std::string::npos)
      << shared.check({1.0});
  EXPECT_NE(statesOf(fresh(kPendulum, {"theta0"}, {0.6})),
            statesOf(fresh(kPendulum, {"theta0"}, {1.0})));
  // And the runs' files are those of runs built on their own.
  const SweepPlan plan = gridPlan({parseVariation("theta0=0.3:0.7:4")});
  const Sweep served(sweepSetup(kPendulum, plan, true));
  const Sweep alone(sweepSetup(kPendulum, plan, false));
  EXPECT_NE(served.buildNote().find("one build serves 4 of 4"), std::string::npos)
      << served.buildNote();
  for (int i = 0; i < served.runCount(); ++i) {
    EXPECT_TRUE(served.sharesBuild(i));
    const RunRecord a = served.run(i), b = alone.run(i);
    EXPECT_EQ(a.status, "ok") << a.message;
    EXPECT_EQ(a.csv, b.csv) << "run " << i + 1;
  }
}

TEST(SharedBuild, RunsThatChooseTheirStatesAnewAreServed) {
  const SweepPlan plan = gridPlan({parseVariation("g=8:12:3")});
  const Sweep shared(sweepSetup(kPendulum, plan, true, kFromAHighAngle));
  const Sweep alone(sweepSetup(kPendulum, plan, false, kFromAHighAngle));
  for (int i = 0; i < shared.runCount(); ++i) {
    EXPECT_TRUE(shared.sharesBuild(i)) << "run " << i + 1;
    const RunRecord a = shared.run(i), b = alone.run(i);
    EXPECT_EQ(a.status, "ok") << a.message;
    EXPECT_EQ(a.csv, b.csv) << "run " << i + 1;
    // Each run does change its states (so the served levels were read).
    dae::BuildOptions options;
    options.overrides = {{"theta0", 1.2}, {"g", plan.values[static_cast<size_t>(i)][0]}};
    const dae::BuiltModel model = dae::buildModel(shared.modelFile(), options);
    sim::RunRequest request = sim::defaultRequest(model);
    request.solver.tEnd = 3.0;
    EXPECT_GT(sim::simulate(model, request).run.statistics.stateSelections, 0) << "run " << i + 1;
  }
  // The served models against fresh builds, the columns before index reduction included.
  const SharedBuild build(shared.modelFile(), {{"theta0", 1.2}}, {"g"}, {10.0}, {});
  for (double g : {8.0, 12.0}) {
    ASSERT_EQ(build.check({g}), "");
    dae::BuildOptions options;
    options.overrides = {{"theta0", 1.2}, {"g", g}};
    EXPECT_EQ(
        modelDifference(*build.modelFor({g}, true), dae::buildModel(shared.modelFile(), options)),
        "")
        << "g = " << g;
  }
}

}  // namespace
}  // namespace ergon::sweep
