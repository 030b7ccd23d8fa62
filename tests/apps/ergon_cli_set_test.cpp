// ergon run and ergon sweep with --set of vector and matrix values (issue 12): a drifting point
// x(t) = x0 + M v t, whose start x0 (a 3-vector), velocity v (a 3-vector) and mixing matrix M
// (2 x 3 rows) are parameters, checked against that closed form; shape mismatches and malformed
// values are one-line errors naming the parameter and both shapes.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "ergon_process.h"

namespace {

using ergon::test::TempDir;
using Result = ergon::test::ProcessResult;

// The drifting point: an integrator of the 2-vector k M v (M 2 x 3, v a 3-vector, k a scalar)
// from the 2-vector x0: x(t) = x0 + k M v t [m].
const char* kDrift = R"({"format": "ergon-bgm", "version": 1, "name": "drift",
  "parameters": [{"name": "x0", "value": [0.5, -1.0], "unit": "m"},
                 {"name": "v", "value": [1.0, 0.0, 0.0], "unit": "m/s"},
                 {"name": "M", "value": [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]},
                 {"name": "k", "value": 2.0}],
  "elements": [{"id": "velocity", "kind": "expr", "expr": "k*M*v", "position": [0.0, 0.0]},
               {"id": "pos", "kind": "integrator", "x0": "x0", "position": [100.0, 0.0]}],
  "signals": [{"from": "velocity", "to": "pos"}],
  "outputs": [{"name": "x", "expr": "pos", "unit": "m"}],
  "run": {"t_end": 1.0, "step": 0.25}})";

// The rows of a CSV text as numbers (the header skipped).
std::vector<std::vector<double>> rows(const std::string& csv) {
  std::vector<std::vector<double>> out;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    out.emplace_back();
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');)
      out.back().push_back(std::strtod(cell.c_str(), nullptr));
  }
  return out;
}

// x(t) = x0 + k M v t for every row (t, x[1], x[2]).
void expectDrift(const std::string& csv, const std::array<double, 2>& x0, double k,
                 const std::array<std::array<double, 3>, 2>& m, const std::array<double, 3>& v) {
  const auto table = rows(csv);
  ASSERT_EQ(table.size(), 5u) << csv;
  for (const auto& row : table) {
    ASSERT_EQ(row.size(), 3u);
    for (size_t i = 0; i < 2; ++i) {
      const double rate = k * (m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2]);
      EXPECT_NEAR(row[1 + i], x0[i] + rate * row[0], 1e-9) << "t = " << row[0];
    }
  }
}

// One line on stderr containing every part, nothing on stdout, the status of an input error
// (2; 3 is an internal error).
void expectError(const Result& r, const std::vector<std::string>& parts) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  for (const auto& part : parts)
    EXPECT_NE(r.err.find(part), std::string::npos) << part << " in: " << r.err;
}

class ErgonCliSet : public ::testing::Test {
 protected:
  void SetUp() override { std::ofstream(model) << kDrift; }
  TempDir dir;
  std::string model = dir.file("drift.bgm");
};

TEST_F(ErgonCliSet, WrittenValuesGiveTheClosedForm) {
  const Result r = ergon::test::runErgon({"run", model, "--quiet"});
  ASSERT_EQ(r.status, 0) << r.err;
  expectDrift(r.out, {0.5, -1.0}, 2.0, {{{1, 0, 0}, {0, 1, 0}}}, {1, 0, 0});
}

TEST_F(ErgonCliSet, VectorAndMatrixValuesReplaceTheWrittenOnes) {
  const Result r =
      ergon::test::runErgon({"run", model, "--quiet", "--set", "x0=[2, 3]", "--set", "v=[1,-2,0.5]",
                             "--set", "M=[[0,1,0],[1,0,4]]", "--set", "k=0.5"});
  ASSERT_EQ(r.status, 0) << r.err;
  expectDrift(r.out, {2.0, 3.0}, 0.5, {{{0, 1, 0}, {1, 0, 4}}}, {1, -2, 0.5});
}

TEST_F(ErgonCliSet, TheLastSetOfANameHolds) {
  const Result r =
      ergon::test::runErgon({"run", model, "--quiet", "--set", "x0=[9, 9]", "--set", "x0=[-1,1]"});
  ASSERT_EQ(r.status, 0) << r.err;
  expectDrift(r.out, {-1.0, 1.0}, 2.0, {{{1, 0, 0}, {0, 1, 0}}}, {1, 0, 0});
}

TEST_F(ErgonCliSet, SweepTakesVectorSetsInEveryRun) {
  const std::string out = dir.file("sweep");
  const Result r = ergon::test::runErgon(
      {"sweep", model, "--out", out, "--vary", "k=1:2:2", "--set", "x0=[2,3]", "--jobs", "1"});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const auto& [file, k] : std::vector<std::pair<std::string, double>>{
           {"run-000001.csv", 1.0}, {"run-000002.csv", 2.0}}) {
    std::ifstream in(out + "/runs/" + file);
    std::stringstream text;
    text << in.rdbuf();
    SCOPED_TRACE(file);
    expectDrift(text.str(), {2.0, 3.0}, k, {{{1, 0, 0}, {0, 1, 0}}}, {1, 0, 0});
  }
}

TEST_F(ErgonCliSet, ShapeMismatchNamesTheParameterAndBothShapes) {
  expectError(ergon::test::runErgon({"run", model, "--set", "x0=[1,2,3]"}),
              {"--set x0", "a 3-vector", "parameter \"x0\" is a 2-vector"});
  expectError(ergon::test::runErgon({"run", model, "--set", "M=[[1,0],[0,1]]"}),
              {"--set M", "a 2x2 matrix", "parameter \"M\" is a 2x3 matrix"});
  expectError(ergon::test::runErgon({"run", model, "--set", "k=[1,2]"}),
              {"--set k", "a 2-vector", "parameter \"k\" is a scalar"});
  expectError(ergon::test::runErgon({"run", model, "--set", "v=1"}),
              {"--set v", "a scalar", "parameter \"v\" is a 3-vector"});
}

TEST_F(ErgonCliSet, MalformedValuesAreRefusedNamingTheOption) {
  for (const std::string bad : {"x0=[1,2", "x0=[1,2]]", "x0=[1,[2]]", "M=[[1,2],[3]]", "x0=[1,abc]",
                                "x0=[]", "x0=[1,nan]"}) {
    SCOPED_TRACE(bad);
    const std::string name = bad.substr(0, bad.find('='));
    expectError(ergon::test::runErgon({"run", model, "--set", bad}), {"--set " + name});
  }
  expectError(ergon::test::runErgon({"run", model, "--set", "nosuch=[1,2]"}),
              {"--set nosuch", "no parameter of that name"});
}

}  // namespace
