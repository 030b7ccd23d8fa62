// Vector and matrix outputs: one result column per entry, named NAME[1] .. NAME[n] (a
// matrix's entries row by row), in the place of the output in the list. Checked against
// closed forms: a rotating vector and its integral, a thrown body's centre of mass and its
// orientation; and what cannot be an output is refused, naming the output.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "error_checks.h"
#include "test_models.h"

namespace ergon::dae::test {
namespace {

using ergon::test::contains;
using ergon::test::inputErrorOf;

// The rotating vector p = [r cos(wt), r sin(wt), 0] made by an expr block whose expression
// is a literal, and its integral x (x(0) = 0): x = [r/w sin(wt), r/w (1 - cos(wt)), 0].
// Outputs: the block, the integrator, the literal itself, a 2x2 matrix literal of t and x,
// and a scalar after them.
const char* kRotatingVector = R"J(
  "parameters": [{"name": "r", "value": 0.5, "unit": "m"}, {"name": "w", "value": 2.0, "unit": "rad/s"}],
  "elements": [{"id": "p", "kind": "expr", "expr": "[r*cos(w*t), r*sin(w*t), 0]"},
               {"id": "x", "kind": "integrator", "x0": "[0, 0, 0]"}],
  "signals": [{"from": "p", "to": "x"}],
  "outputs": [{"name": "p", "expr": "p", "unit": "m"},
              {"name": "x", "expr": "x.out", "unit": "m*s"},
              {"name": "direct", "expr": "[r*cos(w*t), r*sin(w*t), 0]"},
              {"name": "M", "expr": "[[1, t], [x[1], 2*x[2]]]"},
              {"name": "radius", "expr": "norm(p)"}],
  "run": {"t_end": 3.0, "step": 0.1})J";

TEST(VectorOutputs, ColumnsPerEntryInTheOrderOfTheList) {
  const BuiltModel model = buildInline(kRotatingVector);
  const std::vector<std::string> expected = {"p[1]", "p[2]",      "p[3]",      "x[1]",      "x[2]",
                                             "x[3]", "direct[1]", "direct[2]", "direct[3]", "M[1]",
                                             "M[2]", "M[3]",      "M[4]",      "radius"};
  EXPECT_EQ(model.outputNames, expected);
  const sim::SimulationResult result = runModel(model, 3.0, 0.1);
  expectCleanRun(result);
  std::vector<std::string> columns = {"t"};
  columns.insert(columns.end(), expected.begin(), expected.end());
  EXPECT_EQ(result.table.columns, columns);
  // The CSV header names them so too.
  const std::string csv = sim::toCsv(result.table);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t,p[1],p[2],p[3],x[1],x[2],x[3],direct[1],direct[2],direct[3],M[1],M[2],M[3],M[4],"
            "radius");
}

