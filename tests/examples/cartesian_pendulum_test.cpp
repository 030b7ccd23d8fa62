// models/examples/cartesian-pendulum.bgm: a position-level constraint (a rigid C, index 3).
// The rod length held to 1e-10 over 10 s, the period against 4 sqrt(L/g) K(sin(theta0/2))
// (K by the arithmetic-geometric mean), the energy, and start positions off the constraint:
// assembled onto it when a position can follow, refused when none can. Large swings need
// dynamic state selection (the coordinate kept as a state cannot determine the other where
// the rod is aligned with its axis), the default: the swing at the model's own settings, which
// say nothing about states, against RK4 of theta'' = -g/L sin(theta) at a fine step; with
// "states": "static" the run keeps the start's choice.

#include <cmath>

#include "ergon/base/file_io.h"
#include "ergon/dae/equation_listing.h"
#include "ergon/model/bgm_file.h"
#include "example_helpers.h"
#include "temp_dir.h"

namespace ergon::examples_test {
namespace {

// Parameters of the model file [SI units].
constexpr double kM = 1.0, kL = 1.0, kG = 9.81, kTheta0 = 0.6;
const char* const kModel = "examples/cartesian-pendulum.bgm";

TEST(CartesianPendulum, RigidRodGivesIndexThree) {
  const auto model = dae::buildModel(modelPath(kModel));
  // The rod's constraint q(x, y) = 0 holds positions only: differentiated twice.
  EXPECT_EQ(model.structure.index, 3);
  ASSERT_TRUE(model.indexReduced);
  // The solved system keeps the constraint itself and its two derivatives.
  int constraint = 0, once = 0, twice = 0;
  for (const auto& eq : model.solvedSystem.equations) {
    if (eq.element != "rod") continue;
    if (eq.what == "rigid C: constraint q(inputs) = 0") ++constraint;
    if (eq.what == "rigid C: constraint q(inputs) = 0, differentiated") ++once;
    if (eq.what == "rigid C: constraint q(inputs) = 0, differentiated 2 times") ++twice;
  }
  EXPECT_EQ(constraint, 1);
  EXPECT_EQ(once, 1);
  EXPECT_EQ(twice, 1);
  // The rod has no state of its own.
  for (size_t i = 0; i < model.flat.system.unknowns.size(); ++i)
    EXPECT_NE(model.flat.system.nameOf(static_cast<int>(i)), "rod.q");
}

TEST(CartesianPendulum, LengthHeldAndPeriodExact) {
  const ExampleRun run = runExample(kModel);
  expectCleanRun(run);
  EXPECT_TRUE(run.result.notes.empty()) << run.result.notes.front();
  const auto t = run.column("t");
  const auto x = run.column("x");
  const auto vx = run.column("vx");
  const auto y = run.column("y");
  const auto vy = run.column("vy");
  const auto energy = run.column("energy");

  // The start is the model's: on the circle, at rest.
  EXPECT_NEAR(x.front(), kL * std::sin(kTheta0), 1e-15);
  EXPECT_NEAR(y.front(), -kL * std::cos(kTheta0), 1e-15);

  // Rod length, from the sampled positions themselves.
  double lengthError = 0.0;
  for (size_t i = 0; i < t.size(); ++i)
    lengthError = std::max(lengthError, std::abs(std::hypot(x[i], y[i]) - kL));
  expectErrorBelow("cartesian pendulum max rod length error [m]", lengthError, 1e-10);

  // Energy: m g y0 at rest, conserved (relative 100 rtol, as for the angle pendulum).
  const double e0 = -kM * kG * kL * std::cos(kTheta0);
  double drift = 0.0;
  for (double e : energy)
    drift = std::max(drift, std::abs(e - e0) / std::abs(e0));
  expectErrorBelow("cartesian pendulum relative energy drift", drift, 100.0 * run.rtol());

  // Period from the downward zero crossings of x.
  const std::vector<double> crossings = downwardCrossings(t, x, vx);
  ASSERT_GE(crossings.size(), 4u);
  const double period =
      (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  const double exact = 4.0 * std::sqrt(kL / kG) * ellipticK(std::sin(kTheta0 / 2.0));
  // Released at x > 0, the bob first crosses x = 0 downwards a quarter period later.
  expectErrorBelow("cartesian pendulum relative quarter-period error",
                   std::abs(crossings.front() - exact / 4.0) / exact, 100.0 * run.rtol());
  expectErrorBelow("cartesian pendulum relative period error", std::abs(period - exact) / exact,
                   100.0 * run.rtol());
  // The velocity stays tangent to the rod: x vx + y vy = 0.
  double radial = 0.0;
  for (size_t i = 0; i < t.size(); ++i)
    radial = std::max(radial, std::abs(x[i] * vx[i] + y[i] * vy[i]));
  expectErrorBelow("cartesian pendulum max radial velocity [m/s]", radial, 1e-8);
}

TEST(CartesianPendulum, StartOffTheRodIsAssembled) {
  // y0 below the circle: the coordinate with the larger constraint gradient (y) follows
  // from the constraint and the state x keeps its value; the run notes the moved start.
  const double x0 = kL * std::sin(kTheta0), y0 = -0.9;
  const ExampleRun run = runExample(kModel, {{"y0", y0}});
  expectCleanRun(run);
  EXPECT_NEAR(run.column("x").front(), x0, 1e-15);
  EXPECT_NEAR(run.column("y").front(), -std::sqrt(kL * kL - x0 * x0), 1e-12);
  bool noted = false;
  for (const auto& note : run.result.notes)
    noted = noted || (note.find("y.out") != std::string::npos &&
                      note.find("given -0.9") != std::string::npos);
  EXPECT_TRUE(noted) << "no note of the moved start of y";
  double lengthError = 0.0;
  const auto x = run.column("x"), y = run.column("y");
  for (size_t i = 0; i < x.size(); ++i)
    lengthError = std::max(lengthError, std::abs(std::hypot(x[i], y[i]) - kL));
  expectErrorBelow("assembled cartesian pendulum max rod length error [m]", lengthError, 1e-10);
}

TEST(CartesianPendulum, StartNoPositionCanReachIsRefused) {
  // x0 = 1.5, y0 = -1.2: x follows from the constraint (the larger gradient), and with
  // |y| = 1.2 > L no x puts the bob on the rod: the nearest is x = 0, 0.2 m off.
  const ExampleRun run = runExample(kModel, {{"x0", 1.5}, {"y0", -1.2}});
  EXPECT_EQ(run.result.run.status, solver::RunStatus::Failed);
  EXPECT_NE(run.result.run.message.find("position constraint of element rod"), std::string::npos)
      << run.result.run.message;
  EXPECT_NE(run.result.run.message.find("residual q is 0.2"), std::string::npos)
      << run.result.run.message;
  EXPECT_TRUE(run.result.table.rows.empty());
}

// The largest distance between the bob's sampled positions and those of the angle pendulum
// theta'' = -(g/L) sin(theta) from rest at theta0, integrated by RK4 [m].
double positionErrorAgainstRk4(const ExampleRun& run, double theta0) {
  const auto t = run.column("t"), x = run.column("x"), y = run.column("y");
  const auto reference = rk4<2>(
      [](double, const std::array<double, 2>& s) {
        return std::array<double, 2>{s[1], -kG / kL * std::sin(s[0])};
      },
      {theta0, 0.0}, t.back(), t[1] - t[0], 200);
  EXPECT_EQ(reference.size(), t.size());
  double error = 0.0;
  for (size_t i = 0; i < t.size() && i < reference.size(); ++i)
    error = std::max(error, std::hypot(x[i] - kL * std::sin(reference[i][0]),
                                       y[i] + kL * std::cos(reference[i][0])));
  return error;
}

TEST(CartesianPendulum, SwingThroughTheBottomSwitchesTheStates) {
  // From theta0 = 1.2 the start keeps y as the state (x has the larger constraint gradient);
  // at the bottom y cannot determine x, and the run switches to x, which stays good (|x|
  // never reaches L on this swing): one switch, accuracy at the model's rtol 1e-8. The
  // model's run settings do not name the states: the switch is the default's.
  const std::string text = readFile(modelPath(kModel));
  EXPECT_EQ(text.find("\"states\""), std::string::npos);
  const double theta0 = 1.2;
  const ExampleRun run = runExample(kModel, {{"theta0", theta0}});
  EXPECT_TRUE(run.model.run.dynamicStates);
  EXPECT_TRUE(run.request.dynamicStates);
  test::expectCleanRunWithStateSwitches(run);
  EXPECT_EQ(run.result.run.statistics.stateSelections, 1);
  ASSERT_EQ(run.result.run.warnings.size(), 1u);
  EXPECT_NE(run.result.run.warnings.front().find("der(y.out)"), std::string::npos)
      << run.result.run.warnings.front();
  expectErrorBelow("cartesian pendulum theta0 = 1.2 max position error vs RK4 [m]",
                   positionErrorAgainstRk4(run, theta0), 1e-6 * kL);
  const auto x = run.column("x"), y = run.column("y");
  double lengthError = 0.0;
  for (size_t i = 0; i < x.size(); ++i)
    lengthError = std::max(lengthError, std::abs(std::hypot(x[i], y[i]) - kL));
  expectErrorBelow("cartesian pendulum theta0 = 1.2 max rod length error [m]", lengthError, 1e-10);
}

TEST(CartesianPendulum, StaticStatesKeepTheStartsChoice) {
  // The same swing from 1.2 rad with "states": "static" in the file: no switch is made (the
  // run keeps y as its state through the bottom, where it cannot determine x; it fails there
  // or loses accuracy, which is why the static choice is no longer the default).
  model::Component component = model::loadComponentFile(modelPath(kModel));
  component.run.dynamicStates = false;
  const test::TempDir dir;
  const std::string file = dir.file("cartesian-pendulum.bgm");
  writeFileAtomically(file, model::serializeComponent(component));
  EXPECT_NE(readFile(file).find("\"states\": \"static\""), std::string::npos);
  dae::BuildOptions options;
  options.overrides = {{"theta0", 1.2}};
  const ExampleRun run = test::runModelFile(file, options);
  EXPECT_FALSE(run.request.dynamicStates);
  EXPECT_EQ(run.result.run.statistics.stateSelections, 0);
  for (const auto& w : run.result.run.warnings)
    EXPECT_EQ(w.find("state selection"), std::string::npos) << w;
}

TEST(CartesianPendulum, SwingAboveTheHorizontalSwitchesBackAndForth) {
  // From theta0 = 2.5 (above the horizontal) each coordinate in turn becomes unable to
  // determine the other (x where the rod is vertical, y where it is horizontal): about four
  // switches per period. The angle pendulum from 2.5 rad is itself sensitive (an error of
  // 1.2e-5 m at rtol 1e-8 for the angle model pendulum.bgm), so compared at rtol 1e-10.
  const double theta0 = 2.5;
  const ExampleRun run = runExample(kModel, {{"theta0", theta0}}, [](sim::RunRequest& r) {
    r.solver.rtol = 1e-10;
    r.solver.atol = 1e-12;
  });
  test::expectCleanRunWithStateSwitches(run);
  EXPECT_GE(run.result.run.statistics.stateSelections, 10);
  expectErrorBelow("cartesian pendulum theta0 = 2.5 max position error vs RK4 [m]",
                   positionErrorAgainstRk4(run, theta0), 1e-6 * kL);
  // Energy: drift relative to the largest kinetic energy, m g L (1 - cos theta0).
  const auto energy = run.column("energy");
  const double e0 = -kM * kG * kL * std::cos(theta0);
  double drift = 0.0;
  for (double e : energy)
    drift = std::max(drift, std::abs(e - e0) / (kM * kG * kL * (1.0 - std::cos(theta0))));
  expectErrorBelow("cartesian pendulum theta0 = 2.5 energy drift / largest kinetic energy", drift,
                   100.0 * run.rtol());
}

}  // namespace
}  // namespace ergon::examples_test
