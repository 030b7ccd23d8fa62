// Reduction: alias elimination through junction chains, constant folding, contradictions,
// and the values of eliminated unknowns checked against a solve of the full system.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <random>
#include <set>

#include "ergon/base/error.h"
#include "ergon/dae/reduction.h"
#include "ergon/expr/builders.h"
#include "ergon/expr/evaluate.h"
#include "ergon/expr/resolve.h"
#include "test_models.h"

namespace ergon::dae::test {
namespace {

namespace ex = ergon::expr;

double eval(const ex::ExprPtr& e, const EquationSystem& s, double t, const std::vector<double>& y,
            const std::vector<double>& yp) {
  return evaluateAt(e, s, t, y, yp);
}

// Se (e = 2*3 + k = 7) -> 1 -> 0 -> 1 -> I (m = 2): every junction has two bonds, so every
// bond effort is an alias of the constant 7 and every flow an alias of p/m. What is left is
// the one state equation p' = 7: 9 unknowns and equations become 1.
TEST(Reduction, ChainOfTwoPortJunctionsCollapsesToOneState) {
  FlatModel flat = flattenModel(R"J(
    "parameters": [{"name": "k", "value": 1.0}],
    "elements": [{"id": "force", "kind": "Se", "e": "2*3 + k"}, {"id": "j1", "kind": "1"},
                 {"id": "j2", "kind": "0"}, {"id": "j3", "kind": "1"},
                 {"id": "mass", "kind": "I", "I": 2.0}],
    "bonds": [{"from": "force", "to": "j1"}, {"from": "j1", "to": "j2"}, {"from": "j2", "to": "j3"},
              {"from": "j3", "to": "mass"}])J");
  ASSERT_EQ(flat.system.unknowns.size(), 9u);
  ASSERT_EQ(flat.system.equations.size(), 9u);
  ReducedSystem red = reduce(flat.system);
  ASSERT_EQ(red.system.unknowns.size(), 1u);
  ASSERT_EQ(red.system.equations.size(), 1u);
  EXPECT_EQ(red.system.nameOf(0), "mass.p");
  EXPECT_EQ(red.removedEquations, 8);
  EXPECT_EQ(red.aliasCount + red.substitutedCount, 8);

  // The remaining equation holds for p' = 7 and not for p' = 0.
  EXPECT_NEAR(eval(red.system.equations[0].residual, red.system, 0.0, {0.3}, {7.0}), 0.0, 1e-14);
  EXPECT_GT(std::fabs(eval(red.system.equations[0].residual, red.system, 0.0, {0.3}, {0.0})), 1.0);

  // Efforts folded to the constant 7; flows evaluate to p/m.
  for (size_t i = 0; i < flat.system.unknowns.size(); ++i) {
    const Unknown& u = flat.system.unknowns[i];
    SCOPED_TRACE(flat.system.nameOf(static_cast<int>(i)));
    if (u.role == UnknownRole::Effort) {
      EXPECT_EQ(red.reducedIndex[i], -1);
      EXPECT_TRUE(ex::isConstant(red.valueOf(i), 7.0)) << ex::toString(red.valueOf(i));
    } else if (u.role == UnknownRole::Flow) {
      EXPECT_EQ(red.reducedIndex[i], -1);
      EXPECT_NEAR(eval(red.valueOf(i), red.system, 0.0, {0.3}, {7.0}), 0.15, 1e-15);
    } else {
      EXPECT_EQ(red.reducedIndex[i], 0);
    }
  }
}

// Without trees (a run-only build), the reduction leaves the same system in the arena: the
// same unknowns, no tree equations, and residuals whose nodes evaluate bit for bit as the
// trees of a reduction with trees do (the same model flattened and reduced again).
TEST(Reduction, WithoutTreesTheArenaHoldsTheSameSystem) {
  ReductionOptions noTrees;
  noTrees.treeResiduals = false;
  FlatModel a = flattenModel(kMassSpringDamper);
  FlatModel b = flattenModel(kMassSpringDamper);
  const ReducedSystem withTrees = reduce(a.system);
  const ReducedSystem inArena = reduce(b.system, noTrees);
  EXPECT_TRUE(inArena.system.equations.empty());
  const FlatSystem& remaining = inArena.remaining;
  ASSERT_EQ(remaining.equations.size(), withTrees.system.equations.size());
  ASSERT_EQ(remaining.unknowns.size(), withTrees.system.unknowns.size());
  ASSERT_EQ(inArena.system.unknowns.size(), remaining.unknowns.size());
  std::mt19937 random(3);
  std::uniform_real_distribution<double> value(-2.0, 2.0);
  std::vector<double> y(remaining.unknowns.size()), yp(remaining.unknowns.size());
  for (size_t i = 0; i < y.size(); ++i) {
    EXPECT_EQ(remaining.nameOf(static_cast<int>(i)), withTrees.system.nameOf(static_cast<int>(i)));
    y[i] = value(random);
    yp[i] = value(random);
  }
  ex::EvalContext context;
  context.t = 0.7;
  context.y = y.data();
  context.yp = yp.data();
  for (size_t k = 0; k < remaining.equations.size(); ++k) {
    const Equation& tree = withTrees.system.equations[k];
    EXPECT_EQ(remaining.elementOf(remaining.equations[k]), tree.element);
    EXPECT_EQ(remaining.descriptionOf(remaining.equations[k]), tree.what);
    EXPECT_EQ(ex::evaluate(*remaining.graph, remaining.equations[k].residual, context),
              ex::evaluate(tree.residual, context))
        << tree.element;
  }
}

// Two equations pinning one unknown to different constants: after eliminating x with
// one of them, the other reduces to 0 = c and is refused, naming its element.
TEST(Reduction, ContradictionNamesTheElement) {
  EquationSystem s;
  s.addUnknown("holder", "x", UnknownRole::Signal);
  s.equations = {{ex::sub(ex::variable(0), ex::constant(1.0)), "first", "x = 1"},
                 {ex::sub(ex::variable(0), ex::constant(2.0)), "second", "x = 2"}};
  try {
    reduce(s);
    FAIL() << "no error";
  } catch (const InputError& e) {
    std::string m = e.what();
    EXPECT_TRUE(m.find("'first'") != std::string::npos || m.find("'second'") != std::string::npos)
        << m;
    EXPECT_NE(m.find("contradict"), std::string::npos) << m;
    EXPECT_NE(m.find("0 = "), std::string::npos) << m;
  }
}

// A consistent duplicate (x = 1 and 2x = 2) is no contradiction: it reduces to 0 = 0.
TEST(Reduction, ConsistentDuplicateIsDropped) {
  EquationSystem s;
  s.addUnknown("holder", "x", UnknownRole::Signal);
  s.equations = {{ex::sub(ex::variable(0), ex::constant(1.0)), "first", "x = 1"},
                 {ex::sub(ex::mul(ex::constant(2.0), ex::variable(0)), ex::constant(2.0)), "second",
                  "2x = 2"}};
  ReducedSystem red = reduce(s);
  EXPECT_TRUE(red.system.equations.empty());
  EXPECT_TRUE(ex::isConstant(red.valueOf(0), 1.0));
}

// Two effort sources with different constants on one 0-junction: the model reduces to a
// contradiction, which buildModel reports naming one of the elements involved.
TEST(Reduction, TwoConstantEffortSourcesOnAZeroJunctionContradict) {
  try {
    buildInline(R"J(
      "elements": [{"id": "src1", "kind": "Se", "e": 1.0}, {"id": "src2", "kind": "Se", "e": 2.0},
                   {"id": "j", "kind": "0"}],
      "bonds": [{"from": "src1", "to": "j"}, {"from": "src2", "to": "j"}])J");
    FAIL() << "no error";
  } catch (const InputError& e) {
    std::string m = e.what();
    std::cout << "two sources: " << m << "\n";
    EXPECT_TRUE(m.find("'src1'") != std::string::npos || m.find("'src2'") != std::string::npos ||
                m.find("'j'") != std::string::npos)
        << m;
    EXPECT_NE(m.find("contradict"), std::string::npos) << m;
  }
}

// A linear DC motor with a gear and a flexible shaft (GY, TF, both junction kinds):
// at a random state, the full system is linear in the algebraic unknowns and the state
// derivatives; solving it with Eigen gives every unknown's value, which the reduced
// system's valueOf must reproduce from the kept unknowns alone.
const char* kMotor = R"J(
  "parameters": [{"name": "V", "value": 12.0}, {"name": "Ra", "value": 1.5}, {"name": "La", "value": 0.02},
                 {"name": "kt", "value": 0.08}, {"name": "J", "value": 0.001}, {"name": "bm", "value": 0.0002},
                 {"name": "n", "value": 3.0}, {"name": "kc", "value": 50.0}, {"name": "JL", "value": 0.002},
                 {"name": "bl", "value": 0.01}],
  "elements": [{"id": "source", "kind": "Se", "e": "V*sin(t)"}, {"id": "i", "kind": "1"},
               {"id": "ra", "kind": "R", "R": "Ra"}, {"id": "la", "kind": "I", "I": "La"},
               {"id": "gy", "kind": "GY", "r": "kt"}, {"id": "w", "kind": "1"},
               {"id": "rotor", "kind": "I", "I": "J"}, {"id": "fr", "kind": "R", "R": "bm"},
               {"id": "gear", "kind": "TF", "m": "1/n"}, {"id": "c0", "kind": "0"},
               {"id": "shaft", "kind": "C", "C": "1/kc"}, {"id": "w2", "kind": "1"},
               {"id": "load", "kind": "I", "I": "JL"}, {"id": "drag", "kind": "R", "R": "bl"}],
  "bonds": [{"from": "source", "to": "i"}, {"from": "i", "to": "ra"}, {"from": "i", "to": "la"},
            {"from": "i", "to": "gy.p1"}, {"from": "gy.p2", "to": "w"}, {"from": "w", "to": "rotor"},
            {"from": "w", "to": "fr"}, {"from": "w", "to": "gear.p1"}, {"from": "gear.p2", "to": "c0"},
            {"from": "c0", "to": "shaft"}, {"from": "c0", "to": "w2"}, {"from": "w2", "to": "load"},
            {"from": "w2", "to": "drag"}])J";

TEST(Reduction, ValueOfEliminatedUnknownsMatchesSolvingTheFullSystem) {
  FlatModel flat = flattenModel(kMotor);
  const EquationSystem full = treesOf(flat.system);
  const int n = static_cast<int>(full.unknowns.size());
  ASSERT_EQ(static_cast<int>(full.equations.size()), n);
  ReducedSystem red = reduce(full);
  EXPECT_LT(red.system.unknowns.size(), full.unknowns.size());

  // Which unknowns are differential (their derivative appears).
  std::vector<bool> differential(static_cast<size_t>(n), false);
  for (const auto& eq : full.equations)
    ex::forEachNode(eq.residual, [&](const ex::Node& node) {
      if (node.op == ex::Op::Derivative) differential[static_cast<size_t>(node.index)] = true;
    });

  std::mt19937 random(2024);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    const double t = 0.3 + trial;
    // z[k] is y'[k] for a differential unknown (y[k] given at random), else y[k].
    std::vector<double> y(static_cast<size_t>(n), 0.0), yp(static_cast<size_t>(n), 0.0);
    for (int k = 0; k < n; ++k)
      if (differential[static_cast<size_t>(k)]) y[static_cast<size_t>(k)] = uniform(random);
    auto residualAt = [&](const Eigen::VectorXd& z) {
      std::vector<double> yy = y, yyp = yp;
      for (int k = 0; k < n; ++k)
        (differential[static_cast<size_t>(k)] ? yyp : yy)[static_cast<size_t>(k)] = z[k];
      Eigen::VectorXd r(n);
      for (int i = 0; i < n; ++i)
        r[i] = eval(full.equations[static_cast<size_t>(i)].residual, full, t, yy, yyp);
      return r;
    };
    // F is affine in z: F(z) = A z + F(0).
    Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    Eigen::VectorXd r0 = residualAt(zero);
    Eigen::MatrixXd A(n, n);
    for (int k = 0; k < n; ++k) {
      Eigen::VectorXd unit = zero;
      unit[k] = 1.0;
      A.col(k) = residualAt(unit) - r0;
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(A);
    ASSERT_EQ(lu.rank(), n);
    Eigen::VectorXd z = lu.solve(-r0);
    ASSERT_LT(residualAt(z).norm(), 1e-10);
    for (int k = 0; k < n; ++k)
      (differential[static_cast<size_t>(k)] ? yp : y)[static_cast<size_t>(k)] = z[k];

    // The reduced point: the kept unknowns with their full-system values.
    const size_t nr = red.system.unknowns.size();
    std::vector<double> yr(nr), ypr(nr);
    for (int k = 0; k < n; ++k) {
      int r = red.reducedIndex[static_cast<size_t>(k)];
      if (r < 0) continue;
      yr[static_cast<size_t>(r)] = y[static_cast<size_t>(k)];
      ypr[static_cast<size_t>(r)] = yp[static_cast<size_t>(k)];
    }
    for (int k = 0; k < n; ++k) {
      double value = eval(red.valueOf(static_cast<size_t>(k)), red.system, t, yr, ypr);
      EXPECT_NEAR(value, y[static_cast<size_t>(k)],
                  1e-9 * (1.0 + std::fabs(y[static_cast<size_t>(k)])))
          << full.nameOf(k);
    }
    // The reduced equations hold there too.
    for (const auto& eq : red.system.equations)
      EXPECT_NEAR(eval(eq.residual, red.system, t, yr, ypr), 0.0, 1e-9)
          << eq.element << ": " << eq.what;
  }
}

// Options: with no substitution allowed beyond aliases, fewer unknowns are eliminated, and
// the kept ones are still all those with a derivative.
TEST(Reduction, SmallDefinitionLimitKeepsMoreUnknowns) {
  FlatModel flat = flattenModel(kMotor);
  ReductionOptions tight;
  tight.maxDefinitionSize = 1;
  ReducedSystem few = reduce(flat.system, tight);
  ReducedSystem many = reduce(flat.system);
  EXPECT_GT(few.system.unknowns.size(), many.system.unknowns.size());
  EXPECT_EQ(few.system.unknowns.size(), few.system.equations.size());
  EXPECT_EQ(many.system.unknowns.size(), many.system.equations.size());
  for (size_t i = 0; i < flat.system.unknowns.size(); ++i)
    if (flat.system.unknowns[i].role == UnknownRole::State) {
      const std::string name = flat.system.nameOf(static_cast<int>(i));
      EXPECT_GE(unknownIndex(few.system, name), 0) << name;
      EXPECT_GE(unknownIndex(many.system, name), 0) << name;
    }
}

// A system of four states y1..y4 (y' = -y) and one algebraic unknown v whose equation
// `vEquation` makes from the leaves v, y1, ..., y4 (in that order).
EquationSystem fourStatesAndV(
    const std::function<ex::ExprPtr(const std::vector<ex::ExprPtr>&)>& vEquation) {
  EquationSystem s;
  s.addUnknown("", "v", UnknownRole::Signal);
  std::vector<ex::ExprPtr> leaves = {ex::variable(0)};
  for (int k = 1; k <= 4; ++k) {
    s.addUnknown("", "y" + std::to_string(k), UnknownRole::State, 1.0, true);
    leaves.push_back(ex::variable(k));
    s.equations.push_back({ex::add(ex::derivative(k), leaves.back()), "y", "y' = -y"});
  }
  s.equations.push_back({vEquation(leaves), "v", "defines v"});
  return s;
}

// v = y1 + y2 + y3 + y4 is too large a definition for the first pass (four other leaves) and
// is substituted in the second.
TEST(Reduction, DefinitionWithManyLeavesIsSubstitutedInTheSecondPass) {
  EquationSystem s = fourStatesAndV([](const std::vector<ex::ExprPtr>& y) {
    return ex::sub(y[0], ex::add(ex::add(y[1], y[2]), ex::add(y[3], y[4])));
  });
  ReducedSystem red = reduce(s);
  EXPECT_EQ(red.reducedIndex[0], -1);
  EXPECT_EQ(red.substitutedCount, 1);
  EXPECT_EQ(red.aliasCount, 0);
  EXPECT_NEAR(eval(red.valueOf(0), red.system, 0.0, {1.0, 2.0, 3.0, 4.0}, {0, 0, 0, 0}), 10.0,
              1e-15);
}

// v + S - S = 0 with the same sum S twice: its leaves cancel when 0 is put for v, so v is the
// constant 0, an alias found in the first pass even though the equation has many leaves.
TEST(Reduction, CancellingLeavesStillGiveATinyDefinition) {
  EquationSystem s = fourStatesAndV([](const std::vector<ex::ExprPtr>& y) {
    ex::ExprPtr sum = ex::add(ex::add(y[1], y[2]), ex::add(y[3], y[4]));
    return ex::sub(ex::add(y[0], sum), sum);
  });
  ReducedSystem red = reduce(s);
  EXPECT_EQ(red.reducedIndex[0], -1);
  EXPECT_EQ(red.aliasCount, 1);
  EXPECT_EQ(red.substitutedCount, 0);
  EXPECT_TRUE(ex::isConstant(red.valueOf(0), 0.0)) << ex::toString(red.valueOf(0));
}

// The cosine of a quarter turn leaves 2.2e-16 in a rotation: an unknown multiplied by it is not
// solved for (its definition would be 2^52 times the equation). x appears linearly only there,
// beside y with coefficient 1 (E1) or sin(t) (E2): x stays an unknown, y is eliminated.
TEST(Reduction, AnUnknownWhoseCoefficientIsRoundingIsNotSolvedFor) {
  const double residue = 2.220446049250313e-16;
  for (bool varying : {false, true}) {
    SCOPED_TRACE(varying ? "beside sin(t) y" : "beside y");
    EquationSystem s;
    s.addUnknown("a", "x", UnknownRole::Signal);
    s.addUnknown("b", "y", UnknownRole::Signal);
    const ex::ExprPtr x = ex::variable(0), y = ex::variable(1);
    const ex::ExprPtr other = varying ? ex::mul(ex::make(ex::Op::Sin, {ex::timeNode()}), y) : y;
    s.equations = {{ex::sub(ex::add(ex::mul(ex::constant(residue), x), other), ex::constant(1.0)),
                    "e1", "residue x + y = 1"},
                   {ex::sub(ex::add(ex::mul(x, x), y), ex::constant(5.0)), "e2", "x^2 + y = 5"}};
    const ReducedSystem red = reduce(s);
    EXPECT_GE(red.reducedIndex[0], 0) << "x was solved for through its rounding coefficient";
    ASSERT_EQ(red.system.unknowns.size(), 1u);
  }
}

// A small coefficient with nothing beside it to be small against is an ordinary one:
// 1e-15 x = 1 defines x = 1e15 (a femtofarad's charge in SI units is such a number).
TEST(Reduction, ASmallCoefficientAloneIsSolvedFor) {
  EquationSystem s;
  s.addUnknown("a", "x", UnknownRole::Signal);
  s.equations = {{ex::sub(ex::mul(ex::constant(1e-15), ex::variable(0)), ex::constant(1.0)), "e1",
                  "1e-15 x = 1"}};
  const ReducedSystem red = reduce(s);
  EXPECT_EQ(red.reducedIndex[0], -1);
  EXPECT_NEAR(eval(red.valueOf(0), red.system, 0.0, {}, {}) / 1e15, 1.0, 1e-15)
      << ex::toString(red.valueOf(0));
}

}  // namespace
}  // namespace ergon::dae::test
