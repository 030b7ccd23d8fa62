// A run driven by a cubic table (the "interpolation": "cubic" option of table blocks): a free
// mass pushed by a force table of sin(t) sampled every 0.05 s, against the analytic response
// v = (1 - cos t)/m, x = (t - sin t)/m; the cubic table gives no time event inside it (its
// ends are at the run's start and end), the linear one a kink at every row.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "model_run.h"
#include "temp_dir.h"

namespace ergon::sim {
namespace {

// A mass m = 2 kg pushed by the table's force; the table's rows of sin(t), t = 0 .. 10 s.
std::string tableDrivenMass(const std::string& interpolation) {
  std::string rows;
  char text[80];
  for (int i = 0; i <= 200; ++i) {
    const double t = 0.05 * i;
    std::snprintf(text, sizeof text, "%s[%.17g, %.17g]", i ? ", " : "", t, std::sin(t));
    rows += text;
  }
  return R"({"format": "ergon-bgm", "version": 1, "name": "table-driven-mass",
  "elements": [
    {"id": "force", "kind": "Se", "e": "F", "inputs": ["F"], "position": [0.0, 0.0]},
    {"id": "mass", "kind": "I", "I": 2.0, "position": [1.0, 0.0]},
    {"id": "pos", "kind": "integrator", "x0": 0.0, "position": [2.0, 0.0]},
    {"id": "drive", "kind": "table", "interpolation": ")" +
         interpolation + R"(", "data": [)" + rows + R"(], "position": [3.0, 0.0]}],
  "bonds": [{"from": "force", "to": "mass"}],
  "signals": [{"from": "drive", "to": "force.F"}, {"from": "mass.f", "to": "pos"}],
  "outputs": [{"name": "x", "expr": "pos"}, {"name": "v", "expr": "mass.f"}],
  "run": {"t_end": 10.0, "step": 0.1, "rtol": 1e-08, "atol": 1e-10}})";
}

TEST(CubicTableRun, SineForceTableGivesTheAnalyticResponseWithoutEvents) {
  const test::TempDir dir;
  const std::string path = dir.file("drive.bgm");
  for (const std::string interpolation : {"cubic", "linear"}) {
    SCOPED_TRACE(interpolation);
    std::ofstream(path) << tableDrivenMass(interpolation);
    const test::ModelRun run = test::runModelFile(path);
    test::expectCleanRun(run);
    const auto t = run.column("t"), x = run.column("x"), v = run.column("v");
    double errorX = 0.0, errorV = 0.0;
    for (size_t i = 0; i < t.size(); ++i) {
      errorX = std::max(errorX, std::fabs(x[i] - (t[i] - std::sin(t[i])) / 2.0));
      errorV = std::max(errorV, std::fabs(v[i] - (1.0 - std::cos(t[i])) / 2.0));
    }
    if (interpolation == "cubic") {
      // The spline's error (5/384 h^4 = 8e-8 of the force at most) integrated over 10 s, and
      // the integration's: 1e-6.
      EXPECT_LT(errorX, 1e-6);
      EXPECT_LT(errorV, 1e-6);
      EXPECT_EQ(run.result.run.statistics.timeEvents, 0);
    } else {
      // The chords' error h^2/8 = 3e-4 of the force, averaging out in part: visibly worse.
      EXPECT_GT(errorV, 1e-5);
      // Each inner row a kink (199), those closer together than IDA's step passed over.
      EXPECT_GT(run.result.run.statistics.timeEvents, 0);
      EXPECT_LE(run.result.run.statistics.timeEvents, 199);
    }
  }
}

}  // namespace
}  // namespace ergon::sim
