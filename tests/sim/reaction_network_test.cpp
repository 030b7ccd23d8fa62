// The reaction network A + B <-> C of reaction_network.h at K_B = 2.0001 (the value at which
// the ported case failed in IDACalcIC) and its neighbours, at the model's default settings and
// at rtol 1e-10 / atol 1e-12, against the closed form of its extent: every sample of the three
// amounts and of the reaction flux.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include "model_run.h"
#include "reaction_network.h"
#include "temp_dir.h"

namespace ergon::sim {
namespace {

using test::ModelRun;

// Largest |column - exact(t)| over the samples.
template <typename F>
double deviation(const ModelRun& run, const std::string& column, F exact) {
  const auto t = run.column("t"), value = run.column(column);
  double worst = 0.0;
  for (size_t i = 0; i < t.size(); ++i)
    worst = std::max(worst, std::fabs(value[i] - exact(t[i])));
  return worst;
}

TEST(ReactionNetwork, MatchesTheClosedFormAtKb2p0001AndItsNeighbours) {
  const test::TempDir dir;
  const std::string path = dir.file("reaction.bgm");
  std::ofstream(path) << test_models::reactionNetwork();
  for (const double kB : {1.9999, 2.0, 2.0001, 2.0002}) {
    for (const bool tight : {false, true}) {
      SCOPED_TRACE("K_B = " + std::to_string(kB) + (tight ? ", rtol 1e-10" : ", defaults"));
      dae::BuildOptions options;
      options.overrides["K_B"] = kB;
      const ModelRun run = test::runModelFile(path, options, [tight](RunRequest& request) {
        if (!tight) return;
        request.solver.rtol = 1e-10;
        request.solver.atol = 1e-12;
      });
      test::expectCleanRun(run);
      test_models::ReactionSolution exact;
      exact.p.kB = kB;
      // The start: the given amounts, and the flux they give.
      EXPECT_NEAR(run.column("a").front(), exact.p.a0, 1e-14);
      EXPECT_NEAR(run.column("v").front(), exact.flux(0.0), 1e-12);
      // The run goes most of the way to equilibrium (10 s, the extent's time constant about
      // 0.5 s), so the comparison covers the transient and the rest.
      EXPECT_LT(std::fabs(run.final("a") - (exact.p.a0 - exact.x1())), 1e-4);
      // Bounds: 1e-5 of the amounts' scale (1 mol) at the default rtol 1e-6, 1e-8 at 1e-10.
      const double bound = tight ? 1e-8 : 1e-5;
      EXPECT_LT(deviation(run, "a", [&](double t) { return exact.a(t); }), bound);
      EXPECT_LT(deviation(run, "b", [&](double t) { return exact.b(t); }), bound);
      EXPECT_LT(deviation(run, "c", [&](double t) { return exact.c(t); }), bound);
      EXPECT_LT(deviation(run, "v", [&](double t) { return exact.flux(t); }), bound);
    }
  }
}

}  // namespace
}  // namespace ergon::sim
