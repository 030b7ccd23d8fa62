// Flattening: unknown and equation counts, hierarchical names, vector and matrix elements,
// signal blocks, parameter overrides and the sign conventions of bond directions.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>
#include <set>
#include <string>

#include "ergon/base/error.h"
#include "ergon/expr/evaluate.h"
#include "test_models.h"

namespace ergon::dae::test {
namespace {

namespace ex = ergon::expr;

// Names of all unknowns of a system.
std::set<std::string> unknownNames(const FlatSystem& s) {
  std::set<std::string> names;
  for (size_t i = 0; i < s.unknowns.size(); ++i)
    names.insert(s.nameOf(static_cast<int>(i)));
  return names;
}

// Residuals of every equation at (t, y, yp).
std::vector<double> residuals(const FlatSystem& flat, double t, const std::vector<double>& y,
                              const std::vector<double>& yp) {
  const EquationSystem s = treesOf(flat);
  std::vector<double> r;
  for (const auto& eq : s.equations)
    r.push_back(evaluateAt(eq.residual, s, t, y, yp));
  return r;
}

// Mass-spring-damper: 4 bonds give 8 bond unknowns, plus the states q and p: 10.
// Equations: 1-junction with 4 bonds 3 + 1, Se 1, I 2, C 2, R 1: 10.
TEST(Flatten, MassSpringDamperCountsAndNames) {
  FlatModel flat = flattenModel(kMassSpringDamper);
  EXPECT_EQ(flat.system.unknowns.size(), 10u);
  EXPECT_EQ(flat.system.equations.size(), 10u);
  EXPECT_EQ(flat.graph.elements.size(), 5u);
  EXPECT_EQ(flat.graph.bonds.size(), 4u);
  EXPECT_EQ(flat.elementCount, 5);
  EXPECT_EQ(unknownNames(flat.system),
            (std::set<std::string>{"force.e", "force.f", "mass.e", "mass.f", "spring.e", "spring.f",
                                   "damper.e", "damper.f", "mass.p", "spring.q"}));
  // The storage states are states with a given start, the bond variables are not.
  const Unknown& p = flat.system.unknowns[static_cast<size_t>(unknownIndex(flat.system, "mass.p"))];
  EXPECT_EQ(p.role, UnknownRole::State);
  EXPECT_TRUE(p.fixedStart);
  EXPECT_EQ(std::string(flat.system.names->element(p)), "mass");
  const Unknown& e =
      flat.system.unknowns[static_cast<size_t>(unknownIndex(flat.system, "damper.e"))];
  EXPECT_EQ(e.role, UnknownRole::Effort);
  EXPECT_FALSE(e.fixedStart);
  EXPECT_EQ(flat.parameters.at("k"), 4.0);
}

// Sf -> 0 -> C, 0 -> 1 -> R, 1 -> I: 5 bonds give 10 bond unknowns, plus q and p: 12.
// Equations: Sf 1, 0-junction with 3 bonds 2 + 1, 1-junction with 3 bonds 2 + 1, C 2, R 1,
// I 2: 12. The bond between the junctions is named after both: "j-s".
TEST(Flatten, TwoJunctionGraphCountsAndJunctionBondName) {
  FlatModel flat = flattenModel(R"J(
    "elements": [{"id": "src", "kind": "Sf", "f": 1.0}, {"id": "j", "kind": "0"},
                 {"id": "cap", "kind": "C", "C": 2.0}, {"id": "s", "kind": "1"},
                 {"id": "res", "kind": "R", "R": 3.0}, {"id": "ind", "kind": "I", "I": 0.5}],
    "bonds": [{"from": "src", "to": "j"}, {"from": "j", "to": "cap"}, {"from": "j", "to": "s"},
              {"from": "s", "to": "res"}, {"from": "s", "to": "ind"}])J");
  EXPECT_EQ(flat.system.unknowns.size(), 12u);
  EXPECT_EQ(flat.system.equations.size(), 12u);
  EXPECT_GE(unknownIndex(flat.system, "j-s.e"), 0);
  EXPECT_GE(unknownIndex(flat.system, "j-s.f"), 0);
  int junctionEquations = 0;
  for (const auto& eq : flat.system.equations)
    junctionEquations += flat.system.elementOf(eq) == "j" || flat.system.elementOf(eq) == "s";
  EXPECT_EQ(junctionEquations, 6);
}

// Definitions nested two deep: the top instance "a" of #Outer holds "b" of #Inner, which
// holds the mass. Parameters flow down through "set" (m = 2*M, M from the top) and are
// overridden by hierarchical name from the build options.
const char* kNested = R"J(
  "parameters": [{"name": "F", "value": 3.0}, {"name": "M", "value": 2.0}],
  "definitions": {
    "Outer": {
      "parameters": [{"name": "M", "value": 1.0}],
      "definitions": {
        "Inner": {
          "parameters": [{"name": "m", "value": 1.0}],
          "elements": [{"id": "p", "kind": "port"}, {"id": "j", "kind": "1"},
                       {"id": "mass", "kind": "I", "I": "m"}],
          "bonds": [{"from": "p", "to": "j"}, {"from": "j", "to": "mass"}]
        }
      },
      "elements": [{"id": "p", "kind": "port"},
                   {"id": "b", "kind": "component", "ref": "#Inner", "set": {"m": "2*M"}}],
      "bonds": [{"from": "p", "to": "b.p"}]
    }
  },
  "elements": [{"id": "force", "kind": "Se", "e": "F"},
               {"id": "a", "kind": "component", "ref": "#Outer", "set": {"M": "M"}}],
  "bonds": [{"from": "force", "to": "a.p"}],
  "outputs": [{"name": "v", "expr": "a.b.mass.f"}, {"name": "p", "expr": "a.b.mass.p"}])J";

// Flat nodes force, a.p, a.b.j, a.b.mass, a.b.p (each component's elements by id, the
// instances' after their parent's); bonds force->a.p, a.p->a.b.p, a.b.p->a.b.j,
// a.b.j->a.b.mass: 8 bond unknowns + the state = 9. Equations: Se 1, two ports 2 each,
// the 2-bond junction 2, I 2 = 9. Elements at every level: 2 + 2 + 3 = 7.
TEST(Flatten, HierarchicalNamesTwoLevelsDeep) {
  FlatModel flat = flattenModel(kNested);
  EXPECT_EQ(flat.system.unknowns.size(), 9u);
  EXPECT_EQ(flat.system.equations.size(), 9u);
  EXPECT_EQ(flat.elementCount, 7);
  std::vector<std::string> paths;
  for (const auto& e : flat.graph.elements)
    paths.push_back(e.path);
  EXPECT_EQ(paths, (std::vector<std::string>{"force", "a.p", "a.b.j", "a.b.mass", "a.b.p"}));
  for (const char* name : {"a.b.mass.p", "a.b.mass.e", "a.b.mass.f", "a.b.p.e", "a.p.f", "force.e"})
    EXPECT_GE(unknownIndex(flat.system, name), 0) << name;
  EXPECT_EQ(std::string(flat.system.unknownElement(unknownIndex(flat.system, "a.b.mass.p"))),
            "a.b.mass");
  // "set" expressions are evaluated in the parent's scope: a.M = M = 2, a.b.m = 2*a.M = 4.
  EXPECT_EQ(flat.parameters.at("a.M"), 2.0);
  EXPECT_EQ(flat.parameters.at("a.b.m"), 4.0);
}

// The nested model simulated: p' = F, so v = F t / m with m = a.b.m; an override of a.M
// reaches a.b.m through the "set" expression, an override of a.b.m replaces it.
TEST(Flatten, OverridesByHierarchicalNameChangeTheResult) {
  struct Case {
    std::map<std::string, double> overrides;
    double m;
  };
  for (const Case& c : {Case{{}, 4.0}, Case{{{"a.M", 5.0}}, 10.0}, Case{{{"a.b.m", 6.0}}, 6.0},
                        Case{{{"F", 3.0}, {"a.b.m", 1.5}}, 1.5}}) {
    BuildOptions options;
    options.overrides = c.overrides;
    BuiltModel model = buildInline(kNested, options);
    EXPECT_EQ(model.flat.parameters.at("a.b.m"), c.m);
    sim::SimulationResult r = runModel(model, 2.0, 0.5);
    expectCleanRun(r);
    auto t = column(r.table, "t");
    auto v = column(r.table, "v");
    auto p = column(r.table, "p");
    ASSERT_EQ(t.size(), 5u);
    for (size_t i = 0; i < t.size(); ++i) {
      EXPECT_NEAR(p[i], 3.0 * t[i], 1e-9);
      EXPECT_NEAR(v[i], 3.0 * t[i] / c.m, 1e-9);
    }
  }
}

// An override naming no parameter is refused with the name in the message.
TEST(Flatten, OverrideOfUnknownParameterIsAnInputError) {
  FlattenOptions options;
  options.overrides["a.b.k"] = 1.0;
  try {
    flattenModel(kNested, options);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a.b.k"), std::string::npos) << e.what();
  }
}

// A "set" of a parameter the component does not have is refused, naming the instance.
TEST(Flatten, SetOfMissingParameterNamesTheInstance) {
  std::string body = kNested;
  body.replace(body.find("\"set\": {\"M\": \"M\"}"), 17, "\"set\": {\"Q\": \"M\"}");
  try {
    flattenModel(body);
    FAIL() << "no error";
  } catch (const InputError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("'a'"), std::string::npos) << m;
    EXPECT_NE(m.find("\"Q\""), std::string::npos) << m;
  }
}

