#include "ergon/sweep/thread_sweep.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <future>
#include <mutex>
#include <thread>

namespace ergon::sweep {

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

ProgressCounter::ProgressCounter(int total, int skipped, int skippedFailed)
    : skipped_(skipped), start_(now()) {
  progress_.total = total;
  progress_.done = skipped;
  progress_.failed = skippedFailed;
}

SweepProgress ProgressCounter::add(bool failed) {
  ++progress_.done;
  if (failed) ++progress_.failed;
  return state();
}

SweepProgress ProgressCounter::state() const {
  SweepProgress p = progress_;
  p.elapsed = now() - start_;
  const int made = p.done - skipped_;
  if (made > 0) p.remaining = p.elapsed / made * (p.total - p.done);
  return p;
}

std::string progressText(const SweepProgress& p) {
  std::string text = std::to_string(p.done) + "/" + std::to_string(p.total) + " runs, " +
                     std::to_string(p.failed) + " failed";
  if (p.remaining >= 0 && p.done < p.total) {
    char left[64];
    std::snprintf(left, sizeof left, ", about %.0f s left", std::ceil(p.remaining));
    text += left;
  }
  return text;
}

bool rowFailed(const Sweep& sweep, int index, const std::string& row) {
  const std::string prefix = sweep.rowPrefix(index);
  return row.compare(prefix.size(), 3, "ok,") != 0;
}

int failedCount(const Sweep& sweep, const std::vector<std::string>& rows) {
  int failed = 0;
  for (size_t i = 0; i < rows.size(); ++i)
    if (rowFailed(sweep, static_cast<int>(i), rows[i])) ++failed;
  return failed;
}

std::string summaryText(const Sweep& sweep, const std::vector<std::string>& rows) {
  std::string text = sweep.summaryHeader();
  for (const auto& r : rows)
    text += r;
  return text;
}

SweepStart sweepStart(const Sweep& sweep, const SweepOutput& out, bool resume) {
  SweepStart start;
  const int total = sweep.runCount();
  start.rows.resize(static_cast<size_t>(total));
  for (int i = 0; i < total; ++i) {
    std::optional<std::string> row = resume ? out.completedRow(sweep, i) : std::nullopt;
    if (!row) {
      start.todo.push_back(i);
      continue;
    }
    ++start.skipped;
    if (rowFailed(sweep, i, *row)) ++start.skippedFailed;
    start.rows[static_cast<size_t>(i)] = std::move(*row);
  }
  return start;
}

namespace {

// The runs still to do, taken by the threads as they come free, each written as it ends; the
// first error that is not a run's own (a file that cannot be written) stops them all.
class RunQueue {
 public:
  RunQueue(const Sweep& sweep, const SweepOutput& out, SweepStart& start, ProgressCounter& counter,
           const std::function<void(const SweepProgress&)>& progress, std::vector<int> todo)
      : sweep_(sweep),
        out_(out),
        start_(start),
        counter_(counter),
        progress_(progress),
        todo_(std::move(todo)) {}

  // Writes a run's files and counts it.
  void finish(const RunRecord& record) {
    try {
      std::string row = sweep_.summaryRow(record);
      out_.write(record, row);
      std::lock_guard<std::mutex> guard(lock_);
      const SweepProgress p = counter_.add(record.status != "ok");
      start_.rows[static_cast<size_t>(record.index)] = std::move(row);
      if (progress_) progress_(p);
    } catch (...) {
      stop();
    }
  }

  // Takes the next run until none is left or the sweep stopped.
  void work() {
    for (;;) {
      const size_t k = next_.fetch_add(1);
      if (k >= todo_.size()) return;
      RunRecord record;
      try {
        record = sweep_.run(todo_[k]);
      } catch (...) {
        stop();
        return;
      }
      finish(record);
    }
  }

  // The error that stopped the sweep, thrown here.
  void rethrow() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  void stop() {
    std::lock_guard<std::mutex> guard(lock_);
    if (!error_) error_ = std::current_exception();
    next_ = todo_.size();
  }

