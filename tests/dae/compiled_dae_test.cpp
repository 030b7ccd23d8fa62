// The compiled DAE: sparse Jacobian against central finite differences of the residual,
// the CSC pattern, differential flags and start values, for every example model and a
// few inline ones; and every example runs with its own settings without warnings.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>

#include "ergon/base/error.h"
#include "ergon/dae/compiled_dae.h"
#include "ergon/expr/resolve.h"
#include "test_models.h"

namespace ergon::dae::test {
namespace {

namespace ex = ergon::expr;

std::vector<std::string> exampleFiles() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(ERGON_MODELS_DIR "/examples"))
    if (entry.path().extension() == ".bgm") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

// The pattern is compressed sparse column: n + 1 column starts from 0 to nnz, rows in
// range and strictly ascending within each column.
void expectValidPattern(const solver::SparsePattern& p, int n) {
  ASSERT_EQ(p.n, n);
  ASSERT_EQ(p.columnStart.size(), static_cast<size_t>(n + 1));
  EXPECT_EQ(p.columnStart.front(), 0);
  EXPECT_EQ(p.columnStart.back(), p.nonZeros());
  for (int j = 0; j < n; ++j) {
    ASSERT_LE(p.columnStart[static_cast<size_t>(j)], p.columnStart[static_cast<size_t>(j + 1)]);
    for (int k = p.columnStart[static_cast<size_t>(j)];
         k < p.columnStart[static_cast<size_t>(j + 1)]; ++k) {
      EXPECT_GE(p.rowIndex[static_cast<size_t>(k)], 0);
      EXPECT_LT(p.rowIndex[static_cast<size_t>(k)], n);
      if (k > p.columnStart[static_cast<size_t>(j)]) {
        EXPECT_LT(p.rowIndex[static_cast<size_t>(k - 1)], p.rowIndex[static_cast<size_t>(k)])
            << "column " << j;
      }
    }
  }
}

// At random points, every entry of dF/dy + cj dF/dy' equals the central difference
// (F(y + h e_j, y' + cj h e_j) - F(y - h e_j, y' - cj h e_j)) / 2h, and entries outside
// the pattern are zero. Returns the largest error relative to 1 + |J|.
double checkJacobian(const CompiledDae& dae, unsigned seed) {
  const int n = dae.size();
  const auto& p = dae.jacobianPattern();
  auto ws = dae.makeWorkspace();
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> value(0.5, 1.5), rate(-1.0, 1.0), cjs(0.1, 10.0),
      times(0.1, 5.0);
  double worst = 0.0;
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> y(static_cast<size_t>(n)), yp(static_cast<size_t>(n));
    for (auto& v : y)
      v = value(random);
    for (auto& v : yp)
      v = rate(random);
    const double cj = cjs(random), t = times(random);
    std::vector<double> values(static_cast<size_t>(p.nonZeros()));
    dae.jacobian(*ws, t, y.data(), yp.data(), cj, values.data());
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n);
    for (int j = 0; j < n; ++j)
      for (int k = p.columnStart[static_cast<size_t>(j)];
           k < p.columnStart[static_cast<size_t>(j + 1)]; ++k)
        J(p.rowIndex[static_cast<size_t>(k)], j) = values[static_cast<size_t>(k)];
    std::vector<double> rPlus(static_cast<size_t>(n)), rMinus(static_cast<size_t>(n));
    for (int j = 0; j < n; ++j) {
      const double h = 1e-6 * (1.0 + std::fabs(y[static_cast<size_t>(j)]));
      std::vector<double> yPlus = y, yMinus = y, ypPlus = yp, ypMinus = yp;
      yPlus[static_cast<size_t>(j)] += h;
      yMinus[static_cast<size_t>(j)] -= h;
      ypPlus[static_cast<size_t>(j)] += cj * h;
      ypMinus[static_cast<size_t>(j)] -= cj * h;
      dae.residual(*ws, t, yPlus.data(), ypPlus.data(), rPlus.data());
      dae.residual(*ws, t, yMinus.data(), ypMinus.data(), rMinus.data());
      for (int i = 0; i < n; ++i) {
        double fd = (rPlus[static_cast<size_t>(i)] - rMinus[static_cast<size_t>(i)]) / (2.0 * h);
        double err = std::fabs(fd - J(i, j)) / (1.0 + std::fabs(J(i, j)));
        worst = std::max(worst, err);
        EXPECT_LT(err, 1e-6) << "entry (" << i << ", " << j << ") of " << dae.variableName(j)
                             << " in an equation of " << dae.equationElement(i) << ": " << J(i, j)
                             << " vs finite difference " << fd;
      }
    }
  }
  return worst;
}

