// Invalid options throw ergon::InputError naming the option.

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "ergon/base/error.h"
#include "ergon/solver/ida_solver.h"
#include "test_systems.h"

namespace ergon::solver::test {
namespace {

// Runs the decay problem with modified options / inputs and returns the InputError text.
std::string inputErrorOf(const std::function<void(SolverOptions&)>& change,
                         std::vector<double> y0 = {1.0}, std::vector<double> yp0 = {-1.0}) {
  const LambdaSystem system = decaySystem(1.0);
  SolverOptions options;
  change(options);
  try {
    integrate(system, y0, yp0, options, [](double, const double*, const double*) {});
  } catch (const InputError& error) {
    return error.what();
  }
  return "no InputError";
}

TEST(Options, InvalidOptionsThrowInputError) {
  EXPECT_NE(inputErrorOf([](SolverOptions& o) { o.outputStep = 0.0; }).find("outputStep"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([](SolverOptions& o) { o.outputStep = -0.1; }).find("outputStep = -0.1"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([](SolverOptions& o) { o.tEnd = -1.0; }).find("tEnd = -1"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([](SolverOptions& o) { o.rtol = -1e-6; }).find("rtol"), std::string::npos);
  EXPECT_NE(inputErrorOf([](SolverOptions& o) { o.atol = -1.0; }).find("atol = -1"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([](SolverOptions& o) {
              o.atolPerVariable = {1e-8, 1e-8};
            }).find("atolPerVariable"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([](SolverOptions& o) { o.maxSteps = 0; }).find("maxSteps = 0"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([](SolverOptions&) {}, {1.0, 2.0}).find("y0"), std::string::npos);
  EXPECT_NE(inputErrorOf([](SolverOptions&) {}, {1.0}, {}).find("yp0"), std::string::npos);
}

TEST(Options, ValidOptionsDoNotThrow) {
  EXPECT_EQ(inputErrorOf([](SolverOptions& o) { o.atolPerVariable = {1e-8}; }), "no InputError");
  EXPECT_EQ(inputErrorOf([](SolverOptions& o) { o.rtol = 0.0; }), "no InputError");
}

}  // namespace
}  // namespace ergon::solver::test
