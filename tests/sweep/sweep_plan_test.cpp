// Sweep plans: grid values and order, the seeded sampler's values and moments, and the
// messages for malformed --vary and --sample.

#include "ergon/sweep/sweep_plan.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ergon/base/error.h"
#include "error_checks.h"

namespace ergon::sweep {
namespace {

TEST(SweepPlan, GridIsTheCartesianProductWithExactEnds) {
  const SweepPlan plan = gridPlan({parseVariation("k=1:4:4"), parseVariation("b=0.1:0.3:3")});
  ASSERT_EQ(plan.names, (std::vector<std::string>{"k", "b"}));
  ASSERT_EQ(plan.values.size(), 12u);
  // The first varies slowest.
  EXPECT_EQ(plan.values[0], (std::vector<double>{1, 0.1}));
  EXPECT_EQ(plan.values[2], (std::vector<double>{1, 0.3}));
  EXPECT_EQ(plan.values[3], (std::vector<double>{2, 0.1}));
  EXPECT_EQ(plan.values[11], (std::vector<double>{4, 0.3}));
  EXPECT_DOUBLE_EQ(plan.values[1][1], 0.2);
  const SweepPlan one = gridPlan({parseVariation("cell1.k=2.5:2.5:1")});
  ASSERT_EQ(one.values.size(), 1u);
  EXPECT_EQ(one.values[0][0], 2.5);
}

TEST(SweepPlan, SamplesDependOnTheSeedOnly) {
  const std::vector<Sampling> s = {parseSampling("k=uniform(2,5)"),
                                   parseSampling("m=normal(1,0.1)")};
  const SweepPlan a = samplePlan(s, 50, 7), b = samplePlan(s, 50, 7), c = samplePlan(s, 50, 8);
  EXPECT_EQ(a.values, b.values);
  EXPECT_NE(a.values, c.values);
  // A longer plan with the same seed starts with the same runs.
  const SweepPlan longer = samplePlan(s, 80, 7);
  for (size_t r = 0; r < 50; ++r)
    EXPECT_EQ(longer.values[r], a.values[r]);
}

TEST(SweepPlan, SampleMomentsMatchTheDistributions) {
  const int n = 20000;
  const SweepPlan p =
      samplePlan({parseSampling("u=uniform(2,5)"), parseSampling("g=normal(1,0.5)")}, n, 42);
  double su = 0, sg = 0, sgg = 0, lo = 1e9, hi = -1e9;
  for (const auto& row : p.values) {
    su += row[0];
    lo = std::min(lo, row[0]);
    hi = std::max(hi, row[0]);
    sg += row[1];
    sgg += row[1] * row[1];
  }
  const double meanG = sg / n, varG = sgg / n - meanG * meanG;
  // Mean of U(2,5) is 3.5 (sd of the mean 0.866/sqrt(n) = 0.006); N(1, 0.5): mean 1, var 0.25.
  EXPECT_NEAR(su / n, 3.5, 0.03);
  EXPECT_GE(lo, 2.0);
  EXPECT_LT(hi, 5.0);
  EXPECT_NEAR(meanG, 1.0, 0.02);
  EXPECT_NEAR(varG, 0.25, 0.01);
}

TEST(SweepPlan, MalformedInputIsNamed) {
  using test::contains;
  using test::inputErrorOf;
  EXPECT_TRUE(contains(inputErrorOf([] { parseVariation("k=1:2"); }), "--vary \"k=1:2\""));
  EXPECT_TRUE(contains(inputErrorOf([] { parseVariation("=1:2:3"); }), "NAME=A:B:N"));
  EXPECT_TRUE(contains(inputErrorOf([] { parseVariation("k=1:2:0"); }), "N = 0"));
  EXPECT_TRUE(contains(inputErrorOf([] { parseVariation("k=1:2:2.5"); }), "N = 2.5"));
  EXPECT_TRUE(contains(inputErrorOf([] { parseVariation("k=x:2:3"); }), "\"x\" is not a number"));
  EXPECT_TRUE(contains(inputErrorOf([] { parseVariation("k=1:2:1"); }), "N = 1"));
  EXPECT_TRUE(contains(inputErrorOf([] { parseSampling("k=gauss(1,2)"); }),
                       "unknown distribution \"gauss\""));
  EXPECT_TRUE(contains(inputErrorOf([] { parseSampling("k=uniform(3,2)"); }), "A <= B"));
  EXPECT_TRUE(contains(inputErrorOf([] { parseSampling("k=normal(1,-1)"); }), "SIGMA >= 0"));
  EXPECT_TRUE(contains(inputErrorOf([] { parseSampling("k=uniform(1 2)"); }), "NAME=uniform(A,B)"));
  EXPECT_TRUE(contains(inputErrorOf([] {
                         gridPlan({parseVariation("k=1:2:2"), parseVariation("k=1:3:2")});
                       }),
                       "k: given twice"));
  EXPECT_TRUE(contains(inputErrorOf([] { samplePlan({parseSampling("k=uniform(1,2)")}, 0, 1); }),
                       "--runs"));
  EXPECT_TRUE(contains(inputErrorOf([] {
                         gridPlan({parseVariation("a=0:1:1000"), parseVariation("b=0:1:1001")});
                       }),
                       "more than 1000000 runs"));
  EXPECT_TRUE(
      contains(inputErrorOf([] { samplePlan({parseSampling("k=uniform(1,2)")}, 2000000, 1); }),
               "--runs: give 1 to 1000000 runs"));
}

}  // namespace
}  // namespace ergon::sweep
