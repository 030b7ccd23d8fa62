// ergon-sweep-mpi: `mpirun -n R ergon-sweep-mpi MODEL.bgm --out DIR ...` runs ergon sweep over
// R ranks. Every rank sets up the sweep on a thread while MPI starts (MPI_Init mostly waits on
// the launcher); rank 0, known from the launcher's environment, starts its own runs as soon as
// its set-up is done. Rank 0 hands out the runs to the ranks that ask (dynamic scheduling, each
// worker holding the next run's index before its current run ends), makes runs itself on a
// second thread, and writes every file (on a few threads); ranks 1..R-1 run them (each as
// ergon sweep's threads do) and send back the summary line and the CSV in one message. So R
// ranks are R workers. With one rank it is ergon sweep --jobs 1.

#include <mpi.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <exception>
#include <functional>
#include <future>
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

constexpr int kTagResult = 1;  ///< worker -> rank 0: a run's result, or (empty) a request
constexpr int kTagWork = 2;    ///< rank 0 -> worker: the index of a run, -1 for none left
constexpr int kTagClaim = 3;   ///< worker -> rank 0, first: the run it made before MPI was up
/// Requests a worker keeps open at rank 0: one for the run it makes, one for the next.
constexpr int kSlots = 2;
constexpr int kWriterThreads = 4;  ///< rank 0's threads writing files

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

// Where the launcher put this process, read before MPI starts: Open MPI and MPICH's Hydra say
// (OMPI_COMM_WORLD_RANK and _SIZE, PMI_RANK and PMI_SIZE); rank -1 when neither does.
struct LauncherPlace {
  int rank = -1;
  int size = 0;
};

LauncherPlace launcherPlace() {
  auto number = [](const char* name) {
    const char* value = std::getenv(name);
    if (value == nullptr) return -1L;
    char* end = nullptr;
    const long n = std::strtol(value, &end, 10);
    return end != value && *end == '\0' && n >= 0 ? n : -1L;
  };
  for (const auto& [rank, size] : {std::pair{"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"},
                                   std::pair{"PMI_RANK", "PMI_SIZE"}}) {
    const long r = number(rank), n = number(size);
    if (r >= 0 && r < n) return {static_cast<int>(r), static_cast<int>(n)};
  }
  return {};
}

// The run a worker makes before MPI is up, as soon as its build is done: in a fresh sweep (no
// --resume: every run is to make) under a launcher that says where each rank is, rank r
// (1..R-1) starts with run index r - 1, and rank 0 with index R - 1. -1 for none.
int firstRunOf(int rank, const LauncherPlace& place, const cli::CommandLine& cl, int runs) {
  if (cl.resume || place.size <= 1 || rank < 1 || rank >= place.size || rank > runs) return -1;
  return rank - 1;
}

// Rank 0's part of the sweep: the runs to make, their progress, the writers and its own runs
// (started as soon as this is made).
class RankZero {
 public:
  /// `place`: where the launcher says the ranks are, for the runs the workers start on before
  /// MPI is up (firstRunOf), which rank 0 keeps for them.
  RankZero(const cli::CommandLine& cl, const sweep::Sweep& sweep,
           std::unique_ptr<sweep::SweepOutput> out, const LauncherPlace& place)
      : out_(std::move(out)),
        start_(sweep::sweepStart(sweep, *out_, cl.resume)),
        counter_(sweep.runCount(), start_.skipped, start_.skippedFailed) {
    for (int r = 0; r < place.size; ++r)
      kept_.push_back(firstRunOf(r, place, cl, sweep.runCount()));
    // Those are the first entries of the runs to make (all of them, in order).
    next_ = static_cast<size_t>(
        std::count_if(kept_.begin(), kept_.end(), [](int i) { return i >= 0; }));
    const auto progress = cli::sweepProgressLine(cl);
    if (progress) progress(counter_.state());
    writers_ = std::make_unique<Writers>(sweep, *out_, start_, counter_, progress, kWriterThreads);
    local_ = std::make_unique<LocalWorker>(sweep, start_.todo, next_, *writers_);
  }
  RankZero(const RankZero&) = delete;
  RankZero& operator=(const RankZero&) = delete;
  ~RankZero() { stop(); }

