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

// The first of equals farthest from the base values, among the eligible runs.
int farthestRun(const std::vector<std::vector<double>>& runs, const std::vector<double>& base,
                const std::function<bool(size_t)>& eligible) {
  int farthest = -1;
  double distance = -1.0;
  for (size_t i = 0; i < runs.size(); ++i) {
    if (!eligible(i)) continue;
    double d = 0.0;
    for (size_t k = 0; k < base.size(); ++k)
      d += std::fabs(runs[i][k] - base[k]) / (std::fabs(base[k]) + 1e-300);
    if (d > distance) {
      distance = d;
      farthest = static_cast<int>(i);
    }
  }
  return farthest;
}

bool triesSharedBuild(const SweepSetup& setup) {
  return setup.shareBuild && !setup.keepForListings && !setup.plan.values.empty();
}

Sweep::Sweep(SweepSetup setup, HeadStart headStart) : setup_(std::move(setup)) {
  // One build for the runs when it may serve them: its base model is the model the varied
  // names are checked on and the columns are taken from (the runs' values, not the file's).
  std::shared_ptr<SharedBuild> shared;
  if (triesSharedBuild(setup_)) {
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
  if (shared) shareOneBuild(std::move(shared), headStart);
}

// One build for the runs (docs/sweeps.md, "One build for many runs"): made at base values,
// each run's values checked against its guards before any run starts, and verified against a
// build of its own for another run's values: the head start's probe when the build serves it,
// else one made on a thread beside the first runs.
void Sweep::shareOneBuild(std::shared_ptr<SharedBuild> shared, const HeadStart& headStart) {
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
  for (size_t i = 0; i < runs.size(); ++i)
    reasons[i] = shared->check(runs[i]);
  const int probe =
      farthestRun(runs, baseValues(runs), [&](size_t i) { return reasons[i].empty(); });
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
  // The head start's runs were made on their own builds while this one was made.
  std::string early;
  for (int i : headStart.runs) {
    if (!served_[static_cast<size_t>(i)]) continue;
    served_[static_cast<size_t>(i)] = 0;
    early += (early.empty() ? "" : ", ") + std::to_string(i + 1);
  }
  if (!early.empty())
    buildNote_ += " (built on their own while it was made: run" +
                  std::string(early.find(',') == std::string::npos ? " " : "s ") + early + ")";
  shared_ = shared;

  // The verification: everything it reads is its own copy. It compares with the head start's
  // build of the probe when there is one (when the first served run is done), else builds
  // the probe on a thread of its own now.
  const std::vector<double> values = runs[static_cast<size_t>(probe)];
  const std::string run = "run " + std::to_string(probe + 1);
  auto compare =
      [shared, values, run, difference = setup_.difference](
          const std::function<std::shared_ptr<const dae::BuiltModel>()>& fresh) -> std::string {
    try {
      const std::shared_ptr<const dae::BuiltModel> model = fresh();
      const std::string d = difference(*shared->modelFor(values, true), *model);
      return d.empty() ? d : "a place of the build keeps no recipe (" + run + ": " + d + ")";
    } catch (const Error& e) {
      return run + " does not build on its own (" + e.what() + ")";
    }
  };
  if (probe == headStart.probe && headStart.probeModel.valid()) {
    verification_ = std::async(std::launch::deferred, [compare, model = headStart.probeModel] {
      return compare([&] { return model.get(); });
    });
    return;
  }
  dae::BuildOptions options;
  options.overrides = setup_.overrides;
  options.arrayOverrides = setup_.arrayOverrides;
  for (size_t k = 0; k < setup_.plan.names.size(); ++k)
    options.overrides[setup_.plan.names[k]] = values[k];
  verification_ = std::async(std::launch::async, [compare, options, file = setup_.modelFile] {
    return compare(
        [&] { return std::make_shared<const dae::BuiltModel>(dae::buildModel(file, options)); });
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

namespace {

// The build options of run `index`: its values on top of --set, as ergon run --set builds.
dae::BuildOptions runOptions(const SweepSetup& setup, int index, bool listable) {
  dae::BuildOptions options;
  options.overrides = setup.overrides;
  options.arrayOverrides = setup.arrayOverrides;
  options.keepForListings = listable;
  const auto& values = setup.plan.values[static_cast<size_t>(index)];
  for (size_t k = 0; k < values.size(); ++k)
    options.overrides[setup.plan.names[k]] = values[k];
  return options;
}

// Runs run `index` on `model`: the rows as ergon run writes them, the statistics of the
// run's own columns as they come.
RunRecord runOn(const SweepSetup& setup, int index, const dae::BuiltModel& model) {
  RunRecord record;
  record.index = index;
  sim::RunRequest request = setup.request(model);
  request.stream.columns = [&](const std::vector<std::string>& columns) {
    record.columns.assign(columns.begin() + (columns.empty() ? 0 : 1), columns.end());
    const size_t n = record.columns.size();
    record.finals.assign(n, kNaN);
    record.mins.assign(n, kNaN);
    record.maxs.assign(n, kNaN);
    sim::appendCsvHeader(record.csv, columns);
  };
  request.stream.row = [&](const std::vector<double>& row) {
    sim::appendCsvRow(record.csv, row);
    for (size_t c = 0; c < record.columns.size(); ++c) {
      const double v = row[c + 1];
      record.finals[c] = v;
      if (std::isnan(v)) continue;
      if (!(record.mins[c] <= v)) record.mins[c] = v;
      if (!(record.maxs[c] >= v)) record.maxs[c] = v;
    }
  };
  request.keepRows = false;
  const sim::SimulationResult result = sim::simulate(model, request);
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
  return record;
}

// A run refused before it ran: no file.
RunRecord errorRecord(int index, const std::string& message) {
  RunRecord record;
  record.index = index;
  record.status = "error";
  record.message = message;
  return record;
}

}  // namespace

RunRecord runBuiltAlone(const SweepSetup& setup, int index, bool listable,
                        std::promise<std::shared_ptr<const dae::BuiltModel>>* model) {
  std::shared_ptr<const dae::BuiltModel> built;
  try {
    built = std::make_shared<const dae::BuiltModel>(
        dae::buildModel(setup.modelFile, runOptions(setup, index, listable)));
  } catch (const Error& e) {
    if (model) model->set_exception(std::current_exception());
    return errorRecord(index, e.what());
  } catch (...) {
    if (model) model->set_exception(std::current_exception());
    throw;
  }
  if (model) model->set_value(built);
  try {
    return runOn(setup, index, *built);
  } catch (const Error& e) {
    return errorRecord(index, e.what());
  }
}

RunRecord Sweep::adopt(RunRecord record) const {
  // A run whose header was written: its columns must be the sweep's.
  const bool header = record.hasCsv && !record.csv.empty();
  if (header && record.columns != columns_) {
    std::string names;
    for (const auto& name : setup_.plan.names)
      names += (names.empty() ? "" : ", ") + name;
    record =
        errorRecord(record.index, "the values of " + names +
                                      " change the model's columns (a parameter that changes the "
                                      "structure cannot be swept)");
  }
  if (!record.hasCsv) record.csv.clear();
  if (!record.hasCsv || record.csv.empty()) {
    const size_t n = columns_.size();
    record.columns = columns_;
    record.finals.assign(n, kNaN);
    record.mins.assign(n, kNaN);
    record.maxs.assign(n, kNaN);
  }
  return record;
}

RunRecord Sweep::runWith(int index, bool served) const {
  if (!served) return adopt(runBuiltAlone(setup_, index, setup_.keepForListings));
  try {
    const std::shared_ptr<const dae::BuiltModel> model =
        shared_->modelFor(setup_.plan.values[static_cast<size_t>(index)]);
    return adopt(runOn(setup_, index, *model));
  } catch (const Error& e) {
    return adopt(errorRecord(index, e.what()));
  }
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
