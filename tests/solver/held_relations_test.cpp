// The modes of held relations (libs/solver/src/held_relations.cpp) and a run that holds one:
// y' = if(y > 0.5, 2, 1) from y = 0, written as a system whose residual reads the relation
// from the run's modes. Against the closed form y = t up to t = 0.5, then 0.5 + 2 (t - 0.5).

#include "held_relations.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "ergon/solver/ida_solver.h"
#include "test_systems.h"

namespace ergon::solver::test {
namespace {

// Scratch of the system: the modes it holds (null: live).
class HoldingWorkspace : public DaeWorkspace {
 public:
  const double* modes = nullptr;
};

// One unknown y, F = y' - (relation ? 2 : 1), the relation y > 0.5 held or live; counts the
// residual evaluations made with the relation live while the run holds it.
class RelaySystem : public DaeSystem {
 public:
  int size() const override { return 1; }
  std::unique_ptr<DaeWorkspace> makeWorkspace() const override {
    return std::make_unique<HoldingWorkspace>();
  }
  void residual(DaeWorkspace& ws, double /*t*/, const double* y, const double* yp,
                double* r) const override {
    r[0] = yp[0] - (relation(ws, y) != 0.0 ? 2.0 : 1.0);
  }
  const SparsePattern& jacobianPattern() const override { return pattern_; }
  void jacobian(DaeWorkspace& /*ws*/, double /*t*/, const double* /*y*/, const double* /*yp*/,
                double cj, double* values) const override {
    values[0] = cj;
  }
  const std::vector<double>& differentialIds() const override { return ids_; }
  std::string variableName(int /*i*/) const override { return "y"; }
  std::string variableElement(int /*i*/) const override { return "relay"; }
  std::string equationElement(int /*i*/) const override { return "relay"; }

  int relationCount() const override { return 1; }
  void holdRelations(DaeWorkspace& ws, const double* modes) const override {
    static_cast<HoldingWorkspace&>(ws).modes = modes;
  }
  void evaluateRelations(DaeWorkspace& /*ws*/, double /*t*/, const double* y, const double* /*yp*/,
                         double* values, double* g, double* scales) const override {
    if (values) values[0] = y[0] > 0.5 ? 1.0 : 0.0;
    if (g) g[0] = y[0] - 0.5;
    if (scales) scales[0] = std::fabs(y[0]) + 0.5;
  }
  double relationValueOnSide(int /*k*/, int side) const override { return side > 0 ? 1.0 : 0.0; }
  int relationSide(int /*k*/, double value) const override { return value != 0.0 ? 1 : -1; }

 private:
  static double relation(DaeWorkspace& ws, const double* y) {
    const double* modes = static_cast<HoldingWorkspace&>(ws).modes;
    return modes ? modes[0] : (y[0] > 0.5 ? 1.0 : 0.0);
  }
  SparsePattern pattern_ = densePattern(1);
  std::vector<double> ids_{1.0};
};

TEST(HeldModes, SwitchOnlyAtCrossingsOrPastTheHysteresis) {
  const RelaySystem system;
  auto ws = system.makeWorkspace();
  constexpr double kAtol = 1e-8;
  HeldModes held(system, kAtol);
  ASSERT_EQ(held.count(), 1);
  const double yp[1] = {1.0};
  // The start: the value there.
  const double below[1] = {0.2};
  EXPECT_FALSE(held.takeValues(*ws, 0.0, below, yp));
  EXPECT_EQ(held.modes()[0], 0.0);
  // Past the zero by less than the hysteresis (1e-9 of |y| + 0.5, plus atol): kept.
  const double hair[1] = {0.5 + 1e-12};
  EXPECT_FALSE(held.switchPastHysteresis(*ws, 0.0, hair, yp));
  EXPECT_EQ(held.modes()[0], 0.0);
  // Clearly past it: switched.
  const double above[1] = {0.6};
  EXPECT_TRUE(held.switchPastHysteresis(*ws, 0.0, above, yp));
  EXPECT_EQ(held.modes()[0], 1.0);
  // A crossing switches to the side it went, whatever the value at the point.
  const int falling[1] = {-1}, rising[1] = {1}, none[1] = {0};
  EXPECT_TRUE(held.switchCrossed(falling));
  EXPECT_EQ(held.modes()[0], 0.0);
  EXPECT_FALSE(held.switchCrossed(none));
  EXPECT_TRUE(held.switchCrossed(rising));
  EXPECT_EQ(held.modes()[0], 1.0);
  // Held true a hair below the zero: the root function has the held side's sign there and
  // crosses only once g is past the zero by the hysteresis.
  const double justBelow[1] = {0.5 - 1e-12};
  held.settle(*ws, 0.0, justBelow, yp);
  double r = 0.0;
  held.roots(*ws, 0.0, justBelow, yp, &r);
  EXPECT_GT(r, 0.0);
  const double eps = 1e-9 * 1.0 + kAtol;
  const double inside[1] = {0.5 - 0.5 * eps}, outside[1] = {0.5 - 3.0 * eps};
  held.roots(*ws, 0.0, inside, yp, &r);
  EXPECT_GT(r, 0.0);
  held.roots(*ws, 0.0, outside, yp, &r);
  EXPECT_LT(r, 0.0);
  // On its own side the root function is g itself (the exact switching point).
  held.settle(*ws, 0.0, above, yp);
  held.roots(*ws, 0.0, above, yp, &r);
  EXPECT_DOUBLE_EQ(r, 0.1);
}

TEST(HeldModes, RunSwitchesTheHeldRelationAtItsCrossing) {
  const RelaySystem system;
  SolverOptions options;
  options.tEnd = 1.0;
  options.outputStep = 0.05;
  options.rtol = 1e-9;
  options.atol = 1e-11;
  for (const bool live : {false, true}) {
    SCOPED_TRACE(live ? "live" : "held");
    options.liveRelations = live;
    std::vector<double> ts, ys;
    const RunResult result =
        integrate(system, {0.0}, {1.0}, options, [&](double t, const double* y, const double*) {
          ts.push_back(t);
          ys.push_back(y[0]);
        });
    ASSERT_EQ(result.status, RunStatus::Finished) << result.message;
    EXPECT_EQ(result.statistics.stateEvents, 1);
    for (size_t i = 0; i < ts.size(); ++i) {
      const double exact = ts[i] <= 0.5 ? ts[i] : 0.5 + 2.0 * (ts[i] - 0.5);
      EXPECT_NEAR(ys[i], exact, 1e-8) << "t = " << ts[i];
    }
    // Held, no step straddles the switch: no error-test failure.
    if (!live) {
      EXPECT_EQ(result.statistics.errorTestFailures, 0);
    }
  }
}

}  // namespace
}  // namespace ergon::solver::test
