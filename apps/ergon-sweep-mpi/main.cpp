// ergon-sweep-mpi: `mpirun -n R ergon-sweep-mpi MODEL.bgm --out DIR ...` runs ergon sweep over
// R ranks. Rank 0 hands out the runs one at a time to the ranks that ask (dynamic scheduling),
// runs runs itself on a second thread between them, and writes every file (on a few threads);
// ranks 1..R-1 run them (each as ergon sweep's threads do) and send back the summary line and
// the CSV. So R ranks are R workers. With one rank it is ergon sweep --jobs 1.

#include <mpi.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <deque>
#include <exception>
#include <functional>
#include <iostream>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "command_line.h"
#include "ergon/base/error.h"

namespace {

using namespace ergon;

constexpr int kTagResult = 1;  ///< worker -> rank 0: a run's result (or, first, none)
constexpr int kTagWork = 2;    ///< rank 0 -> worker: the index of the next run, -1 to stop

// A run's result as bytes: index, whether it has a CSV, the lengths, then the row and the CSV.
struct ResultHeader {
  std::int32_t index;
  std::int32_t hasCsv;
  std::uint64_t rowSize;
  std::uint64_t csvSize;
};

std::string packResult(const sweep::RunRecord& record, const std::string& row) {
  ResultHeader h{record.index, record.hasCsv ? 1 : 0, row.size(), record.csv.size()};
  std::string bytes(sizeof h, '\0');
  std::memcpy(bytes.data(), &h, sizeof h);
  return bytes + row + record.csv;
}

// A result back into a record (index, CSV) and its row.
void unpackResult(const std::vector<char>& bytes, sweep::RunRecord& record, std::string& row) {
  ResultHeader h{};
  ERGON_ASSERT(bytes.size() >= sizeof h);
  std::memcpy(&h, bytes.data(), sizeof h);
  ERGON_ASSERT(bytes.size() == sizeof h + h.rowSize + h.csvSize);
  record.index = h.index;
  record.hasCsv = h.hasCsv != 0;
  row.assign(bytes.data() + sizeof h, h.rowSize);
  record.csv.assign(bytes.data() + sizeof h + h.rowSize, h.csvSize);
}

double seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Rank 0's writers: the files of the runs that came back are written (each atomically, flushed
// to disk) on a few threads, so that the disk's latency does not hold up the dispatching.
class Writers {
 public:
  Writers(const sweep::Sweep& sweep, const sweep::SweepOutput& out, sweep::SweepStart& start,
          sweep::ProgressCounter& counter,
          std::function<void(const sweep::SweepProgress&)> progress, int threads)
      : sweep_(sweep), out_(out), start_(start), counter_(counter), progress_(std::move(progress)) {
    for (int t = 0; t < threads; ++t)
      threads_.emplace_back([this] { drain(); });
  }
  ~Writers() { stop(); }
  Writers(const Writers&) = delete;
  Writers& operator=(const Writers&) = delete;

  void push(sweep::RunRecord record, std::string row) {
    std::lock_guard<std::mutex> guard(lock_);
    queue_.push_back({std::move(record), std::move(row)});
    ready_.notify_one();
  }
  /// Waits for every file; rethrows the first write that failed.
  void finish() {
    stop();
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  }

 private:
  // The writers write what is queued and end.
  void stop() {
    {
      std::lock_guard<std::mutex> guard(lock_);
      closed_ = true;
      ready_.notify_all();
    }
    for (auto& t : threads_)
      if (t.joinable()) t.join();
  }

  void drain() {
    for (;;) {
      std::pair<sweep::RunRecord, std::string> item;
      {
        std::unique_lock<std::mutex> guard(lock_);
        ready_.wait(guard, [&] { return closed_ || !queue_.empty(); });
        if (queue_.empty()) return;
        item = std::move(queue_.front());
        queue_.pop_front();
      }
      try {
        out_.write(item.first, item.second);
      } catch (...) {
        std::lock_guard<std::mutex> guard(lock_);
        if (!error_) error_ = std::current_exception();
        continue;
      }
      std::lock_guard<std::mutex> guard(lock_);
      const int index = item.first.index;
      const sweep::SweepProgress p = counter_.add(sweep::rowFailed(sweep_, index, item.second));
      start_.rows[static_cast<size_t>(index)] = std::move(item.second);
      if (progress_) progress_(p);
    }
  }

