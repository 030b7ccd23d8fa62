// Benchmark: the robot's 20 s run (models/robot-rrp/robot.bgm, 2001 output times) without
// and with ergon-visual coupled off screen, as `ergon run --visual --offscreen` runs it. The
// two are timed in process (simulate(); the peer thread times the visualizer's start-up and
// the 2001 exchanges) and as whole `ergon run` processes (load, build, solve, CSV), which is
// what a user waits for. Needs an X display (xvfb-run). Usage:
// coupled_run_benchmark [REPEAT]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>

#include "ergon/dae/model_build.h"
#include "ergon/sim/simulation.h"
#include "ergon/sim/visual_link.h"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// A peer that times its inner peer's start-up and the exchanges (on the run's peer thread).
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
    const auto t0 = Clock::now();
    const bool ok = inner_->exchange(t, sent, received, error);
    exchangeSeconds += since(t0);
    return ok;
  }
  void end() override {
    const auto t0 = Clock::now();
    inner_->end();
    endSeconds = since(t0);
  }
  double startSeconds = 0.0;     ///< in begin(): spawn, VTK, meshes, handshake
  double exchangeSeconds = 0.0;  ///< in exchange(): each STEP written and its REPLY read
  double endSeconds = 0.0;       ///< in end(): goodbye, the visualizer's exit

 private:
  std::shared_ptr<ergon::sim::Exchange> inner_;
};

// Wall time [s] of a shell command; negative when it failed.
double timeCommand(const std::string& command) {
  const auto t0 = Clock::now();
  const int status = std::system(command.c_str());
  return status == 0 ? since(t0) : -1.0;
}

}  // namespace

int main(int argc, char** argv) {
  const int repeat = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const std::string robot = std::string(ERGON_VISUAL_REPO_DIR) + "/models/robot-rrp/robot.bgm";
  const ergon::dae::BuiltModel model = ergon::dae::buildModel(robot);
  double plain = 1e30, coupled = 1e30, start = 1e30, exchanges = 1e30, ending = 1e30;
  double plainProcess = 1e30, coupledProcess = 1e30;
  for (int r = 0; r < repeat; ++r) {
    // In process, uncoupled.
    auto t0 = Clock::now();
    ergon::sim::SimulationResult a = ergon::sim::simulate(model, ergon::sim::defaultRequest(model));
    plain = std::min(plain, since(t0));
    // In process, coupled off screen.
    ergon::sim::VisualLaunch launch;
    launch.program = ERGON_VISUAL_EXE;
    launch.offscreen = true;
    auto peer = std::make_shared<TimedStart>(ergon::sim::makeVisualExchange(launch));
    ergon::sim::RunRequest request = ergon::sim::defaultRequest(model);
    request.exchanges["visual"] = peer;
    t0 = Clock::now();
    ergon::sim::SimulationResult b = ergon::sim::simulate(model, request);
    const double total = since(t0);
    if (b.table.columns.back() != "pzv" || b.table.rows.size() != 2001 || !std::isfinite(b.table.rows.back().back())) {
      std::fprintf(stderr, "coupled_run_benchmark: the coupled run did not get the visual tip\n");
      return 1;
    }
    coupled = std::min(coupled, total);
    start = std::min(start, peer->startSeconds);
    exchanges = std::min(exchanges, peer->exchangeSeconds);
    ending = std::min(ending, peer->endSeconds);
    // Whole processes, as the user runs them: load, build, solve, CSV (and the visualizer).
    const std::string run = std::string(ERGON_EXE) + " run " + robot + " -q -o /dev/null";
    const double p = timeCommand(run), c = timeCommand(run + " --visual --offscreen");
    if (p < 0 || c < 0) {
      std::fprintf(stderr, "coupled_run_benchmark: ergon run failed\n");
      return 1;
    }
    plainProcess = std::min(plainProcess, p);
    coupledProcess = std::min(coupledProcess, c);
  }
  std::printf("| run | time [s] | ratio to uncoupled |\n|---|---|---|\n");
  std::printf("| `ergon run`, uncoupled (process) | %.4f | 1 |\n", plainProcess);
  std::printf("| `ergon run --visual --offscreen` (process) | %.4f | %.2f |\n", coupledProcess,
              coupledProcess / plainProcess);
  std::printf("| simulate(), uncoupled (in process) | %.4f | 1 |\n", plain);
  std::printf("| simulate(), coupled (in process) | %.4f | %.2f |\n", coupled, coupled / plain);
  std::printf("| of which the visualizer's start-up (peer thread) | %.4f | |\n", start);
  std::printf("| of which the 2001 exchanges (peer thread) | %.4f | |\n", exchanges);
  std::printf("| of which the goodbye and the visualizer's exit (peer thread) | %.4f | |\n", ending);
  return 0;
}
