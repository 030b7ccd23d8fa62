// ergon compare's metrics against hand-computed values: linear columns on different grids
// (interpolation exact), and a circle against the same circle shifted by d (pointwise, Hausdorff
// and discrete Fréchet distances all d).

#include "ergon/sweep/csv_compare.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ergon/base/error.h"
#include "ergon/base/file_io.h"
#include "error_checks.h"
#include "temp_dir.h"

namespace ergon::sweep {
namespace {

sim::ResultTable table(std::vector<std::string> columns, std::vector<std::vector<double>> rows) {
  sim::ResultTable t;
  t.columns = std::move(columns);
  t.rows = std::move(rows);
  return t;
}

TEST(CsvCompare, LinearColumnsOnDifferentGrids) {
  // a: x = 2t, y = t on t = 0, 0.1, ..., 1; b: x = 2t + 0.5, y = 1.25 t on t = 0, 0.25, ..., 1.
  sim::ResultTable a = table({"t", "x", "y", "only_a"}, {});
  for (int i = 0; i <= 10; ++i) {
    const double t = i / 10.0;
    a.rows.push_back({t, 2 * t, t, 0});
  }
  sim::ResultTable b = table({"t", "y", "x"}, {});
  for (int i = 0; i <= 4; ++i) {
    const double t = i / 4.0;
    b.rows.push_back({t, 1.25 * t, 2 * t + 0.5});
  }
  const Comparison c = compareTables(a, b, {}, {});
  ASSERT_EQ(c.columns.size(), 2u);
  EXPECT_EQ(c.columns[0].name, "x");
  EXPECT_NEAR(c.columns[0].max, 0.5, 1e-14);
  EXPECT_NEAR(c.columns[0].rms, 0.5, 1e-14);
  EXPECT_EQ(c.columns[0].samples, 11u);
  // y: |b - a| = 0.25 t: max 0.25, rms 0.25 sqrt(mean(t_i^2)) = 0.25 sqrt(3.85 / 11).
  EXPECT_NEAR(c.columns[1].max, 0.25, 1e-14);
  EXPECT_NEAR(c.columns[1].rms, 0.25 * std::sqrt(3.85 / 11.0), 1e-14);
  EXPECT_FALSE(c.path);
  // Named columns only; one that b lacks is refused.
  EXPECT_EQ(compareTables(a, b, {"y"}, {}).columns.size(), 1u);
  EXPECT_TRUE(test::contains(test::inputErrorOf([&] { compareTables(a, b, {"only_a"}, {}); }),
                             "\"only_a\" is not in the second file"));
}

TEST(CsvCompare, CircleAgainstShiftedCircle) {
  const double r = 0.3, d = 0.05;
  const int n = 360;
  sim::ResultTable a = table({"t", "px", "py", "pz"}, {});
  sim::ResultTable b = a;
  for (int i = 0; i <= n; ++i) {
    const double t = i / static_cast<double>(n), phi = 2 * M_PI * t;
    a.rows.push_back({t, r * std::cos(phi), r * std::sin(phi), 0.1});
    b.rows.push_back({t, r * std::cos(phi) + d, r * std::sin(phi), 0.1});
  }
  const Comparison c = compareTables(a, b, {}, {"px", "py", "pz"});
  ASSERT_TRUE(c.path);
  // The columns too: px differs by d everywhere, py and pz not at all.
  ASSERT_EQ(c.columns.size(), 3u);
  EXPECT_NEAR(c.columns[0].max, d, 1e-15);
  EXPECT_EQ(c.columns[1].max, 0.0);
  EXPECT_NEAR(c.path->rms, d, 1e-15);
  EXPECT_NEAR(c.path->max, d, 1e-15);
  // Hausdorff: the point of a at angle 0 is d from b's circle (closer to none of its samples);
  // Fréchet: at least Hausdorff, at most the pointwise coupling's d.
  EXPECT_NEAR(c.path->hausdorff, d, 1e-12);
  EXPECT_NEAR(c.path->frechet, d, 1e-12);
  // A circle against itself reversed: Hausdorff 0, Fréchet the diameter walked against.
  sim::ResultTable reversed = a;
  std::reverse(reversed.rows.begin(), reversed.rows.end());
  for (size_t i = 0; i < reversed.rows.size(); ++i)
    reversed.rows[i][0] = a.rows[i][0];
  const Comparison back = compareTables(a, reversed, {}, {"px", "py", "pz"});
  EXPECT_NEAR(back.path->hausdorff, 0.0, 1e-12);
  EXPECT_GT(back.path->frechet, r);
  const std::string json = comparisonJson(compareTables(a, b, {"px"}, {"px", "py", "pz"}));
  EXPECT_TRUE(test::contains(json, "{\"columns\": {\"px\": {\"max\": 0.05")) << json;
  EXPECT_TRUE(test::contains(json, "\"path\": {\"rms\": ")) << json;
  EXPECT_TRUE(test::contains(json, "\"frechet\": ")) << json;
}

TEST(CsvCompare, ReadsErgonCsvAndNamesBadLines) {
  test::TempDir dir;
  writeFileAtomically(dir.file("a.csv"), "t,x\n0,1\n0.5,\n1,inf\n");
  const sim::ResultTable t = readCsvTable(dir.file("a.csv"));
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_TRUE(std::isnan(t.rows[1][1]));
  EXPECT_TRUE(std::isinf(t.rows[2][1]));
  writeFileAtomically(dir.file("b.csv"), "t,x\n0,1\n0.5,abc\n");
  EXPECT_TRUE(test::contains(test::inputErrorOf([&] { readCsvTable(dir.file("b.csv")); }),
                             "b.csv:3: column x: \"abc\" is not a number"));
  writeFileAtomically(dir.file("c.csv"), "t,x\n0,1,2\n");
  EXPECT_TRUE(test::contains(test::inputErrorOf([&] { readCsvTable(dir.file("c.csv")); }),
                             "c.csv:2: 3 fields where the header has 2"));
}

}  // namespace
}  // namespace ergon::sweep
