#include "ergon/sim/simulation.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "ergon/expr/builders.h"

#include "ergon/base/file_io.h"
#include "ergon/dae/start_values.h"

namespace ergon::sim {

RunRequest defaultRequest(const dae::BuiltModel& model) {
  RunRequest r;
  const model::RunSettings& run = model.document.run;
  r.solver.tStart = 0.0;
  r.solver.tEnd = run.tEnd;
  r.solver.outputStep = run.step;
  r.solver.rtol = run.rtol;
  r.solver.atol = run.atol;
  if (run.maxStep) r.solver.maxStep = *run.maxStep;
  return r;
}

namespace {

// The IPC blocks of a run and their peers: exchanges at each sample, faults kept as notes.
class IpcExchanges {
 public:
  IpcExchanges(const dae::BuiltModel& model, const RunRequest& request, std::vector<std::string>& notes)
      : externals_(static_cast<size_t>(model.flat.externalCount), std::nan("")), notes_(notes) {
    for (const auto& block : model.ipcBlocks) {
      auto it = request.exchanges.find(block.path);
      if (it == request.exchanges.end() || !it->second) continue;
      Peer peer{&block, it->second, std::make_unique<dae::OutputEvaluator>(block.inputs, model.solvedSystem.tables),
                std::vector<double>(block.inputs.size()), std::vector<double>(block.returnNames.size()), true};
      std::string error;
      if (!peer.exchange->begin(block, error)) {
        notes_.push_back("ipc block '" + block.path + "': " + error + "; the run goes on without it");
        peer.exchange->end();
        continue;
      }
      peers_.push_back(std::move(peer));
    }
  }
  ~IpcExchanges() {
    for (auto& peer : peers_)
      if (peer.alive) peer.exchange->end();
  }
  IpcExchanges(const IpcExchanges&) = delete;
  IpcExchanges& operator=(const IpcExchanges&) = delete;

  /// Whether a block has a live peer at the start of the run.
  bool connected(const std::string& path) const {
    for (const auto& peer : peers_)
      if (peer.block->path == path) return true;
    return false;
  }

  /// Sends every live block's inputs at (t, y, y'); true when some peer now owes an answer
  /// (collect() reads it). A peer that fails is dropped, its returns NaN from then on.
  bool post(double t, const double* y, const double* yp) {
    bool waiting = false;
    for (auto& peer : peers_) {
      if (!peer.alive) continue;
      peer.inputs->evaluate(t, y, yp, peer.sent.data());
      std::string error;
      bool ok = true;
      for (size_t k = 0; k < peer.sent.size() && ok; ++k) {
        if (std::isfinite(peer.sent[k])) continue;
        error = "input '" + peer.block->inputNames[k] + "' is not finite";
        ok = false;
      }
      peer.postedTime = t;
      peer.posted = ok && peer.exchange->post(t, peer.sent, error);
      if (peer.posted) {
        waiting = true;
      } else {
        drop(peer, t, error);
      }
    }
    return waiting;
  }

  /// Reads the answers to post() and holds them as the blocks' returns.
  void collect() {
    for (auto& peer : peers_) {
      if (!peer.alive || !peer.posted) continue;
      peer.posted = false;
      std::string error;
      const bool ok = peer.exchange->collect(peer.received, error) &&
                      peer.received.size() == peer.block->returnNames.size();
      if (!ok) {
        drop(peer, peer.postedTime, error);
        continue;
      }
      for (size_t k = 0; k < peer.block->returnNames.size(); ++k)
        externals_[static_cast<size_t>(peer.block->firstSlot) + k] = peer.received[k];
    }
  }

  const double* externals() const { return externals_.data(); }

 private:
  struct Peer {
    const dae::IpcBlock* block;
    std::shared_ptr<Exchange> exchange;
    std::unique_ptr<dae::OutputEvaluator> inputs;
    std::vector<double> sent, received;
    bool alive;
    bool posted = false;        ///< owes the answer to the inputs of postedTime
    double postedTime = 0.0;    ///< [s]
  };