  const sweep::SweepOutput& out() const { return *out_; }
  const std::vector<int>& todo() const { return start_.todo; }
  /// How many runs are not handed out yet (to a rank or to rank 0's own thread).
  size_t remaining() const { return todo().size() - std::min(next_.load(), todo().size()); }
  /// The run kept for worker `rank` to start on before MPI is up, -1 for none.
  int keptFor(int rank) const {
    return rank < static_cast<int>(kept_.size()) ? kept_[static_cast<size_t>(rank)] : -1;
  }
  /// The next run to hand out, -1 when none is left.
  std::int32_t take() {
    const size_t k = next_.fetch_add(1);
    return k < todo().size() ? todo()[k] : -1;
  }
  void write(sweep::RunRecord record, std::string row) {
    writers_->push(std::move(record), std::move(row));
  }
  /// Waits for rank 0's own runs and every file; returns how many runs rank 0 made.
  /// Rethrows the first error of its runs or writers.
  size_t finish() {
    const size_t own = local_->finish();
    writers_->finish();
    return own;
  }
  /// The summary's rows (complete after finish()).
  const std::vector<std::string>& rows() const { return start_.rows; }
  /// Hands out nothing more and waits for the run in hand (when another rank cannot set up).
  void stop() {
    next_ = todo().size();
    local_.reset();
    writers_.reset();
  }

 private:
  std::unique_ptr<sweep::SweepOutput> out_;
  sweep::SweepStart start_;
  std::vector<int> kept_;  ///< by rank: the run kept for it (firstRunOf)
  sweep::ProgressCounter counter_;
  std::atomic<size_t> next_{0};  ///< the next entry of start_.todo to hand out or run here
  std::unique_ptr<Writers> writers_;
  std::unique_ptr<LocalWorker> local_;
};

// What rank 0 knows of a worker: requests it has not answered, runs handed out and not back,
// and how many of its requests were answered with "none left".
struct WorkerState {
  int held = 0;
  int inHand = 0;
  int refused = 0;
};

// Waits for `request` with short sleeps: a blocking wait spins, taking a core from the runs
// (rank 0's own while it agrees with the others, another rank's at the end).
void waitSleeping(MPI_Request& request) {
  for (int done = 0;;) {
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) return;
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
}

