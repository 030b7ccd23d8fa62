// Rows streamed as a run makes them: the columns first, then every row in time order, the
// same values the table keeps; with keepRows false the table keeps none (a run's memory does
// not grow with its samples) and the count and the last time still say what was made.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ergon/dae/model_build.h"
#include "ergon/sim/simulation.h"

namespace ergon::sim {
namespace {

const std::string kModel = std::string(ERGON_MODELS_DIR) + "/examples/mass-spring-damper.bgm";

// Runs `model` over [0, 1] s with a stream that records what it is given.
SimulationResult runStreamed(const dae::BuiltModel& model, bool keepRows,
                             std::vector<std::string>& columns,
                             std::vector<std::vector<double>>& rows) {
  RunRequest request = defaultRequest(model);
  request.solver.tEnd = 1.0;
  request.solver.outputStep = 0.01;
  request.keepRows = keepRows;
  request.stream.columns = [&](const std::vector<std::string>& c) {
    EXPECT_TRUE(rows.empty()) << "the columns come before the first row";
    columns = c;
  };
  request.stream.row = [&](const std::vector<double>& row) { rows.push_back(row); };
  return simulate(model, request);
}

TEST(RowStream, StreamedRowsAreTheTablesRows) {
  const dae::BuiltModel model = dae::buildModel(kModel);
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  const SimulationResult r = runStreamed(model, true, columns, rows);
  ASSERT_EQ(r.run.status, solver::RunStatus::Finished) << r.run.message;
  EXPECT_EQ(columns, r.table.columns);
  ASSERT_EQ(rows.size(), 101u);
  EXPECT_EQ(rows, r.table.rows);
  EXPECT_EQ(r.rowCount, 101u);
  EXPECT_DOUBLE_EQ(r.lastTime, 1.0);
  for (size_t i = 1; i < rows.size(); ++i)
    EXPECT_GT(rows[i][0], rows[i - 1][0]);
}

TEST(RowStream, WithoutKeepingRowsTheTableHoldsOnlyItsColumns) {
  const dae::BuiltModel model = dae::buildModel(kModel);
  std::vector<std::string> keptColumns, columns;
  std::vector<std::vector<double>> keptRows, rows;
  const SimulationResult kept = runStreamed(model, true, keptColumns, keptRows);
  const SimulationResult streamed = runStreamed(model, false, columns, rows);
  ASSERT_EQ(streamed.run.status, solver::RunStatus::Finished) << streamed.run.message;
  EXPECT_TRUE(streamed.table.rows.empty());
  EXPECT_EQ(streamed.table.columns, kept.table.columns);
  EXPECT_EQ(streamed.rowCount, 101u);
  EXPECT_EQ(rows, keptRows);
}

// The CSV of streamed rows, header and rows appended one by one, is toCsv of the table.
TEST(RowStream, CsvRowsAppendedOneByOneAreTheTablesCsv) {
  const dae::BuiltModel model = dae::buildModel(kModel);
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  const SimulationResult r = runStreamed(model, true, columns, rows);
  std::string text;
  appendCsvHeader(text, columns);
  for (const auto& row : rows)
    appendCsvRow(text, row);
  EXPECT_EQ(text, toCsv(r.table));
}

}  // namespace
}  // namespace ergon::sim
