// Vector and matrix literals ([a, b, c], [[a, b], [c, d]]) wherever a model writes an
// expression: parameter values, set values, element properties (an effort source, an inertia's
// start momentum, a modulus that sets a two-port's bond sizes), block expressions, an
// integrator's x0, outputs and model events. Checked against analytic solutions; malformed
// literals are refused naming the element and the position; the file keeps them as written.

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

// A ball as a 3-vector inertia under the effort [0, -m g, 0], thrown along x, bouncing
// elastically on the plane y = 0 (the event's condition and new momentum are dot products
// with literals); a unit flow through the modulus [a, 2, 3] (3x1: a 1-bond in, a 3-bond out)
// into a 3-vector C; and a definition whose vector parameter is set by a literal of the
// parent's parameters, integrated from a literal start.
const char* kLiterals = R"J(
  "parameters": [{"name": "m", "value": 2.0, "unit": "kg"}, {"name": "g", "value": 9.81, "unit": "m/s^2"},
                 {"name": "h0", "value": 1.5, "unit": "m"}, {"name": "a", "value": 0.5},
                 {"name": "start", "value": "[0, h0, 0]", "unit": "m"}],
  "definitions": {
    "Drift": {
      "parameters": [{"name": "v", "value": "[0, 0, 0]", "unit": "m/s"}],
      "elements": [{"id": "velocity", "kind": "expr", "expr": "v", "position": [0.0, 0.0]},
                   {"id": "pos", "kind": "integrator", "x0": "[1, 2, 3]", "position": [100.0, 0.0]},
                   {"id": "out", "kind": "output", "shape": 3, "position": [200.0, 0.0]}],
      "signals": [{"from": "velocity", "to": "pos"}, {"from": "pos", "to": "out"}]
    }
  },
  "elements": [{"id": "gravity", "kind": "Se", "dim": 3, "e": "[0, -m*g, 0]"},
               {"id": "v", "kind": "1", "dim": 3},
               {"id": "ball", "kind": "I", "dim": 3, "I": "m", "p0": "m*[0.4, 0, 0]"},
               {"id": "x", "kind": "integrator", "x0": "start"},
               {"id": "rate", "kind": "Sf", "f": 1.0},
               {"id": "arm", "kind": "MTF", "m": "[a, 2, 3]"},
               {"id": "j", "kind": "0", "dim": 3},
               {"id": "store", "kind": "C", "dim": 3, "C": 1.0},
               {"id": "drift", "kind": "component", "ref": "#Drift", "set": {"v": "[1, -2*a, 0.5]"}}],
  "bonds": [{"from": "gravity", "to": "v"}, {"from": "v", "to": "ball"},
            {"from": "rate", "to": "arm.p1"}, {"from": "arm.p2", "to": "j"}, {"from": "j", "to": "store"}],
  "signals": [{"from": "ball.f", "to": "x"}],
  "outputs": [{"name": "x", "expr": "x", "unit": "m"}, {"name": "q", "expr": "store.q"},
              {"name": "drift", "expr": "drift.out", "unit": "m"},
              {"name": "vx", "expr": "dot(ball.f, [1, 0, 0])", "unit": "m/s"}],
  "events": [{"when": "dot([0, 1, 0], x) < 0",
              "reinit": [{"state": "ball.p[2]", "value": "dot([0, -1, 0], ball.p)"}]}],
  "run": {"t_end": 2.0, "step": 0.01})J";

TEST(LiteralValues, EveryPlaceAnExpressionGoes) {
  const double g = 9.81, h0 = 1.5, a = 0.5;  // [m/s^2], [m], [-]
  const BuiltModel model = buildInline(kLiterals);
  const sim::SimulationResult result = runModel(model, 2.0, 0.01);
  expectCleanRun(result);
  EXPECT_EQ(result.run.statistics.stateEvents, 2);  // bounces at t1 and 3 t1 (5 t1 > 2 s)
  const auto t = column(result.table, "t");
  ASSERT_EQ(t.size(), 201u);
  const auto x1 = column(result.table, "x[1]"), x2 = column(result.table, "x[2]");
  const auto x3 = column(result.table, "x[3]"), vx = column(result.table, "vx");
  const double t1 = std::sqrt(2.0 * h0 / g);  // [s] first impact; then every 2 t1
  double worstHeight = 0.0;
  for (size_t i = 0; i < t.size(); ++i) {
    const double tau = std::fmod(t[i] + t1, 2.0 * t1) - t1;  // [s] from the last apex
    worstHeight = std::max(worstHeight, std::abs(x2[i] - (h0 - 0.5 * g * tau * tau)));
    EXPECT_NEAR(x1[i], 0.4 * t[i], 1e-9);
    EXPECT_NEAR(x3[i], 0.0, 1e-12);
    EXPECT_NEAR(vx[i], 0.4, 1e-12);
    const double q[3] = {a * t[i], 2.0 * t[i], 3.0 * t[i]};
    const double drift[3] = {1.0 + t[i], 2.0 - 2.0 * a * t[i], 3.0 + 0.5 * t[i]};
    for (int k = 0; k < 3; ++k) {
      const std::string entry = "[" + std::to_string(k + 1) + "]";
      EXPECT_NEAR(result.table.rows[i][static_cast<size_t>(columnIndex(result.table, "q" + entry))],
                  q[k], 1e-9);
      EXPECT_NEAR(
          result.table.rows[i][static_cast<size_t>(columnIndex(result.table, "drift" + entry))],
          drift[k], 1e-9);
    }
  }
  EXPECT_LT(worstHeight, 3e-10) << "height off the elastic bounces";  // 2.2e-11 measured
}

