// libs/sim: running a built model, the result table and its CSV text, and runs that fail.
// (Kept here with the dae tests; it exercises the whole pipeline.)

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>
#include <sstream>
#include <unistd.h>

#include "ergon/base/file_io.h"
#include "test_models.h"

namespace ergon::dae::test {
namespace {

// Splits CSV text into lines and cells.
std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream ls(line);
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

// Mass-spring-damper from 0 to 20 s every 0.01 s: 2001 rows (both ends included), the header
// names t and the outputs, the position follows the analytic step response and the CSV
// text has one line per row after the header.
TEST(Simulation, MassSpringDamperTableAndCsvShape) {
  BuiltModel model = buildInline(kMassSpringDamper);
  sim::RunRequest request = sim::defaultRequest(model);
  EXPECT_EQ(request.solver.tEnd, 20.0);
  EXPECT_EQ(request.solver.outputStep, 0.01);
  EXPECT_EQ(request.solver.rtol, 1e-8);
  EXPECT_EQ(request.solver.atol, 1e-10);
  sim::SimulationResult r = sim::simulate(model, request);
  expectCleanRun(r);
  EXPECT_EQ(r.table.columns, (std::vector<std::string>{"t", "x", "velocity", "energy"}));
  ASSERT_EQ(r.table.rows.size(), 2001u);
  EXPECT_EQ(r.table.rows.front()[0], 0.0);
  EXPECT_EQ(r.table.rows.back()[0], 20.0);
  double worst = 0.0;
  for (const auto& row : r.table.rows) {
    ASSERT_EQ(row.size(), 4u);
    worst = std::max(worst, std::fabs(row[1] - msdPosition(row[0], 1.0, 4.0, 0.4, 2.0)));
  }
  std::cout << "msd: largest position error " << worst << " (rtol 1e-8)\n";
  EXPECT_LT(worst, 1e-6);

  auto csv = parseCsv(sim::toCsv(r.table));
  ASSERT_EQ(csv.size(), 2002u);
  EXPECT_EQ(csv[0], (std::vector<std::string>{"t", "x", "velocity", "energy"}));
  for (const auto& line : csv) EXPECT_EQ(line.size(), 4u);
}

// Every variable with allVariables: the 10 unknowns of the full system, by name.
TEST(Simulation, AllVariablesGivesEveryUnknown) {
  BuiltModel model = buildInline(kMassSpringDamper);
  sim::RunRequest request = sim::defaultRequest(model);
  request.solver.tEnd = 1.0;
  request.allVariables = true;
  sim::SimulationResult r = sim::simulate(model, request);
  expectCleanRun(r);
  EXPECT_EQ(r.table.columns.size(), 11u);
  for (const char* name : {"force.e", "force.f", "mass.e", "mass.f", "mass.p", "spring.q", "damper.e"})
    EXPECT_GE(columnIndex(r.table, name), 0) << name;
  // Consistency at every row: damper.e = b * mass.f and spring.e = k * spring.q.
  auto de = column(r.table, "damper.e"), mf = column(r.table, "mass.f"), se = column(r.table, "spring.e"),
       q = column(r.table, "spring.q");
  for (size_t i = 0; i < de.size(); ++i) {
    EXPECT_NEAR(de[i], 0.4 * mf[i], 1e-14);
    EXPECT_NEAR(se[i], 4.0 * q[i], 1e-14);
  }
}

// Outputs and then every variable: the outputs as without, the variables equal to an
// allVariables run's.
TEST(Simulation, OutputsAndVariablesGivesBoth) {
  BuiltModel model = buildInline(kMassSpringDamper);
  sim::RunRequest request = sim::defaultRequest(model);
  request.solver.tEnd = 1.0;
  sim::SimulationResult outputs = sim::simulate(model, request);
  request.allVariables = true;
  sim::SimulationResult variables = sim::simulate(model, request);
  request.allVariables = false;
  request.outputsAndVariables = true;
  sim::SimulationResult both = sim::simulate(model, request);
  expectCleanRun(both);
  ASSERT_EQ(both.table.columns.size(), outputs.table.columns.size() + variables.table.columns.size() - 1);
  ASSERT_EQ(both.table.rows.size(), outputs.table.rows.size());
  for (const auto& table : {outputs.table, variables.table})
    for (size_t c = 1; c < table.columns.size(); ++c) {
      const int at = columnIndex(both.table, table.columns[c]);
      ASSERT_GE(at, 0) << table.columns[c];
      for (size_t i = 0; i < table.rows.size(); ++i)
        EXPECT_EQ(both.table.rows[i][static_cast<size_t>(at)], table.rows[i][c]) << table.columns[c];
    }
}

// toCsv writes numbers that read back exactly: random bit patterns, awkward decimals,
// extremes and subnormals, through strtod cell by cell; non-finite values become nan/inf.
TEST(Simulation, CsvNumbersRoundTripExactly) {
  sim::ResultTable table;
  table.columns = {"t", "a", "b", "c"};
  std::mt19937_64 random(99);
  std::vector<double> special = {0.1, 1.0 / 3.0, 2.0 / 3.0, 1e-300, 4.9e-324, 2.2250738585072014e-308,
                                 std::numeric_limits<double>::max(), -0.0, 123456789012345678.0,
                                 0.30000000000000004, 1e21, 9007199254740993.0, -1.5e-7};
  while (special.size() % 4) special.push_back(0.0);
  for (size_t i = 0; i < special.size(); i += 4)
    table.rows.push_back({special[i], special[i + 1], special[i + 2], special[i + 3]});
  for (int r = 0; r < 500; ++r) {
    std::vector<double> row;
    while (row.size() < 4) {
      uint64_t bits = random();
      double d;
      std::memcpy(&d, &bits, sizeof d);
      if (std::isfinite(d)) row.push_back(d);
    }
    table.rows.push_back(row);
  }
  auto csv = parseCsv(sim::toCsv(table));
  ASSERT_EQ(csv.size(), table.rows.size() + 1);
  for (size_t r = 0; r < table.rows.size(); ++r) {
    ASSERT_EQ(csv[r + 1].size(), 4u);
    for (size_t c = 0; c < 4; ++c) {
      const std::string& cell = csv[r + 1][c];
      char* end = nullptr;
      double back = std::strtod(cell.c_str(), &end);
      EXPECT_EQ(*end, '\0') << cell;
      EXPECT_EQ(std::memcmp(&back, &table.rows[r][c], sizeof back), 0)
          << cell << " reads back as " << back << ", written from " << table.rows[r][c];
    }
  }
  // Short values stay short: 0.1 is "0.1", not 17 digits.
  EXPECT_EQ(csv[1][0], "0.1");

  sim::ResultTable odd;
  odd.columns = {"t", "v"};
  odd.rows = {{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()},
              {0.0, -std::numeric_limits<double>::infinity()}};
  EXPECT_EQ(sim::toCsv(odd), "t,v\n,inf\n0,-inf\n");
}

// writeCsv writes exactly toCsv's text.
TEST(Simulation, WriteCsvWritesTheCsvText) {
  BuiltModel model = buildInline(kMassSpringDamper);
  sim::RunRequest request = sim::defaultRequest(model);
  request.solver.tEnd = 1.0;
  request.solver.outputStep = 0.1;
  sim::SimulationResult r = sim::simulate(model, request);
  expectCleanRun(r);
  ASSERT_EQ(r.table.rows.size(), 11u);
  std::string path = (std::filesystem::temp_directory_path() / ("ergon-sim-test-" + std::to_string(getpid()) + ".csv")).string();
  sim::writeCsv(r.table, path);
  EXPECT_EQ(readFile(path), sim::toCsv(r.table));
  std::filesystem::remove(path);
}

// An effort sqrt(1 - t) on a mass turns NaN after t = 1: the run returns Failed with a
// message naming the time and an element, and keeps the samples before t = 1, which
// follow p = (2/3)(1 - (1 - t)^(3/2)).
TEST(Simulation, FailedRunKeepsTheRowsBeforeTheFailure) {
  BuiltModel model = buildInline(R"J(
    "elements": [{"id": "push", "kind": "Se", "e": "sqrt(1 - t)"}, {"id": "v", "kind": "1"},
                 {"id": "mass", "kind": "I", "I": 1.0}],
    "bonds": [{"from": "push", "to": "v"}, {"from": "v", "to": "mass"}],
    "outputs": [{"name": "p", "expr": "mass.p"}])J");
  sim::SimulationResult r = runModel(model, 2.0, 0.01, false, 1e-8, 1e-10);
  std::cout << "failure: " << r.run.message << " (" << r.table.rows.size() << " rows)\n";
  ASSERT_EQ(r.run.status, solver::RunStatus::Failed);
  EXPECT_GE(r.run.failureTime, 0.95);
  EXPECT_LE(r.run.failureTime, 1.01);
  EXPECT_NE(r.run.message.find("t = "), std::string::npos) << r.run.message;
  EXPECT_TRUE(r.run.message.find("'push'") != std::string::npos || r.run.message.find("'mass'") != std::string::npos ||
              r.run.message.find("'v'") != std::string::npos)
      << r.run.message;
  ASSERT_GE(r.table.rows.size(), 95u);
  ASSERT_LE(r.table.rows.size(), 101u);
  for (size_t i = 0; i < r.table.rows.size(); ++i) {
    double t = r.table.rows[i][0];
    EXPECT_NEAR(t, 0.01 * static_cast<double>(i), 1e-12);
    EXPECT_LE(t, 1.0 + 1e-12);
    EXPECT_NEAR(r.table.rows[i][1], 2.0 / 3.0 * (1.0 - std::pow(1.0 - t, 1.5)), 1e-6) << t;
  }
}

// A progress callback returning false cancels the run; the samples so far stay.
TEST(Simulation, ProgressCallbackCancels) {
  BuiltModel model = buildInline(kMassSpringDamper);
  sim::RunRequest request = sim::defaultRequest(model);
  sim::SimulationResult r = sim::simulate(model, request, [](double t, double) { return t < 5.0; });
  EXPECT_EQ(r.run.status, solver::RunStatus::Cancelled);
  EXPECT_LT(r.table.rows.size(), 2001u);
  ASSERT_FALSE(r.table.rows.empty());
  EXPECT_LE(r.table.rows.back()[0], 5.0 + 1.0);
}

}  // namespace
}  // namespace ergon::dae::test