// Differential flags: 1 exactly for the unknowns whose derivative appears; start values
// are the unknowns' starts.
void expectFlagsAndStarts(const CompiledDae& dae, const EquationSystem& system) {
  std::vector<double> expected(system.unknowns.size(), 0.0);
  for (const auto& eq : system.equations)
    ex::forEachNode(eq.residual, [&](const ex::Node& node) {
      if (node.op == ex::Op::Derivative) expected[static_cast<size_t>(node.index)] = 1.0;
    });
  EXPECT_EQ(dae.differentialIds(), expected);
  ASSERT_EQ(dae.startValues().size(), system.unknowns.size());
  for (size_t i = 0; i < system.unknowns.size(); ++i) {
    EXPECT_EQ(dae.startValues()[i], system.unknowns[i].start);
    EXPECT_EQ(dae.variableName(static_cast<int>(i)), system.nameOf(static_cast<int>(i)));
  }
}

TEST(CompiledDae, ExamplesHaveExactJacobiansAndValidPatterns) {
  const auto files = exampleFiles();
  ASSERT_FALSE(files.empty());
  unsigned seed = 1;
  for (const auto& file : files) {
    SCOPED_TRACE(file);
    BuiltModel model;
    try {
      model = buildModel(file);
    } catch (const Error& e) {
      ADD_FAILURE() << "example does not build: " << e.what();
      continue;
    }
    const CompiledDae& dae = *model.dae;
    expectValidPattern(dae.jacobianPattern(), dae.size());
    expectFlagsAndStarts(dae, model.solvedSystem);
    double worst = checkJacobian(dae, seed++);
    std::cout << std::filesystem::path(file).filename().string() << ": n = " << dae.size()
              << ", nnz = " << dae.jacobianPattern().nonZeros() << ", largest Jacobian error "
              << worst << "\n";
  }
}

// Two tapes with the same instructions (operators, registers, constants' bits) and outputs.
void expectSameTape(const ex::Tape& a, const ex::Tape& b, const char* which) {
  SCOPED_TRACE(which);
  const std::vector<ex::Tape::Instruction> xs = a.instructions(), ys = b.instructions();
  ASSERT_EQ(xs.size(), ys.size());
  for (size_t k = 0; k < xs.size(); ++k) {
    const ex::Tape::Instruction& x = xs[k];
    const ex::Tape::Instruction& y = ys[k];
    ASSERT_TRUE(x.op == y.op && x.dst == y.dst && x.a == y.a && x.b == y.b && x.c == y.c &&
                std::memcmp(&x.value, &y.value, sizeof(double)) == 0)
        << "instruction " << k;
  }
  EXPECT_EQ(a.outputRegisters(), b.outputRegisters());
}

// Every example's reduced system compiled from its arena gives the tapes, pattern, flags and
// starts of the same system compiled from its trees, and a Jacobian the finite differences
// confirm.
TEST(CompiledDae, FromTheArenaAsFromTheTrees) {
  unsigned seed = 100;
  int fromArena = 0;
  for (const auto& file : exampleFiles()) {
    SCOPED_TRACE(file);
    const BuiltModel model = buildModel(file);
    const CompiledDae byTrees(model.reduced.system);
    const CompiledDae byArena(model.reduced.remaining);
    expectSameTape(byArena.residualTape(), byTrees.residualTape(), "residual");
    expectSameTape(byArena.jacobianTape(), byTrees.jacobianTape(), "jacobian");
    expectSameTape(byArena.relationTape(), byTrees.relationTape(), "relations");
    EXPECT_EQ(byArena.jacobianPattern().columnStart, byTrees.jacobianPattern().columnStart);
    EXPECT_EQ(byArena.jacobianPattern().rowIndex, byTrees.jacobianPattern().rowIndex);
    EXPECT_EQ(byArena.relationCount(), byTrees.relationCount());
    expectFlagsAndStarts(byArena, model.reduced.system);
    for (int i = 0; i < byArena.size(); ++i)
      EXPECT_EQ(byArena.equationElement(i), byTrees.equationElement(i));
    checkJacobian(byArena, seed++);
    if (byArena.relationCount() == 0) ++fromArena;
  }
  EXPECT_GT(fromArena, 3);  // most examples hold no relation
}

