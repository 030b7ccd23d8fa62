#include "results_file.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "ergon/base/error.h"

namespace ergon::visual {
namespace {

// The comma-separated fields of `line` (a trailing CR removed, each field trimmed of blanks).
std::vector<std::string> splitFields(std::string line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::vector<std::string> fields;
  std::size_t from = 0;
  for (;;) {
    const std::size_t comma = line.find(',', from);
    std::string f =
        line.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
    const std::size_t a = f.find_first_not_of(" \t");
    const std::size_t b = f.find_last_not_of(" \t");
    fields.push_back(a == std::string::npos ? std::string() : f.substr(a, b - a + 1));
    if (comma == std::string::npos) break;
    from = comma + 1;
  }
  return fields;
}

bool blank(const std::string& line) {
  return line.find_first_not_of(" \t\r") == std::string::npos;
}

// Row values at `t` of `rows` over `times`: linear between the rows around it, the ends outside.
std::vector<double> interpolated(const std::vector<double>& times,
                                 const std::vector<std::vector<double>>& rows, std::size_t i,
                                 double t) {
  if (!(t > times.front())) return rows.front();
  if (t >= times.back()) return rows.back();
  const double w = (t - times[i]) / (times[i + 1] - times[i]);
  std::vector<double> v(rows[i].size());
  for (std::size_t j = 0; j < v.size(); ++j)
    v[j] = rows[i][j] + w * (rows[i + 1][j] - rows[i][j]);
  return v;
}

// [W] effort x rate per row and joint, the rate by central differences (one-sided at the ends).
std::vector<std::vector<double>> powerOf(const Results& r,
                                         const std::vector<std::vector<double>>& efforts) {
  std::vector<std::vector<double>> power(r.rows());
  for (std::size_t i = 0; i < r.rows(); ++i) {
    const std::size_t a = i > 0 ? i - 1 : i, b = i + 1 < r.rows() ? i + 1 : i;
    power[i].assign(efforts[i].size(), 0.0);
    if (a == b) continue;  // one row: no rate
    for (std::size_t j = 0; j < efforts[i].size(); ++j) {
      const double rate = (r.joints[b][j] - r.joints[a][j]) / (r.times[b] - r.times[a]);
      power[i][j] = efforts[i][j] * rate;
    }
  }
  return power;
}

}  // namespace

std::vector<double> Results::jointsAt(double t) const {
  return interpolated(times, joints, rowAt(t), t);
}

std::vector<double> Results::powerAt(double t) const {
  return power.empty() ? std::vector<double>() : interpolated(times, power, rowAt(t), t);
}

double Results::largestPower() const {
  double largest = 0.0;
  for (const std::vector<double>& row : power)
    for (double p : row)
      largest = std::max(largest, std::abs(p));
  return largest;
}

std::size_t Results::rowAt(double t) const {
  const auto after = std::upper_bound(times.begin(), times.end(), t);
  return after == times.begin() ? 0 : static_cast<std::size_t>(after - times.begin()) - 1;
}

Results readResults(const std::string& file, const std::vector<std::string>& jointNames,
                    const std::vector<std::string>& effortColumns) {
  const std::string where = "ergon-visual: " + file;
  std::ifstream in(file);
  if (!in) throw InputError(where + ": cannot open the results file (--replay)");
  const auto fail = [&](int line, const std::string& what) {
    return InputError(where + ":" + std::to_string(line) + ": " + what);
  };

  // The header: t, then the names.
  std::string text;
  int lineNo = 0;
  if (!std::getline(in, text) || blank(text))
    throw fail(1, "expected the header 't,<names>' of an 'ergon run' CSV");
  lineNo = 1;
  const std::vector<std::string> header = splitFields(text);
  if (header.front() != "t")
    throw fail(1, "the first column is '" + header.front() + "', expected 't'");
  const std::size_t n = jointNames.size();

  // The column of each joint: by name, or by position when no name matches.
  Results results;
  results.file = file;
  std::vector<std::size_t> column(n);
  std::size_t matched = 0;
  std::string missing;
  for (std::size_t j = 0; j < n; ++j) {
    const auto it = std::find(header.begin() + 1, header.end(), jointNames[j]);
    if (it != header.end()) {
      column[j] = static_cast<std::size_t>(it - header.begin());
      ++matched;
    } else if (missing.empty()) {
      missing = jointNames[j];
    }
  }
  if (matched == 0 && n > 0) {
    if (header.size() - 1 < n)
      throw fail(1, "no column is named after a joint of the script and there are only " +
                        std::to_string(header.size() - 1) + " columns after t for its " +
                        std::to_string(n) + " joints");
    for (std::size_t j = 0; j < n; ++j)
      column[j] = j + 1;
    results.byPosition = true;
  } else if (matched < n) {
    throw fail(1, "no column '" + missing + "' (joint " +
                      std::to_string(std::find(jointNames.begin(), jointNames.end(), missing) -
                                     jointNames.begin() + 1) +
                      " of the script)");
  }
  for (std::size_t j = 0; j < n; ++j)
    results.jointColumns.push_back(header[column[j]]);
  // The drive efforts' columns, for the power.
  std::vector<std::size_t> effortColumn;
  for (const std::string& name : effortColumns) {
    const auto it = std::find(header.begin() + 1, header.end(), name);
    if (it == header.end()) throw fail(1, "no column '" + name + "' (--power)");
    effortColumn.push_back(static_cast<std::size_t>(it - header.begin()));
  }
  std::vector<std::vector<double>> efforts;

  // The rows.
  std::vector<double> values(header.size());
  while (std::getline(in, text)) {
    ++lineNo;
    if (blank(text)) continue;
    const std::vector<std::string> fields = splitFields(text);
    if (fields.size() != header.size())
      throw fail(lineNo, std::to_string(fields.size()) + " fields, the header has " +
                             std::to_string(header.size()));
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const std::string& f = fields[c];
      char* end = nullptr;
      values[c] = std::strtod(f.c_str(), &end);  // underflow is fine, overflow is inf
      if (f.empty() || end != f.c_str() + f.size())
        throw fail(lineNo, "column '" + header[c] + "': '" + f + "' is not a number");
    }
    if (!std::isfinite(values[0])) throw fail(lineNo, "t is not finite");
    if (!results.times.empty() && !(values[0] > results.times.back())) {
      std::ostringstream msg;
      msg << "t = " << values[0]
          << " does not increase (the row before has t = " << results.times.back() << ")";
      throw fail(lineNo, msg.str());
    }
    std::vector<double> q(n);
    for (std::size_t j = 0; j < n; ++j) {
      q[j] = values[column[j]];
      if (!std::isfinite(q[j]))
        throw fail(lineNo, "joint column '" + header[column[j]] + "' is not finite");
    }
    std::vector<double> e(effortColumn.size());
    for (std::size_t j = 0; j < e.size(); ++j) {
      e[j] = values[effortColumn[j]];
      if (!std::isfinite(e[j]))
        throw fail(lineNo, "effort column '" + header[effortColumn[j]] + "' is not finite");
    }
    results.times.push_back(values[0]);
    results.joints.push_back(std::move(q));
    efforts.push_back(std::move(e));
  }
  if (in.bad()) throw InputError(where + ": read error");
  if (results.times.empty()) throw fail(lineNo + 1, "no rows after the header");
  if (!effortColumns.empty()) results.power = powerOf(results, efforts);
  return results;
}

}  // namespace ergon::visual
