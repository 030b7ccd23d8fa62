// The power view of a coupled run computed in process (apps/ergon-visual/power_meter.h): the
// efforts and rates found by name among HELLO's values, effort x rate against the product
// written here, the difference quotient of the joint values against its closed form for a
// quadratic motion, the largest |power| so far and the colour bar's range, the refusal of a
// name HELLO lacks; and the command line's --power, --power-rates and --power-range.

#include "power_meter.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "command_line.h"
#include "ergon/base/error.h"

namespace ergon::visual {
namespace {

const std::vector<std::string> kHello = {"theta1", "tau1", "theta2", "w2", "w1", "tau2"};

TEST(PowerMeter, EffortTimesTheRateTheSimulationSends) {
  PowerMeter meter({"tau1", "tau2"}, {"w1", "w2"});
  EXPECT_TRUE(meter.carries("tau2"));
  EXPECT_TRUE(meter.carries("w1"));
  EXPECT_FALSE(meter.carries("theta1"));
  ASSERT_EQ(meter.bind(kHello), "");
  EXPECT_TRUE(meter.exactRates());
  // theta1, tau1, theta2, w2, w1, tau2: joint 1 delivers 2 x 3, joint 2 absorbs -4 x 0.5.
  meter.step(0.0, {0.1, 2.0, 0.2, 0.5, 3.0, -4.0}, {0.1, 0.2});
  ASSERT_EQ(meter.watts().size(), 2u);
  EXPECT_DOUBLE_EQ(meter.watts()[0], 6.0);
  EXPECT_DOUBLE_EQ(meter.watts()[1], -2.0);
  EXPECT_DOUBLE_EQ(meter.largest(), 6.0);
  // The largest |power| so far stays when the power falls; the range follows it unless fixed.
  meter.step(0.01, {0.1, 1.0, 0.2, 0.5, 1.0, 1.0}, {0.1, 0.2});
  EXPECT_DOUBLE_EQ(meter.watts()[0], 1.0);
  EXPECT_DOUBLE_EQ(meter.watts()[1], 0.5);
  EXPECT_DOUBLE_EQ(meter.largest(), 6.0);
  EXPECT_DOUBLE_EQ(meter.scale(0.0), 6.0);
  EXPECT_DOUBLE_EQ(meter.scale(2.5), 2.5);
  meter.step(0.02, {0.1, -10.0, 0.2, 0.0, 1.0, 7.0}, {0.1, 0.2});
  EXPECT_DOUBLE_EQ(meter.largest(), 10.0);
  EXPECT_EQ(powerText(meter, 3), "tau1 -10 W, tau2 0 W");
  // A new session starts from nothing: 1 W until power flows.
  ASSERT_EQ(meter.bind(kHello), "");
  EXPECT_DOUBLE_EQ(meter.largest(), 0.0);
  EXPECT_DOUBLE_EQ(meter.scale(0.0), 1.0);
}

TEST(PowerMeter, WithoutRatesTheBackwardDifferenceQuotientOfTheJointValues) {
  // q1 = a t^2, q2 = b t: (q(t) - q(t - h)) / h = a (2 t - h) and b exactly.
  const double a = 0.7, b = -0.3, effort1 = 2.0, effort2 = 5.0;
  PowerMeter meter({"tau1", "tau2"}, {});
  ASSERT_EQ(meter.bind(kHello), "");
  EXPECT_FALSE(meter.exactRates());
  const auto stepAt = [&](double t) {
    meter.step(t, {a * t * t, effort1, b * t, 0.0, 0.0, effort2}, {a * t * t, b * t});
  };
  // The first step has no rate: no power.
  stepAt(1.0);
  EXPECT_EQ(meter.watts(), (std::vector<double>{0.0, 0.0}));
  double last = 1.0;
  for (double t : {1.25, 1.5, 2.0, 3.0}) {
    stepAt(t);
    const double h = t - last;
    EXPECT_NEAR(meter.watts()[0], effort1 * a * (2.0 * t - h), 1e-12) << t;
    EXPECT_NEAR(meter.watts()[1], effort2 * b, 1e-12) << t;
    last = t;
  }
  // A step at the same time keeps the last power (no division by zero).
  const std::vector<double> before = meter.watts();
  meter.step(3.0, {100.0, effort1, 100.0, 0.0, 0.0, effort2}, {100.0, 100.0});
  EXPECT_EQ(meter.watts(), before);
}

TEST(PowerMeter, ANameHelloLacksIsNamedWithWhatHelloHas) {
  PowerMeter efforts({"tau1", "tau9"}, {});
  const std::string e = efforts.bind(kHello);
  EXPECT_EQ(e,
            "--power: the simulation sends no value 'tau9' (its HELLO names theta1, tau1, "
            "theta2, w2, w1, tau2)");
  PowerMeter rates({"tau1", "tau2"}, {"w1", "v3"});
  EXPECT_NE(rates.bind(kHello).find("--power-rates: the simulation sends no value 'v3'"),
            std::string::npos);
  PowerMeter none({"tau1"}, {});
  EXPECT_EQ(none.bind({}), "--power: the simulation sends no value 'tau1' (its HELLO names none)");
}

TEST(PowerMeter, CommandLine) {
  const Options o = parseCommandLine({"a.visual", "--pipe", "d", "--power", "tau1,tau2",
                                      "--power-rates", "w1,w2", "--power-range", "0.5"});
  EXPECT_EQ(o.power, (std::vector<std::string>{"tau1", "tau2"}));
  EXPECT_EQ(o.powerRates, (std::vector<std::string>{"w1", "w2"}));
  EXPECT_DOUBLE_EQ(o.powerRange, 0.5);
  EXPECT_NO_THROW(parseCommandLine({"a.visual", "--pipe", "d", "--power", "tau1,tau2"}));
  EXPECT_NO_THROW(
      parseCommandLine({"a.visual", "--replay", "r.csv", "--power", "t1", "--power-range", "2"}));
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"a.visual", "--power", "tau1,tau2"},
           {"a.visual", "--pipe", "d", "--power-rates", "w1,w2"},
           {"a.visual", "--replay", "r.csv", "--power", "tau1,tau2", "--power-rates", "w1,w2"},
           {"a.visual", "--pipe", "d", "--power", "tau1,tau2", "--power-rates", "w1"},
           {"a.visual", "--pipe", "d", "--power", "tau1", "--power-range", "0"},
           {"a.visual", "--pipe", "d", "--power", "tau1", "--power-range", "-1"},
           {"a.visual", "--pipe", "d", "--power-range", "1"}})
    EXPECT_THROW(parseCommandLine(args), InputError) << ::testing::PrintToString(args);
}

}  // namespace
}  // namespace ergon::visual