// Inline models with vectors, matrices, an MTF and the Cartesian pendulum after index
// reduction (products of unknowns, so entries vary with the point).
TEST(CompiledDae, InlineModelsHaveExactJacobians) {
  const char* matrixModel = R"J(
    "parameters": [{"name": "J", "value": [[2.0, 0.5, 0.0], [0.5, 3.0, 0.2], [0.0, 0.2, 4.0]]}],
    "elements": [{"id": "torque", "kind": "Se", "dim": 3, "e": ["sin(t)", 0.0, "t"]},
                 {"id": "w", "kind": "1", "dim": 3}, {"id": "body", "kind": "I", "dim": 3, "I": "J"},
                 {"id": "fr", "kind": "R", "dim": 3, "e": ["f[1]^3", "0.5*f[2]", "f[3]*abs(f[3])"]}],
    "bonds": [{"from": "torque", "to": "w"}, {"from": "w", "to": "body"}, {"from": "w", "to": "fr"}])J";
  // An MTF modulated by a signal into a nonlinear C and a nonlinear conductance (index 2:
  // the C's effort is imposed).
  const char* nonlinear = R"J(
    "elements": [{"id": "src", "kind": "Se", "e": "cos(t)"}, {"id": "ratio", "kind": "expr", "expr": "2 + sin(t)"},
                 {"id": "tf", "kind": "MTF", "m": "r", "inputs": ["r"]}, {"id": "c", "kind": "C", "e": "q + q^3"},
                 {"id": "j", "kind": "0"}, {"id": "leak", "kind": "R", "f": "exp(e) - 1"}],
    "bonds": [{"from": "src", "to": "tf.p1"}, {"from": "tf.p2", "to": "j"}, {"from": "j", "to": "c"},
              {"from": "j", "to": "leak"}],
    "signals": [{"from": "ratio", "to": "tf.r"}])J";
  unsigned seed = 100;
  for (const char* body : {matrixModel, nonlinear}) {
    BuiltModel model = buildInline(body);
    expectValidPattern(model.dae->jacobianPattern(), model.dae->size());
    expectFlagsAndStarts(*model.dae, model.solvedSystem);
    EXPECT_LT(checkJacobian(*model.dae, seed++), 1e-6);
  }
  EquationSystem pendulum = cartesianPendulum(1.0, 9.81, 0.5);
  IndexReduction red = reduceIndex(pendulum, analyseStructure(pendulum));
  CompiledDae dae(red.system);
  expectValidPattern(dae.jacobianPattern(), dae.size());
  expectFlagsAndStarts(dae, red.system);
  EXPECT_LT(checkJacobian(dae, seed++), 1e-6);
}

// A non-square system is a defect of the caller, refused as an internal error.
TEST(CompiledDae, NonSquareSystemIsRefused) {
  EquationSystem s;
  s.addUnknown("a", "x", UnknownRole::Signal);
  s.addUnknown("a", "y", UnknownRole::Signal);
  s.equations = {{ex::sub(ex::variable(0), ex::variable(1)), "a", "x = y"}};
  EXPECT_THROW(CompiledDae{s}, InternalError);
}

// Every example runs over its own default time span with its own tolerances: finished,
// no warnings, one sample per output step.
TEST(CompiledDae, ExamplesRunWithoutWarnings) {
  for (const auto& file : exampleFiles()) {
    SCOPED_TRACE(file);
    BuiltModel model;
    try {
      model = buildModel(file);
    } catch (const Error& e) {
      ADD_FAILURE() << "example does not build: " << e.what();
      continue;
    }
    sim::RunRequest request = sim::defaultRequest(model);
    sim::SimulationResult r = sim::simulate(model, request);
    expectCleanRun(r);
    const auto expectedRows =
        static_cast<size_t>(std::floor(request.solver.tEnd / request.solver.outputStep + 1e-9)) + 1;
    EXPECT_GE(r.table.rows.size(), expectedRows);
    EXPECT_LE(r.table.rows.size(), expectedRows + 1);
    for (const auto& row : r.table.rows)
      for (double v : row)
        ASSERT_TRUE(std::isfinite(v));
  }
}

}  // namespace
}  // namespace ergon::dae::test
