#pragma once
// The peer of an IPC block that is the 3D visualizer: starts ergon-visual with the block's
// script, couples it over the named pipes (libs/ipc, docs/protocol.md) and exchanges the
// joint values for the tip at each output time.

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "ergon/dae/model_build.h"
#include "ergon/sim/exchange.h"
#include "ergon/sim/simulation.h"

namespace ergon::sim {

struct VisualLaunch {
  /// The ergon-visual program: a path, or a name looked up in PATH.
  std::string program = "ergon-visual";
  /// Render offscreen (no window). Without a display the visualizer runs offscreen; when it
  /// is to write snapshots it is started under `xvfb-run -a` (VTK needs an X server even
  /// offscreen), which must then be installed.
  bool offscreen = false;
  /// Extra arguments for ergon-visual (--snapshot FILE --snapshot-at T, --size WxH, ...).
  std::vector<std::string> arguments;
  /// The directory every mesh must lie in (ergon-visual --mesh-root). Empty: the project
  /// holding the script (the parent of the "models" directory above it), else the current
  /// directory.
  std::string meshRoot;
  /// Where its stdout and stderr go ("": this process's stderr).
  std::string logFile;
  std::chrono::milliseconds connectTimeout{20000};  ///< start-up and handshake
  std::chrono::milliseconds replyTimeout{2000};     ///< each exchange
};

/// Makes ergon-visual (started as `launch` says) the peer of every IPC block of `model` that
/// names a script; returns how many blocks were coupled.
int coupleVisualizer(const dae::BuiltModel& model, const VisualLaunch& launch, RunRequest& request);

/// The power view of a coupled run (`ergon run --visual-power E1,... [--visual-power-rates
/// R1,...] [--visual-power-range W]`): the names of the drive efforts among the ipc block's
/// inputs, in joint order, comma-separated ("" off); the names of their rates ("": ergon-visual
/// takes difference quotients); the colour bar's fixed range [W] as written ("": it grows).
struct PowerView {
  std::string efforts;
  std::string rates;
  std::string range;
};

/// Appends to `launch.arguments` what ergon-visual gets for `power`: --power E1,...,
/// --power-rates R1,... and --power-range W, each only when given (nothing when efforts is "").
void addPowerViewArguments(const PowerView& power, VisualLaunch& launch);

/// ergon-visual next to `executable` (the running program's path, argv[0] or
/// /proc/self/exe) when it is there, else "ergon-visual" for a PATH search.
std::string visualProgramBeside(const std::string& executable);

/// The mesh root ergon-visual gets for `script` when VisualLaunch::meshRoot is empty: the
/// parent of the nearest "models" directory above the script ("" when there is none).
std::string visualMeshRoot(const std::string& script);

/// A peer that starts ergon-visual in begin() and stops it in end() (an interactive window
/// is left open for the user after an orderly goodbye).
std::shared_ptr<Exchange> makeVisualExchange(const VisualLaunch& launch);

}  // namespace ergon::sim
