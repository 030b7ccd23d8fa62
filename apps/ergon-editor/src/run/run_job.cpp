#include "run/run_job.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <mutex>

#include "ergon/base/error.h"
#include "ergon/sim/paced_exchange.h"
#include "run/build_summary.h"
#include "run/run_parameters.h"

namespace ergon::editor {

namespace {

using Clock = std::chrono::steady_clock;

// "run 1 finished: ..." and the like: how the run ended, in one line.
QString endLine(const QString& runName, const sim::SimulationResult& result) {
  // (rows streamed out are counted, not kept)
  const auto samples = std::max(result.rowCount, result.table.rows.size());
  const double reached = !result.table.rows.empty() ? result.table.rows.back().front()
                         : samples                  ? result.lastTime
                                                    : 0.0;
  switch (result.run.status) {
    case solver::RunStatus::Finished:
      return QStringLiteral("%1 finished: %2 samples, solved in %3 s")
          .arg(runName)
          .arg(samples)
          .arg(result.solveSeconds, 0, 'g', 3);
    case solver::RunStatus::Cancelled:
      return QStringLiteral("%1 cancelled at t = %2 s (%3 samples kept)")
          .arg(runName)
          .arg(reached, 0, 'g', 6)
          .arg(samples);
    case solver::RunStatus::Failed:
      break;
  }
  return QStringLiteral("%1 failed: %2 (%3 samples kept)")
      .arg(runName, QString::fromStdString(result.run.message))
      .arg(samples);
}

// Notes and warnings of a run, then how it ended (a failure as a warning, else a note).
void reportRun(const QString& runName, const sim::SimulationResult& result,
               const RunJobEvents& events) {
  for (const auto& note : result.notes)
    events.message(QStringLiteral("%1: note: %2").arg(runName, QString::fromStdString(note)),
                   false);
  for (const auto& warning : result.run.warnings)
    events.message(
        QStringLiteral("%1: solver warning: %2").arg(runName, QString::fromStdString(warning)),
        true);
  events.message(endLine(runName, result), result.run.status == solver::RunStatus::Failed);
}

}  // namespace

void runJob(const model::Component& document, const std::string& file, const RunParameters& params,
            const QString& runName, const sim::VisualLaunch& visual,
            const std::atomic<bool>& cancel, const RunJobEvents& events) {
  try {
    // Build; the counts go out at once.
    dae::BuildOptions options;
    options.libraryDirs = params.libraryDirs;
    auto built = std::make_shared<dae::BuiltModel>(dae::buildModel(document, file, options));
    const dae::BuiltModel& model = *built;
    events.built(buildSummary(model));
    if (events.model) events.model(built);

    // The 3D view: ergon-visual as the peer of the model's IPC blocks (the run says when
    // it cannot connect, in its notes).
    sim::RunRequest request = runRequest(model, params);
    if (params.visual) {
      // The dialog's visualizer instead of ergon-visual and its power view; the exchanges
      // paced at its speed.
      const sim::VisualLaunch launch = runVisualLaunch(visual, params);
      const int coupled = sim::coupleVisualizer(model, launch, request);
      for (auto& [path, exchange] : request.exchanges)
        exchange = sim::pacedExchange(exchange, params.speed);
      const QString pace = params.speed > 0.0
                               ? QStringLiteral(", paced at %1x real time").arg(params.speed)
                               : QStringLiteral(", as fast as possible");
      events.message(coupled > 0
                         ? QStringLiteral("%1: 3D view: %2 started for %3 ipc block(s)%4")
                               .arg(runName, QString::fromStdString(launch.program))
                               .arg(coupled)
                               .arg(pace)
                         : QStringLiteral("%1: 3D view: the model has no ipc block with a visual "
                                          "script; running without it")
                               .arg(runName),
                     coupled == 0);
    }

    // Cancelled during the build: an empty, cancelled result.
    auto result = std::make_shared<sim::SimulationResult>();
    if (cancel.load()) {
      result->table.columns.push_back("t");
      result->table.columns.insert(result->table.columns.end(), model.outputNames.begin(),
                                   model.outputNames.end());
      result->run.status = solver::RunStatus::Cancelled;
      reportRun(runName, *result, events);
      events.finished(std::move(result));
      return;
    }

    // Rows stream out in batches, at the progress reports and, when the rows come from a
    // peer's thread (a coupled run's rows are made as the viewer answers, paced, long after
    // the integration), from the stream itself every kProgressInterval. A batch goes out
    // under the lock, so that batches keep their order whichever thread sends them.
    std::mutex batchMutex;
    std::vector<std::vector<double>> batch;
    Clock::time_point lastFlush = Clock::now();
    auto flushLocked = [&] {
      lastFlush = Clock::now();
      if (batch.empty() || !events.rows) return;
      std::vector<std::vector<double>> out;
      out.swap(batch);
      events.rows(std::move(out));
    };
    auto flush = [&] {
      std::lock_guard<std::mutex> lock(batchMutex);
      flushLocked();
    };
    if (events.rows) {
      request.stream.columns = [&](const std::vector<std::string>& columns) {
        if (events.columns) events.columns(columns);
      };
      request.stream.row = [&](const std::vector<double>& row) {
        std::lock_guard<std::mutex> lock(batchMutex);
        batch.push_back(row);
        if (std::chrono::duration<double>(Clock::now() - lastFlush).count() >= kProgressInterval)
          flushLocked();
      };
      request.keepRows = false;
    }

    // Simulate; progress and rows are reported now and then, and the cancel flag polled.
    Clock::time_point lastReport{};
    auto progress = [&](double t, double tEnd) {
      const auto now = Clock::now();
      if (std::chrono::duration<double>(now - lastReport).count() >= kProgressInterval ||
          t >= tEnd) {
        lastReport = now;
        flush();
        events.progress(t, tEnd);
      }
      return !cancel.load();
    };
    *result = sim::simulate(model, request, progress);
    flush();
    reportRun(runName, *result, events);
    events.finished(std::move(result));
  } catch (const std::exception& e) {
    // Build errors (InputError naming file and element) and solver setup errors.
    events.failed(QString::fromStdString(e.what()));
  } catch (...) {
    events.failed(QStringLiteral("%1: unexpected error").arg(runName));
  }
}

}  // namespace ergon::editor