// Polls for a worker's message with short sleeps (a blocking probe spins, taking a core from
// the runs) and receives it into `bytes`; returns its source and sets `tag`.
int receiveFromAWorker(std::vector<char>& bytes, int& tag) {
  MPI_Status status;
  for (int arrived = 0;;) {
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &status);
    if (arrived) break;
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  int size = 0;
  MPI_Get_count(&status, MPI_CHAR, &size);
  bytes.resize(static_cast<size_t>(size));
  tag = status.MPI_TAG;
  MPI_Recv(bytes.data(), size, MPI_CHAR, status.MPI_SOURCE, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return status.MPI_SOURCE;
}

// Rank 0: answers the workers' requests while its own thread makes runs, has every result
// written, then writes the summary. A worker that is busy gets its next run ahead only while
// at least one run per rank is left, so that the last runs go to whoever is free first.
int coordinate(const cli::CommandLine& cl, const sweep::Sweep& sweep, RankZero& zero, int ranks) {
  std::vector<WorkerState> workers(static_cast<size_t>(ranks));
  int working = ranks - 1;
  size_t dispatched = 0;  // runs sent to ranks 1..R-1
  double busy = 0.0;      // rank 0's own time for the messages it answered [s]
  std::vector<char> bytes;
  while (working > 0) {
    int tag = 0;
    const int source = receiveFromAWorker(bytes, tag);
    const double t0 = seconds();
    WorkerState& w = workers[static_cast<size_t>(source)];
    ++w.held;
    const bool isResult = tag == kTagResult && !bytes.empty();
    if (isResult) --w.inHand;
    if (tag == kTagClaim) {
      // The worker's first message: the run it is making already, or none (then the run kept
      // for it is its first).
      std::int32_t claimed = -1;
      ERGON_ASSERT(bytes.size() == sizeof claimed);
      std::memcpy(&claimed, bytes.data(), sizeof claimed);
      const std::int32_t kept = zero.keptFor(source);
      ERGON_ASSERT(claimed < 0 || claimed == kept);
      if (claimed < 0 && kept >= 0) {
        MPI_Send(&kept, 1, MPI_INT32_T, source, kTagWork, MPI_COMM_WORLD);
        --w.held;
        ++dispatched;
      }
      if (kept >= 0) ++w.inHand;
    }
    // The worker's next runs first, so that it works while this one is written.
    while (w.held > 0) {
      const size_t left = zero.remaining();
      if (w.inHand > 0 && left > 0 && left < static_cast<size_t>(ranks)) break;
      const std::int32_t work = left > 0 ? zero.take() : -1;
      MPI_Send(&work, 1, MPI_INT32_T, source, kTagWork, MPI_COMM_WORLD);
      --w.held;
      if (work >= 0) {
        ++w.inHand;
        ++dispatched;
      } else if (++w.refused == kSlots) {
        --working;
      }
    }
    if (isResult) {
      sweep::RunRecord record;
      std::string row;
      unpackResult(bytes, record, row);
      zero.write(std::move(record), std::move(row));
    }
    busy += seconds() - t0;
  }
  const size_t own = zero.finish();
  const std::vector<std::string>& rows = zero.rows();
  zero.out().finish(sweep, rows);
  if (ranks == 1) return cli::sweepEnd(cl, sweep, zero.out(), rows, "");
  char detail[160];
  std::snprintf(detail, sizeof detail,
                " on %d ranks (rank 0: %.3g ms per run dispatched, %zu of %zu runs made there)",
                ranks, dispatched ? 1e3 * busy / static_cast<double>(dispatched) : 0.0, own,
                zero.todo().size());
  return cli::sweepEnd(cl, sweep, zero.out(), rows, detail);
}

// The result of a run as one message to rank 0 (which is also a request for the next).
void sendResult(const sweep::Sweep& sweep, const sweep::RunRecord& record) {
  const std::string result = packResult(record, sweep.summaryRow(record));
  MPI_Send(result.data(), static_cast<int>(result.size()), MPI_CHAR, 0, kTagResult, MPI_COMM_WORLD);
}

// Ranks 1..R-1: keep kSlots requests open at rank 0, so that the next run's index is there
// when a run ends; each result goes back in one message that is also the next request. The
// first message says which run the rank is making already (`firstRun`, made by `making`).
void work(const sweep::Sweep& sweep, std::int32_t firstRun,
          const std::function<sweep::RunRecord()>& making) {
  MPI_Send(&firstRun, 1, MPI_INT32_T, 0, kTagClaim, MPI_COMM_WORLD);
  if (firstRun >= 0)
    sendResult(sweep, making());
  else
    MPI_Send(nullptr, 0, MPI_CHAR, 0, kTagResult, MPI_COMM_WORLD);
  for (int open = kSlots; open > 0;) {
    std::int32_t index = -1;
    MPI_Recv(&index, 1, MPI_INT32_T, 0, kTagWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    --open;
    if (index < 0) continue;
    sendResult(sweep, sweep.run(index));
    ++open;
  }
}

// What a rank sets up before the sweep: the command line, the sweep (the model's build and
// the shared build) and, on rank 0, its part; or why it could not.
struct Setup {
  LauncherPlace place;
  std::promise<void> ready;  ///< set up (or failed); the first run may still be going
  cli::CommandLine cl;
  bool help = false;
  std::unique_ptr<sweep::Sweep> sweep;
  std::unique_ptr<RankZero> zero;
  std::string error;              ///< for the user ("" when set up)
  int code = 2;                   ///< the exit status for `error`
  std::exception_ptr unexpected;  ///< not bad input: a defect or no memory
  int firstRun = -1;              ///< the run a worker makes before MPI is up (firstRunOf)
  sweep::RunRecord first;         ///< its record, once the set-up thread has ended
  std::exception_ptr firstError;  ///< a defect or no memory in that run
};

// Runs one step of the set-up, recording in `s` why it failed.
template <typename Step>
void recordFailure(Setup& s, const Step& step) {
  try {
    step();
  } catch (const InternalError& e) {
    s.error = std::string(e.what()) + " (this is a bug in Ergon)";
    s.code = 3;
  } catch (const Error& e) {
    s.error = e.what();
  } catch (...) {
    s.unexpected = std::current_exception();
  }
}

// Rank 0's part: the output (DIR or the HDF5 file), what is left to run, and its own runs.
void setUpRankZero(Setup& s) {
  recordFailure(s, [&] {
    s.zero = std::make_unique<RankZero>(s.cl, *s.sweep, cli::sweepOutput(s.cl, *s.sweep), s.place);
  });
}

// The command line and the sweep; on the launcher's rank 0 rank 0's part too (and its runs
// start), on another rank its first run is made after (firstRunOf).
void setUp(int argc, char** argv, Setup& s) {
  recordFailure(s, [&] {
    std::vector<char*> args = {argv[0], const_cast<char*>("sweep")};
    args.insert(args.end(), argv + 1, argv + argc);
    s.cl = cli::parseCommandLine(static_cast<int>(args.size()), args.data());
    s.help = s.cl.help || s.cl.command == "help";
    if (!s.help) s.sweep = std::make_unique<sweep::Sweep>(cli::sweepSetup(s.cl));
  });
  if (s.place.rank == 0 && s.sweep) setUpRankZero(s);
  if (s.sweep && s.error.empty())
    s.firstRun = firstRunOf(s.place.rank, s.place, s.cl, s.sweep->runCount());
  s.ready.set_value();
  if (s.firstRun < 0) return;
  try {
    s.first = s.sweep->run(s.firstRun);
  } catch (...) {
    s.firstError = std::current_exception();
  }
}

// Every rank has set up the sweep; if any could not (the same bad input everywhere, or rank
// 0's directory), all stop: rank 0 says why, or a rank that failed where rank 0 did not.
// `settingUp` is the set-up thread, still making a worker's first run.
int sweepOnRanks(Setup& s, int rank, int ranks, std::thread& settingUp) {
  if (s.unexpected) std::rethrow_exception(s.unexpected);
  if (s.help) {
    if (rank == 0) std::cout << cli::helpText("sweep");
    return 0;
  }
  ERGON_ASSERT(s.place.rank < 0 || (s.place.rank == rank && s.place.size == ranks));
  if (rank == 0 && !s.zero && s.sweep) {
    setUpRankZero(s);
    if (s.unexpected) std::rethrow_exception(s.unexpected);
  }
  // One collective: whether every rank set up, and whether rank 0 did.
  const int ok = s.error.empty() ? 1 : 0;
  std::array<int, 2> mine = {ok, rank == 0 ? ok : 1}, all = {0, 0};
  MPI_Request agreeing = MPI_REQUEST_NULL;
  MPI_Iallreduce(mine.data(), all.data(), 2, MPI_INT, MPI_MIN, MPI_COMM_WORLD, &agreeing);
  waitSleeping(agreeing);
  const bool allOk = all[0] != 0, rank0Ok = all[1] != 0;
  if (!allOk) {
    if (s.zero) s.zero->stop();
    if (!ok && (rank == 0 || rank0Ok))
      std::cerr << "ergon-sweep-mpi: " << (rank ? "rank " + std::to_string(rank) + ": " : "")
                << s.error << "\n";
    return ok ? 2 : s.code;
  }
  if (rank == 0) return coordinate(s.cl, *s.sweep, *s.zero, ranks);
  work(*s.sweep, s.firstRun, [&] {
    settingUp.join();
    if (s.firstError) std::rethrow_exception(s.firstError);
    return std::move(s.first);
  });
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // The set-up runs on a thread while MPI starts; on the rank the launcher calls 0, rank 0's
  // runs start there too. Rank 0 has threads (its own runs, the writers); only the main
  // thread calls MPI.
  Setup setup;
  setup.place = launcherPlace();
  std::future<void> ready = setup.ready.get_future();
  std::thread settingUp([&] { setUp(argc, argv, setup); });
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  ready.wait();
  int status = 0;
  try {
    status = sweepOnRanks(setup, rank, ranks, settingUp);
  } catch (const std::exception& e) {
    // A file rank 0 cannot write, or a defect: nothing sensible goes on.
    std::cerr << "ergon-sweep-mpi: rank " << rank << ": " << e.what() << "\n";
    MPI_Abort(MPI_COMM_WORLD, 2);
  }
  if (settingUp.joinable()) settingUp.join();
  // Every rank's status to rank 0, which exits with the worst.
  int worst = 0;
  MPI_Request reducing = MPI_REQUEST_NULL;
  MPI_Ireduce(&status, &worst, 1, MPI_INT, MPI_MAX, 0, MPI_COMM_WORLD, &reducing);
  waitSleeping(reducing);
  MPI_Finalize();
  return rank == 0 ? worst : 0;
}
