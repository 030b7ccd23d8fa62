// Benchmark: the robot's 20 s run (models/robot-rrp/robot.bgm, 2001 output times) without
// and with ergon-visual coupled off screen, as `ergon run --visual --offscreen` runs it. The
// coupled time is split into the visualizer's start-up (spawn, VTK, meshes, handshake) and
// the run with its 2001 exchanges. Needs an X display (xvfb-run). Usage:
// coupled_run_benchmark [REPEAT]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "ergon/dae/model_build.h"
#include "ergon/sim/simulation.h"
#include "ergon/sim/visual_link.h"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// A peer that times its inner peer's start-up and the time the run spends sending to it and
// waiting for its answers.
class TimedStart : public ergon::sim::Exchange {
 public:
  explicit TimedStart(std::shared_ptr<ergon::sim::Exchange> inner) : inner_(std::move(inner)) {}
  bool begin(const ergon::dae::IpcBlock& block, std::string& error) override {
    const auto t0 = Clock::now();
    const bool ok = inner_->begin(block, error);
    startSeconds = since(t0);
    return ok;
  }
  bool exchange(double t, const std::vector<double>& sent, std::vector<double>& received,
                std::string& error) override {
    return inner_->exchange(t, sent, received, error);
  }
  bool post(double t, const std::vector<double>& sent, std::string& error) override {
    const auto t0 = Clock::now();
    const bool ok = inner_->post(t, sent, error);
    postSeconds += since(t0);
    return ok;
  }
  bool collect(std::vector<double>& received, std::string& error) override {
    const auto t0 = Clock::now();
    const bool ok = inner_->collect(received, error);
    collectSeconds += since(t0);
    return ok;
  }
  void end() override { inner_->end(); }
  double startSeconds = 0.0;
  double postSeconds = 0.0;     ///< in post(): writing the STEPs
  double collectSeconds = 0.0;  ///< in collect(): waiting for and reading the REPLYs

 private:
  std::shared_ptr<ergon::sim::Exchange> inner_;
};

}  // namespace

int main(int argc, char** argv) {
  const int repeat = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const ergon::dae::BuiltModel model =
      ergon::dae::buildModel(std::string(ERGON_VISUAL_REPO_DIR) + "/models/robot-rrp/robot.bgm");
  double plain = 1e30, coupled = 1e30, start = 1e30, exchanges = 1e30, posting = 1e30, waiting = 1e30;
  for (int r = 0; r < repeat; ++r) {
    // Uncoupled.
    auto t0 = Clock::now();
    ergon::sim::SimulationResult a = ergon::sim::simulate(model, ergon::sim::defaultRequest(model));
    plain = std::min(plain, since(t0));
    // Coupled off screen.
    ergon::sim::VisualLaunch launch;
    launch.program = ERGON_VISUAL_EXE;
    launch.offscreen = true;
    auto peer = std::make_shared<TimedStart>(ergon::sim::makeVisualExchange(launch));
    ergon::sim::RunRequest request = ergon::sim::defaultRequest(model);
    request.exchanges["visual"] = peer;
    t0 = Clock::now();
    ergon::sim::SimulationResult b = ergon::sim::simulate(model, request);
    const double total = since(t0);
    if (b.table.columns.back() != "pzv" || b.table.rows.size() != 2001) {
      std::fprintf(stderr, "coupled_run_benchmark: the coupled run did not get the visual tip\n");
      return 1;
    }
    coupled = std::min(coupled, total);
    start = std::min(start, peer->startSeconds);
    exchanges = std::min(exchanges, total - peer->startSeconds);
    posting = std::min(posting, peer->postSeconds);
    waiting = std::min(waiting, peer->collectSeconds);
  }
  std::printf("| run | time [s] | ratio to uncoupled |\n|---|---|---|\n");
  std::printf("| uncoupled | %.4f | 1 |\n", plain);
  std::printf("| coupled, whole (start-up + run) | %.4f | %.2f |\n", coupled, coupled / plain);
  std::printf("| coupled, visualizer start-up | %.4f | |\n", start);
  std::printf("| coupled, run with 2001 exchanges | %.4f | %.2f |\n", exchanges, exchanges / plain);
  std::printf("| of which sending the STEPs | %.4f | |\n", posting);
  std::printf("| of which waiting for the REPLYs | %.4f | |\n", waiting);
  return 0;
}
