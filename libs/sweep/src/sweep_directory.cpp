#include "ergon/sweep/sweep_directory.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "ergon/base/error.h"
#include "ergon/base/file_io.h"
#include "ergon/sweep/thread_sweep.h"

namespace ergon::sweep {

namespace {

// "run-000042" for index 41.
std::string runName(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "run-%06d", index + 1);
  return name;
}

}  // namespace

SweepDirectory::SweepDirectory(std::string dir) : dir_(std::move(dir)) {
  if (dir_.empty()) throw InputError("--out: give the sweep's directory");
  std::error_code ec;
  std::filesystem::create_directories(dir_ + "/runs", ec);
  if (ec) throw InputError("--out " + dir_ + ": cannot create the directory: " + ec.message());
  if (::access((dir_ + "/runs").c_str(), W_OK | X_OK) != 0)
    throw InputError("--out " + dir_ + ": cannot write there");
}

std::string SweepDirectory::runFile(int index) const {
  return dir_ + "/runs/" + runName(index) + ".csv";
}

std::string SweepDirectory::rowFile(int index) const {
  return dir_ + "/runs/" + runName(index) + ".row";
}

std::optional<std::string> SweepDirectory::completedRow(const Sweep& sweep, int index) const {
  const std::string path = rowFile(index);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  std::string row = readFile(path);
  const std::string prefix = sweep.rowPrefix(index);
  if (row.compare(0, prefix.size(), prefix) != 0 || row.empty() || row.back() != '\n')
    throw InputError("--resume: " + path + " is not of this sweep (run " +
                     std::to_string(index + 1) + " has other values); use another --out");
  return row;
}

void SweepDirectory::write(const RunRecord& record, const std::string& row) const {
  if (record.hasCsv) writeFileAtomically(runFile(record.index), record.csv);
  writeFileAtomically(rowFile(record.index), row);
}

void SweepDirectory::finish(const Sweep& sweep, const std::vector<std::string>& rows) const {
  writeFileAtomically(summaryFile(), summaryText(sweep, rows));
}

}  // namespace ergon::sweep
