#pragma once
// The work of one run, as the worker thread does it: build the document, simulate it, and
// report each stage through callbacks (called on the thread that runs the job).

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "run/run_controller.h"
#include "run/visual_coupling.h"

namespace ergon::editor {

/// Where a job reports. Exactly one of `finished` and `failed` is called, last.
struct RunJobEvents {
  std::function<void(const QStringList& lines)> built;
  /// The built model, right after `built` (the variables dock lists its variables).
  std::function<void(std::shared_ptr<const dae::BuiltModel> model)> model;
  std::function<void(double t, double tEnd)> progress;  ///< at most every kProgressInterval
  /// The run's columns ("t" first), once, before the first rows.
  std::function<void(const std::vector<std::string>& columns)> columns;
  /// Rows made since the last call, in order (at most every kProgressInterval, and at the
  /// end): the run keeps none itself, so its memory does not grow with its samples.
  std::function<void(std::vector<std::vector<double>> rows)> rows;
  /// A message; `warning` as RunController::message says (false: a note).
  std::function<void(const QString& text, bool warning)> message;
  std::function<void(std::shared_ptr<const sim::SimulationResult> result)> finished;
  std::function<void(const QString& error)> failed;
};

/// Least time between two progress reports [s].
inline constexpr double kProgressInterval = 0.05;

/// Builds `document` (at `file`) and runs it with `params`, coupled to ergon-visual started
/// as `visual` says when params.visual; stops at the next sample once `cancel` is set.
/// Never throws: build errors and exceptions go to `failed`.
void runJob(const model::Component& document, const std::string& file, const RunParameters& params,
            const QString& runName, const sim::VisualLaunch& visual,
            const std::atomic<bool>& cancel, const RunJobEvents& events);

}  // namespace ergon::editor
