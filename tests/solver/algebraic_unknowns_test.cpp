// The algebraic unknowns as functions of the states (libs/solver/src/algebraic_unknowns.h):
// the tolerances the states induce in them, and samples put back onto F = 0, on the index-1
// system x' = -x + z, 0 = z - 2x, where z = 2x and x' = x exactly.

#include "algebraic_unknowns.h"

#include <gtest/gtest.h>

#include <vector>

#include "test_systems.h"

namespace ergon::solver::test {
namespace {

TEST(StateInducedTolerances, AreTheStatesToleranceTimesTheSensitivity) {
  const LambdaSystem system = index1System();
  const double rtol = 1e-6, atol = 1e-9;
  const std::vector<double> tolerances =
      stateInducedTolerances(system, 0.0, {3.0, 6.0}, {3.0, 0.0}, rtol, atol);
  ASSERT_EQ(tolerances.size(), 2u);
  // x keeps atol; dz/dx = 2, so z's is 2 (rtol |x| + atol).
  EXPECT_DOUBLE_EQ(tolerances[0], atol);
  EXPECT_NEAR(tolerances[1], 2.0 * (rtol * 3.0 + atol), 1e-22);
}

TEST(StateInducedTolerances, AtAStateOfZeroComeFromItsAbsoluteTolerance) {
  // At x = 0 only x's atol is left: z's tolerance is 2 atol.
  const LambdaSystem system = index1System();
  const std::vector<double> tolerances =
      stateInducedTolerances(system, 0.0, {0.0, 0.0}, {0.0, 0.0}, 1e-12, 1e-9);
  ASSERT_EQ(tolerances.size(), 2u);
  EXPECT_NEAR(tolerances[1], 2e-9, 1e-24);
}

TEST(StateInducedTolerances, EmptyWithoutAlgebraicUnknowns) {
  EXPECT_TRUE(stateInducedTolerances(decaySystem(2.0), 0.0, {1.0}, {-2.0}, 1e-6, 1e-9).empty());
}

TEST(ConsistentSample, SolvesTheAlgebraicUnknownsAndRatesFromTheStates) {
  const LambdaSystem system = index1System();
  ConsistentSample sample(system);
  // An interpolated sample off the equations: z and x' a little wrong, x as interpolated.
  std::vector<double> y = {3.0, 5.9}, yp = {2.9, 0.4};
  sample.correct(0.5, y, yp);
  EXPECT_EQ(y[0], 3.0);            // the state is kept
  EXPECT_NEAR(y[1], 6.0, 1e-15);   // z = 2x
  EXPECT_NEAR(yp[0], 3.0, 1e-15);  // x' = -x + z
  EXPECT_EQ(yp[1], 0.4);           // an algebraic unknown's y' is not solved for
}

}  // namespace
}  // namespace ergon::solver::test