// Text parameters ('...') are kept as written, default or "set", and not evaluated; vector and
// matrix parameters are kept by hierarchical name beside the scalars; an expression that uses
// text is refused, naming the parameter.
TEST(Flatten, TextAndArrayParametersAreKept) {
  std::string body = kNested;
  body.replace(body.find("\"parameters\": [{\"name\": \"m\", \"value\": 1.0}]"), 43,
               "\"parameters\": [{\"name\": \"m\", \"value\": 1.0}, "
               "{\"name\": \"look\", \"value\": \"'sphere 1'\"}, "
               "{\"name\": \"r\", \"value\": [1.0, \"2*m\", 3.0]}, "
               "{\"name\": \"R\", \"value\": [[1.0, 2.0], [3.0, \"m\"]]}]");
  body.replace(body.find("\"set\": {\"m\": \"2*M\"}"), 19,
               "\"set\": {\"m\": \"2*M\", \"look\": \"'box 1 2 3'\"}");
  FlatModel flat = flattenModel(body);
  EXPECT_EQ(flat.textParameters.at("a.b.look"), "box 1 2 3");
  EXPECT_EQ(flat.parameters.count("a.b.look"), 0u);
  const ArrayParameter& r = flat.arrayParameters.at("a.b.r");
  EXPECT_EQ(r.rows, 3);
  EXPECT_EQ(r.cols, 1);
  EXPECT_EQ(r.data, (std::vector<double>{1.0, 8.0, 3.0}));  // m = 2 M = 4
  const ArrayParameter& R = flat.arrayParameters.at("a.b.R");
  EXPECT_EQ(R.rows, 2);
  EXPECT_EQ(R.cols, 2);
  EXPECT_EQ(R.data, (std::vector<double>{1.0, 2.0, 3.0, 4.0}));  // row-major

  body.replace(body.find("\"I\": \"m\""), 8, "\"I\": \"look\"");
  try {
    flattenModel(body);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("parameter \"look\" is text"), std::string::npos)
        << e.what();
  }
}