TEST(VectorOutputs, RotatingVectorAndItsIntegralMatchTheFormulas) {
  const double r = 0.5, w = 2.0;  // [m], [rad/s]
  const BuiltModel model = buildInline(kRotatingVector);
  const sim::SimulationResult result = runModel(model, 3.0, 0.1);
  expectCleanRun(result);
  const auto t = column(result.table, "t");
  ASSERT_EQ(t.size(), 31u);
  const auto p1 = column(result.table, "p[1]"), p2 = column(result.table, "p[2]");
  const auto p3 = column(result.table, "p[3]");
  const auto d1 = column(result.table, "direct[1]"), d2 = column(result.table, "direct[2]");
  const auto x1 = column(result.table, "x[1]"), x2 = column(result.table, "x[2]");
  const auto x3 = column(result.table, "x[3]");
  const auto m1 = column(result.table, "M[1]"), m2 = column(result.table, "M[2]");
  const auto m3 = column(result.table, "M[3]"), m4 = column(result.table, "M[4]");
  const auto radius = column(result.table, "radius");
  for (size_t i = 0; i < t.size(); ++i) {
    // Functions of t alone: to rounding.
    EXPECT_NEAR(p1[i], r * std::cos(w * t[i]), 1e-15);
    EXPECT_NEAR(p2[i], r * std::sin(w * t[i]), 1e-15);
    EXPECT_EQ(p3[i], 0.0);
    EXPECT_NEAR(d1[i], r * std::cos(w * t[i]), 1e-15);
    EXPECT_NEAR(d2[i], r * std::sin(w * t[i]), 1e-15);
    EXPECT_NEAR(radius[i], r, 1e-15);
    // The integral: to the run's tolerances (rtol 1e-10, atol 1e-12; 4.8e-10 measured).
    EXPECT_NEAR(x1[i], r / w * std::sin(w * t[i]), 5e-9);
    EXPECT_NEAR(x2[i], r / w * (1.0 - std::cos(w * t[i])), 5e-9);
    EXPECT_NEAR(x3[i], 0.0, 1e-12);
    // The matrix row by row: [[1, t], [x1, 2 x2]].
    EXPECT_EQ(m1[i], 1.0);
    EXPECT_NEAR(m2[i], t[i], 1e-15);
    EXPECT_NEAR(m3[i], r / w * std::sin(w * t[i]), 5e-9);
    EXPECT_NEAR(m4[i], 2.0 * r / w * (1.0 - std::cos(w * t[i])), 1e-8);
  }
}

// A box thrown on the library's free joint, spinning about its principal axis z: its centre
// of mass flies on x0 + v0 t + g t^2/2 and it turns about z at the constant rate W, so its
// orientation is Rz(W t). Both outputs are vectors or matrices of the library's signals:
// the body's xC (an output port of shape 3) and frame b's R (a 3x3 bundle member).
const char* kThrownBox = R"J(
  "parameters": [{"name": "m", "value": 2.0, "unit": "kg"},
                 {"name": "g", "value": 9.81, "unit": "m/s^2"},
                 {"name": "x0", "value": "[0.5, -0.25, 1]", "unit": "m"},
                 {"name": "v0", "value": "[1, 0.5, 6]", "unit": "m/s"},
                 {"name": "W", "value": 3.0, "unit": "rad/s"}],
  "elements": [
    {"id": "ground", "kind": "component", "ref": "library:mechanics3d/world.bgm", "position": [0.0, 0.0]},
    {"id": "flight", "kind": "component", "ref": "library:mechanics3d/free.bgm",
     "set": {"r_init": "x0"}, "position": [150.0, 0.0]},
    {"id": "box", "kind": "component", "ref": "library:mechanics3d/body.bgm",
     "set": {"J": "[[0.02, 0, 0], [0, 0.03, 0], [0, 0, 0.04]]", "g": "[0, 0, -g]",
             "h_init": "[0, 0, 0.04*W]", "m": "m", "p_init": "m*v0"},
     "position": [300.0, 0.0]}],
  "connections": [{"from": "ground.frame", "to": "flight.a"}, {"from": "flight.b", "to": "box.a"}],
  "outputs": [{"name": "xC", "expr": "box.xC", "unit": "m"},
              {"name": "R", "expr": "box.b.R"}],
  "run": {"t_end": 2.0, "step": 0.05})J";

// The thrown box, built as if its file lay beside the library's examples (so that
// "library:" references resolve).
BuiltModel buildThrownBox() {
  return buildModel(parseModel(kThrownBox),
                    std::string(ERGON_MODELS_DIR) + "/mechanics3d-examples/vector-outputs.bgm");
}

