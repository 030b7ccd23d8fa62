#include "ergon/sweep/sweep.h"

#include <algorithm>
#include <cmath>
#include <future>
#include <limits>

#include "ergon/base/error.h"
#include "ergon/ipc/message.h"

namespace ergon::sweep {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A number as a CSV field: its shortest exact text, empty for NaN.
void appendField(std::string& out, double value) {
  out += ',';
  if (!std::isnan(value)) ipc::appendNumber(out, value);
}

// A text as a CSV field, quoted when it holds a comma, a quote or a line break.
void appendText(std::string& out, const std::string& text) {
  out += ',';
  if (text.find_first_of(",\"\n\r") == std::string::npos) {
    out += text;
    return;
  }
  out += '"';
  for (char c : text) {
    if (c == '"') out += '"';
    out += c == '\n' || c == '\r' ? ' ' : c;
  }
  out += '"';
}

// The columns a run of `model` writes (t first), from a run cancelled before its first step.
std::vector<std::string> runColumns(const dae::BuiltModel& model, const RequestMaker& makeRequest) {
  sim::RunRequest request = makeRequest(model);
  std::vector<std::string> columns;
  request.stream.columns = [&](const std::vector<std::string>& c) { columns = c; };
  request.stream.row = [](const std::vector<double>&) {};
  request.keepRows = false;
  sim::simulate(model, request, [](double, double) { return false; });
  return columns;
}

}  // namespace

Sweep::Sweep(SweepSetup setup) : setup_(std::move(setup)) {
  // One build for the runs when it may serve them: its base model is the model the varied
  // names are checked on and the columns are taken from (the runs' values, not the file's).
  std::shared_ptr<SharedBuild> shared;
  if (setup_.shareBuild && !setup_.keepForListings && runCount() > 0) {
    try {
      shared = std::make_shared<SharedBuild>(setup_.modelFile, setup_.overrides, setup_.plan.names,
                                             baseValues(setup_.plan.values), setup_.arrayOverrides);
    } catch (const Error& e) {
      buildNote_ = std::string("every run is built on its own: the base values do not build (") +
                   e.what() + ")";
    }
  }
  dae::BuiltModel plain;
  if (!shared) {
    dae::BuildOptions options;
    options.overrides = setup_.overrides;
    options.arrayOverrides = setup_.arrayOverrides;
    plain = dae::buildModel(setup_.modelFile, options);
  }
  const dae::BuiltModel& model = shared ? shared->base() : plain;
  // Every varied name is a scalar parameter of the model.
  for (const auto& name : setup_.plan.names) {
    if (model.flat.parameters.count(name)) continue;
    std::string known;
    int listed = 0;
    for (const auto& [p, value] : model.flat.parameters)
      if (listed++ < 12) known += (known.empty() ? "" : ", ") + p;
    if (listed > 12) known += ", ...";
    throw InputError(setup_.modelFile + ": no parameter \"" + name + "\" to vary" +
                     (known.empty() ? " (the model has none)" : " (parameters: " + known + ")"));
  }
  columns_ = runColumns(model, setup_.request);
  if (!columns_.empty()) columns_.erase(columns_.begin());
  if (shared) shareOneBuild(std::move(shared));
}

// One build for the runs (docs/sweeps.md, "One build for many runs"): made at base values,
// each run's values checked against its guards before any run starts, and verified against a
// build of its own for another run's values on a thread beside the first runs.
void Sweep::shareOneBuild(std::shared_ptr<SharedBuild> shared) {
  const std::vector<std::vector<double>>& runs = setup_.plan.values;
  served_.assign(runs.size(), 0);
  if (!shared->refused().empty()) {
    buildNote_ = "every run is built on its own: " + shared->refused();
    return;
  }
  // The guards of every run; the served run farthest from the base values is built on its
  // own as well and compared with the model the shared build makes for it: a place of the
  // build that kept no recipe would show there.
  std::vector<std::string> reasons(runs.size());
  const std::vector<double> base = baseValues(runs);
  int probe = -1;
  double farthest = -1.0;
  for (size_t i = 0; i < runs.size(); ++i) {
    reasons[i] = shared->check(runs[i]);
    if (!reasons[i].empty()) continue;
    double distance = 0.0;
    for (size_t k = 0; k < base.size(); ++k)
      distance += std::fabs(runs[i][k] - base[k]) / (std::fabs(base[k]) + 1e-300);
    if (distance > farthest) {
      farthest = distance;
      probe = static_cast<int>(i);
    }
  }
  if (probe < 0) {
    buildNote_ =
        "every run is built on its own: no run's values keep the decisions of the "
        "build (" +
        reasons.front() + ")";
    return;
  }
  int count = 0, listed = 0;
  std::string alone;
  for (size_t i = 0; i < runs.size(); ++i) {
    served_[i] = reasons[i].empty() ? 1 : 0;
    count += served_[i];
    if (reasons[i].empty()) continue;
    if (listed++ < 3)
      alone += (alone.empty() ? "" : "; ") + std::string("run ") + std::to_string(i + 1) + ": " +
               reasons[i];
    else if (listed == 4)
      alone += "; ...";
  }
  buildNote_ =
      "one build serves " + std::to_string(count) + " of " + std::to_string(runs.size()) + " runs";
  if (!alone.empty()) buildNote_ += "; the others are built on their own (" + alone + ")";
  shared_ = shared;

  // The verification, on its own thread: everything it reads is its own copy.
  dae::BuildOptions options;
  options.overrides = setup_.overrides;
  options.arrayOverrides = setup_.arrayOverrides;
  const std::vector<double> values = runs[static_cast<size_t>(probe)];
  for (size_t k = 0; k < setup_.plan.names.size(); ++k)
    options.overrides[setup_.plan.names[k]] = values[k];
  verification_ = std::async(
      std::launch::async,
      [shared, options, values, probe, file = setup_.modelFile,
       difference = setup_.difference]() -> std::string {
        const std::string run = "run " + std::to_string(probe + 1);
        try {
          const dae::BuiltModel fresh = dae::buildModel(file, options);
          const std::string d = difference(*shared->modelFor(values, true), fresh);
          return d.empty() ? d : "a place of the build keeps no recipe (" + run + ": " + d + ")";
        } catch (const Error& e) {
          return run + " does not build on its own (" + e.what() + ")";
        }
      });
}