// Vector bonds of dim 3: Se -> 1 -> I, all dim 3. Bond unknowns 2 bonds x 3 x 2 = 12, states 3:
// 15. Equations: Se 3, junction (1 equal + 1 sum) x 3 = 6, I (storage + constitutive) x 3 = 6:
// 15. Each component is named with [1]..[3]; with e = (1, 2t, 3) and I = 2: p = (t, t^2, 3t).
const char* kVector3 = R"J(
  "elements": [{"id": "push", "kind": "Se", "dim": 3, "e": [1.0, "2*t", 3.0]},
               {"id": "j", "kind": "1", "dim": 3},
               {"id": "body", "kind": "I", "dim": 3, "I": 2.0}],
  "bonds": [{"from": "push", "to": "j"}, {"from": "j", "to": "body"}],
  "outputs": [{"name": "p1", "expr": "body.p[1]"}, {"name": "p2", "expr": "body.p[2]"},
              {"name": "f2", "expr": "body.f[2]"}, {"name": "p3", "expr": "body.p[3]"}])J";

TEST(Flatten, VectorBondsOfDimThree) {
  FlatModel flat = flattenModel(kVector3);
  EXPECT_EQ(flat.system.unknowns.size(), 15u);
  EXPECT_EQ(flat.system.equations.size(), 15u);
  ASSERT_EQ(flat.graph.bonds.size(), 2u);
  for (const auto& b : flat.graph.bonds)
    EXPECT_EQ(b.dim, 3);
  for (const char* base : {"push.e", "push.f", "body.e", "body.f", "body.p"}) {
    EXPECT_LT(unknownIndex(flat.system, base), 0) << base << " without index";
    for (int k = 1; k <= 3; ++k) {
      std::string name = std::string(base) + "[" + std::to_string(k) + "]";
      EXPECT_GE(unknownIndex(flat.system, name), 0) << name;
    }
  }
  BuiltModel model = buildInline(kVector3);
  sim::SimulationResult r = runModel(model, 1.0, 0.25);
  expectCleanRun(r);
  auto t = column(r.table, "t");
  auto p1 = column(r.table, "p1"), p2 = column(r.table, "p2"), p3 = column(r.table, "p3");
  auto f2 = column(r.table, "f2");
  for (size_t i = 0; i < t.size(); ++i) {
    EXPECT_NEAR(p1[i], t[i], 1e-9);
    EXPECT_NEAR(p2[i], t[i] * t[i], 1e-8);
    EXPECT_NEAR(p3[i], 3.0 * t[i], 1e-9);
    EXPECT_NEAR(f2[i], t[i] * t[i] / 2.0, 1e-8);
  }
}