  const Sweep& sweep_;
  const SweepOutput& out_;
  SweepStart& start_;
  ProgressCounter& counter_;
  const std::function<void(const SweepProgress&)>& progress_;
  const std::vector<int> todo_;
  std::atomic<size_t> next_{0};
  std::mutex lock_;
  std::exception_ptr error_;
};

}  // namespace

std::vector<std::string> runOnThreads(const Sweep& sweep, const SweepOutput& out, int jobs,
                                      bool resume,
                                      const std::function<void(const SweepProgress&)>& progress) {
  SweepStart start = sweepStart(sweep, out, resume);
  ProgressCounter counter(sweep.runCount(), start.skipped, start.skippedFailed);
  if (progress) progress(counter.state());
  RunQueue queue(sweep, out, start, counter, progress, start.todo);
  const int threads = std::max(1, std::min<int>(jobs, static_cast<int>(start.todo.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t)
    pool.emplace_back([&] { queue.work(); });
  queue.work();
  for (auto& t : pool)
    t.join();
  queue.rethrow();
  out.finish(sweep, start.rows);
  return std::move(start.rows);
}

HeadStart headStartRuns(const SweepSetup& setup, int jobs) {
  HeadStart head;
  const std::vector<std::vector<double>>& runs = setup.plan.values;
  const int count = std::min(jobs - 1, static_cast<int>(runs.size()) - 1);
  if (count <= 0) return head;
  const int farthest = farthestRun(runs, baseValues(runs), [](size_t) { return true; });
  head.runs.push_back(farthest);
  if (triesSharedBuild(setup)) head.probe = farthest;
  for (int i = 0; static_cast<int>(head.runs.size()) < count; ++i)
    if (i != farthest) head.runs.push_back(i);
  return head;
}

ThreadSweep sweepOnThreads(SweepSetup setup, int jobs, bool resume,
                           const std::function<std::unique_ptr<SweepOutput>(const Sweep&)>& open,
                           const std::function<void(const SweepProgress&)>& progress) {
  ThreadSweep result;
  HeadStart head = resume ? HeadStart() : headStartRuns(setup, jobs);
  if (head.runs.empty()) {
    result.sweep = std::make_unique<Sweep>(std::move(setup));
    result.out = open(*result.sweep);
    result.rows = runOnThreads(*result.sweep, *result.out, jobs, resume, progress);
    return result;
  }

  // The head start: a thread per run, each building its run on its own (the probe's build
  // handed to the sweep's verification), then, once the sweep is set up, writing it and
  // taking the next runs.
  std::promise<std::shared_ptr<const dae::BuiltModel>> probeModel;
  if (head.probe >= 0) head.probeModel = probeModel.get_future().share();
  std::promise<void> setUp;
  const std::shared_future<void> ready = setUp.get_future().share();
  std::unique_ptr<RunQueue> queue;
  std::vector<std::thread> pool;
  for (int i : head.runs)
    pool.emplace_back([&, i] {
      const bool probe = i == head.probe;
      RunRecord record =
          runBuiltAlone(setup, i, probe || setup.keepForListings, probe ? &probeModel : nullptr);
      try {
        ready.get();
      } catch (...) {
        return;  // the set-up's error is thrown by the first thread
      }
      queue->finish(result.sweep->adopt(std::move(record)));
      queue->work();
    });

  // The set-up on this thread, then its share of the runs.
  SweepStart start;
  std::unique_ptr<ProgressCounter> counter;
  try {
    result.sweep = std::make_unique<Sweep>(setup, head);
    result.out = open(*result.sweep);
    start = sweepStart(*result.sweep, *result.out, false);
    std::vector<int> todo;
    for (int i : start.todo)
      if (std::find(head.runs.begin(), head.runs.end(), i) == head.runs.end()) todo.push_back(i);
    counter = std::make_unique<ProgressCounter>(result.sweep->runCount(), 0, 0);
    if (progress) progress(counter->state());
    queue = std::make_unique<RunQueue>(*result.sweep, *result.out, start, *counter, progress,
                                       std::move(todo));
    setUp.set_value();
  } catch (...) {
    setUp.set_exception(std::current_exception());
    for (auto& t : pool)
      t.join();
    throw;
  }
  queue->work();
  for (auto& t : pool)
    t.join();
  queue->rethrow();
  result.out->finish(*result.sweep, start.rows);
  result.rows = std::move(start.rows);
  return result;
}

}  // namespace ergon::sweep