void Sweep::settle() const {
  std::call_once(settled_, [this] {
    if (!verification_.valid()) return;
    const std::string why = verification_.get();
    if (why.empty()) return;
    buildNote_ = "every run is built on its own: " + why;
    verificationFailed_ = true;
  });
}

bool Sweep::servedBeforeVerification(int index) const {
  return shared_ && served_[static_cast<size_t>(index)] != 0;
}

bool Sweep::sharesBuild(int index) const {
  settle();
  return !verificationFailed_ && servedBeforeVerification(index);
}

const std::string& Sweep::buildNote() const {
  settle();
  return buildNote_;
}

// A served run is made while the verification may still be running, and made again on its
// own build when the verification finds a difference.
RunRecord Sweep::run(int index) const {
  ERGON_ASSERT(index >= 0 && index < runCount());
  const bool served = servedBeforeVerification(index);
  RunRecord record = runWith(index, served);
  if (served && !sharesBuild(index)) record = runWith(index, false);
  return record;
}

RunRecord Sweep::runWith(int index, bool served) const {
  RunRecord record;
  record.index = index;
  const size_t n = columns_.size();
  record.finals.assign(n, kNaN);
  record.mins.assign(n, kNaN);
  record.maxs.assign(n, kNaN);
  try {
    // The model with this run's values on top of --set: what ergon run --set builds.
    dae::BuildOptions options;
    options.overrides = setup_.overrides;
    options.arrayOverrides = setup_.arrayOverrides;
    options.keepForListings = setup_.keepForListings;
    const auto& values = setup_.plan.values[static_cast<size_t>(index)];
    for (size_t k = 0; k < values.size(); ++k)
      options.overrides[setup_.plan.names[k]] = values[k];
    std::shared_ptr<const dae::BuiltModel> shared;
    if (served) shared = shared_->modelFor(values);
    const dae::BuiltModel own =
        shared ? dae::BuiltModel() : dae::buildModel(setup_.modelFile, options);
    const dae::BuiltModel& model = shared ? *shared : own;

    // The rows as ergon run writes them, the statistics as they come.
    sim::RunRequest request = setup_.request(model);
    bool sameColumns = true;
    request.stream.columns = [&](const std::vector<std::string>& columns) {
      sameColumns = columns.size() == n + 1 &&
                    std::equal(columns.begin() + 1, columns.end(), columns_.begin());
      sim::appendCsvHeader(record.csv, columns);
    };
    request.stream.row = [&](const std::vector<double>& row) {
      sim::appendCsvRow(record.csv, row);
      if (!sameColumns) return;
      for (size_t c = 0; c < n; ++c) {
        const double v = row[c + 1];
        record.finals[c] = v;
        if (std::isnan(v)) continue;
        if (!(record.mins[c] <= v)) record.mins[c] = v;
        if (!(record.maxs[c] >= v)) record.maxs[c] = v;
      }
    };
    request.keepRows = false;
    const sim::SimulationResult result = sim::simulate(model, request);
    if (!sameColumns) {
      std::string names;
      for (const auto& name : setup_.plan.names)
        names += (names.empty() ? "" : ", ") + name;
      record.status = "error";
      record.message = "the values of " + names +
                       " change the model's columns (a parameter that changes the structure "
                       "cannot be swept)";
      record.csv.clear();
      record.finals.assign(n, kNaN);
      record.mins.assign(n, kNaN);
      record.maxs.assign(n, kNaN);
      return record;
    }
    record.hasCsv = true;
    record.rows = result.rowCount;
    record.steps = result.run.statistics.steps;
    switch (result.run.status) {
      case solver::RunStatus::Failed:
        record.status = "failed";
        break;
      case solver::RunStatus::Cancelled:
        record.status = "cancelled";
        break;
      default:
        record.status = "ok";
    }
    record.message = result.run.message;
  } catch (const Error& e) {
    record.status = "error";
    record.message = e.what();
    record.hasCsv = false;
    record.csv.clear();
  }
  return record;
}

std::string Sweep::summaryHeader() const {
  std::string out = "run";
  for (const auto& name : setup_.plan.names)
    out += "," + name;
  out += ",status,steps";
  for (const auto& c : columns_)
    out += "," + c + "_final," + c + "_min," + c + "_max";
  out += ",message\n";
  return out;
}

std::string Sweep::rowPrefix(int index) const {
  std::string out = std::to_string(index + 1);
  for (double v : setup_.plan.values[static_cast<size_t>(index)])
    appendField(out, v);
  out += ',';
  return out;
}

std::string Sweep::summaryRow(const RunRecord& record) const {
  std::string out = rowPrefix(record.index);
  out += record.status;
  out += ',';
  if (record.hasCsv) out += std::to_string(record.steps);
  for (size_t c = 0; c < columns_.size(); ++c) {
    appendField(out, record.finals[c]);
    appendField(out, record.mins[c]);
    appendField(out, record.maxs[c]);
  }
  appendText(out, record.message);
  out += '\n';
  return out;
}

}  // namespace ergon::sweep
