#include "ergon/sim/simulation.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <memory>

#include "ergon/expr/builders.h"

#include "ergon/base/file_io.h"
#include "ergon/dae/start_values.h"
#include "model_events.h"
#include "peer_thread.h"

namespace ergon::sim {

RunRequest defaultRequest(const dae::BuiltModel& model) {
  RunRequest r;
  const model::RunSettings& run = model.run;
  r.solver.tStart = 0.0;
  r.solver.tEnd = run.tEnd;
  r.solver.outputStep = run.step;
  r.solver.rtol = run.rtol;
  r.solver.atol = run.atol;
  if (run.maxStep) r.solver.maxStep = *run.maxStep;
  r.dynamicStates = run.dynamicStates;
  return r;
}

namespace {

// The IPC blocks of a run that have peers, each on its thread (PeerThread): the inputs of
// every sample are posted, a sample's returns are asked for when its row is made.
class IpcPeers {
 public:
  IpcPeers(const dae::BuiltModel& model, const RunRequest& request)
      : externals_(static_cast<size_t>(model.flat.externalCount), std::nan("")) {
    for (const auto& block : model.ipcBlocks) {
      auto it = request.exchanges.find(block.path);
      if (it == request.exchanges.end() || !it->second) continue;
      peers_.push_back(
          Peer{std::make_unique<PeerThread>(block, it->second),
               std::make_unique<dae::OutputEvaluator>(block.inputs, model.solvedSystem.tables)});
    }
  }

  bool empty() const { return peers_.empty(); }

  /// Whether the run has a peer for the block at `path` (connected or not).
  bool has(const std::string& path) const {
    for (const auto& peer : peers_)
      if (peer.thread->block().path == path) return true;
    return false;
  }

  /// Posts every peer's inputs at (t, y, y') as the next sample.
  void post(double t, const double* y, const double* yp) {
    for (auto& peer : peers_) {
      std::vector<double> sent(peer.thread->block().inputNames.size());
      peer.inputs->evaluate(t, y, yp, sent.data());
      std::string fault;
      for (size_t k = 0; k < sent.size() && fault.empty(); ++k)
        if (!std::isfinite(sent[k]))
          fault = "input '" + peer.thread->block().inputNames[k] + "' is not finite";
      peer.thread->post(t, std::move(sent), fault);
    }
  }

  /// The externals (the returns by External slot) of sample `k`, or nullptr when some peer has
  /// not answered it yet and `wait` is false.
  const double* returns(size_t k, bool wait) {
    for (auto& peer : peers_)
      if (!peer.thread->returns(k, wait, externals_.data() + peer.thread->block().firstSlot))
        return nullptr;
    return externals_.data();
  }

  /// Ends every session (the queued exchanges are made first) and appends the peers' notes.
  void finish(std::vector<std::string>& notes) {
    for (auto& peer : peers_) {
      peer.thread->finish();
      for (auto& note : peer.thread->takeNotes())
        notes.push_back(std::move(note));
    }
  }

