// Which choices of states a run rates (dae::hasStateChoice): a choice whose dummy derivatives
// are each defined explicitly (a tree of joints, a rotation made from a quaternion) is regular
// at every point and is kept unrated; one whose matrix depends on the configuration (the
// Cartesian pendulum's constraint gradient, a four-bar's loop) is rated. The structural
// answer is checked numerically: at random points (every unknown and derivative drawn at
// random, far from any motion the model makes, and each set to 0 in turn) the kept choice's
// pivoted-QR quality never comes near zero, while the pendulum's vanishes.

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "ergon/dae/index_reduction.h"
#include "ergon/dae/model_build.h"
#include "model_run.h"

namespace ergon::dae::test {
namespace {

using ergon::test::modelPath;

// The smallest and largest quality of the build's choice over `count` random points and, at
// each, the same point with each unknown and each derivative set to 0 in turn (where a pivot
// that depends on the configuration vanishes).
std::pair<double, double> qualityRange(const BuiltModel& model, int count, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> value(-2.0, 2.0);
  const auto n = model.solvedSystem.unknowns.size();
  std::vector<double> y(n), yp(n);
  double lowest = 1e300, highest = 0.0;
  auto rate = [&] {
    const SelectionPoint point = selectionPoint(model.indexReduction, 0.0, y.data(), yp.data());
    const double quality = selectionQuality(model.indexReduction, point);
    lowest = std::min(lowest, quality);
    highest = std::max(highest, quality);
  };
  for (int k = 0; k < count; ++k) {
    for (size_t i = 0; i < n; ++i) {
      y[i] = value(random);
      yp[i] = value(random);
    }
    rate();
    for (size_t i = 0; i < n; ++i)
      for (std::vector<double>* values : {&y, &yp}) {
        const double kept = (*values)[i];
        (*values)[i] = 0.0;
        rate();
        (*values)[i] = kept;
      }
  }
  return {lowest, highest};
}

TEST(StateChoice, ChoicesRegularAtEveryPointAreKeptUnrated) {
  for (const char* file : {"robot-rrp/robot.bgm", "mechanics3d-examples/spherical-pendulum.bgm",
                           "mechanics3d-examples/spherical-loop.bgm"}) {
    const BuiltModel model = buildModel(modelPath(file));
    ASSERT_TRUE(model.indexReduced) << file;
    EXPECT_FALSE(hasStateChoice(model.indexReduction)) << file;
    EXPECT_FALSE(model.beforeIndexReduction) << file << ": nothing made for switching";
    // Triangular with constant pivots: no point makes it singular.
    const auto [lowest, highest] = qualityRange(model, 20, 11);
    std::cout << "[measured] " << file << ": quality over 20 random points and their zeros "
              << lowest << " .. " << highest << "\n";
    EXPECT_GT(lowest, 1e-6) << file;
  }
}

TEST(StateChoice, ChoicesThatDependOnTheConfigurationAreRated) {
  for (const char* file : {"examples/cartesian-pendulum.bgm", "mechanics3d-examples/four-bar.bgm",
                           "mechanics3d-examples/hinge-loop.bgm"}) {
    const BuiltModel model = buildModel(modelPath(file));
    ASSERT_TRUE(model.indexReduced) << file;
    EXPECT_TRUE(hasStateChoice(model.indexReduction)) << file;
    EXPECT_TRUE(model.beforeIndexReduction) << file;
  }
  // The pendulum's choice (a coordinate's derivative from the constraint's gradient (x, y)) is
  // singular where the chosen coordinate vanishes.
  const BuiltModel pendulum = buildModel(modelPath("examples/cartesian-pendulum.bgm"));
  const auto [lowest, highest] = qualityRange(pendulum, 20, 11);
  std::cout << "[measured] cartesian-pendulum.bgm: quality over 20 random points and their zeros "
            << lowest << " .. " << highest << "\n";
  EXPECT_LT(lowest, 1e-12 * highest);
}

}  // namespace
}  // namespace ergon::dae::test
