// Models without states (libs/solver/src/stateless_run.h): a resistor network behind a flow
// source is solved at each output time, with the outputs and CSV of any run; a network with
// no solution fails with a message naming the time and the element.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ergon/sim/simulation.h"
#include "test_models.h"

namespace ergon::dae::test {
namespace {

// A flow source f = 2 sin t [A] into a 0-junction with r1 (R = 2 ohm) and r2 (`r2` spliced in).
std::string network(const std::string& r2) {
  return R"J("name": "network",
    "elements": [
      {"id": "src", "kind": "Sf", "f": "2*sin(t)"},
      {"id": "j", "kind": "0"},
      {"id": "r1", "kind": "R", "R": 2.0},
      {"id": "r2", "kind": "R", )J" +
         r2 + R"J(}
    ],
    "bonds": [{"from": "src", "to": "j"}, {"from": "j", "to": "r1"}, {"from": "j", "to": "r2"}],
    "outputs": [{"name": "u", "expr": "j.e"}, {"name": "i1", "expr": "r1.f"}])J";
}

TEST(StatelessRun, LinearNetworkNeedsNoUnknownAtAll) {
  const BuiltModel model = buildInline(network(R"J("R": 3.0)J"));
  EXPECT_EQ(model.dae->size(), 0);  // everything is a definition of t
  const sim::SimulationResult result = runModel(model, 1.0, 0.1);
  expectCleanRun(result);
  ASSERT_EQ(result.table.rows.size(), 11u);
  const auto t = column(result.table, "t"), u = column(result.table, "u"),
             i1 = column(result.table, "i1");
  // u = f R1 R2 / (R1 + R2) = 1.2 f, i1 = u / R1.
  for (size_t k = 0; k < t.size(); ++k) {
    EXPECT_NEAR(u[k], 1.2 * 2.0 * std::sin(t[k]), 1e-15);
    EXPECT_NEAR(i1[k], 0.6 * 2.0 * std::sin(t[k]), 1e-15);
  }
  EXPECT_EQ(sim::toCsv(result.table).substr(0, 7), "t,u,i1\n");
}

// The voltage u of the nonlinear network: i1 + i2 = f with i1 = u/2 and u = i2^3 + i2, i.e.
// u/2 + i2(u) = f with i2(u) the real root of i2^3 + i2 = u; both increasing in u, so
// bisection on u (independent of the model's Newton iteration).
double nonlinearVoltage(double f) {
  auto current2 = [](double u) {
    double lo = -10.0, hi = 10.0;
    for (int k = 0; k < 200; ++k) {
      const double mid = 0.5 * (lo + hi);
      (mid * mid * mid + mid < u ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  double lo = -100.0, hi = 100.0;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (mid / 2.0 + current2(mid) < f ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(StatelessRun, NonlinearNetworkIsSolvedAtEachSample) {
  const BuiltModel model = buildInline(network(R"J("e": "f^3 + f")J"));
  ASSERT_GT(model.dae->size(), 0);
  for (double d : model.dae->differentialIds())
    EXPECT_EQ(d, 0.0);  // no states
  const sim::SimulationResult result = runModel(model, 1.0, 0.1);
  expectCleanRun(result);
  ASSERT_EQ(result.table.rows.size(), 11u);
  const auto t = column(result.table, "t"), u = column(result.table, "u");
  for (size_t k = 0; k < t.size(); ++k)
    EXPECT_NEAR(u[k], nonlinearVoltage(2.0 * std::sin(t[k])), 1e-12) << "t = " << t[k];
}

TEST(StatelessRun, NetworkWithoutSolutionFailsNamingTheElement) {
  // r2 takes f2 = u^2 + 3 >= 3 A and r1 u/2: the source's f = 2 sin t <= 2 A would need
  // u/2 + u^2 + 3 = f, whose left side is at least 2.9375 (at u = -1/4): no real root.
  const BuiltModel model = buildInline(network(R"J("f": "e^2 + 3")J"));
  const sim::SimulationResult result = runModel(model, 1.0, 0.1);
  EXPECT_EQ(result.run.status, solver::RunStatus::Failed);
  EXPECT_NE(result.run.message.find("no solution of the algebraic equations at t = 0"),
            std::string::npos)
      << result.run.message;
  // The remaining equation is a combination of the network's laws; it is named by one of its
  // elements (which one follows from the reduction, not from the physics).
  const std::size_t at = result.run.message.find("in an equation of element ");
  ASSERT_NE(at, std::string::npos) << result.run.message;
  const std::string element = result.run.message.substr(at + 26);
  EXPECT_TRUE(element == "src" || element == "j" || element == "r1" || element == "r2")
      << result.run.message;
  EXPECT_TRUE(result.table.rows.empty());
}

}  // namespace
}  // namespace ergon::dae::test
