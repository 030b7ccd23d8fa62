// The complete example of docs/file-format.md ("A link carries a whole vector or matrix"): a
// 3x3 rotation on one link, a 3-vector on the next and its integral, at the model's default
// settings, against the closed form p = Rz(omega t) r and s = integral of p from 0.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include "model_run.h"
#include "temp_dir.h"

namespace ergon::sim {
namespace {

TEST(VectorSignals, TheDocumentsSpinningPointFollowsItsClosedForm) {
  const test::TempDir dir;
  const std::string path = dir.file("spin.bgm");
  std::ofstream(path) << R"m({
  "format": "ergon-bgm", "version": 1, "name": "spinning-point",
  "parameters": [{"name": "omega", "value": 2.0, "unit": "rad/s"},
                 {"name": "r", "value": [0.3, 0.0, 0.1], "unit": "m"}],
  "elements": [
    {"id": "turn", "kind": "expr",
     "expr": "[[cos(omega*t), -sin(omega*t), 0], [sin(omega*t), cos(omega*t), 0], [0, 0, 1]]",
     "position": [200.0, 0.0]},
    {"id": "point", "kind": "expr", "inputs": ["R"], "expr": "R*r", "position": [300.0, 0.0]},
    {"id": "swept", "kind": "integrator", "x0": [0.0, 0.0, 0.0], "position": [400.0, 0.0]}
  ],
  "signals": [{"from": "turn", "to": "point.R"}, {"from": "point", "to": "swept"}],
  "outputs": [{"name": "p", "expr": "point", "unit": "m"},
              {"name": "s", "expr": "swept", "unit": "m s"}],
  "run": {"t_end": 3.0, "step": 0.1}
})m";
  const test::ModelRun run = test::runModelFile(path);
  test::expectCleanRun(run);
  constexpr double kOmega = 2.0, kX = 0.3, kZ = 0.1;
  const auto t = run.column("t");
  ASSERT_EQ(t.size(), 31u);
  double worstP = 0.0, worstS = 0.0;
  for (size_t k = 0; k < t.size(); ++k) {
    const double c = std::cos(kOmega * t[k]), s = std::sin(kOmega * t[k]);
    const double p[3] = {kX * c, kX * s, kZ};
    const double integral[3] = {kX * s / kOmega, kX * (1.0 - c) / kOmega, kZ * t[k]};
    for (int i = 0; i < 3; ++i) {
      const std::string entry = "[" + std::to_string(i + 1) + "]";
      worstP = std::max(worstP, std::fabs(run.column("p" + entry)[k] - p[i]));
      worstS = std::max(worstS, std::fabs(run.column("s" + entry)[k] - integral[i]));
    }
  }
  // p is a function of t (exact to rounding); s is integrated at the default rtol 1e-6.
  EXPECT_LT(worstP, 1e-15);
  EXPECT_LT(worstS, 1e-5);
}

}  // namespace
}  // namespace ergon::sim
