#include "peer_thread.h"

#include <cmath>
#include <cstdio>

namespace ergon::sim {

PeerThread::PeerThread(const dae::IpcBlock& block, std::shared_ptr<Exchange> exchange)
    : block_(block), exchange_(std::move(exchange)) {
  thread_ = std::thread([this] { serve(); });
}

PeerThread::~PeerThread() {
  finish();
}

void PeerThread::post(double t, std::vector<double> inputs, const std::string& fault) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::size_t sample = posted_++;
    if (closed_ || failedFrom_ != kNever) return;
    queue_.push_back(Job{sample, t, std::move(inputs), fault});
  }
  changed_.notify_all();
}

bool PeerThread::started(bool wait) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (wait) changed_.wait(lock, [this] { return started_; });
  return started_;
}

bool PeerThread::connected() {
  std::lock_guard<std::mutex> lock(mutex_);
  return connected_;
}

bool PeerThread::returns(std::size_t k, bool wait, double* values) {
  std::unique_lock<std::mutex> lock(mutex_);
  // Known: answered, or never to be answered (refused, failed at or before k).
  auto known = [&] { return k < answers_.size() || k >= failedFrom_; };
  if (wait) changed_.wait(lock, known);
  if (!known()) return false;
  for (std::size_t i = 0; i < block_.returnNames.size(); ++i)
    values[i] = k < answers_.size() ? answers_[k][i] : std::nan("");
  return true;
}

void PeerThread::finish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

std::vector<std::string> PeerThread::takeNotes() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::move(notes_);
}

void PeerThread::failLocked(const Job& job, const std::string& error) {
  char at[48];
  std::snprintf(at, sizeof at, "at t = %.6g s", job.t);
  notes_.push_back("ipc block '" + block_.path + "' " + at + ": " + error +
                   "; the run goes on and its outputs are empty from then on");
  failedFrom_ = job.sample;
  queue_.clear();
}

void PeerThread::serve() {
  // Connect. A peer that refuses is ended at once; every sample's returns are then NaN.
  std::string error;
  const bool ok = exchange_->begin(block_, error);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    started_ = true;
    connected_ = ok;
    if (!ok) {
      notes_.push_back("ipc block '" + block_.path + "': " + error +
                       "; the run goes on without it");
      failedFrom_ = 0;
      queue_.clear();
    }
  }
  changed_.notify_all();

  // The exchanges, one at a time in the order posted, until the queue is closed and empty
  // or the peer fails. An exchange that answers with an error (a bad reply: the session goes
  // on, docs/protocol.md section 6) gives NaN for its sample; the first is noted with its
  // time, the others counted.
  std::size_t badAnswers = 0;
  double firstBad = 0.0;  // [s]
  while (ok) {
    Job job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [this] { return !queue_.empty() || closed_; });
      if (queue_.empty()) break;
      job = std::move(queue_.front());
      queue_.pop_front();
    }
    std::vector<double> received;
    error = job.fault;
    bool answered = error.empty() && exchange_->exchange(job.t, job.inputs, received, error);
    if (answered && received.size() != block_.returnNames.size()) {
      error = "the peer sent " + std::to_string(received.size()) + " values for " +
              std::to_string(block_.returnNames.size()) + " returns";
      answered = false;
    }
    if (!answered && error.empty()) error = "the exchange failed";
    if (answered && !error.empty() && badAnswers++ == 0) {
      firstBad = job.t;
      std::lock_guard<std::mutex> lock(mutex_);
      char at[48];
      std::snprintf(at, sizeof at, "at t = %.6g s", job.t);
      notes_.push_back("ipc block '" + block_.path + "' " + at + ": " + error +
                       "; that sample's outputs are empty and the session goes on");
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (answered) {
        answers_.push_back(std::move(received));
      } else {
        failLocked(job, error);
      }
    }
    changed_.notify_all();
    if (!answered) break;
  }
  if (badAnswers > 1) {
    char from[48];
    std::snprintf(from, sizeof from, "from t = %.6g s", firstBad);
    std::lock_guard<std::mutex> lock(mutex_);
    notes_.push_back("ipc block '" + block_.path + "': " + std::to_string(badAnswers) +
                     " samples " + from + " got no valid answer (their outputs are empty)");
  }
  exchange_->end();
}

}  // namespace ergon::sim