// A vector variable named without its index is a vector output, one column per entry in the
// output's place; where a scalar is needed (an event's new value), it is refused, telling how
// to index it.
TEST(Flatten, VectorOutputWithoutIndexIsOneOutputPerEntry) {
  std::string body = kVector3;
  body.replace(body.find("body.p[1]"), 9, "body.p");
  const FlatModel flat = flattenModel(body);
  std::vector<std::string> names;
  for (const auto& o : flat.outputs)
    names.push_back(o.name);
  EXPECT_EQ(names, (std::vector<std::string>{"p1[1]", "p1[2]", "p1[3]", "p2", "f2", "p3"}));
  for (int k = 0; k < 3; ++k) {
    ASSERT_EQ(flat.outputs[static_cast<size_t>(k)].expr->op, expr::Op::Variable);
    EXPECT_EQ(flat.outputs[static_cast<size_t>(k)].expr->index,
              unknownIndex(flat.system, "body.p[" + std::to_string(k + 1) + "]"));
  }

  body += R"J(, "events": [{"when": "body.p[1] > 1",
                             "reinit": [{"state": "body.p[1]", "value": "body.p"}]}])J";
  try {
    flattenModel(body);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("body.p[1] to body.p[3]"), std::string::npos) << e.what();
  }
}

// A 3x3 inertia matrix: the constitutive equations are I f - p = 0 (f the inward flow). At a
// random point their residuals equal (I f - p)_k computed with Eigen; simulated with a
// constant effort (1, 0, 0), p = (t, 0, 0) and f = I^-1 p.
const char* kMatrixInertia = R"J(
  "parameters": [{"name": "J", "value": [[2.0, 0.5, 0.0], [0.5, 3.0, 0.2], [0.0, 0.2, 4.0]]}],
  "elements": [{"id": "torque", "kind": "Se", "dim": 3, "e": [1.0, 0.0, 0.0]},
               {"id": "w", "kind": "1", "dim": 3},
               {"id": "body", "kind": "I", "dim": 3, "I": "J"}],
  "bonds": [{"from": "torque", "to": "w"}, {"from": "w", "to": "body"}],
  "outputs": [{"name": "f1", "expr": "body.f[1]"}, {"name": "f2", "expr": "body.f[2]"},
              {"name": "f3", "expr": "body.f[3]"}])J";

