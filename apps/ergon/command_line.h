#pragma once
// Parsing of the ergon command line shared by the subcommands.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ergon/dae/model_build.h"
#include "ergon/sim/simulation.h"

namespace ergon::cli {

/// Options common to the subcommands; each takes what it needs.
struct CommandLine {
  std::string command;  ///< run, equations, check, help
  std::string model;    ///< MODEL.bgm (parts: the output directory)
  std::optional<double> tEnd, step, rtol, atol, maxStep;
  std::map<std::string, double> overrides;
  std::string out;   ///< --out FILE.csv
  bool all = false;  ///< --all
  bool help = false;
  bool quiet = false;
  bool checkOnly = false;  ///< format --check
  bool visual = false;     ///< run --visual: couple ergon-visual to the ipc block
  bool offscreen = false;  ///< run --offscreen (with --visual)
  bool trail = false;      ///< run --trail: the visualizer draws the tip's path (with --visual)
  std::string snapshot;    ///< run --snapshot FILE.png (with --visual)
  std::string snapshotAt;  ///< run --snapshot-at T,... (with --visual)
  std::string visualizer;  ///< run --visualizer PROGRAM (with --visual; "": ergon-visual)
  /// run --speed F|max (with --visual) [model s per wall s]: 0.1..10, 0 for "max" (as fast as
  /// possible); unset: real time (1) when a window is shown, else as fast as possible.
  std::optional<double> speed;
};

/// Parses argv; throws InputError naming the offending argument.
CommandLine parseCommandLine(int argc, char** argv);

/// The help text of one command (or the overview for "").
std::string helpText(const std::string& command);

/// Builds the model named on the command line with its --set overrides.
dae::BuiltModel buildFromCommandLine(const CommandLine& cl, bool keepForListings = true);

/// `argv0` locates ergon-visual beside the program for --visual.
int runCommand(const CommandLine& cl, const char* argv0);
int equationsCommand(const CommandLine& cl);
int checkCommand(const CommandLine& cl);
int formatCommand(const CommandLine& cl);
int partsCommand(const CommandLine& cl);

}  // namespace ergon::cli
