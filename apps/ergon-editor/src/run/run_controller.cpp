#include "run/run_controller.h"

#include <atomic>
#include <functional>
#include <iterator>
#include <memory>
#include <mutex>
#include <thread>

#include "run/document_copy.h"
#include "run/run_job.h"
#include "run/run_parameters.h"
#include "run/visual_coupling.h"

namespace ergon::editor {

struct RunController::Impl {
  std::thread worker;
  /// The current run's cancel flag (each run has its own, the worker keeps it alive).
  std::shared_ptr<std::atomic<bool>> cancel;
  bool active = false;  ///< GUI thread's view: a run is going
  int generation = 0;   ///< id of the current run; late events of older runs are ignored
  int runCount = 0;
};

RunController::RunController(QObject* parent) : QObject(parent), impl_(std::make_unique<Impl>()) {
  qRegisterMetaType<std::shared_ptr<const ergon::sim::SimulationResult>>();
}

RunController::~RunController() {
  // Stop the worker; its queued events die with this object.
  if (impl_->cancel) impl_->cancel->store(true);
  if (impl_->worker.joinable()) impl_->worker.join();
}

bool RunController::start(const model::Component& document, const QString& file,
                          const RunParameters& params, QString* error) {
  // One run at a time, with values the solver accepts.
  QString problem =
      impl_->active ? QStringLiteral("a run is already going") : checkRunParameters(params);
  if (!problem.isEmpty()) {
    if (error) *error = problem;
    return false;
  }
  // The previous worker has posted its last event and is ending.
  if (impl_->worker.joinable()) impl_->worker.join();

  // This run's name, id and cancel flag.
  const QString runName = params.label.isEmpty()
                              ? nextRunName()
                              : QStringLiteral("%1 (%2)").arg(nextRunName(), params.label);
  ++impl_->runCount;
  const int generation = ++impl_->generation;
  auto cancelFlag = std::make_shared<std::atomic<bool>>(false);
  impl_->cancel = cancelFlag;
  impl_->active = true;

  // Events from the worker are queued to this object's (the GUI) thread; the progress of a
  // run that is no longer current is dropped, its messages and its end are still reported.
  auto post = [this](std::function<void()> f) {
    QMetaObject::invokeMethod(this, std::move(f), Qt::QueuedConnection);
  };
  auto current = [this, generation] { return generation == impl_->generation; };
  RunJobEvents events;
  events.built = [=](const QStringList& lines) {
    post([=] {
      if (current()) Q_EMIT built(lines);
    });
  };
  events.model = [=](std::shared_ptr<const dae::BuiltModel> model) {
    post([=] {
      if (current()) Q_EMIT modelBuilt(model);
    });
  };
  // The rows come in batches to a table of the GUI thread's, which the result then holds.
  auto live = std::make_shared<sim::SimulationResult>();
  auto liveTable = std::shared_ptr<const sim::ResultTable>(live, &live->table);
  events.columns = [=](const std::vector<std::string>& columns) {
    post([=] {
      live->table.columns = columns;
      Q_EMIT started(liveTable, runName);
    });
  };
  // Rows that arrive while the GUI thread is still busy with earlier ones wait in one buffer
  // with one event posted for all of them, so that a GUI slower than the run (a plot of
  // hundreds of columns) takes them in large steps instead of falling behind by one queued
  // event and one redraw per batch.
  struct PendingRows {
    std::mutex lock;
    std::vector<std::vector<double>> rows;
    bool posted = false;  ///< a drain event is queued
  };
  auto pending = std::make_shared<PendingRows>();
  events.rows = [=](std::vector<std::vector<double>> rows) {
    {
      const std::lock_guard<std::mutex> hold(pending->lock);
      auto& waiting = pending->rows;
      waiting.insert(waiting.end(), std::make_move_iterator(rows.begin()),
                     std::make_move_iterator(rows.end()));
      if (pending->posted) return;
      pending->posted = true;
    }
    post([=] {
      std::vector<std::vector<double>> batch;
      {
        const std::lock_guard<std::mutex> hold(pending->lock);
        batch.swap(pending->rows);
        pending->posted = false;
      }
      const std::size_t first = live->table.rows.size();
      auto& kept = live->table.rows;
      kept.insert(kept.end(), std::make_move_iterator(batch.begin()),
                  std::make_move_iterator(batch.end()));
      Q_EMIT rowsAdded(first, runName);
    });
  };
  events.progress = [=](double t, double tEnd) {
    post([=] {
      if (current()) Q_EMIT progress(t, tEnd);
    });
  };
  events.message = [=](const QString& text, bool warning) {
    post([=] { Q_EMIT message(text, warning); });
  };
  events.finished = [=](std::shared_ptr<const sim::SimulationResult> result) {
    post([=] {
      if (current()) impl_->active = false;
      // The streamed table with the run's status, statistics and notes.
      live->run = result->run;
      live->notes = result->notes;
      live->rowCount = result->rowCount;
      live->lastTime = result->lastTime;
      live->solveSeconds = result->solveSeconds;
      if (live->table.columns.empty()) live->table.columns = result->table.columns;
      if (live->table.rows.empty()) live->table.rows = result->table.rows;
      Q_EMIT finished(live, runName);
    });
  };
  events.failed = [=](const QString& text) {
    post([=] {
      if (current()) impl_->active = false;
      Q_EMIT failed(text);
    });
  };

  // The worker owns a private copy of the document and the file name; how to start the 3D
  // view is decided here, on the GUI thread.
  const std::string fileName = file.toStdString();
  const sim::VisualLaunch visual = params.visual ? editorVisualLaunch() : sim::VisualLaunch{};
  impl_->worker = std::thread([doc = deepCopy(document), fileName, params, runName, visual,
                               cancelFlag, events = std::move(events)] {
    runJob(doc, fileName, params, runName, visual, *cancelFlag, events);
  });
  return true;
}

bool RunController::running() const {
  return impl_->active;
}

void RunController::cancel() {
  if (impl_->active && impl_->cancel) impl_->cancel->store(true);
}

void RunController::wait() {
  // After the join the run is over; its last events are still queued for the event loop.
  if (impl_->worker.joinable()) impl_->worker.join();
  impl_->active = false;
}

QString RunController::nextRunName() const {
  return QStringLiteral("run %1").arg(impl_->runCount + 1);
}

}  // namespace ergon::editor