TEST(Flatten, MatrixInertiaEquationsEvaluateToJfMinusP) {
  FlatModel flat = flattenModel(kMatrixInertia);
  Eigen::Matrix3d J;
  J << 2.0, 0.5, 0.0, 0.5, 3.0, 0.2, 0.0, 0.2, 4.0;
  const size_t n = flat.system.unknowns.size();
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-2.0, 2.0);
  std::vector<double> y(n), yp(n);
  for (auto& v : y)
    v = uniform(random);
  for (auto& v : yp)
    v = uniform(random);
  Eigen::Vector3d f, p;
  for (int k = 0; k < 3; ++k) {
    f[k] =
        y[static_cast<size_t>(unknownIndex(flat.system, "body.f[" + std::to_string(k + 1) + "]"))];
    p[k] =
        y[static_cast<size_t>(unknownIndex(flat.system, "body.p[" + std::to_string(k + 1) + "]"))];
  }
  Eigen::Vector3d expected = J * f - p;
  std::vector<double> r = residuals(flat.system, 0.3, y, yp);
  int k = 0;
  for (size_t i = 0; i < flat.system.equations.size(); ++i) {
    if (flat.system.descriptionOf(flat.system.equations[i]) != "constitutive: I f = p") continue;
    ASSERT_LT(k, 3);
    EXPECT_EQ(flat.system.elementOf(flat.system.equations[i]), "body");
    EXPECT_NEAR(r[i], expected[k], 1e-12) << "row " << k;
    ++k;
  }
  EXPECT_EQ(k, 3);

  BuiltModel model = buildInline(kMatrixInertia);
  sim::SimulationResult run = runModel(model, 1.0, 0.5);
  expectCleanRun(run);
  Eigen::Vector3d fEnd = J.inverse() * Eigen::Vector3d(1.0, 0.0, 0.0);
  const auto& last = run.table.rows.back();
  ASSERT_DOUBLE_EQ(last[0], 1.0);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(last[static_cast<size_t>(c + 1)], fEnd[c], 1e-9);
}

// An MTF with a 3x2 modulus has a port p1 of dim 2 and a port p2 of dim 3. Sf (dim 2) ->
// MTF -> R (dim 3): f2 = M f1, e2 = R f2, e1 = M^T e2. At that analytic solution every
// residual vanishes; disturbing one value makes some residual nonzero.
TEST(Flatten, MtfWithThreeByTwoMatrixHasPortsOfDimTwoAndThree) {
  const char* body = R"J(
    "parameters": [{"name": "M", "value": [[1.0, 2.0], [0.5, -1.0], [3.0, 0.0]]}],
    "elements": [{"id": "src", "kind": "Sf", "dim": 2, "f": [1.0, 2.0]},
                 {"id": "tf", "kind": "MTF", "m": "M"},
                 {"id": "load", "kind": "R", "dim": 3, "R": 2.0}],
    "bonds": [{"from": "src", "to": "tf.p1"}, {"from": "tf.p2", "to": "load"}])J";
  FlatModel flat = flattenModel(body);
  ASSERT_EQ(flat.graph.bonds.size(), 2u);
  EXPECT_EQ(flat.graph.bonds[0].dim, 2);
  EXPECT_EQ(flat.graph.bonds[1].dim, 3);
  // Sf 2 + MTF (3 + 2) + R 3 equations for 2*2 + 3*2 unknowns.
  EXPECT_EQ(flat.system.unknowns.size(), 10u);
  EXPECT_EQ(flat.system.equations.size(), 10u);

  Eigen::Matrix<double, 3, 2> M;
  M << 1.0, 2.0, 0.5, -1.0, 3.0, 0.0;
  Eigen::Vector2d f1(1.0, 2.0);
  Eigen::Vector3d f2 = M * f1, e2 = 2.0 * f2;
  Eigen::Vector2d e1 = M.transpose() * e2;
  std::vector<double> y(10, std::nan("")), yp(10, 0.0);
  auto set = [&](const std::string& name, double value) {
    int i = unknownIndex(flat.system, name);
    ASSERT_GE(i, 0) << name;
    y[static_cast<size_t>(i)] = value;
  };
  for (int j = 0; j < 2; ++j) {
    set("src.e[" + std::to_string(j + 1) + "]", e1[j]);
    set("src.f[" + std::to_string(j + 1) + "]", f1[j]);
  }
  for (int i = 0; i < 3; ++i) {
    set("tf.e2[" + std::to_string(i + 1) + "]", e2[i]);
    set("tf.f2[" + std::to_string(i + 1) + "]", f2[i]);
  }
  for (double r : residuals(flat.system, 0.0, y, yp))
    EXPECT_NEAR(r, 0.0, 1e-12);
  y[static_cast<size_t>(unknownIndex(flat.system, "tf.f2[3]"))] += 0.1;
  double worst = 0.0;
  for (double r : residuals(flat.system, 0.0, y, yp))
    worst = std::max(worst, std::fabs(r));
  EXPECT_GT(worst, 0.05);

  // A dim-3 source on p1 does not fit the 2 columns of the modulus.
  std::string wrong = body;
  wrong.replace(wrong.find("\"dim\": 2, \"f\": [1.0, 2.0]"), 25,
                "\"dim\": 3, \"f\": [1.0, 2.0, 3.0]");
  try {
    flattenModel(wrong);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vector sizes differ"), std::string::npos) << e.what();
  }
}

