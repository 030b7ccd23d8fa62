#include "ergon/sweep/csv_compare.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <tuple>

#include "ergon/base/error.h"
#include "ergon/base/file_io.h"
#include "ergon/ipc/message.h"

namespace ergon::sweep {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The index of column `name` in `table`, or -1.
int columnIndex(const sim::ResultTable& table, const std::string& name) {
  auto it = std::find(table.columns.begin(), table.columns.end(), name);
  return it == table.columns.end() ? -1 : static_cast<int>(it - table.columns.begin());
}

// Column `c` of `table` at time t, linear between the samples around it (t within range).
double valueAt(const sim::ResultTable& table, int c, double t) {
  const auto& rows = table.rows;
  auto it = std::lower_bound(rows.begin(), rows.end(), t,
                             [](const std::vector<double>& row, double x) { return row[0] < x; });
  if (it == rows.end()) return rows.back()[static_cast<size_t>(c)];
  if ((*it)[0] == t || it == rows.begin()) return (*it)[static_cast<size_t>(c)];
  const auto& lo = *(it - 1);
  const auto& hi = *it;
  const double w = (t - lo[0]) / (hi[0] - lo[0]);
  return lo[static_cast<size_t>(c)] + w * (hi[static_cast<size_t>(c)] - lo[static_cast<size_t>(c)]);
}

// The rows of a's times that lie within b's time range.
std::vector<size_t> commonRows(const sim::ResultTable& a, const sim::ResultTable& b) {
  std::vector<size_t> rows;
  if (a.rows.empty() || b.rows.empty()) return rows;
  const double t0 = b.rows.front()[0], t1 = b.rows.back()[0];
  for (size_t i = 0; i < a.rows.size(); ++i)
    if (a.rows[i][0] >= t0 && a.rows[i][0] <= t1) rows.push_back(i);
  return rows;
}

// A path's points (rows where all three coordinates are there).
std::vector<std::array<double, 3>> pathPoints(const sim::ResultTable& table,
                                              const std::array<int, 3>& c) {
  std::vector<std::array<double, 3>> points;
  for (const auto& row : table.rows) {
    std::array<double, 3> p{row[static_cast<size_t>(c[0])], row[static_cast<size_t>(c[1])],
                            row[static_cast<size_t>(c[2])]};
    if (!std::isnan(p[0]) && !std::isnan(p[1]) && !std::isnan(p[2])) points.push_back(p);
  }
  return points;
}

double distance(const std::array<double, 3>& p, const std::array<double, 3>& q) {
  return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                   (p[2] - q[2]) * (p[2] - q[2]));
}

// The directed Hausdorff distance from P to Q: the largest distance of a point of P to Q.
double directedHausdorff(const std::vector<std::array<double, 3>>& p,
                         const std::vector<std::array<double, 3>>& q) {
  double worst = 0.0;
  for (const auto& x : p) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& y : q)
      nearest = std::min(nearest, distance(x, y));
    worst = std::max(worst, nearest);
  }
  return worst;
}

// The discrete Fréchet distance (Eiter and Mannila), one row of the table at a time.
double discreteFrechet(const std::vector<std::array<double, 3>>& p,
                       const std::vector<std::array<double, 3>>& q) {
  std::vector<double> previous(q.size()), current(q.size());
  for (size_t i = 0; i < p.size(); ++i) {
    for (size_t j = 0; j < q.size(); ++j) {
      const double d = distance(p[i], q[j]);
      double reach;
      if (i == 0 && j == 0)
        reach = d;
      else if (i == 0)
        reach = std::max(current[j - 1], d);
      else if (j == 0)
        reach = std::max(previous[0], d);
      else
        reach = std::max(std::min({previous[j], previous[j - 1], current[j - 1]}), d);
      current[j] = reach;
    }
    std::swap(previous, current);
  }
  return previous.back();
}

void appendJsonNumber(std::string& out, double v) {
  if (std::isfinite(v))
    ipc::appendNumber(out, v);
  else
    out += "null";
}

// A name as a JSON string.
void appendJsonString(std::string& out, const std::string& s) {
  out += '"';
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  out += '"';
}

}  // namespace

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> fields;
  size_t start = 0;
  for (;;) {
    const size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

sim::ResultTable readCsvTable(const std::string& path) {
  return parseCsvTable(readFile(path), path);
}

sim::ResultTable parseCsvTable(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  sim::ResultTable table;
  std::string line;
  if (!std::getline(in, line) || line.empty())
    throw InputError(path + ": empty (a CSV file with a header t,<names> is expected)");
  table.columns = splitCsvLine(line);
  if (table.columns[0] != "t") throw InputError(path + ":1: the first column is not t");
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::vector<std::string> fields = splitCsvLine(line);
    if (fields.size() != table.columns.size())
      throw InputError(path + ":" + std::to_string(number) + ": " + std::to_string(fields.size()) +
                       " fields where the header has " + std::to_string(table.columns.size()));
    std::vector<double> row;
    row.reserve(fields.size());
    for (size_t k = 0; k < fields.size(); ++k) {
      const std::string& f = fields[k];
      if (f.empty()) {
        row.push_back(kNaN);
        continue;
      }
      char* end = nullptr;
      const double v = std::strtod(f.c_str(), &end);
      if (*end != '\0')
        throw InputError(path + ":" + std::to_string(number) + ": column " + table.columns[k] +
                         ": \"" + f.substr(0, 40) + "\" is not a number");
      row.push_back(v);
    }
    if (std::isnan(row[0]) || (!table.rows.empty() && !(row[0] >= table.rows.back()[0])))
      throw InputError(path + ":" + std::to_string(number) + ": t does not increase");
    table.rows.push_back(std::move(row));
  }
  return table;
}

