#include "ergon/sweep/thread_sweep.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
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

std::vector<std::string> runOnThreads(const Sweep& sweep, const SweepOutput& out, int jobs,
                                      bool resume,
                                      const std::function<void(const SweepProgress&)>& progress) {
  SweepStart start = sweepStart(sweep, out, resume);
  std::vector<std::string>& rows = start.rows;
  const std::vector<int>& todo = start.todo;
  ProgressCounter counter(sweep.runCount(), start.skipped, start.skippedFailed);
  if (progress) progress(counter.state());

  // The workers take the next run as they come free; the first error that is not a run's
  // own (a file that cannot be written) stops them and is thrown here.
  std::atomic<size_t> next{0};
  std::mutex lock;
  std::exception_ptr error;
  auto work = [&] {
    for (;;) {
      const size_t k = next.fetch_add(1);
      if (k >= todo.size()) return;
      try {
        const RunRecord record = sweep.run(todo[k]);
        std::string row = sweep.summaryRow(record);
        out.write(record, row);
        std::lock_guard<std::mutex> guard(lock);
        const SweepProgress p = counter.add(record.status != "ok");
        rows[static_cast<size_t>(record.index)] = std::move(row);
        if (progress) progress(p);
      } catch (...) {
        std::lock_guard<std::mutex> guard(lock);
        if (!error) error = std::current_exception();
        next = todo.size();
        return;
      }
    }
  };
  const int threads = std::max(1, std::min<int>(jobs, static_cast<int>(todo.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t)
    pool.emplace_back(work);
  work();
  for (auto& t : pool)
    t.join();
  if (error) std::rethrow_exception(error);
  out.finish(sweep, rows);
  return rows;
}

}  // namespace ergon::sweep