// A flow source f = 1 through an MTF modulated by a signal m(t) = 2 + sin t into a C:
// q' = m(t), so q = 2t + 1 - cos t, and the source's effort is m(t) q.
// (Found failing with std::out_of_range "map::at": portDim compiled the modulus before
// the block outputs existed; fixed in flatten.cpp during this work.)
TEST(Flatten, ModulatedTransformerWithSignalInput) {
  const char* body = R"J(
    "elements": [{"id": "src", "kind": "Sf", "f": 1.0}, {"id": "ratio", "kind": "expr", "expr": "2 + sin(t)"},
                 {"id": "tf", "kind": "MTF", "m": "r", "inputs": ["r"]}, {"id": "cap", "kind": "C", "C": 1.0}],
    "bonds": [{"from": "src", "to": "tf.p1"}, {"from": "tf.p2", "to": "cap"}],
    "signals": [{"from": "ratio", "to": "tf.r"}],
    "outputs": [{"name": "q", "expr": "cap.q"}, {"name": "e", "expr": "src.e"}])J";
  BuiltModel model = buildInline(body);
  sim::SimulationResult r = runModel(model, 3.0, 0.1);
  expectCleanRun(r);
  auto t = column(r.table, "t"), q = column(r.table, "q"), e = column(r.table, "e");
  ASSERT_EQ(t.size(), 31u);
  for (size_t i = 0; i < t.size(); ++i) {
    double exact = 2.0 * t[i] + 1.0 - std::cos(t[i]);
    EXPECT_NEAR(q[i], exact, 1e-7) << t[i];
    EXPECT_NEAR(e[i], (2.0 + std::sin(t[i])) * exact, 1e-7) << t[i];
  }
}

