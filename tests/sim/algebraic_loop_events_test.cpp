// Algebraic unknowns that jump at a time event in electrical networks, against closed forms
// written here (issue 17's remaining cases), each at the model's default settings and at rtol
// 1e-10 / atol 1e-12:
// - an algebraic loop through a TF: a source stepping from E0 to E1 at t1 behind R1, a TF of
//   modulus n, a shunt R2 at the node that a switch doubles at t1, and R3 in series with a
//   capacitor: the shunt's current is an algebraic unknown of the solved system (the loop of
//   R1 through the TF and R2, whose coefficient is not constant, is not eliminated), and it
//   jumps at t1;
// - a C in parallel with an R driven by a flow source whose flow steps at t1, started at the
//   steady state where every value is 1 or 0 (the ported case that failed at t = 0 at rtol 1e-10
//   from zero guesses): the capacitor's flow jumps there, its voltage does not. (Today's
//   reduction leaves the charge as the only unknown and eliminates the flows and efforts.)
// Conventions: voltages [V] are efforts, currents [A] flows, times [s]; the TF writes
// f2 = n f1, e1 = n e2 (docs/file-format.md).

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "model_run.h"
#include "network_models.h"
#include "temp_dir.h"

namespace ergon::sim {
namespace {

using test::ModelRun;

// Writes `text` as a model file in `dir` and runs it at its own settings, or at rtol 1e-10 /
// atol 1e-12 (`tight`).
ModelRun runText(const test::TempDir& dir, const std::string& text, bool tight) {
  const std::string path = dir.file("network.bgm");
  std::ofstream(path) << text;
  return test::runModelFile(path, {}, [tight](RunRequest& request) {
    if (!tight) return;
    request.solver.rtol = 1e-10;
    request.solver.atol = 1e-12;
  });
}

// The loop through the TF: parameters [SI units].
constexpr double kE0 = 2.0, kE1 = 10.0, kT1 = 0.4;  // source before and after t1 [V], t1 [s]
constexpr double kR1 = 1000.0, kR2 = 2000.0, kR3 = 500.0, kN = 2.5, kC = 1e-3;  // [Ohm], [F]
constexpr double kR2After = 2.0 * kR2;  // the shunt from t1 on [Ohm]
constexpr double kLoopEnd = 2.0;        // [s]

// The loop's closed form, phase by phase (before t1: E0 and R2; from t1: E1 and 2 R2). Seen
// from the TF's secondary, the source is E/n behind R1/n^2; with the shunt Rs at the node,
// Thevenin's equivalent is Vth = (E/n) Rs/(R1/n^2 + Rs) behind Rth = (R1/n^2) Rs/(R1/n^2 + Rs),
// and the capacitor charges through Rth + R3 with tau = (Rth + R3) C, from 0 towards Vth of the
// first phase and from its value at t1 towards that of the second. The node voltage follows from
// the node's current balance, (E/n - v) n^2/R1 = v/Rs + (v - vC)/R3.
struct TfLoopSolution {
  double g1 = kN * kN / kR1;  // the source branch seen from the node [S]
  double source(double t) const { return t >= kT1 ? kE1 : kE0; }
  double shunt(double t) const { return t >= kT1 ? kR2After : kR2; }
  double rth(double t) const { return 1.0 / (g1 + 1.0 / shunt(t)); }
  double tau(double t) const { return (rth(t) + kR3) * kC; }
  double thevenin(double t) const { return source(t) / kN * g1 * rth(t); }
  double vC(double t) const {
    const double before = thevenin(0.0) * (1.0 - std::exp(-std::min(t, kT1) / tau(0.0)));
    if (t < kT1) return before;
    return thevenin(t) + (before - thevenin(t)) * std::exp(-(t - kT1) / tau(t));
  }
  double node(double t) const {
    return (g1 * source(t) / kN + vC(t) / kR3) / (g1 + 1.0 / shunt(t) + 1.0 / kR3);
  }
  double shuntCurrent(double t) const { return node(t) / shunt(t); }
  // The current through R1 [A]: the TF's primary flow, the secondary's over n.
  double sourceCurrent(double t) const { return (source(t) / kN - node(t)) * g1 / kN; }
};

// Largest deviation of a column from `exact` over the samples, skipping those within 1e-9 s
// of t1 (a sample at the event is that of either side).
template <typename F>
double deviation(const ModelRun& run, const std::string& column, F exact) {
  const auto t = run.column("t"), value = run.column(column);
  double worst = 0.0;
  for (size_t i = 0; i < t.size(); ++i)
    if (std::fabs(t[i] - kT1) > 1e-9) worst = std::max(worst, std::fabs(value[i] - exact(t[i])));
  return worst;
}

// The loop runs from t = 0 (it once failed there with IDA_ERR_FAIL at h = 3.8e-12), and its
// node voltage and shunt current jump at the time event as the closed form says; before and
// after, every sample matches it.
TEST(AlgebraicLoopEvents, LoopThroughATfJumpsItsNodeVoltageAtTheSourceStep) {
  const test::TempDir dir;
  const TfLoopSolution exact;
  for (const bool tight : {false, true}) {
    SCOPED_TRACE(tight ? "rtol 1e-10" : "default settings");
    const ModelRun run = runText(dir, test_models::tfLoop(), tight);
    test::expectCleanRun(run);
    ASSERT_NEAR(run.column("t").back(), kLoopEnd, 1e-12);
    // The loop's unknown stays algebraic in the solved system.
    bool shuntSolved = false;
    const auto& solved = run.model.solvedSystem;
    for (size_t i = 0; i < solved.unknowns.size(); ++i)
      shuntSolved = shuntSolved || solved.nameOf(static_cast<int>(i)) == "r2.f";
    EXPECT_TRUE(shuntSolved);
    EXPECT_EQ(run.result.run.statistics.timeEvents, 1);
    // Bounds: 1e-5 of the quantity's scale at the default rtol 1e-6, 1e-8 at rtol 1e-10.
    const double bound = tight ? 1e-8 : 1e-5;
    EXPECT_LT(deviation(run, "v_C", [&](double t) { return exact.vC(t); }), bound * kE1);
    EXPECT_LT(deviation(run, "v_node", [&](double t) { return exact.node(t); }), bound * kE1);
    EXPECT_LT(deviation(run, "i_source", [&](double t) { return exact.sourceCurrent(t); }),
              bound * kE1 / kR1);
    EXPECT_LT(deviation(run, "i_shunt", [&](double t) { return exact.shuntCurrent(t); }),
              bound * kE1 / kR2);
    // The jump itself: the samples on each side of t1 (the step is 0.01 s, t1 a sample).
    const auto t = run.column("t"), node = run.column("v_node");
    size_t after = 0;
    while (after < t.size() && t[after] < kT1 + 1e-9)
      ++after;
    ASSERT_LT(after, t.size());
    const double jump = node[after] - node[after - 2];
    const double exactJump = exact.node(t[after]) - exact.node(t[after - 2]);
    EXPECT_NEAR(jump, exactJump, bound * kE1);
    EXPECT_GT(std::fabs(exactJump), 1.0);  // a jump, not a drift
  }
}

// C || R behind a flow source: parameters [SI units].
constexpr double kF0 = 1.0, kF1 = 3.0, kRp = 1.0, kCp = 0.5;  // [A], [Ohm], [F]

// The closed form: v = R f0 until t1, then v = R f1 + (R f0 - R f1) exp(-(t - t1)/(R C)); the
// resistor carries v/R and the capacitor the rest, which jumps from 0 to f1 - f0 at t1.
double parallelVoltage(double t) {
  if (t < kT1) return kRp * kF0;
  return kRp * kF1 + (kRp * kF0 - kRp * kF1) * std::exp(-(t - kT1) / (kRp * kCp));
}
double parallelSource(double t) {
  return t >= kT1 ? kF1 : kF0;
}

TEST(AlgebraicLoopEvents, ParallelRcBehindAFlowSourceJumpsTheCapacitorFlowAtTheStep) {
  const test::TempDir dir;
  for (const bool tight : {false, true}) {
    SCOPED_TRACE(tight ? "rtol 1e-10" : "default settings");
    const ModelRun run = runText(dir, test_models::parallelRc(), tight);
    test::expectCleanRun(run);
    EXPECT_EQ(run.result.run.statistics.timeEvents, 1);
    const double bound = tight ? 1e-8 : 1e-5;
    // The start is the steady state: v = 1, i_R = 1, i_C = 0 from the first sample on.
    EXPECT_NEAR(run.column("v").front(), 1.0, 1e-12);
    EXPECT_NEAR(run.column("i_R").front(), 1.0, 1e-12);
    EXPECT_NEAR(run.column("i_C").front(), 0.0, 1e-12);
    EXPECT_LT(deviation(run, "v", parallelVoltage), bound * kRp * kF1);
    EXPECT_LT(deviation(run, "i_R", [](double t) { return parallelVoltage(t) / kRp; }),
              bound * kF1);
    EXPECT_LT(deviation(run, "i_C",
                        [](double t) { return parallelSource(t) - parallelVoltage(t) / kRp; }),
              bound * kF1);
    // Just after t1 the capacitor takes the whole step of the source.
    const auto t = run.column("t"), iC = run.column("i_C");
    size_t after = 0;
    while (after < t.size() && t[after] < kT1 + 1e-9)
      ++after;
    ASSERT_LT(after, t.size());
    const double exactAfter = kF1 - parallelVoltage(t[after]) / kRp;
    EXPECT_NEAR(iC[after], exactAfter, bound * kF1);
    EXPECT_GT(exactAfter, 1.0);
  }
}

}  // namespace
}  // namespace ergon::sim
