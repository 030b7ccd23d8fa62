// The table block's "interpolation" (libs/dae/src/flatten.cpp's table reader): "linear" by
// default, "cubic" the not-a-knot spline through the rows, anything else refused naming the
// element and the value. Checked against the function the rows were sampled from.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ergon/base/error.h"
#include "test_models.h"

namespace ergon::dae::test {
namespace {

// A table block of t with the rows of x^3 at x = 0, 1, 2, 3, 4 and the given extra property.
std::string cubeTable(const std::string& interpolation) {
  return R"("elements": [{"id": "tb", "kind": "table", "position": [0.0, 0.0],
     "data": [[0.0, 0.0], [1.0, 1.0], [2.0, 8.0], [3.0, 27.0], [4.0, 64.0]])" +
         interpolation + "}]";
}

TEST(TableInterpolation, LinearByDefaultCubicWhenAsked) {
  const FlatModel linear = flattenModel(cubeTable(""));
  ASSERT_EQ(linear.system.tables.size(), 1u);
  EXPECT_EQ(linear.system.tables[0].interpolation, expr::Interpolation::Linear);
  EXPECT_DOUBLE_EQ(linear.system.tables[0].value(2.5), (8.0 + 27.0) / 2.0);  // the chord
  const FlatModel said = flattenModel(cubeTable(R"(, "interpolation": "linear")"));
  EXPECT_EQ(said.system.tables[0].interpolation, expr::Interpolation::Linear);
  const FlatModel cubic = flattenModel(cubeTable(R"(, "interpolation": "cubic")"));
  ASSERT_EQ(cubic.system.tables.size(), 1u);
  const expr::Table& table = cubic.system.tables[0];
  EXPECT_EQ(table.interpolation, expr::Interpolation::Cubic);
  // The spline through samples of a cubic is that cubic: 2.5^3 and its slope 3 * 2.5^2.
  EXPECT_NEAR(table.value(2.5), 15.625, 1e-12);
  EXPECT_NEAR(table.slope(0.5), 0.75, 1e-12);
}

TEST(TableInterpolation, AnotherValueIsRefusedNamingTheElement) {
  try {
    flattenModel(cubeTable(R"(, "interpolation": "spline")"));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("tb"), std::string::npos) << message;
    EXPECT_NE(message.find(R"("interpolation" must be "linear" or "cubic", not "spline")"),
              std::string::npos)
        << message;
  }
}

}  // namespace
}  // namespace ergon::dae::test