  // A failed peer: a note, its returns NaN from now on, no more exchanges.
  void drop(Peer& peer, double t, const std::string& error) {
    for (size_t k = 0; k < peer.block->returnNames.size(); ++k)
      externals_[static_cast<size_t>(peer.block->firstSlot) + k] = std::nan("");
    char at[48];
    std::snprintf(at, sizeof at, "at t = %.6g s", t);
    notes_.push_back("ipc block '" + peer.block->path + "' " + at + ": " +
                     (error.empty() ? std::string("the peer sent the wrong number of values") : error) +
                     "; the run goes on and its outputs are empty from then on");
    peer.alive = false;
    peer.posted = false;
    peer.exchange->end();
  }
  std::vector<Peer> peers_;
  std::vector<double> externals_;     ///< by External slot; NaN while nothing came back
  std::vector<std::string>& notes_;
};

}  // namespace

SimulationResult simulate(const dae::BuiltModel& model, const RunRequest& request,
                          const solver::ProgressCallback& progress) {
  SimulationResult result;
  IpcExchanges ipc(model, request, result.notes);

  // Columns: the outputs (or all variables); outputs that need an unconnected IPC block's
  // returns are left out.
  std::vector<std::string> names;
  std::vector<expr::ExprPtr> exprs;
  if (request.allVariables) {
    names = model.allNames;
    exprs = dae::allVariableExpressions(model);
  } else {
    // One pass over the outputs: each kept, or listed under the first unconnected block it needs.
    std::vector<std::string> leftOut(model.ipcBlocks.size());
    for (size_t i = 0; i < model.outputNames.size(); ++i) {
      size_t needs = model.ipcBlocks.size();
      for (size_t b = 0; b < model.ipcBlocks.size() && needs == model.ipcBlocks.size(); ++b) {
        const auto& block = model.ipcBlocks[b];
        if (!ipc.connected(block.path) &&
            expr::usesExternal(model.outputExpressions[i], block.firstSlot, static_cast<int>(block.returnNames.size())))
          needs = b;
      }
      if (needs < model.ipcBlocks.size()) {
        leftOut[needs] += (leftOut[needs].empty() ? "" : ", ") + model.outputNames[i];
        continue;
      }
      names.push_back(model.outputNames[i]);
      exprs.push_back(model.outputExpressions[i]);
    }
    for (size_t b = 0; b < model.ipcBlocks.size(); ++b)
      if (!leftOut[b].empty())
        result.notes.push_back("outputs " + leftOut[b] + " need ipc block '" + model.ipcBlocks[b].path +
                               "' connected (ergon run --visual); they are left out");
    if (request.outputsAndVariables) {
      std::vector<expr::ExprPtr> variables = dae::allVariableExpressions(model);
      names.insert(names.end(), model.allNames.begin(), model.allNames.end());
      exprs.insert(exprs.end(), variables.begin(), variables.end());
    }
  }
  result.table.columns.push_back("t");
  result.table.columns.insert(result.table.columns.end(), names.begin(), names.end());

  // Each sample: evaluate the chosen expressions at the solution point into a row.
  dae::OutputEvaluator evaluator(exprs, model.solvedSystem.tables);
  std::vector<double> values(static_cast<size_t>(evaluator.size()));
  auto addRow = [&](double t, const double* y, const double* yp) {
    evaluator.evaluate(t, y, yp, ipc.externals(), values.data());
    std::vector<double> row;
    row.reserve(values.size() + 1);
    row.push_back(t);
    row.insert(row.end(), values.begin(), values.end());
    result.table.rows.push_back(std::move(row));
  };

  // With IPC peers a sample's row waits for their answers: the inputs go out at once, the
  // integration goes on to the next output time meanwhile, and the row is made when the
  // answers have been read (before the next inputs go out: still one exchange at a time).
  const size_t n = model.solvedSystem.unknowns.size();
  struct PendingSample {
    bool waiting = false;
    double t = 0.0;
    std::vector<double> y, yp;
  } pending;
  auto finishPending = [&] {
    if (!pending.waiting) return;
    pending.waiting = false;
    ipc.collect();
    addRow(pending.t, pending.y.data(), pending.yp.data());
  };
  auto sink = [&](double t, const double* y, const double* yp) {
    finishPending();
    if (!ipc.post(t, y, yp)) {
      addRow(t, y, yp);
      return;
    }
    pending.waiting = true;
    pending.t = t;
    pending.y.assign(y, y + n);
    pending.yp.assign(yp, yp + n);
  };

  // States whose start the constraints fix (index reduction): compare with what was given.
  std::vector<int> fixedByConstraints;
  std::vector<expr::ExprPtr> fixedExprs;
  for (const auto& name : model.indexReduction.statesMadeAlgebraic) {
    auto it = std::find(model.allNames.begin(), model.allNames.end(), name);
    if (it == model.allNames.end()) continue;
    int i = static_cast<int>(it - model.allNames.begin());
    fixedByConstraints.push_back(i);
    fixedExprs.push_back(dae::solvedExpression(model, expr::variable(i)));
  }
  dae::OutputEvaluator startCheck(fixedExprs, model.solvedSystem.tables);
  std::vector<double> startValues(fixedExprs.size());
  bool firstSample = true;
  auto checkedSink = [&](double t, const double* y, const double* yp) {
    if (firstSample && !fixedExprs.empty()) {
      startCheck.evaluate(t, y, yp, startValues.data());
      std::string list;
      int count = 0;
      for (size_t k = 0; k < fixedExprs.size(); ++k) {
        double given = model.flat.system.unknowns[static_cast<size_t>(fixedByConstraints[k])].start;
        if (std::fabs(startValues[k] - given) > 1e-9 * std::max(1.0, std::fabs(given))) {
          char text[64];
          std::snprintf(text, sizeof text, " (given %.6g, consistent %.6g)", given, startValues[k]);
          if (count < 3) list += (count ? ", " : "") + model.allNames[static_cast<size_t>(fixedByConstraints[k])] + text;
          ++count;
        }
      }
      if (count > 0)
        result.notes.push_back("the constraints fix the start of " + std::to_string(count) +
                               (count == 1 ? " state" : " states") + " differently from the model: " + list +
                               (count > 3 ? ", and " + std::to_string(count - 3) + " more (ergon check lists them)" : ""));
    }
    firstSample = false;
    sink(t, y, yp);
  };

  // Start values: the model's, carried over to states that index reduction introduced.
  std::vector<double> y0 = model.dae->startValues();
  std::vector<double> yp0(y0.size(), 0.0);
  std::string transferNote = dae::transferStartValues(model, request.solver.tStart, y0, yp0);
  if (!transferNote.empty()) result.notes.push_back(transferNote);
  auto start = std::chrono::steady_clock::now();
  result.run = solver::integrate(*model.dae, y0, yp0, request.solver, checkedSink, progress);
  finishPending();
  result.solveSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

std::string toCsv(const ResultTable& table) {
  std::string out;
  for (size_t i = 0; i < table.columns.size(); ++i) out += (i ? "," : "") + table.columns[i];
  out += "\n";
  char buffer[40];
  for (const auto& row : table.rows) {
    for (size_t i = 0; i < row.size(); ++i) {
      if (i) out += ",";
      if (std::isfinite(row[i])) {
        // Shortest text that reads back exactly.
        auto result = std::to_chars(buffer, buffer + sizeof buffer, row[i]);
        out.append(buffer, result.ptr);
      } else if (!std::isnan(row[i])) {
        out += row[i] > 0 ? "inf" : "-inf";
      }
    }
    out += "\n";
  }
  return out;
}

void writeCsv(const ResultTable& table, const std::string& path) {
  writeFileAtomically(path, toCsv(table));
}

}  // namespace ergon::sim