Comparison compareTables(const sim::ResultTable& a, const sim::ResultTable& b,
                         const std::vector<std::string>& columns,
                         const std::vector<std::string>& path) {
  // The columns compared: those named, or all they share.
  std::vector<std::string> names = columns;
  if (names.empty())
    for (size_t k = 1; k < a.columns.size(); ++k)
      if (columnIndex(b, a.columns[k]) >= 0) names.push_back(a.columns[k]);
  auto both = [&](const std::string& name) {
    const int ia = columnIndex(a, name), ib = columnIndex(b, name);
    if (ia < 1 || ib < 1)
      throw InputError("column \"" + name + "\" is not in " +
                       (ia < 1 ? "the first" : "the second") + " file");
    return std::pair<int, int>{ia, ib};
  };
  const std::vector<size_t> rows = commonRows(a, b);
  if (rows.empty()) throw InputError("the two files have no common times");

  Comparison result;
  for (const auto& name : names) {
    const auto [ia, ib] = both(name);
    ColumnDifference d;
    d.name = name;
    double sum = 0.0;
    for (size_t r : rows) {
      const double va = a.rows[r][static_cast<size_t>(ia)];
      const double vb = valueAt(b, ib, a.rows[r][0]);
      if (std::isnan(va) || std::isnan(vb)) continue;
      const double diff = std::fabs(vb - va);
      d.max = std::max(d.max, diff);
      sum += diff * diff;
      ++d.samples;
    }
    d.rms = d.samples ? std::sqrt(sum / static_cast<double>(d.samples)) : kNaN;
    if (!d.samples) d.max = kNaN;
    result.columns.push_back(d);
  }

  if (!path.empty()) {
    if (path.size() != 3) throw InputError("--path: give three columns X,Y,Z");
    std::array<int, 3> ca{}, cb{};
    for (size_t k = 0; k < 3; ++k)
      std::tie(ca[k], cb[k]) = both(path[k]);
    PathDistance p;
    double sum = 0.0;
    size_t count = 0;
    for (size_t r : rows) {
      const double t = a.rows[r][0];
      std::array<double, 3> pa{}, pb{};
      for (size_t k = 0; k < 3; ++k) {
        pa[k] = a.rows[r][static_cast<size_t>(ca[k])];
        pb[k] = valueAt(b, cb[k], t);
      }
      const double d = distance(pa, pb);
      if (std::isnan(d)) continue;
      p.max = std::max(p.max, d);
      sum += d * d;
      ++count;
    }
    p.rms = count ? std::sqrt(sum / static_cast<double>(count)) : kNaN;
    const auto pointsA = pathPoints(a, ca), pointsB = pathPoints(b, cb);
    if (pointsA.empty() || pointsB.empty())
      throw InputError("--path: a file has no sample with all three coordinates");
    p.hausdorff =
        std::max(directedHausdorff(pointsA, pointsB), directedHausdorff(pointsB, pointsA));
    p.frechet = discreteFrechet(pointsA, pointsB);
    result.path = p;
  }
  return result;
}

std::string comparisonJson(const Comparison& c) {
  std::string out = "{\"columns\": {";
  for (size_t k = 0; k < c.columns.size(); ++k) {
    if (k) out += ", ";
    appendJsonString(out, c.columns[k].name);
    out += ": {\"max\": ";
    appendJsonNumber(out, c.columns[k].max);
    out += ", \"rms\": ";
    appendJsonNumber(out, c.columns[k].rms);
    out += "}";
  }
  out += "}";
  if (c.path) {
    out += ", \"path\": {\"rms\": ";
    appendJsonNumber(out, c.path->rms);
    out += ", \"max\": ";
    appendJsonNumber(out, c.path->max);
    out += ", \"hausdorff\": ";
    appendJsonNumber(out, c.path->hausdorff);
    out += ", \"frechet\": ";
    appendJsonNumber(out, c.path->frechet);
    out += "}";
  }
  out += "}\n";
  return out;
}

std::string comparisonText(const Comparison& c) {
  std::string out;
  char line[256];
  if (!c.columns.empty()) {
    std::snprintf(line, sizeof line, "%-24s %14s %14s %9s\n", "column", "max |b-a|", "rms",
                  "samples");
    out += line;
  }
  for (const auto& d : c.columns) {
    std::snprintf(line, sizeof line, "%-24s %14.6g %14.6g %9zu\n", d.name.c_str(), d.max, d.rms,
                  d.samples);
    out += line;
  }
  if (c.path) {
    std::snprintf(line, sizeof line,
                  "path: rms %.6g, max %.6g (pointwise at common times); Hausdorff %.6g, "
                  "discrete Frechet %.6g\n",
                  c.path->rms, c.path->max, c.path->hausdorff, c.path->frechet);
    out += line;
  }
  return out;
}

}  // namespace ergon::sweep