// Signal blocks: a table of t (inline data), an expression, a gain, a sum and an
// integrator. r(t) = table [(0,0), (2,4), (10,4)], wave = r + sin(3t), twice = 2 wave,
// diff = twice - r = r + 2 sin(3t), x' = diff with x(0) = 1, so
// x = 1 + R(t) + (2/3)(1 - cos 3t) with R = t^2 up to t = 2 and 4 + 4 (t - 2) after.
TEST(Flatten, SignalBlocksGiveTheAnalyticIntegral) {
  const char* body = R"J(
    "elements": [{"id": "ramp", "kind": "table", "data": [[0.0, 0.0], [2.0, 4.0], [10.0, 4.0]]},
                 {"id": "wave", "kind": "expr", "expr": "r + sin(3*t)", "inputs": ["r"]},
                 {"id": "twice", "kind": "gain", "k": 2.0},
                 {"id": "diff", "kind": "sum", "signs": "+-", "inputs": ["a", "b"]},
                 {"id": "x", "kind": "integrator", "x0": 1.0}],
    "signals": [{"from": "ramp", "to": "wave.r"}, {"from": "wave", "to": "twice"},
                {"from": "twice", "to": "diff.a"}, {"from": "ramp", "to": "diff.b"},
                {"from": "diff", "to": "x"}],
    "outputs": [{"name": "x", "expr": "x"}, {"name": "ramp", "expr": "ramp"},
                {"name": "diff", "expr": "diff"}])J";
  // One output unknown and one equation per block; the integrator's output is a state.
  FlatModel flat = flattenModel(body);
  EXPECT_EQ(unknownNames(flat.system),
            (std::set<std::string>{"ramp.out", "wave.out", "twice.out", "diff.out", "x.out"}));
  EXPECT_EQ(flat.system.equations.size(), 5u);
  const Unknown& x = flat.system.unknowns[static_cast<size_t>(unknownIndex(flat.system, "x.out"))];
  EXPECT_EQ(x.role, UnknownRole::State);
  EXPECT_EQ(x.start, 1.0);

  BuiltModel model = buildInline(body);
  sim::SimulationResult r = runModel(model, 4.0, 0.01);
  expectCleanRun(r);
  auto t = column(r.table, "t"), xs = column(r.table, "x"), ramp = column(r.table, "ramp"),
       diff = column(r.table, "diff");
  ASSERT_EQ(t.size(), 401u);
  double worst = 0.0;
  for (size_t i = 0; i < t.size(); ++i) {
    double ti = t[i];
    double rampExact = ti <= 2.0 ? 2.0 * ti : 4.0;
    double integral = ti <= 2.0 ? ti * ti : 4.0 + 4.0 * (ti - 2.0);
    EXPECT_NEAR(ramp[i], rampExact, 1e-12) << ti;
    EXPECT_NEAR(diff[i], rampExact + 2.0 * std::sin(3.0 * ti), 1e-12) << ti;
    worst = std::max(worst,
                     std::fabs(xs[i] - (1.0 + integral + 2.0 / 3.0 * (1.0 - std::cos(3.0 * ti)))));
  }
  std::cout << "signal blocks: largest error of the integrator " << worst << "\n";
  EXPECT_LT(worst, 1e-6);
}

