#pragma once
// Runs on a worker thread: build the document, then simulate, with progress and Cancel;
// the window stays responsive. Optionally coupled to ergon-visual (the 3D view).
//
// Interface agreed between the run part and the main window; the run part owns the
// implementation (apps/ergon-editor/src/run/).

#include <QMetaType>
#include <QObject>
#include <QString>
#include <memory>
#include <string>
#include <vector>

#include "ergon/dae/model_build.h"
#include "ergon/model/document.h"
#include "ergon/sim/simulation.h"
#include "ergon/sim/visual_link.h"

namespace ergon::editor {

/// What the run dialog asks (defaults from the model's run settings).
struct RunParameters {
  double tEnd = 10.0;  ///< [s]
  double step = 0.01;  ///< [s]
  double rtol = 1e-6;
  double atol = 1e-8;
  bool visual = false;     ///< couple ergon-visual with the model's visual script
  bool variables = false;  ///< record every variable beside the outputs (to plot them)
                           ///< (peer of its ipc blocks, see run/visual_coupling.h)
  /// The run dialog's "Save these settings with the model": end time, step and tolerances
  /// become the document's run settings (one undo step) before the run starts.
  bool keep = false;
  /// With the 3D view: model seconds per wall second the exchanges are paced at
  /// (sim::kMinSpeed..kMaxSpeed), 0 as fast as possible (`ergon run --speed F|max`).
  double speed = 1.0;
  /// With the 3D view: the program started instead of ergon-visual ("" for ergon-visual),
  /// with the same arguments (`ergon run --visualizer PROGRAM`).
  QString visualizer;
  /// With the 3D view: the power view (`ergon run --visual-power E1,... --visual-power-rates
  /// R1,... --visual-power-range W`), the names among the ipc block's inputs; off when
  /// power.efforts is empty.
  sim::PowerView power;
  /// What sets this run apart, added to its name: "run 2 (k = 9)" ("" for "run 2").
  QString label;
  /// Where "library:" references resolve (empty: the default search of the model library).
  std::vector<std::string> libraryDirs;
};

/// Run settings of a document as dialog defaults; the 3D view paced in real time when it is
/// a window, as fast as possible when the editor runs offscreen.
RunParameters defaultRunParameters(const model::Component& document);

class RunController : public QObject {
  Q_OBJECT
 public:
  explicit RunController(QObject* parent = nullptr);
  ~RunController() override;

  /// Builds `document` (located at `file` for its references) and runs it on a worker
  /// thread. Returns false (with `error`) when a run is already going.
  bool start(const model::Component& document, const QString& file, const RunParameters& params,
             QString* error = nullptr);
  bool running() const;
  /// Stops the run at its next output sample (finished() then reports it Cancelled, with
  /// the rows computed so far).
  void cancel();
  /// Blocks until the worker ends (tests; shutdown); its last signals are still queued.
  void wait();
  /// Name the next run will get ("run 1", "run 2", ...; with RunParameters::label after it
  /// in parentheses).
  QString nextRunName() const;

 Q_SIGNALS:
  /// Build finished: counts and diagnostics, one line each.
  void built(const QStringList& lines);
  /// The run's table, when its columns are known: rows are added to it as the run makes
  /// them (rowsAdded), and finished() delivers the result that holds it.
  void started(std::shared_ptr<const ergon::sim::ResultTable> table, const QString& runName);
  /// Rows [first, table->rows.size()) of the started table are new.
  void rowsAdded(std::size_t first, const QString& runName);
  /// The run's built model (after built()), shared with the run.
  void modelBuilt(std::shared_ptr<const ergon::dae::BuiltModel> model);
  void progress(double t, double tEnd);
  /// A message for the messages dock: `warning` for a problem the user should look at (a
  /// solver warning, a run that failed, a 3D view that could not be had), false for a note
  /// (what the run did: its notes, how it ended, the 3D view started). Only warnings mark the
  /// elements they name on the canvas.
  void message(const QString& text, bool warning);
  /// The run ended (finished, failed or cancelled); the table keeps what was computed (the
  /// table of started(), complete).
  void finished(std::shared_ptr<const ergon::sim::SimulationResult> result, const QString& runName);
  void failed(const QString& error);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ergon::editor

// The result travels in queued connections and QSignalSpy.
Q_DECLARE_METATYPE(std::shared_ptr<const ergon::sim::SimulationResult>)