TEST(VectorOutputs, BodyCentreOfMassAndOrientationMatchTheClosedForms) {
  const double g = 9.81, W = 3.0;  // [m/s^2], [rad/s]
  const double x0[3] = {0.5, -0.25, 1.0}, v0[3] = {1.0, 0.5, 6.0};
  const BuiltModel model = buildThrownBox();
  ASSERT_EQ(model.outputNames.size(), 12u);
  EXPECT_EQ(model.outputNames[0], "xC[1]");
  EXPECT_EQ(model.outputNames[2], "xC[3]");
  EXPECT_EQ(model.outputNames[3], "R[1]");
  EXPECT_EQ(model.outputNames[11], "R[9]");
  const sim::SimulationResult result = runModel(model, 2.0, 0.05);
  expectCleanRun(result);
  const auto t = column(result.table, "t");
  ASSERT_EQ(t.size(), 41u);
  double worstX = 0.0, worstR = 0.0;
  for (int k = 0; k < 3; ++k) {
    const auto x = column(result.table, "xC[" + std::to_string(k + 1) + "]");
    const double gk = k == 2 ? -g : 0.0;
    for (size_t i = 0; i < t.size(); ++i)
      worstX = std::max(worstX, std::abs(x[i] - (x0[k] + v0[k] * t[i] + 0.5 * gk * t[i] * t[i])));
  }
  // Rz(W t) row by row: R[2] is row 1, column 2 (-sin), R[4] row 2, column 1 (sin).
  for (size_t i = 0; i < t.size(); ++i) {
    const double c = std::cos(W * t[i]), s = std::sin(W * t[i]);
    const double expected[9] = {c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0};
    for (int k = 0; k < 9; ++k)
      worstR = std::max(worstR,
                        std::abs(result.table.rows[i][static_cast<size_t>(4 + k)] - expected[k]));
  }
  // At rtol 1e-10, atol 1e-12 (3.1e-10 m and 6.6e-12 measured).
  EXPECT_LT(worstX, 3e-9) << "centre of mass off the parabola";
  EXPECT_LT(worstR, 1e-10) << "orientation off Rz(W t)";
}

// What has no value as a whole is refused, naming the output and what it names.
TEST(VectorOutputs, BundlesAndComponentsAreNotOutputs) {
  std::string body = kThrownBox;
  auto replace = [&body](const std::string& from, const std::string& to) {
    ASSERT_NE(body.find(from), std::string::npos) << from;
    body.replace(body.find(from), from.size(), to);
  };
  replace(R"({"name": "R", "expr": "box.b.R"})", R"({"name": "frame", "expr": "box.b"})");
  std::string message = inputErrorOf([&] {
    buildModel(parseModel(body),
               std::string(ERGON_MODELS_DIR) + "/mechanics3d-examples/vector-outputs.bgm");
  });
  EXPECT_TRUE(contains(message, "output \"frame\" \"box.b\""));
  EXPECT_TRUE(contains(message,
                       "\"box.b\" is a bundle (v a 3-bond, w a 3-bond, x a 3-vector "
                       "signal, R a 3x3 matrix signal), not a value: name a signal "
                       "member or a bond member's effort or flow (box.b.x, box.b.v.f)"));

  replace(R"("expr": "box.b"})", R"("expr": "flight"})");
  message = inputErrorOf([&] {
    buildModel(parseModel(body),
               std::string(ERGON_MODELS_DIR) + "/mechanics3d-examples/vector-outputs.bgm");
  });
  EXPECT_TRUE(contains(message, "output \"frame\" \"flight\""));
  EXPECT_TRUE(contains(message, "\"flight\" is a component; name something inside it"));
}

// An output whose literal is malformed is refused with the position in its expression.
TEST(VectorOutputs, MalformedLiteralsNameTheOutputAndPosition) {
  const std::string message = inputErrorOf([] {
    buildInline(R"J(
      "elements": [{"id": "x", "kind": "integrator", "x0": 1.0}, {"id": "z", "kind": "gain", "k": 0.0}],
      "signals": [{"from": "x", "to": "z"}, {"from": "z", "to": "x"}],
      "outputs": [{"name": "bad", "expr": "[[x, 1], [2]]"}])J");
  });
  EXPECT_TRUE(contains(message,
                       "output \"bad\" \"[[x, 1], [2]]\": at character 10: row 2 has 1 "
                       "entry, row 1 has 2"));
}

}  // namespace
}  // namespace ergon::dae::test
