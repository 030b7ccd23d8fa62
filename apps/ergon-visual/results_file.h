#pragma once
// ResultsFile: the CSV that `ergon run` writes (header "t,<names>", one row per sample), read
// for a replay: the time column and the columns of the script's joints, with the pose between
// rows interpolated linearly.

#include <cstddef>
#include <string>
#include <vector>

namespace ergon::visual {

/// The joint trajectory of a results file.
struct Results {
  std::string file;                         ///< as given, for messages
  std::vector<std::string> jointColumns;    ///< (dim n) the column used for each joint
  bool byPosition = false;                  ///< no joint name matched: the first n columns after t
  std::vector<double> times;                ///< [s] (dim rows) strictly increasing
  std::vector<std::vector<double>> joints;  ///< (dim rows, n) [rad]/[m] joint values per row

  /// The number of rows (at least 1).
  std::size_t rows() const { return times.size(); }
  /// [s] the first and last time.
  double start() const { return times.front(); }
  double end() const { return times.back(); }
  /// The joint values at `t` [s]: linear between the rows around it, the first or last row
  /// outside the file's time span.
  std::vector<double> jointsAt(double t) const;
  /// The 0-based row with the largest time <= t (0 before the start).
  std::size_t rowAt(double t) const;
};

/// Reads `file` for the joints named `jointNames` (dim n, in chain order). Each joint takes the
/// column of its name; when no name matches any column, the first n columns after t are taken
/// instead. Throws InputError (one line, "ergon-visual: FILE:LINE: ...") when the file cannot be
/// read, a line is malformed (field count, a field that is not a number, a non-finite time or
/// joint value), t is not strictly increasing, a joint's column is missing (some names matched
/// but not all) or there are too few columns or no rows.
Results readResults(const std::string& file, const std::vector<std::string>& jointNames);

}  // namespace ergon::visual