// An Sf feeding a C and an R in parallel (0-junction): C e' = f0 - e/R, so the common effort
// is e = R f0 (1 - exp(-t/(R C))) and q = C e, whatever the directions of the C, R and Sf
// bonds: all 8 combinations give that answer (the Sf's value is the flow leaving it).
std::string rcModel(bool reverseC, bool reverseR, bool reverseSf) {
  auto bond = [](bool reverse, const char* element) {
    return reverse ? std::string("{\"from\": \"") + element + "\", \"to\": \"j\"}"
                   : std::string("{\"from\": \"j\", \"to\": \"") + element + "\"}";
  };
  std::string sf = reverseSf ? bond(false, "src") : bond(true, "src");  // normal: src -> j
  return std::string(R"J(
    "elements": [{"id": "src", "kind": "Sf", "f": 2.0}, {"id": "j", "kind": "0"},
                 {"id": "cap", "kind": "C", "C": 0.5}, {"id": "res", "kind": "R", "R": 3.0}],
    "outputs": [{"name": "v", "expr": "j.e"}, {"name": "q", "expr": "cap.q"},
                {"name": "source_effort", "expr": "src.e"}],
    "bonds": [)J") +
         sf + ", " + bond(reverseC, "cap") + ", " + bond(reverseR, "res") + "]";
}

TEST(Flatten, ReversedBondsOnCRAndSfGiveTheSamePhysics) {
  const double f0 = 2.0, C = 0.5, R = 3.0;
  for (int variant = 0; variant < 8; ++variant) {
    bool rc = variant & 1, rr = variant & 2, rs = variant & 4;
    SCOPED_TRACE("reversed C " + std::to_string(rc) + ", R " + std::to_string(rr) + ", Sf " +
                 std::to_string(rs));
    BuiltModel model = buildInline(rcModel(rc, rr, rs));
    sim::SimulationResult r = runModel(model, 5.0, 0.05);
    expectCleanRun(r);
    auto t = column(r.table, "t"), v = column(r.table, "v"), q = column(r.table, "q"),
         se = column(r.table, "source_effort");
    ASSERT_EQ(t.size(), 101u);
    double worst = 0.0;
    for (size_t i = 0; i < t.size(); ++i) {
      double e = R * f0 * (1.0 - std::exp(-t[i] / (R * C)));
      worst = std::max({worst, std::fabs(v[i] - e), std::fabs(q[i] - C * e), std::fabs(se[i] - e)});
    }
    EXPECT_LT(worst, 1e-7);
  }
}

// The mass-spring-damper with each of its four one-port bonds (Se, I, C, R) in either
// direction: 16 variants, one physics. The stored energy p^2/2m + q^2/2C is the same in
// all: E = m v^2/2 + k x^2/2 with v = F0/(m wd) exp(-sigma t) sin(wd t). Signs are
// conventions: a state counts along its own bond (mass.p flips with the mass's bond), and
// the 1-junction's common flow counts along the bonds, so it flips with the source's bond
// (Se: e = value, efforts are never flipped, docs/file-format.md).
TEST(Flatten, ReversedOnePortBondsOfMassSpringDamperGiveTheSamePhysics) {
  const double m = 1.0, k = 4.0, b = 0.4, F0 = 2.0;
  const double sigma = b / (2.0 * m), wd = std::sqrt(k / m - sigma * sigma);
  const char* names[] = {"force", "mass", "spring", "damper"};
  for (int variant = 0; variant < 16; ++variant) {
    std::string bonds;
    for (int i = 0; i < 4; ++i) {
      // The source's bond normally points into the junction, the others out of it.
      bool intoJunction = (i == 0) != (((variant >> i) & 1) != 0);
      std::string e = names[i];
      bonds +=
          std::string(i ? ", " : "") + (intoJunction ? "{\"from\": \"" + e + "\", \"to\": \"v\"}"
                                                     : "{\"from\": \"v\", \"to\": \"" + e + "\"}");
    }
    SCOPED_TRACE("variant " + std::to_string(variant) + ": " + bonds);
    BuiltModel model = buildInline(R"J(
      "elements": [{"id": "force", "kind": "Se", "e": 2.0}, {"id": "v", "kind": "1"},
                   {"id": "mass", "kind": "I", "I": 1.0}, {"id": "spring", "kind": "C", "C": 0.25},
                   {"id": "damper", "kind": "R", "R": 0.4}],
      "outputs": [{"name": "v", "expr": "v.f"}, {"name": "p", "expr": "mass.p"},
                  {"name": "energy", "expr": "mass.p^2/2 + spring.q^2*2"}],
      "bonds": [)J" + bonds + "]");
    sim::SimulationResult r = runModel(model, 10.0, 0.05);
    expectCleanRun(r);
    auto t = column(r.table, "t"), v = column(r.table, "v"), p = column(r.table, "p"),
         energy = column(r.table, "energy");
    ASSERT_EQ(t.size(), 201u);
    const double junctionSign = (variant & 1) ? -1.0 : 1.0;
    const double massSign = ((variant >> 1) & 1) ? -1.0 : 1.0;
    double worst = 0.0;
    for (size_t i = 0; i < t.size(); ++i) {
      double vel = F0 / (m * wd) * std::exp(-sigma * t[i]) * std::sin(wd * t[i]);
      double x = msdPosition(t[i], m, k, b, F0);
      worst = std::max({worst, std::fabs(energy[i] - (m * vel * vel / 2.0 + k * x * x / 2.0)),
                        std::fabs(v[i] - junctionSign * vel),
                        std::fabs(p[i] - junctionSign * massSign * m * vel)});
    }
    EXPECT_LT(worst, 1e-7);
  }
}

}  // namespace
}  // namespace ergon::dae::test