// A literal's shape sets a two-port's bond sizes as an array of rows would: [a, 2, 3] is 3x1.
TEST(LiteralValues, ModulusShapeSetsBondSizes) {
  const FlatModel flat = flattenModel(kLiterals);
  // p1: the scalar bond from the flow source; p2: a 3-bond.
  EXPECT_GE(unknownIndex(flat.system, "arm.e2[3]"), 0);
  EXPECT_LT(unknownIndex(flat.system, "arm.e2[4]"), 0);
  EXPECT_GE(unknownIndex(flat.system, "rate.f"), 0);
  EXPECT_LT(unknownIndex(flat.system, "rate.f[1]"), 0);
  ASSERT_EQ(flat.arrayParameters.count("drift.v"), 1u);
  EXPECT_EQ(flat.arrayParameters.at("drift.v").data, (std::vector<double>{1.0, -1.0, 0.5}));
  EXPECT_EQ(flat.arrayParameters.at("start").data, (std::vector<double>{0.0, 1.5, 0.0}));
}

// Malformed literals and entries that are not scalars: refused, naming the element or
// parameter, the text and the position.
TEST(LiteralValues, ErrorsNameTheElementAndPosition) {
  auto errorWith = [](const std::string& from, const std::string& to) {
    std::string body = kLiterals;
    EXPECT_NE(body.find(from), std::string::npos) << from;
    body.replace(body.find(from), from.size(), to);
    return inputErrorOf([&] { buildInline(body); });
  };
  std::string message = errorWith(R"("e": "[0, -m*g, 0]")", R"("e": "[[0, 1], [2]]")");
  EXPECT_TRUE(contains(message, "element 'gravity'"));
  EXPECT_TRUE(
      contains(message, "\"[[0, 1], [2]]\": at character 10: row 2 has 1 entry, row 1 has 2"));

  message = errorWith(R"("value": "[0, h0, 0]")", R"("value": "[0, h0, [1, 2]]")");
  EXPECT_TRUE(contains(message, "parameter \"start\""));
  EXPECT_TRUE(contains(message, "at character 9: entry 3 is a list but entry 1 is not"));

  message = errorWith(R"("x0": "[1, 2, 3]")", R"("x0": "[1, v, 3]")");
  EXPECT_TRUE(contains(message, "element 'pos'"));
  EXPECT_TRUE(contains(message,
                       "at character 5: entry 2 of the literal is a 3-vector: the entries "
                       "of a literal are scalars"));

  message = errorWith(R"("set": {"v": "[1, -2*a, 0.5]"})", R"("set": {"v": "[1, -2*a"})");
  EXPECT_TRUE(contains(message, "set \"v\""));
  EXPECT_TRUE(contains(message, "expected ']' (to match '[' at character 1)"));

  message = errorWith(R"("when": "dot([0, 1, 0], x) < 0")", R"("when": "[0, 1, 0] < 0")");
  EXPECT_TRUE(contains(message, "event \"[0, 1, 0] < 0\""));
  EXPECT_TRUE(contains(message, "a comparison takes scalars, not a 3-vector"));
}

// The canonical file keeps literals as written: saving, loading and saving again gives the
// same bytes, and the text holds the literals unchanged.
TEST(LiteralValues, RoundTripKeepsTheText) {
  const std::string saved = model::serializeComponent(parseModel(kLiterals));
  EXPECT_EQ(model::serializeComponent(model::parseComponent(saved, "/tmp/x.bgm")), saved);
  for (const char* literal : {"\"[0, -m*g, 0]\"", "\"m*[0.4, 0, 0]\"", "\"[a, 2, 3]\"",
                              "\"[1, -2*a, 0.5]\"", "\"dot([0, 1, 0], x) < 0\""})
    EXPECT_TRUE(contains(saved, literal));
}

}  // namespace
}  // namespace ergon::dae::test
