// models/examples/series-rlc.bgm against the closed-form under-damped step response.

#include <cmath>

#include "example_helpers.h"

namespace ergon::examples_test {
namespace {

// Parameters of the model file [SI units].
constexpr double kV0 = 10.0, kR = 2.0, kL = 0.1, kC = 1e-3;

TEST(SeriesRlc, EquationCounts) {
  const auto model = dae::buildModel(modelPath("examples/series-rlc.bgm"));
  // Before reduction: 4 bonds (source, R, L, C on one 1-junction) -> 8 port variables +
  // 2 states (inductor.p, capacitor.q) = 10 unknowns; equations: junction 3 equal flows +
  // 1 effort sum, Se 1, R 1, I 2, C 2 = 10.
  // After reduction (libs/dae/src/reduction.cpp substitutes algebraic unknowns that enter
  // an equation linearly with a constant coefficient, when their definition has at most
  // 24 nodes and no derivative): the model
  // is linear, every algebraic unknown is substituted; one equation per state remains, 2 x 2.
  expectCounts(model, {10, 10, 2, 2});
  // Full system: algebraic port variables, index 1; reduced: an ODE, index 0.
  expectIndex(model, 1, 0);
}

TEST(SeriesRlc, StepResponseMatchesClosedForm) {
  const ExampleRun run = runExample("examples/series-rlc.bgm");
  expectCleanRun(run);
  const auto t = run.column("t");
  const auto vc = run.column("v_C");
  const auto i = run.column("current");

  // L C v'' + R C v' + v = V0: w0 = 1/sqrt(LC) = 100 rad/s, zeta = R/2 sqrt(C/L) = 0.1.
  const double w0 = 1.0 / std::sqrt(kL * kC), zeta = kR / 2.0 * std::sqrt(kC / kL);
  const double wd = w0 * std::sqrt(1.0 - zeta * zeta);
  auto vExact = [&](double s) {
    return kV0 * (1.0 - std::exp(-zeta * w0 * s) *
                            (std::cos(wd * s) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * s)));
  };
  // i = C v' = V0/(L wd) e^{-zeta w0 t} sin(wd t).
  auto iExact = [&](double s) { return kV0 / (kL * wd) * std::exp(-zeta * w0 * s) * std::sin(wd * s); };
  const double errV = maxAbsError(t, vc, vExact);
  const double errI = maxAbsError(t, i, iExact);
  // Bound: 100*(rtol*scale + atol): the global error of the ~8 periods integrated stays
  // within a hundred local error tolerances (scale: largest |v_C|, |i|).
  const double boundV = 100.0 * (run.rtol() * maxAbs(vc) + run.atol());
  const double boundI = 100.0 * (run.rtol() * maxAbs(i) + run.atol());
  expectErrorBelow("series-rlc v_C max abs error [V]", errV, boundV);
  expectErrorBelow("series-rlc current max abs error [A]", errI, boundI);
  // Settles at V0 with no current (e^{-zeta w0 t_end} = e^{-5}: within 1 % of V0).
  EXPECT_NEAR(vc.back(), kV0, 0.01 * kV0);
}

}  // namespace
}  // namespace ergon::examples_test
