// Tests of piecewise-linear tables.

#include "ergon/expr/table.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ergon::expr {
namespace {

const Table kTable{{0.0, 1.0, 3.0}, {10.0, 20.0, 0.0}, Interpolation::Linear, {}};

// Linear between breakpoints, exact at breakpoints.
TEST(Table, Interpolates) {
  EXPECT_DOUBLE_EQ(kTable.value(0.5), 15.0);
  EXPECT_DOUBLE_EQ(kTable.value(2.0), 10.0);
  EXPECT_DOUBLE_EQ(kTable.value(2.5), 5.0);
  EXPECT_EQ(kTable.value(0.0), 10.0);
  EXPECT_EQ(kTable.value(1.0), 20.0);
  EXPECT_EQ(kTable.value(3.0), 0.0);
}

// Held at the end values outside the range.
TEST(Table, ClampsOutside) {
  EXPECT_EQ(kTable.value(-5.0), 10.0);
  EXPECT_EQ(kTable.value(1e300), 0.0);
  EXPECT_EQ(kTable.value(-INFINITY), 10.0);
  EXPECT_TRUE(std::isnan(kTable.value(NAN)));
}

// Slope of the segment on the right, zero outside.
TEST(Table, Slope) {
  EXPECT_DOUBLE_EQ(kTable.slope(0.5), 10.0);
  EXPECT_DOUBLE_EQ(kTable.slope(2.0), -10.0);
  EXPECT_DOUBLE_EQ(kTable.slope(0.0), 10.0);
  EXPECT_DOUBLE_EQ(kTable.slope(1.0), -10.0);
  EXPECT_EQ(kTable.slope(-0.1), 0.0);
  EXPECT_EQ(kTable.slope(3.0), 0.0);
  EXPECT_EQ(kTable.slope(4.0), 0.0);
}

// One point: constant, slope zero.
TEST(Table, SinglePoint) {
  const Table single{{2.0}, {7.0}, Interpolation::Linear, {}};
  for (double at : {-1.0, 2.0, 5.0}) {
    EXPECT_EQ(single.value(at), 7.0);
    EXPECT_EQ(single.slope(at), 0.0);
  }
}

// Binary search over many points agrees with the closed form.
TEST(Table, ManyPoints) {
  Table square;
  for (int i = 0; i <= 1000; ++i) {
    square.x.push_back(i * 0.01);
    square.y.push_back(i * 0.01 * i * 0.01);
  }
  for (double at = 0.005; at < 10.0; at += 0.37) {
    EXPECT_NEAR(square.value(at), at * at, 3e-5) << at;
    EXPECT_NEAR(square.slope(at), 2.0 * at, 1.1e-2) << at;
  }
}

}  // namespace
}  // namespace ergon::expr
