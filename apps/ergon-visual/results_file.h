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
  /// (dim rows, n) [W] the power each joint's drive delivers, effort x rate (read with effort
  /// columns; empty otherwise): the effort column's value times the joint's rate, the time
  /// derivative of its column by central differences between rows (one-sided at the ends).
  std::vector<std::vector<double>> power;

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
  /// [W] the joints' power at `t`, linear between rows like jointsAt (power read).
  std::vector<double> powerAt(double t) const;
  /// [W] the largest |power| of any joint in any row (0 without power).
  double largestPower() const;
};

/// Reads `file` for the joints named `jointNames` (dim n, in chain order). Each joint takes the
/// column of its name; when no name matches any column, the first n columns after t are taken
/// instead. Throws InputError (one line, "ergon-visual: FILE:LINE: ...") when the file cannot be
/// read, a line is malformed (field count, a field that is not a number, a non-finite time or
/// joint value), t is not strictly increasing, a joint's column is missing (some names matched
/// but not all) or there are too few columns or no rows.
/// `effortColumns` (empty, or dim n in joint order): the columns of the joints' drive efforts
/// [N m]/[N] for the power (ergon-visual --power); a missing or non-finite one is an
/// InputError too.
Results readResults(const std::string& file, const std::vector<std::string>& jointNames,
                    const std::vector<std::string>& effortColumns = {});

}  // namespace ergon::visual