 private:
  struct Peer {
    std::unique_ptr<PeerThread> thread;
    std::unique_ptr<dae::OutputEvaluator> inputs;
  };
  std::vector<Peer> peers_;
  std::vector<double> externals_;  ///< by External slot; NaN where no peer answers
};

// The most samples a run keeps waiting for their peers' answers before it waits for them (the
// memory of a sample is its y and y': 2n doubles).
constexpr size_t kMaxWaitingSamples = 4096;

// Dynamic state selection: at every sample the quality of the choice of states
// (dae::SelectionCheck: the smallest singular value of the dummy derivatives' columns of the
// row-scaled Jacobian, 0 singular) is compared with that of the choice the selection would
// make there. That is taken when it is kSwitchGain times better (the factor keeps two choices
// of similar quality from alternating); from kHoldGain times better on, IDA is held at the
// samples so that no step goes past one where the switch will be due. The qualities
// themselves depend on the model's units and sizes (1e-3 is usual for a mechanism); only
// their ratio decides. Each switch is a warning, up to kSwitchWarnings of them.
constexpr double kSwitchGain = 3.0;
constexpr double kHoldGain = 1.5;
// A choice's next look for a better one is due where its quality has fallen below this
// fraction of the highest since its last look.
constexpr double kLookFall = 0.9;
constexpr long kSwitchWarnings = 10;

// The warning of a switch at t to the dummy derivatives `dummies`.
std::string switchWarning(double t, const dae::SelectionCheck& check,
                          const std::vector<std::string>& dummies) {
  char text[160];
  std::snprintf(text, sizeof text,
                "state selection: switched at t = %.9g s (the states' quality had fallen to %.3g, "
                "the new choice's is %.3g); dummy derivatives now: ",
                t, check.current, check.best);
  std::string out = text;
  for (size_t k = 0; k < dummies.size(); ++k)
    out += (k ? ", " : "") + dummies[k];
  return out;
}

// Adds a segment of a run to the run so far: its counters, events and warnings; its status,
// message and end (stopped or not) replace those before.
void addSegment(solver::RunResult& run, solver::RunResult segment) {
  solver::SolverStatistics& total = run.statistics;
  const solver::SolverStatistics& more = segment.statistics;
  solver::addCounters(total, more);
  total.timeEvents += more.timeEvents;
  total.stateEvents += more.stateEvents;
  total.eventsWithinMinimumStep += more.eventsWithinMinimumStep;
  total.chatteringConditions += more.chatteringConditions;
  total.consistentValueRetries += more.consistentValueRetries;
  total.eventReinitialisations += more.eventReinitialisations;
  total.blockedCrossings += more.blockedCrossings;
  total.lastOrder = more.lastOrder;
  total.lastStep = more.lastStep;
  total.linearSolver = more.linearSolver;
  run.status = segment.status;
  run.message = std::move(segment.message);
  run.failureTime = segment.failureTime;
  run.worstVariable = segment.worstVariable;
  run.warnings.insert(run.warnings.end(), segment.warnings.begin(), segment.warnings.end());
  run.stopped = segment.stopped;
  run.stopTime = segment.stopTime;
  run.stopY = std::move(segment.stopY);
  run.stopYp = std::move(segment.stopYp);
}

}  // namespace

SimulationResult simulate(const dae::BuiltModel& model, const RunRequest& request,
                          const solver::ProgressCallback& progress) {
  SimulationResult result;
  IpcPeers ipc(model, request);  // the peers start connecting now, while the run goes on

  // The columns: the outputs (or all variables); outputs that need the returns of an IPC
  // block the run has no peer for are left out. A peer that refuses, dies before connecting
  // or fails later leaves its columns in place, empty (NaN) where it gave no answer.
  std::vector<std::string> names;
  std::vector<expr::ExprPtr> exprs;
  std::unique_ptr<dae::OutputEvaluator> evaluator;
  std::vector<double> values;
  // A run whose model had a choice of states may change it: at an assembled start where the
  // build's choice is singular (dae::chooseStatesAtStart), and, with dynamic state selection
  // (asked for by the request), when the choice becomes ill-conditioned (see the segments
  // below); not with ipc peers or the model's own events, whose values are tied to the
  // build's choice.
  const bool canChoose = model.beforeIndexReduction && ipc.empty() && model.events.empty();
  const bool canSwitch = request.dynamicStates && canChoose;

  // Start values: the model's, carried over to states that index reduction introduced, the
  // positions assembled onto the position constraints (rigid C).
  std::vector<double> y0 = model.dae->startValues();
  std::vector<double> yp0(y0.size(), 0.0);
  const std::string transferNote = dae::transferStartValues(model, request.solver.tStart, y0, yp0);
  const std::string gap = dae::positionConstraintGap(model, request.solver.tStart, y0, yp0);
  // An assembled start where the build's choice of states is singular: the states chosen
  // there (the same start in the new choice's unknowns).
  std::string startChoiceNote;
  std::unique_ptr<dae::BuiltModel> startChoice;
  if (canChoose && gap.empty() && !model.positionConstraints.empty())
    startChoice = dae::chooseStatesAtStart(model, request.solver.tStart, y0, yp0, startChoiceNote);
  // The model the run goes on with: the build's, or the choice made at the start or at a
  // switch (dynamic state selection, below).
  const dae::BuiltModel* current = startChoice ? startChoice.get() : &model;

  // The columns over the reduced system, for a run that may change its choice of states.
  const bool overReduced = canSwitch || startChoice;
  std::vector<expr::ExprPtr> reducedColumns;
  auto allVariablesReduced = [&] {
    std::vector<expr::ExprPtr> leaves;
    for (size_t i = 0; i < model.flat.system.unknowns.size(); ++i)
      leaves.push_back(expr::variable(static_cast<int>(i)));
    return dae::reducedExpressions(model, leaves);
  };
  auto chooseColumns = [&] {
    if (request.allVariables) {
      names = dae::allVariableNames(model);
      exprs = dae::allVariableExpressions(model);
      if (overReduced) reducedColumns = allVariablesReduced();
    } else {
      // One pass over the outputs: each kept, or listed under the first unconnected block it needs.
      std::vector<std::string> leftOut(model.ipcBlocks.size());
      for (size_t i = 0; i < model.outputNames.size(); ++i) {
        size_t needs = model.ipcBlocks.size();
        for (size_t b = 0; b < model.ipcBlocks.size() && needs == model.ipcBlocks.size(); ++b) {
          const auto& block = model.ipcBlocks[b];
          if (!ipc.has(block.path) &&
              expr::usesExternal(model.outputExpressions[i], block.firstSlot,
                                 static_cast<int>(block.returnNames.size())))
            needs = b;
        }
        if (needs < model.ipcBlocks.size()) {
          leftOut[needs] += (leftOut[needs].empty() ? "" : ", ") + model.outputNames[i];
          continue;
        }
        names.push_back(model.outputNames[i]);
        exprs.push_back(model.outputExpressions[i]);
        if (overReduced) reducedColumns.push_back(model.beforeIndexReduction->outputs[i]);
      }
      for (size_t b = 0; b < model.ipcBlocks.size(); ++b)
        if (!leftOut[b].empty())
          result.notes.push_back("outputs " + leftOut[b] + " need ipc block '" +
                                 model.ipcBlocks[b].path +
                                 "' connected (ergon run --visual); they are left out");
      if (request.outputsAndVariables) {
        std::vector<expr::ExprPtr> variables = dae::allVariableExpressions(model);
        const std::vector<std::string> all = dae::allVariableNames(model);
        names.insert(names.end(), all.begin(), all.end());
        exprs.insert(exprs.end(), variables.begin(), variables.end());
        if (overReduced) {
          const std::vector<expr::ExprPtr> reduced = allVariablesReduced();
          reducedColumns.insert(reducedColumns.end(), reduced.begin(), reduced.end());
        }
      }
    }
    result.table.columns.push_back("t");
    result.table.columns.insert(result.table.columns.end(), names.begin(), names.end());
    if (request.stream.columns) request.stream.columns(result.table.columns);
    evaluator = std::make_unique<dae::OutputEvaluator>(exprs, model.solvedSystem.tables);
    values.resize(static_cast<size_t>(evaluator->size()));
  };

  // A row: the chosen expressions at the solution point, with the returns of its sample; to
  // the stream, and kept in the table unless the stream is all that wants it.
  const bool keepRows = request.keepRows || !request.stream;
  std::vector<double> row;
  result.lastTime = request.solver.tStart;
  auto addRow = [&](double t, const double* y, const double* yp, const double* externals) {
    evaluator->evaluate(t, y, yp, externals, values.data());
    row.clear();
    row.push_back(t);
    row.insert(row.end(), values.begin(), values.end());
    if (request.stream) request.stream.row(row);
    if (keepRows) result.table.rows.push_back(row);
    ++result.rowCount;
    result.lastTime = t;
  };

  // Without peers each sample is a row at once. With peers a sample's inputs are posted and
  // the sample is kept (t, y, y') until its returns have come: the integration goes on
  // meanwhile, and the rows are made in order as the answers arrive (at the end, waiting).
  const size_t n = model.solvedSystem.unknowns.size();
  struct Sample {
    double t;
    std::vector<double> y, yp;
  };
  std::deque<Sample> waiting;
  size_t rowsMade = 0;
  const std::vector<double> noReturns(static_cast<size_t>(model.flat.externalCount), std::nan(""));
  chooseColumns();
  // Makes the rows of the waiting samples whose answers are in, oldest first; with `wait`,
  // waits for answers until at most `keep` samples are left waiting.
  auto makeRows = [&](bool wait, size_t keep) {
    for (; !waiting.empty(); waiting.pop_front(), ++rowsMade) {
      const double* externals = ipc.returns(rowsMade, wait && waiting.size() > keep);
      if (!externals) return;
      addRow(waiting.front().t, waiting.front().y.data(), waiting.front().yp.data(), externals);
    }
  };
  auto sink = [&](double t, const double* y, const double* yp) {
    if (ipc.empty()) {
      addRow(t, y, yp, noReturns.data());
      return;
    }
    ipc.post(t, y, yp);
    waiting.push_back(Sample{t, std::vector<double>(y, y + n), std::vector<double>(yp, yp + n)});
    // A peer slower than the integration holds the run at most kMaxWaitingSamples ahead.
    makeRows(waiting.size() > kMaxWaitingSamples, kMaxWaitingSamples);
  };

  // States whose start the constraints fix (index reduction): compare with what was given.
  std::vector<expr::ExprPtr> fixedExprs;
  for (const auto& c : model.constrainedStarts)
    fixedExprs.push_back(c.value);
  dae::OutputEvaluator startCheck(fixedExprs, model.solvedSystem.tables);
  std::vector<double> startValues(fixedExprs.size());
  bool firstSample = true;
  std::vector<double> buildY, buildYp;  // the first sample in the build's unknowns
  auto checkedSink = [&](double t, const double* y, const double* yp) {
    if (firstSample && !fixedExprs.empty()) {
      const double* firstY = y;
      const double* firstYp = yp;
      if (current != &model) {
        buildY.assign(n, 0.0);
        buildYp.assign(n, 0.0);
        dae::fillFromPoint(model.indexReduction,
                           dae::selectionPoint(current->indexReduction, t, y, yp), buildY.data(),
                           buildYp.data());
        firstY = buildY.data();
        firstYp = buildYp.data();
      }
      startCheck.evaluate(t, firstY, firstYp, startValues.data());
      std::string list;
      int count = 0;
      for (size_t k = 0; k < fixedExprs.size(); ++k) {
        const double given = model.constrainedStarts[k].given;
        if (std::fabs(startValues[k] - given) > 1e-9 * std::max(1.0, std::fabs(given))) {
          char text[64];
          std::snprintf(text, sizeof text, " (given %.6g, consistent %.6g)", given, startValues[k]);
          if (count < 3) list += (count ? ", " : "") + model.constrainedStarts[k].name + text;
          ++count;
        }
      }
      if (count > 0)
        result.notes.push_back(
            "the constraints fix the start of " + std::to_string(count) +
            (count == 1 ? " state" : " states") + " differently from the model: " + list +
            (count > 3 ? ", and " + std::to_string(count - 3) + " more (ergon check lists them)"
                       : ""));
    }
    firstSample = false;
    sink(t, y, yp);
  };

  if (!transferNote.empty()) result.notes.push_back(transferNote);
  // Never run with a gap in a position constraint (rigid C) that the assembly could not close.
  if (!gap.empty()) {
    result.run.status = solver::RunStatus::Failed;
    result.run.message = gap;
    return result;
  }
  // The columns over the states chosen at the start.
  if (startChoice) {
    result.notes.push_back(startChoiceNote);
    std::vector<expr::ExprPtr> columns;
    for (const auto& e : reducedColumns)
      columns.push_back(dae::overIndexReduction(startChoice->indexReduction, e));
    evaluator = std::make_unique<dae::OutputEvaluator>(columns, startChoice->solvedSystem.tables);
  }
  auto start = std::chrono::steady_clock::now();
  // The model's switching points as events of the run.
  solver::SolverOptions options = request.solver;
  // With position constraints (rigid C), each sample is put back onto the constraints: IDA's
  // interpolation between its steps holds them only to the integration's error level.
  if (!model.positionConstraints.empty()) options.projectSamples = true;
  const solver::SolverOptions segmentOptions = options;
  auto events = std::make_unique<ModelEvents>(*current);
  events->addTo(options);

  // The run in segments: a segment ends at a sample where the choice of states has become
  // ill-conditioned (another choice is kSwitchGain times better), and the next goes on from
  // that sample with the better choice, from the same values of every unknown and
  // derivative.
  std::unique_ptr<dae::BuiltModel> switched = std::move(startChoice);
  dae::SelectionCheck check;
  // A look for alternatives costs far more than the quality alone: one is taken where the
  // quality has fallen below kLookFall of the highest it had since the last look (a choice
  // only becomes worse where its quality falls) and at every sample while a better choice is
  // in sight (`watching`), so that a model whose choice stays the best pays for little more
  // than its quality (the robot's falls a little at most samples: a look at each fall cost
  // four times its solve).
  double reference = 0.0;  // the highest quality since the last look (0: look at the next)
  bool watching = false;
  if (canSwitch)
    options.afterSample = [&](double t, const double* y, const double* yp) {
      using Action = solver::SolverOptions::SampleAction;
      const dae::SelectionPoint point = dae::selectionPoint(current->indexReduction, t, y, yp);
      const double quality = dae::selectionQuality(current->indexReduction, point);
      const bool fallen = reference == 0.0 || quality < kLookFall * reference;
      reference = std::max(reference, quality);
      if (!watching && !fallen) return Action::Continue;
      reference = quality;
      check = dae::checkSelection(current->indexReduction, point);
      watching = !check.bestDummies.empty() &&
                 check.bestDummies != current->indexReduction.dummies &&
                 check.best > kHoldGain * check.current;
      if (watching && check.best > kSwitchGain * check.current) {
        watching = false;
        reference = 0.0;
        return Action::Stop;
      }
      return watching ? Action::Hold : Action::Continue;
    };
  for (;;) {
    solver::RunResult segment =
        solver::integrate(*current->dae, y0, yp0, options, checkedSink, progress);
    addSegment(result.run, std::move(segment));
    if (!result.run.stopped) break;
    result.run.stopped = false;
    // The values of every unknown and derivative at the sample, into the new choice's.
    const dae::SelectionPoint point =
        dae::selectionPoint(current->indexReduction, result.run.stopTime, result.run.stopY.data(),
                            result.run.stopYp.data());
    auto next = std::make_unique<dae::BuiltModel>(dae::withStateChoice(model, check.bestDummies));
    y0.assign(next->solvedSystem.unknowns.size(), 0.0);
    yp0.assign(y0.size(), 0.0);
    dae::fillFromPoint(next->indexReduction, point, y0.data(), yp0.data());
    ++result.run.statistics.stateSelections;
    if (result.run.statistics.stateSelections <= kSwitchWarnings)
      result.run.warnings.push_back(
          switchWarning(result.run.stopTime, check, next->indexReduction.dummyDerivatives));
    // The columns, the switching points and the options of the next segment.
    std::vector<expr::ExprPtr> columns;
    for (const auto& e : reducedColumns)
      columns.push_back(dae::overIndexReduction(next->indexReduction, e));
    evaluator = std::make_unique<dae::OutputEvaluator>(columns, next->solvedSystem.tables);
    switched = std::move(next);
    current = switched.get();
    auto afterSample = options.afterSample;
    options = segmentOptions;
    options.afterSample = std::move(afterSample);
    options.tStart = result.run.stopTime;
    options.sampleOrigin = request.solver.tStart;
    options.deliverStart = false;
    options.projectSamples = !current->positionConstraints.empty();
    events = std::make_unique<ModelEvents>(*current);
    events->addTo(options);
  }
  if (result.run.statistics.stateSelections > kSwitchWarnings)
    result.run.warnings.push_back(
        "state selection: " + std::to_string(result.run.statistics.stateSelections) +
        " switches in all (the first " + std::to_string(kSwitchWarnings) + " are listed)");
  makeRows(true, 0);
  ipc.finish(result.notes);
  result.solveSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

void appendCsvHeader(std::string& out, const std::vector<std::string>& columns) {
  for (size_t i = 0; i < columns.size(); ++i) {
    if (i) out += ',';
    out += columns[i];
  }
  out += '\n';
}

void appendCsvRow(std::string& out, const std::vector<double>& row) {
  char buffer[40];
  for (size_t i = 0; i < row.size(); ++i) {
    if (i) out += ',';
    if (std::isfinite(row[i])) {
      // Shortest text that reads back exactly.
      auto written = std::to_chars(buffer, buffer + sizeof buffer, row[i]);
      out.append(buffer, written.ptr);
    } else if (!std::isnan(row[i])) {
      out += row[i] > 0 ? "inf" : "-inf";
    }
  }
  out += '\n';
}

std::string toCsv(const ResultTable& table) {
  std::string out;
  appendCsvHeader(out, table.columns);
  for (const auto& row : table.rows)
    appendCsvRow(out, row);
  return out;
}

void writeCsv(const ResultTable& table, const std::string& path) {
  writeFileAtomically(path, toCsv(table));
}

}  // namespace ergon::sim
