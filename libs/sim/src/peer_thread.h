#pragma once
// PeerThread: the peer of one IPC block, served on a thread of its own so that the
// integration never waits for it. The run posts each sample's inputs and integrates on; the
// thread connects (Exchange::begin), makes one exchange per posted sample in order (so the
// protocol stays one exchange at a time) and says goodbye (Exchange::end) after the last.
// The run asks for a sample's returns when it makes that sample's row.

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "ergon/dae/flatten.h"
#include "ergon/sim/exchange.h"

namespace ergon::sim {

class PeerThread {
 public:
  /// Starts the thread, which begins with `exchange->begin(block)`. `block` must outlive this.
  PeerThread(const dae::IpcBlock& block, std::shared_ptr<Exchange> exchange);
  /// finish(), then joins the thread.
  ~PeerThread();
  PeerThread(const PeerThread&) = delete;
  PeerThread& operator=(const PeerThread&) = delete;

  const dae::IpcBlock& block() const { return block_; }

  /// Queues the next sample's inputs (samples are numbered 0, 1, 2, ... in the order posted)
  /// at time `t` [s]. A non-empty `fault` (e.g. an input that is not finite) ends the session
  /// at this sample instead, with `fault` in the note. Nothing is queued once the peer failed.
  void post(double t, std::vector<double> inputs, const std::string& fault = "");

  /// Whether begin() has returned; with `wait`, waits until it has.
  bool started(bool wait);
  /// After started(): whether begin() succeeded.
  bool connected();

  /// The returns of sample `k` into `values` (returnNames.size() of them; NaN when the peer
  /// refused to start or failed at or before sample k). False when they are not known yet
  /// and `wait` is false; with `wait`, waits until they are.
  bool returns(std::size_t k, bool wait, double* values);

  /// No more samples: the thread makes the exchanges still queued, says goodbye and ends;
  /// waits for it. Then takeNotes() has all the notes.
  void finish();
  /// The notes for the user (a refusal to start, a failure with its time), once.
  std::vector<std::string> takeNotes();

 private:
  struct Job {
    std::size_t sample;
    double t;  ///< [s]
    std::vector<double> inputs;
    std::string fault;
  };

  // The thread: begin, the exchanges in order, end.
  void serve();
  // Records the failure at `job` and drops the queue (mutex held).
  void failLocked(const Job& job, const std::string& error);

  static constexpr std::size_t kNever = std::numeric_limits<std::size_t>::max();

  const dae::IpcBlock& block_;
  std::shared_ptr<Exchange> exchange_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  std::size_t posted_ = 0;                   ///< samples posted so far
  std::vector<std::vector<double>> answers_; ///< by sample, for the samples answered so far
  std::size_t failedFrom_ = kNever;          ///< samples from here on get NaN
  bool started_ = false;
  bool connected_ = false;
  bool closed_ = false;                      ///< finish() was called: no more posts
  std::vector<std::string> notes_;
  std::thread thread_;
};

}  // namespace ergon::sim
