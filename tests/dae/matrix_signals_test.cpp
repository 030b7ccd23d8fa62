// Vector and matrix signals and matrix expressions in models: one link carries a whole vector
// or matrix, blocks take their shape from what they compute, moduli and values are matrix
// expressions. Checked against analytic solutions; shape errors name both ends.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "error_checks.h"
#include "test_models.h"

namespace ergon::dae::test {
namespace {

using ergon::test::contains;
using ergon::test::inputErrorOf;

// x' = A x with A = [[0, -w], [w, 0]] (a gain of a matrix on a 2-vector link), x(0) = (1, 0):
// x = (cos wt, sin wt).
const char* kRotatingVector = R"J(
  "parameters": [{"name": "w", "value": 1.5}],
  "elements": [{"id": "x", "kind": "integrator", "x0": [1.0, 0.0]},
               {"id": "A", "kind": "gain", "k": [[0.0, "-w"], ["w", 0.0]]}],
  "signals": [{"from": "x", "to": "A"}, {"from": "A", "to": "x"}],
  "outputs": [{"name": "x1", "expr": "x[1]"}, {"name": "x2", "expr": "x.out[2]"},
              {"name": "r", "expr": "norm(x)"}],
  "run": {"t_end": 4.0, "step": 0.1})J";

TEST(MatrixSignals, GainOfAMatrixOnAVectorLink) {
  const BuiltModel model = buildInline(kRotatingVector);
  const sim::SimulationResult result = runModel(model, 4.0, 0.1);
  expectCleanRun(result);
  const auto t = column(result.table, "t");
  const auto x1 = column(result.table, "x1"), x2 = column(result.table, "x2");
  const auto r = column(result.table, "r");
  ASSERT_EQ(t.size(), 41u);
  for (size_t i = 0; i < t.size(); ++i) {
    EXPECT_NEAR(x1[i], std::cos(1.5 * t[i]), 1e-8);
    EXPECT_NEAR(x2[i], std::sin(1.5 * t[i]), 1e-8);
    EXPECT_NEAR(r[i], 1.0, 1e-8);
  }
}

// A rotation matrix Rz(wt) made by an expr block, one 3x3 link into a modulated transformer
// whose modulus is the matrix expression R*axis (3x1: its ports are 1 and 3): a unit flow
// into p1 gives the 3-vector flow R axis into a C (C = 1), so q = integral of Rz(wt) axis:
// with axis = (1, 0, 0), q = (sin(wt)/w, (1 - cos(wt))/w, 0). The expr block "p" is R times
// a vector parameter.
const char* kRotatingFrame = R"J(
  "parameters": [{"name": "w", "value": 2.0}, {"name": "axis", "value": [1.0, 0.0, 0.0]},
                 {"name": "r", "value": [0.3, -0.4, 1.2]}],
  "elements": [{"id": "angle", "kind": "expr", "expr": "w*t"},
               {"id": "rot", "kind": "expr", "inputs": ["th"],
                "expr": [["cos(th)", "-sin(th)", 0.0], ["sin(th)", "cos(th)", 0.0],
                         [0.0, 0.0, 1.0]]},
               {"id": "p", "kind": "expr", "inputs": ["R"], "expr": "R*r"},
               {"id": "rate", "kind": "Sf", "f": 1.0},
               {"id": "arm", "kind": "MTF", "inputs": ["R"], "m": "R*axis"},
               {"id": "j", "kind": "0", "dim": 3},
               {"id": "store", "kind": "C", "dim": 3, "C": 1.0}],
  "bonds": [{"from": "rate", "to": "arm.p1"}, {"from": "arm.p2", "to": "j"},
            {"from": "j", "to": "store"}],
  "signals": [{"from": "angle", "to": "rot.th"}, {"from": "rot", "to": "p.R"},
              {"from": "rot", "to": "arm.R"}],
  "outputs": [{"name": "q1", "expr": "store.q[1]"}, {"name": "q2", "expr": "store.q[2]"},
              {"name": "q3", "expr": "store.q[3]"}, {"name": "p1", "expr": "p[1]"},
              {"name": "p2", "expr": "p[2]"}, {"name": "p3", "expr": "p[3]"},
              {"name": "R12", "expr": "rot[1, 2]"},
              {"name": "orthogonal", "expr": "norm(transpose(rot)*rot*r - r)"}],
  "run": {"t_end": 3.0, "step": 0.1})J";

