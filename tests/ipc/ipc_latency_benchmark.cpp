// Round-trip latency of one lockstep exchange (STEP out, REPLY back) between a simulation and
// a visualizer endpoint, in two threads and in two processes. Prints median, p99 and max.
// Not a test: timings are never asserted.
//
//   ipc_latency_benchmark [--count N] [--joints n] [--returns m]

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "ergon/ipc/simulation_endpoint.h"
#include "ergon/ipc/visual_endpoint.h"

namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using ergon::ipc::SimulationEndpoint;
using ergon::ipc::Status;
using ergon::ipc::VisualEndpoint;
using ergon::ipc::VisualEvent;
using ergon::ipc::VisualEventKind;

// The visualizer: answers every STEP with m values derived from the joints; 0 after BYE.
int serve(const std::string& dir, std::size_t m) {
  VisualEndpoint vis;
  if (!vis.connect(dir, 10s).ok()) return 1;
  std::vector<double> out(m);
  for (;;) {
    VisualEvent e = vis.receive(10s);
    if (e.kind == VisualEventKind::Handshake) {
      vis.accept();
    } else if (e.kind == VisualEventKind::Step) {
      for (std::size_t i = 0; i < m; ++i)
        out[i] = std::sin(e.values[i % e.values.size()]) * 0.5;
      vis.reply(e.seq, e.t, out);
    } else {
      return e.kind == VisualEventKind::Goodbye ? 0 : 2;
    }
  }
}

// Runs `count` exchanges (after a warm-up) and prints the latency statistics.
bool measure(const char* label, SimulationEndpoint& sim, int count, std::size_t n, std::size_t m) {
  // Handshake with n joints and m returned values.
  std::vector<std::string> joints, returns;
  for (std::size_t i = 0; i < n; ++i)
    joints.push_back("q" + std::to_string(i + 1));
  for (std::size_t i = 0; i < m; ++i)
    returns.push_back(i < 3 ? std::string(1, "xyz"[i]) : "r" + std::to_string(i));
  Status s = sim.open(10s);
  if (s.ok()) s = sim.handshake(joints, returns, 10s);
  if (!s.ok()) {
    std::fprintf(stderr, "%s: %s\n", label, s.message().c_str());
    return false;
  }

  // Exchanges with realistic values (full-precision doubles), timed one by one.
  std::vector<double> q(n), reply;
  std::vector<double> us;
  us.reserve(static_cast<std::size_t>(count));
  int warmup = std::min(count / 10 + 10, 1000);
  for (int k = 0; k < warmup + count; ++k) {
    double t = 1e-3 * k;
    for (std::size_t i = 0; i < n; ++i)
      q[i] = std::sin(t * static_cast<double>(i + 1)) + 1.0 / 3.0;
    auto start = Clock::now();
    s = sim.exchange(t, q, reply, 5s);
    auto stop = Clock::now();
    if (!s.ok()) {
      std::fprintf(stderr, "%s: %s\n", label, s.message().c_str());
      return false;
    }
    if (k >= warmup) us.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
  }
  sim.goodbye(5s);

  // Median, p99, max, mean.
  std::sort(us.begin(), us.end());
  auto at = [&](double p) {
    return us[std::min(us.size() - 1,
                       static_cast<std::size_t>(p * static_cast<double>(us.size())))];
  };
  double mean = 0;
  for (double v : us)
    mean += v;
  mean /= static_cast<double>(us.size());
  std::printf(
      "%-10s n=%zu m=%zu exchanges=%d  median %.1f us  p99 %.1f us  max %.1f us  mean %.1f us"
      "  (%.0f exchanges/s)\n",
      label, n, m, count, at(0.5), at(0.99), us.back(), mean, 1e6 / mean);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  // Options.
  int count = 20000;
  std::size_t n = 6, m = 3;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--count"))
      count = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--joints"))
      n = static_cast<std::size_t>(std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--returns"))
      m = static_cast<std::size_t>(std::atoi(argv[i + 1]));
    else {
      std::fprintf(stderr, "usage: %s [--count N] [--joints n] [--returns m]\n", argv[0]);
      return 2;
    }
  }
  if (count < 1 || n < 1 || m < 1) return 2;
  bool ok = true;

  // Two threads of one process.
  {
    SimulationEndpoint sim;
    std::thread visual([&] { serve(sim.directory(), m); });
    ok = measure("threads", sim, count, n, m) && ok;
    visual.join();
  }

  // Two processes (fork).
  {
    SimulationEndpoint sim;
    std::string dir = sim.directory();
    pid_t child = fork();
    if (child == 0) _exit(serve(dir, m));
    ok = measure("processes", sim, count, n, m) && ok;
    int status = 0;
    waitpid(child, &status, 0);
    ok = ok && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  }
  return ok ? 0 : 1;
}
