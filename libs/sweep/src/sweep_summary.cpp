#include "ergon/sweep/sweep_summary.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <sstream>

#include "ergon/base/error.h"
#include "ergon/base/file_io.h"
#include "ergon/sweep/csv_compare.h"
#include "ergon/sweep/hdf5_sweep_file.h"

namespace ergon::sweep {

std::vector<std::string> splitSummaryLine(const std::string& line, std::size_t fields) {
  std::vector<std::string> out;
  std::size_t at = 0;
  for (std::size_t k = 0; k + 1 < fields; ++k) {
    const std::size_t comma = line.find(',', at);
    if (comma == std::string::npos) break;
    out.push_back(line.substr(at, comma - at));
    at = comma + 1;
  }
  // The message: the rest, unquoted.
  std::string rest = at <= line.size() ? line.substr(at) : std::string();
  if (!rest.empty() && rest.back() == '\n') rest.pop_back();
  if (rest.size() >= 2 && rest.front() == '"' && rest.back() == '"') {
    std::string unquoted;
    for (std::size_t i = 1; i + 1 < rest.size(); ++i) {
      unquoted += rest[i];
      if (rest[i] == '"') ++i;  // "" is one quote
    }
    rest = unquoted;
  }
  out.push_back(rest);
  return out;
}

double SweepSummary::number(std::size_t row, std::size_t c) const {
  const std::string& f = rows.at(row).at(c);
  char* end = nullptr;
  const double v = std::strtod(f.c_str(), &end);
  return f.empty() || *end != '\0' ? std::numeric_limits<double>::quiet_NaN() : v;
}

int SweepSummary::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

std::string SweepSummary::runFile(std::size_t row) const {
  char name[48];
  std::snprintf(name, sizeof name, "/runs/run-%06d.csv", std::atoi(rows.at(row).at(0).c_str()));
  return dir + name;
}

bool SweepSummary::hasRun(std::size_t row) const {
  if (!hdf5.empty()) return hasHdf5Run(hdf5, std::atoi(rows.at(row).at(0).c_str()));
  std::error_code ec;
  return std::filesystem::is_regular_file(runFile(row), ec);
}

sim::ResultTable SweepSummary::runTable(std::size_t row) const {
  if (!hdf5.empty()) return readHdf5Run(hdf5, std::atoi(rows.at(row).at(0).c_str()));
  return readCsvTable(runFile(row));
}

SweepSummary readSweepSummary(const std::string& dir) {
  const std::string file = dir + "/summary.csv";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    if (std::filesystem::is_regular_file(dir + "/sweep.h5", ec))
      return readHdf5Summary(dir, dir + "/sweep.h5");
    throw InputError(file +
                     ": no summary here, nor a sweep.h5 (open the directory ergon sweep "
                     "--out wrote)");
  }
  SweepSummary s;
  s.dir = dir;
  std::istringstream in(readFile(file));
  std::string line;
  if (!std::getline(in, line)) throw InputError(file + ":1: empty");
  s.columns = splitCsvLine(line);
  const int status = s.column("status");
  if (s.columns.front() != "run" || status < 1 || s.columns.back() != "message")
    throw InputError(file + ":1: not a sweep's summary (expected run,<names>,status,...,message)");
  s.varied.assign(s.columns.begin() + 1, s.columns.begin() + status);
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::vector<std::string> fields = splitSummaryLine(line, s.columns.size());
    if (fields.size() != s.columns.size() || std::atoi(fields[0].c_str()) < 1)
      throw InputError(file + ":" + std::to_string(number) + ": not a line of this summary (" +
                       std::to_string(fields.size()) + " fields where the header has " +
                       std::to_string(s.columns.size()) + ")");
    s.rows.push_back(std::move(fields));
  }
  return s;
}

}  // namespace ergon::sweep
