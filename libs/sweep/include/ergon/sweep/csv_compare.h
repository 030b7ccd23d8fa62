#pragma once
// Comparing two runs' CSV files: per column differences at common times, and the distance
// between two paths in space (ergon compare).

#include <optional>
#include <string>
#include <vector>

#include "ergon/sim/simulation.h"

namespace ergon::sweep {

/// The comma-separated fields of one line, unquoted (ergon run's files quote nothing).
std::vector<std::string> splitCsvLine(const std::string& line);

/// Reads a CSV file as ergon run writes it (header "t,<names>", numbers, empty for a missing
/// value). Throws InputError naming the file and line of anything else.
sim::ResultTable readCsvTable(const std::string& path);
/// The same from the file's text; `path` names it in messages.
sim::ResultTable parseCsvTable(const std::string& text, const std::string& path);

/// One column's difference b - a at the common times.
struct ColumnDifference {
  std::string name;
  double max = 0.0;  ///< max |b - a|
  double rms = 0.0;  ///< sqrt(mean((b - a)^2))
  std::size_t samples = 0;
};

/// The distance between two paths in space (3 columns each).
struct PathDistance {
  double rms = 0.0;        ///< of the pointwise distance at the common times
  double max = 0.0;        ///< of the pointwise distance at the common times
  double hausdorff = 0.0;  ///< between the two sets of sampled points
  double frechet = 0.0;    ///< discrete Fréchet distance between the two sampled polylines
};

struct Comparison {
  std::vector<ColumnDifference> columns;
  std::optional<PathDistance> path;
};

/// Compares `b` with `a`. The common times are a's times within b's time range; b is
/// interpolated linearly there (exact when the grids are the same). Samples where either value
/// is missing are left out. `columns` empty: every column the two have in common (t aside).
/// `path`: three column names (x, y, z) or none. Throws InputError for a named column one of
/// them lacks, no common times, or a path of other than three columns.
Comparison compareTables(const sim::ResultTable& a, const sim::ResultTable& b,
                         const std::vector<std::string>& columns,
                         const std::vector<std::string>& path);

/// `{"columns": {"NAME": {"max": ..., "rms": ...}, ...}, "path": {...}}` (path only when given).
std::string comparisonJson(const Comparison& comparison);
/// A readable table of the same.
std::string comparisonText(const Comparison& comparison);

}  // namespace ergon::sweep