  const sweep::Sweep& sweep_;
  const sweep::SweepOutput& out_;
  sweep::SweepStart& start_;
  sweep::ProgressCounter& counter_;
  std::function<void(const sweep::SweepProgress&)> progress_;
  std::mutex lock_;
  std::condition_variable ready_;
  std::deque<std::pair<sweep::RunRecord, std::string>> queue_;
  bool closed_ = false;
  std::exception_ptr error_;
  std::vector<std::thread> threads_;
};

// Rank 0's own runs: a thread that takes the next run from the same counter as the
// dispatching (so the scheduling stays dynamic) and queues its files for the writers. MPI is
// called on the main thread only.
class LocalWorker {
 public:
  LocalWorker(const sweep::Sweep& sweep, const std::vector<int>& todo, std::atomic<size_t>& next,
              Writers& writers)
      : thread_([&sweep, &todo, &next, &writers, this] {
          try {
            for (;;) {
              const size_t k = next.fetch_add(1);
              if (k >= todo.size()) return;
              sweep::RunRecord record = sweep.run(todo[k]);
              std::string row = sweep.summaryRow(record);
              writers.push(std::move(record), std::move(row));
              ++runs_;
            }
          } catch (...) {
            // Not a run's own trouble (that is its record): a defect or no memory. The
            // dispatching hands out nothing more; finish() rethrows it.
            error_ = std::current_exception();
            next = todo.size();
          }
        }) {}
  ~LocalWorker() {
    if (thread_.joinable()) thread_.join();
  }
  LocalWorker(const LocalWorker&) = delete;
  LocalWorker& operator=(const LocalWorker&) = delete;

  /// Waits for the run in hand; returns how many runs this thread made. Rethrows its error.
  size_t finish() {
    thread_.join();
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
    return runs_;
  }

