#pragma once
// The bouncing ball of docs/file-format.md ("A bouncing ball"), shared by the event tests: an
// I (m = 0.5 kg) under gravity (g = 9.81 m/s^2), its height an integrator of its velocity
// from 1 m, and the model event "height < 0" that reinitialises its momentum to -e_r p
// (e_r = 0.8). Outputs x (height [m]) and v (velocity [m/s]); `run` is the model's run block.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "model_run.h"

namespace ergon::sim::test_models {

constexpr double kBallGravity = 9.81, kBallDrop = 1.0, kBallRestitution = 0.8;

inline std::string bouncingBall(const std::string& run) {
  return R"m({
  "format": "ergon-bgm", "version": 1, "name": "bouncing-ball",
  "parameters": [{"name": "m", "value": 0.5}, {"name": "g", "value": 9.81},
                 {"name": "e_r", "value": 0.8}],
  "elements": [
    {"id": "gravity", "kind": "Se", "e": "-m*g", "position": [0.0, 0.0]},
    {"id": "ball", "kind": "I", "I": "m", "position": [1.0, 0.0]},
    {"id": "height", "kind": "integrator", "x0": 1.0, "position": [2.0, 0.0]}],
  "bonds": [{"from": "gravity", "to": "ball"}],
  "signals": [{"from": "ball.f", "to": "height"}],
  "outputs": [{"name": "x", "expr": "height"}, {"name": "v", "expr": "ball.f"}],
  "events": [{"when": "height < 0", "reinit": [{"state": "ball.p", "value": "-e_r*ball.p"}]}],
  "run": )m" +
         run + "}";
}

/// t_rest = t1 (1 + e) / (1 - e), t1 = sqrt(2 h0 / g): where the bounces (flights of a
/// geometric series) accumulate [s].
inline double ballRestTime() {
  return std::sqrt(2.0 * kBallDrop / kBallGravity) * (1.0 + kBallRestitution) /
         (1.0 - kBallRestitution);
}

/// Checks that `run` stopped with a failure naming the ball's condition and the time its
/// events accumulate toward, within 1e-6 s of ballRestTime().
inline void expectStoppedAtTheZenoPoint(const test::ModelRun& run) {
  ASSERT_EQ(run.result.run.status, solver::RunStatus::Failed);
  const std::string& message = run.result.run.message;
  const std::string limit = "the events of the condition \"height < 0\" accumulate toward t = ";
  const std::size_t at = message.find(limit);
  ASSERT_NE(at, std::string::npos) << message;
  EXPECT_NEAR(std::stod(message.substr(at + limit.size())), ballRestTime(), 1e-6) << message;
  EXPECT_NE(message.find("Zeno point"), std::string::npos) << message;
}

}  // namespace ergon::sim::test_models
