#pragma once
// Pacing of a coupled run: a peer (Exchange) wrapped so that the exchange at output time t
// happens no earlier than wall time w0 + (t - t0) / speed, where t0 is the model time of the
// first exchange and w0 the wall time of its answer (moved on by the lateness of an answer that
// came more than kStall after its time: a stalled peer is not hurried afterwards). The run's rows
// are made as the peer's answers come (PeerThread), so the whole run then takes its model time
// divided by `speed` to watch; the integration itself is not slowed and runs ahead. Header-only.

#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "ergon/sim/exchange.h"

namespace ergon::sim {

/// The range of a pacing speed [model seconds per wall second]; 0 means "as fast as possible".
constexpr double kMinSpeed = 0.1;
constexpr double kMaxSpeed = 10.0;

/// `inner`, with each exchange held back until its output time is due at `speed` model
/// seconds per wall second (1: real time). begin() and end() are passed on unchanged; the clock
/// starts at the first exchange's answer, so the peer's start-up (and its first frame) is not
/// counted.
class PacedExchange : public Exchange {
 public:
  using Clock = std::chrono::steady_clock;

  /// `speed` must be positive (kMinSpeed..kMaxSpeed for the front ends).
  PacedExchange(std::shared_ptr<Exchange> inner, double speed)
      : inner_(std::move(inner)), speed_(speed) {}

  bool begin(const dae::IpcBlock& block, std::string& error) override {
    started_ = false;
    return inner_->begin(block, error);
  }

  bool exchange(double t, const std::vector<double>& sent, std::vector<double>& received,
                std::string& error) override {
    // The first answer sets the clock (a peer's first frame may take long: its meshes are
    // read then, and what it shows starts from there); each later exchange waits until its
    // time is due.
    if (!started_) {
      const bool answered = inner_->exchange(t, sent, received, error);
      started_ = true;
      t0_ = t;
      w0_ = Clock::now();
      return answered;
    }
    const std::chrono::duration<double> sinceStart((t - t0_) / speed_);  // [s] of wall time
    const Clock::time_point due = w0_ + std::chrono::duration_cast<Clock::duration>(sinceStart);
    std::this_thread::sleep_until(due);
    const bool answered = inner_->exchange(t, sent, received, error);
    // An answer later than kStall (the peer stalled: a first render, a slow frame) moves the
    // clock to it, so that what follows is paced from there instead of hurried to catch up.
    const Clock::duration late = Clock::now() - due;
    if (late > std::chrono::duration_cast<Clock::duration>(kStall)) w0_ += late;
    return answered;
  }

  void end() override { inner_->end(); }

  /// [s] of wall time: an answer later than this after its due time moves the clock; a
  /// shorter lateness is caught up by the exchanges after it.
  static constexpr std::chrono::duration<double> kStall{0.25};

  /// [model s / wall s] the speed it paces at.
  double speed() const { return speed_; }

 private:
  std::shared_ptr<Exchange> inner_;
  double speed_;          ///< [model s / wall s], > 0
  bool started_ = false;  ///< the first exchange has set t0_ and w0_
  double t0_ = 0.0;       ///< [s] model time of the first exchange
  Clock::time_point w0_;  ///< wall time of the first exchange's answer
};

/// `inner` paced at `speed` (> 0), or `inner` itself when `speed` is 0 (as fast as possible).
inline std::shared_ptr<Exchange> pacedExchange(std::shared_ptr<Exchange> inner, double speed) {
  if (speed <= 0.0) return inner;
  return std::make_shared<PacedExchange>(std::move(inner), speed);
}

}  // namespace ergon::sim