TEST(MatrixSignals, MatrixLinkIntoExpressionsAndAModulus) {
  const BuiltModel model = buildInline(kRotatingFrame);
  const sim::SimulationResult result = runModel(model, 3.0, 0.1);
  expectCleanRun(result);
  const auto t = column(result.table, "t");
  const auto q1 = column(result.table, "q1"), q2 = column(result.table, "q2");
  const auto q3 = column(result.table, "q3");
  const auto p1 = column(result.table, "p1"), p2 = column(result.table, "p2");
  const auto p3 = column(result.table, "p3");
  const auto r12 = column(result.table, "R12"), orthogonal = column(result.table, "orthogonal");
  const double w = 2.0, rx = 0.3, ry = -0.4, rz = 1.2;
  for (size_t i = 0; i < t.size(); ++i) {
    const double c = std::cos(w * t[i]), s = std::sin(w * t[i]);
    EXPECT_NEAR(q1[i], s / w, 1e-8);
    EXPECT_NEAR(q2[i], (1.0 - c) / w, 1e-8);
    EXPECT_NEAR(q3[i], 0.0, 1e-12);
    EXPECT_NEAR(p1[i], c * rx - s * ry, 1e-9);
    EXPECT_NEAR(p2[i], s * rx + c * ry, 1e-9);
    EXPECT_NEAR(p3[i], rz, 1e-12);
    EXPECT_NEAR(r12[i], -s, 1e-9);
    EXPECT_NEAR(orthogonal[i], 0.0, 1e-9);
  }
}

// A vector bond's sensed variable is one vector signal: the kinetic energy p.p/(2m) of a
// 3-vector momentum under a constant force F: p = F t, E = |F|^2 t^2 / (2 m).
TEST(MatrixSignals, SensedVectorVariableIsOneSignal) {
  const char* body = R"J(
    "parameters": [{"name": "m", "value": 2.0}, {"name": "F", "value": [1.0, -2.0, 0.5]}],
    "elements": [{"id": "force", "kind": "Se", "dim": 3, "e": "F"},
                 {"id": "v", "kind": "1", "dim": 3},
                 {"id": "body", "kind": "I", "dim": 3, "I": "m"},
                 {"id": "energy", "kind": "expr", "inputs": ["p"], "expr": "dot(p, p)/(2*m)"}],
    "bonds": [{"from": "force", "to": "v"}, {"from": "v", "to": "body"}],
    "signals": [{"from": "body.p", "to": "energy.p"}],
    "outputs": [{"name": "E", "expr": "energy"}])J";
  const BuiltModel model = buildInline(body);
  const sim::SimulationResult result = runModel(model, 2.0, 0.25);
  expectCleanRun(result);
  const auto t = column(result.table, "t"), E = column(result.table, "E");
  for (size_t i = 0; i < t.size(); ++i)
    EXPECT_NEAR(E[i], 5.25 * t[i] * t[i] / 4.0, 1e-9);
}

