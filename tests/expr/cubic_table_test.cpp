// Tests of cubic tables (libs/expr/src/table.cpp, Table::makeCubic): the not-a-knot spline
// against the functions it was sampled from: exact for cubic polynomials, fourth-order error
// (and third-order in its derivative) for sin, twice continuously differentiable at its rows;
// its only switching points in t are its ends.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ergon/expr/builders.h"
#include "ergon/expr/discontinuities.h"
#include "ergon/expr/table.h"

namespace ergon::expr {
namespace {

// A cubic table of f sampled at the abscissae `x`.
template <class F>
Table cubicTable(const std::vector<double>& x, F f) {
  Table table;
  table.x = x;
  for (double xi : x)
    table.y.push_back(f(xi));
  table.makeCubic();
  return table;
}

// Abscissae 0, h, 2h, ... up to `end`.
std::vector<double> uniform(double h, double end) {
  std::vector<double> x;
  for (int i = 0; i * h <= end + 1e-12; ++i)
    x.push_back(i * h);
  return x;
}

// Largest |value - f| and |slope - f'| on a fine grid inside the table.
struct Errors {
  double value = 0.0, slope = 0.0;
};
template <class F, class D>
Errors errors(const Table& table, F f, D df) {
  Errors e;
  const double a = table.x.front(), b = table.x.back();
  for (int k = 0; k <= 10000; ++k) {
    const double at = a + (b - a) * k / 10000.0 * (1.0 - 1e-12);
    e.value = std::max(e.value, std::fabs(table.value(at) - f(at)));
    e.slope = std::max(e.slope, std::fabs(table.slope(at) - df(at)));
  }
  return e;
}

// The not-a-knot spline reproduces a cubic polynomial exactly, on uneven rows too.
TEST(CubicTable, ReproducesACubicPolynomial) {
  auto f = [](double x) { return 2.0 - x + 0.5 * x * x - 0.25 * x * x * x; };
  auto df = [](double x) { return -1.0 + x - 0.75 * x * x; };
  const Table table = cubicTable({-1.0, -0.3, 0.4, 0.5, 1.7, 2.0, 3.1}, f);
  const Errors e = errors(table, f, df);
  EXPECT_LT(e.value, 1e-12);
  EXPECT_LT(e.slope, 1e-12);
}

// Two rows give their line, three their parabola.
TEST(CubicTable, FewRowsGiveTheLineOrTheParabola) {
  const Table line = cubicTable({1.0, 3.0}, [](double x) { return 4.0 * x - 1.0; });
  EXPECT_DOUBLE_EQ(line.value(2.5), 9.0);
  EXPECT_DOUBLE_EQ(line.slope(1.5), 4.0);
  auto parabola = [](double x) { return 3.0 * x * x - 2.0 * x + 1.0; };
  const Table three = cubicTable({0.0, 0.5, 2.0}, parabola);
  const Errors e = errors(three, parabola, [](double x) { return 6.0 * x - 2.0; });
  EXPECT_LT(e.value, 1e-13);
  EXPECT_LT(e.slope, 1e-12);
}

// sin on [0, 6]: halving the spacing divides the error by about 2^4 (the spline's order)
// and the derivative's by about 2^3; at h = 0.05 the error is below h^4 max|sin''''| = 6.25e-6
// times the complete spline's constant 5/384 (the not-a-knot ends add a little: the bound is
// taken as 5/384 h^4 times 2).
TEST(CubicTable, SineErrorIsOfFourthOrder) {
  auto f = [](double x) { return std::sin(x); };
  auto df = [](double x) { return std::cos(x); };
  const double end = 6.0;  // a multiple of both spacings
  const Errors coarse = errors(cubicTable(uniform(0.1, end), f), f, df);
  const Errors fine = errors(cubicTable(uniform(0.05, end), f), f, df);
  // The observed orders log2(coarse / fine): 4 and 3 within 0.3.
  EXPECT_NEAR(std::log2(coarse.value / fine.value), 4.0, 0.3);
  EXPECT_NEAR(std::log2(coarse.slope / fine.slope), 3.0, 0.3);
  const double h = 0.05;
  EXPECT_LT(fine.value, 2.0 * 5.0 / 384.0 * std::pow(h, 4));
}

// The slope is continuous at the rows (no kink inside the table), and so is the second
// derivative (its difference quotient from both sides).
TEST(CubicTable, IsSmoothAtItsRows) {
  const Table table = cubicTable({0.0, 0.3, 0.7, 1.0, 1.6, 2.0},
                                 [](double x) { return std::exp(x) * std::cos(3 * x); });
  for (size_t i = 1; i + 1 < table.x.size(); ++i) {
    const double at = table.x[i], d = 1e-6;
    EXPECT_NEAR(table.slope(at - d), table.slope(at + d), 1e-4) << "row " << i;
    const double left = (table.slope(at - d) - table.slope(at - 2 * d)) / d;
    const double right = (table.slope(at + 2 * d) - table.slope(at + d)) / d;
    EXPECT_NEAR(left, right, 1e-3 * std::max(1.0, std::fabs(left))) << "row " << i;
  }
  // Held outside: the value of the ends, slope 0.
  EXPECT_EQ(table.value(-1.0), table.y.front());
  EXPECT_EQ(table.value(5.0), table.y.back());
  EXPECT_EQ(table.slope(5.0), 0.0);
}

// In t, a cubic table switches only at its ends (kinks: it is held constant outside); a linear
// one at every row.
TEST(CubicTable, OnlyItsEndsAreSwitchingPoints) {
  Tables tables(2);
  tables[0].x = uniform(0.5, 3.0);
  tables[0].y.assign(tables[0].x.size(), 1.0);
  tables[1] = tables[0];
  tables[1].makeCubic();
  for (int id : {0, 1}) {
    const Discontinuities found = findDiscontinuities({make(Op::Table, {timeNode()}, id)}, tables);
    EXPECT_EQ(found.times.size(), id == 0 ? tables[0].x.size() : 2u);
    for (const auto& time : found.times)
      EXPECT_FALSE(time.jump);
  }
}

}  // namespace
}  // namespace ergon::expr