 private:
  size_t runs_ = 0;
  std::exception_ptr error_;
  std::thread thread_;  ///< last: started once the members above are there
};

// Rank 0: hands out the runs, makes runs of its own between, and has every result written.
int coordinate(const cli::CommandLine& cl, const sweep::Sweep& sweep, const sweep::SweepOutput& out,
               int ranks) {
  constexpr int kWriterThreads = 4;
  sweep::SweepStart start = sweep::sweepStart(sweep, out, cl.resume);
  sweep::ProgressCounter counter(sweep.runCount(), start.skipped, start.skippedFailed);
  const auto progress = cli::sweepProgressLine(cl);
  if (progress) progress(counter.state());
  Writers writers(sweep, out, start, counter, progress, kWriterThreads);
  std::atomic<size_t> next{0};  // the next entry of start.todo to hand out or run here
  LocalWorker local(sweep, start.todo, next, writers);
  int working = ranks - 1;
  size_t dispatched = 0;  // runs sent to ranks 1..R-1
  double busy = 0.0;      // rank 0's own time for the runs it dispatched [s]
  std::vector<char> bytes;
  while (working > 0) {
    // Polled with short sleeps: a blocking probe spins, taking a core from the workers.
    MPI_Status status;
    for (int arrived = 0;;) {
      MPI_Iprobe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &arrived, &status);
      if (arrived) break;
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
    const double t0 = seconds();
    int size = 0;
    MPI_Get_count(&status, MPI_CHAR, &size);
    bytes.resize(static_cast<size_t>(size));
    MPI_Recv(bytes.data(), size, MPI_CHAR, status.MPI_SOURCE, kTagResult, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    // The worker's next run first, so that it works while this one is written.
    const size_t k = next.fetch_add(1);
    const std::int32_t work = k < start.todo.size() ? start.todo[k] : -1;
    MPI_Send(&work, 1, MPI_INT32_T, status.MPI_SOURCE, kTagWork, MPI_COMM_WORLD);
    if (work < 0) {
      --working;
    } else {
      ++dispatched;
    }
    if (!bytes.empty()) {
      sweep::RunRecord record;
      std::string row;
      unpackResult(bytes, record, row);
      writers.push(std::move(record), std::move(row));
    }
    busy += seconds() - t0;
  }
  const size_t own = local.finish();
  writers.finish();
  out.finish(sweep, start.rows);
  char detail[160];
  std::snprintf(detail, sizeof detail,
                " on %d ranks (rank 0: %.3g ms per run dispatched, %zu of %zu runs made there)",
                ranks, dispatched ? 1e3 * busy / static_cast<double>(dispatched) : 0.0, own,
                start.todo.size());
  return cli::sweepEnd(cl, sweep, out, start.rows, detail);
}

// Ranks 1..R-1: ask for runs until there are none.
void work(const sweep::Sweep& sweep) {
  std::string result;  // nothing the first time: just asking
  for (;;) {
    MPI_Send(result.data(), static_cast<int>(result.size()), MPI_CHAR, 0, kTagResult,
             MPI_COMM_WORLD);
    std::int32_t index = -1;
    MPI_Recv(&index, 1, MPI_INT32_T, 0, kTagWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (index < 0) return;
    const sweep::RunRecord record = sweep.run(index);
    result = packResult(record, sweep.summaryRow(record));
  }
}

// Every rank sets up the sweep; if any cannot (the same bad input everywhere, or rank 0's
// directory), all stop: rank 0 says why, or a rank that failed where rank 0 did not.
int sweepOnRanks(int argc, char** argv, int rank, int ranks) {
  std::vector<char*> args = {argv[0], const_cast<char*>("sweep")};
  args.insert(args.end(), argv + 1, argv + argc);
  std::string error;
  int code = 2;
  cli::CommandLine cl;
  std::unique_ptr<sweep::Sweep> sweep;
  std::unique_ptr<sweep::SweepOutput> out;
  try {
    cl = cli::parseCommandLine(static_cast<int>(args.size()), args.data());
    if (cl.help || cl.command == "help") {
      if (rank == 0) std::cout << cli::helpText("sweep");
      return 0;
    }
    sweep = std::make_unique<sweep::Sweep>(cli::sweepSetup(cl));
    if (rank == 0) out = cli::sweepOutput(cl, *sweep);
  } catch (const InternalError& e) {
    error = std::string(e.what()) + " (this is a bug in Ergon)";
    code = 3;
  } catch (const Error& e) {
    error = e.what();
  }
  int ok = error.empty() ? 1 : 0, allOk = 0, rank0Ok = ok;
  MPI_Allreduce(&ok, &allOk, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  MPI_Bcast(&rank0Ok, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (!allOk) {
    if (!ok && (rank == 0 || rank0Ok))
      std::cerr << "ergon-sweep-mpi: " << (rank ? "rank " + std::to_string(rank) + ": " : "")
                << error << "\n";
    return ok ? 2 : code;
  }
  if (ranks == 1)
    return cli::sweepEnd(
        cl, *sweep, *out,
        sweep::runOnThreads(*sweep, *out, 1, cl.resume, cli::sweepProgressLine(cl)), "");
  if (rank == 0) return coordinate(cl, *sweep, *out, ranks);
  work(*sweep);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // Rank 0 has threads (its own runs, the writers); only its main thread calls MPI.
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  int status = 0;
  try {
    status = sweepOnRanks(argc, argv, rank, ranks);
  } catch (const std::exception& e) {
    // A file rank 0 cannot write, or a defect: nothing sensible goes on.
    std::cerr << "ergon-sweep-mpi: rank " << rank << ": " << e.what() << "\n";
    MPI_Abort(MPI_COMM_WORLD, 2);
  }
  // Every rank's status to rank 0, which exits with the worst.
  int worst = 0;
  MPI_Reduce(&status, &worst, 1, MPI_INT, MPI_MAX, 0, MPI_COMM_WORLD);
  MPI_Finalize();
  return rank == 0 ? worst : 0;
}
