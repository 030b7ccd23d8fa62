#pragma once
// The command line of ergon-visual: what to show, where, and whether to couple to a simulation.

#include <cstddef>
#include <string>
#include <vector>

namespace ergon::visual {

/// Everything the command line says.
struct Options {
  std::string script;          ///< the visual script (.visual)
  std::string meshRoot = ".";  ///< directory every mesh must lie in (--mesh-root)
  bool offscreen = false;      ///< render without a window (--offscreen)
  std::string snapshot;        ///< PNG file or pattern (--snapshot); empty: none
  std::vector<double> joints;  ///< (dim n) [rad]/[m] initial joints (--joints); empty: home
  std::string pipe;            ///< session directory (--pipe); empty: not coupled
  /// Results CSVs to replay together (--replay A.csv B.csv ...): the first as the script's
  /// robot, the others as ghosts; empty: no replay.
  std::vector<std::string> replay;
  /// Power view (--power E1,E2,...): the effort of each joint's drive, in joint order: with
  /// --replay its column, with --pipe the name of its value in HELLO; empty: off.
  std::vector<std::string> power;
  /// With --pipe and --power (--power-rates R1,R2,...): the HELLO names of the joints' rates,
  /// in joint order; empty: each rate is the difference quotient of the last two STEPs.
  std::vector<std::string> powerRates;
  /// [W] with --power (--power-range W): the colour bar runs from -W to +W; 0: from the
  /// largest |power| (of the file in a replay, seen so far in a coupled run).
  double powerRange = 0.0;
  std::vector<double> snapshotTimes;  ///< [s] ascending (--snapshot-at, repeatable)
  int width = 800;                    ///< [pixel] window width (--size WxH)
  int height = 600;                   ///< [pixel] window height
  double connectTimeout = 10.0;       ///< [s] wait for the simulation (--connect-timeout)
  bool trail = false;                 ///< show the tip trail from the start (--trail)
  bool help = false;                  ///< --help
};

/// Parses the arguments after the program name. Throws InputError naming the bad argument.
Options parseCommandLine(const std::vector<std::string>& args);

/// The usage text (several lines, ending in LF).
std::string usage();

/// The file of snapshot `index` (0-based) of `count` taken at time `t` [s]: `pattern` with
/// "{i}" replaced by index + 1 and "{t}" by the time; without either and with count > 1,
/// "-<index + 1>" is inserted before the extension.
std::string snapshotFileName(const std::string& pattern, std::size_t index, std::size_t count,
                             double t);

}  // namespace ergon::visual
