#pragma once
// Parsing of the ergon command line shared by the subcommands.

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ergon/dae/model_build.h"
#include "ergon/sim/simulation.h"
#include "ergon/sweep/thread_sweep.h"

namespace ergon::cli {

/// Options common to the subcommands; each takes what it needs.
struct CommandLine {
  std::string command;  ///< run, sweep, compare, equations, check, format, parts, import-urdf,
                        ///< visual-script, help
  std::string model;    ///< MODEL.bgm (parts: the output directory; compare: A.csv;
                        ///< import-urdf: ROBOT.urdf)
  std::optional<double> tEnd, step, rtol, atol, maxStep;
  std::map<std::string, double> overrides;  ///< --set NAME=VALUE
  /// --set NAME=[a, b, c] (3 x 1) or NAME=[[a, b], [c, d]] (rows): vectors and matrices.
  std::map<std::string, dae::ArrayParameter> arrayOverrides;
  std::string out;   ///< --out FILE.csv (sweep, import-urdf: the directory; visual-script:
                     ///< FILE.visual)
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
  /// run --visual-power E1,E2,... (with --visual): the power view, passed to ergon-visual as
  /// --power (the names of the drive efforts the ipc block sends; "": off)
  std::string visualPower;
  /// run --visual-power-rates R1,R2,... (with --visual-power): passed as --power-rates
  std::string visualPowerRates;
  /// run --visual-power-range W (with --visual-power) [W]: passed as --power-range
  std::string visualPowerRange;
  /// run --speed F|max (with --visual) [model s per wall s]: 0.1..10, 0 for "max" (as fast as
  /// possible); unset: real time (1) when a window is shown, else as fast as possible.
  std::optional<double> speed;
  // sweep
  std::vector<std::string> vary;      ///< --vary NAME=A:B:N, in order
  std::vector<std::string> sample;    ///< --sample NAME=uniform(A,B)|normal(MU,SIGMA), in order
  std::optional<int> runs;            ///< --runs N (with --sample)
  std::optional<std::uint64_t> seed;  ///< --seed S (with --sample; default 1)
  std::optional<int> jobs;            ///< --jobs K (default: the number of cores)
  bool resume = false;                ///< --resume
  bool hdf5 = false;                  ///< --hdf5: DIR/sweep.h5 instead of the CSV files
  // compare
  std::string second;   ///< B.csv
  std::string columns;  ///< --columns C1,C2,...
  std::string path;     ///< --path X,Y,Z
  bool json = false;    ///< --json
  // import-urdf and visual-script
  std::string tip;    ///< --tip LINK (import-urdf), INSTANCE.PORT
  std::string drive;  ///< --drive velocity|effort (import-urdf; "": velocity)
  std::map<std::string, std::string> motions;    ///< --motion JOINT=EXPR, each joint once
  std::optional<std::array<double, 3>> gravity;  ///< --gravity X,Y,Z [m/s^2]
  std::map<std::string, std::string> packages;   ///< --package NAME=DIR
};

/// NAME and VALUE of `text` given to `option` as NAME=VALUE; throws InputError naming the
/// option when there is no '=' or no name.
std::pair<std::string, std::string> assignment(const std::string& option, const std::string& text);

/// Parses argv; throws InputError naming the offending argument.
CommandLine parseCommandLine(int argc, char** argv);

/// The help text of one command (or the overview for "").
std::string helpText(const std::string& command);

/// Builds the model named on the command line with its --set overrides.
dae::BuiltModel buildFromCommandLine(const CommandLine& cl, bool keepForListings = true);
/// The same from the model's document, loaded already (and changed: ergon run --visual).
dae::BuiltModel buildFromCommandLine(const CommandLine& cl, model::Component document,
                                     bool keepForListings);

/// The run request of ergon run (and of each run of ergon sweep): the model's run settings,
/// then --t-end, --step, --rtol, --atol, --max-step and --all. Throws InputError when there
/// is nothing to write (no declared outputs and no --all).
sim::RunRequest runRequest(const CommandLine& cl, const dae::BuiltModel& model);

/// The sweep the command line asks for (--vary or --sample, each run's request as ergon run's).
/// Throws InputError for a malformed --vary or --sample.
sweep::SweepSetup sweepSetup(const CommandLine& cl);
/// Where the sweep's results go: DIR's CSV files, or DIR/sweep.h5 with --hdf5. Throws
/// InputError naming DIR when it cannot be written.
std::unique_ptr<sweep::SweepOutput> sweepOutput(const CommandLine& cl, const sweep::Sweep& sweep);
/// The sweep's progress line on stderr when it is a terminal (none with --quiet or otherwise).
std::function<void(const sweep::SweepProgress&)> sweepProgressLine(const CommandLine& cl);
/// The last line of a sweep ("N runs, F failed`detail`; DIR/summary.csv or DIR/sweep.h5") unless
/// --quiet; the exit status: 1 when a run failed.
int sweepEnd(const CommandLine& cl, const sweep::Sweep& sweep, const sweep::SweepOutput& out,
             const std::vector<std::string>& rows, const std::string& detail);

/// `argv0` locates ergon-visual beside the program for --visual.
int runCommand(const CommandLine& cl, const char* argv0);
int equationsCommand(const CommandLine& cl);
int checkCommand(const CommandLine& cl);
int formatCommand(const CommandLine& cl);
int partsCommand(const CommandLine& cl);
int sweepCommand(const CommandLine& cl);
int compareCommand(const CommandLine& cl);
/// ergon import-urdf ROBOT.urdf -o DIR [--tip LINK] [--drive ...] [--motion J=EXPR ...] ...
int importUrdfCommand(const CommandLine& cl);
/// ergon visual-script MODEL.bgm -o FILE.visual [--tip INSTANCE.PORT]
int visualScriptCommand(const CommandLine& cl);

}  // namespace ergon::cli