// Shapes are checked where signals meet: a component input declared 3x3 given a 3-vector, a
// block whose declared shape differs from its expression, a gain whose sizes do not fit, a
// vector where a scalar is needed.
TEST(MatrixSignals, ShapeErrorsNameBothEnds) {
  std::string message = inputErrorOf([&] {
    flattenModel(R"J(
      "definitions": {"Joint": {
        "elements": [{"id": "R", "kind": "input", "shape": [3, 3]}, {"id": "y", "kind": "output"},
                     {"id": "trace", "kind": "expr", "inputs": ["M"],
                      "expr": "M[1,1] + M[2,2] + M[3,3]"}],
        "signals": [{"from": "R", "to": "trace.M"}, {"from": "trace", "to": "y"}]}},
      "elements": [{"id": "v", "kind": "integrator", "x0": [1.0, 2.0, 3.0]},
                   {"id": "j", "kind": "component", "ref": "#Joint"},
                   {"id": "zero", "kind": "gain", "k": 0.0}],
      "signals": [{"from": "v", "to": "j.R"}, {"from": "v", "to": "zero"}, {"from": "zero", "to": "v"}],
      "outputs": [{"name": "y", "expr": "j.y"}])J");
  });
  EXPECT_TRUE(contains(message, "signal v -> j.R: j.R takes a 3x3 matrix, v gives a 3-vector"));

  message = inputErrorOf([&] {
    flattenModel(R"J(
      "parameters": [{"name": "r", "value": [1.0, 2.0, 3.0]}],
      "elements": [{"id": "b", "kind": "expr", "expr": "r", "shape": [3, 3]}],
      "outputs": [{"name": "y", "expr": "b[1]"}])J");
  });
  EXPECT_TRUE(contains(message,
                       "element 'b': its expression is a 3-vector but the output is a 3x3 matrix"));

  message = inputErrorOf([&] {
    flattenModel(R"J(
      "elements": [{"id": "x", "kind": "integrator", "x0": [1.0, 2.0, 3.0]},
                   {"id": "g", "kind": "gain", "k": [[1.0, 2.0], [3.0, 4.0]]}],
      "signals": [{"from": "x", "to": "g"}, {"from": "g", "to": "x"}],
      "outputs": [{"name": "y", "expr": "x[1]"}])J");
  });
  EXPECT_TRUE(contains(message, "element 'g': the gain is a 2x2 matrix and the input a 3-vector"));

  message = inputErrorOf([&] {
    flattenModel(R"J(
      "parameters": [{"name": "r", "value": [1.0, 2.0, 3.0]}],
      "elements": [{"id": "b", "kind": "expr", "expr": "2*r"}],
      "outputs": [{"name": "y", "expr": "b + 1"}])J");
  });
  EXPECT_TRUE(contains(message, "'+' of a 3-vector and a scalar"));

  // A vector where a scalar is needed (an event's condition; an output may be a vector).
  message = inputErrorOf([&] {
    flattenModel(R"J(
      "parameters": [{"name": "r", "value": [1.0, 2.0, 3.0]}],
      "elements": [{"id": "b", "kind": "expr", "expr": "cross(r, r)"},
                   {"id": "one", "kind": "expr", "expr": "1"}, {"id": "x", "kind": "integrator"}],
      "signals": [{"from": "one", "to": "x"}],
      "events": [{"when": "b", "reinit": [{"state": "x", "value": "0"}]}])J");
  });
  EXPECT_TRUE(contains(message, "\"b\" is a 3-vector: write b[1] to b[3]"));
}

// A matrix parameter may be a matrix expression of others.
TEST(MatrixSignals, ParametersAreMatrixExpressions) {
  const FlatModel flat = flattenModel(R"J(
    "parameters": [{"name": "a", "value": [0.0, 0.0, 2.0]}, {"name": "S", "value": "skew(a)"},
                   {"name": "x", "value": [1.0, 0.0, 0.0]}, {"name": "n", "value": "norm(S*x)"}],
    "elements": [{"id": "b", "kind": "expr", "expr": "S[2, 1] + n"}],
    "outputs": [{"name": "y", "expr": "b"}])J");
  EXPECT_EQ(flat.parameters.at("n"), 2.0);
}

}  // namespace
}  // namespace ergon::dae::test
