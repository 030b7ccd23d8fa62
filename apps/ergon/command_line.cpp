#include "command_line.h"

#include <cmath>
#include <utility>
#include <vector>

#include "ergon/base/error.h"
#include "ergon/base/number_text.h"
#include "ergon/sim/paced_exchange.h"

namespace ergon::cli {

namespace {

// The pacing speed of --speed: "max" (0, as fast as possible) or a number in
// [kMinSpeed, kMaxSpeed] model seconds per wall second.
double parseSpeed(const std::string& text) {
  if (text == "max") return 0.0;
  const double v = parseNumber("--speed", text);
  if (v < sim::kMinSpeed || v > sim::kMaxSpeed)
    throw InputError("--speed \"" + text + "\": give a factor from 0.1 to 10, or max");
  return v;
}

// The options of ergon sweep that go together.
void checkSweepOptions(const CommandLine& cl) {
  if (cl.out.empty()) throw InputError("ergon sweep needs --out DIR (the sweep's directory)");
  if (cl.vary.empty() && cl.sample.empty())
    throw InputError("ergon sweep needs --vary NAME=A:B:N or --sample NAME=uniform(A,B) ...");
  if (!cl.vary.empty() && !cl.sample.empty())
    throw InputError(
        "ergon sweep: --vary (a grid) and --sample (drawn values) do not go "
        "together; use one or the other");
  if (!cl.sample.empty() && !cl.runs) throw InputError("ergon sweep: --sample needs --runs N");
  if ((cl.runs || cl.seed) && cl.sample.empty())
    throw InputError("ergon sweep: --runs and --seed go with --sample");
  if (cl.hdf5 && cl.resume)
    throw InputError(
        "ergon sweep: --resume does not go with --hdf5 (DIR/sweep.h5 is written whole when the "
        "sweep ends, so a stopped sweep leaves nothing to resume); resume a CSV sweep, or run "
        "again");
}

// X,Y,Z of --gravity [m/s^2].
std::array<double, 3> parseGravity(const std::string& text) {
  std::vector<std::string> parts{""};
  for (char c : text) {
    if (c == ',')
      parts.emplace_back();
    else
      parts.back() += c;
  }
  if (parts.size() != 3) throw InputError("--gravity \"" + text + "\": give X,Y,Z");
  return {parseNumber("--gravity", parts[0]), parseNumber("--gravity", parts[1]),
          parseNumber("--gravity", parts[2])};
}

// The value of --set NAME=[a, b, c] (a vector, 3 x 1) or NAME=[[a, b], [c, d]] (a matrix
// by rows), as the model's literals write them; every entry a number.
dae::ArrayParameter parseArrayValue(const std::string& option, const std::string& text) {
  auto refuse = [&](const std::string& why) -> dae::ArrayParameter {
    throw InputError(option + " \"" + text + "\": " + why +
                     " (write [a, b, c] for a vector, [[a, b], [c, d]] for a matrix by rows)");
  };
  // The text of `s` between a '[' at `at` and its ']', as the entries between commas, nested
  // brackets kept whole; `at` ends after the ']'.
  auto items = [&](const std::string& s, size_t& at) {
    std::vector<std::string> out{""};
    int depth = 0;
    for (++at; at < s.size(); ++at) {
      const char c = s[at];
      if (c == '[') ++depth;
      if (c == ']' && depth-- == 0) {
        ++at;
        return out;
      }
      if (c == ',' && depth == 0)
        out.emplace_back();
      else
        out.back() += c;
    }
    refuse("a '[' is not closed");
    return out;
  };
  auto trimmed = [](const std::string& s) {
    const size_t first = s.find_first_not_of(" \t");
    return first == std::string::npos ? std::string()
                                      : s.substr(first, s.find_last_not_of(" \t") - first + 1);
  };
  const std::string whole = trimmed(text);
  if (whole.empty() || whole.front() != '[') refuse("not a number, vector or matrix");
  size_t at = text.find('[');
  const std::vector<std::string> rows = items(text, at);
  if (!trimmed(text.substr(at)).empty()) refuse("text after the closing ']'");
  dae::ArrayParameter value;
  const bool matrix = trimmed(rows.front()).rfind('[', 0) == 0;
  for (const std::string& row : rows) {
    const std::string entry = trimmed(row);
    if (matrix != (entry.rfind('[', 0) == 0))
      refuse("either every item is a number (a vector) or every item a row in brackets");
    if (!matrix) {
      // A vector: every item is a number.
      value.data.push_back(parseNumber(option, entry));
      value.cols = 1;
      ++value.rows;
      continue;
    }
    // A matrix row.
    size_t inner = row.find('[');
    const std::vector<std::string> entries = items(row, inner);
    if (!trimmed(row.substr(inner)).empty()) refuse("text after a row's ']'");
    if (value.rows > 0 && static_cast<size_t>(value.cols) != entries.size())
      refuse("the rows have different lengths");
    for (const std::string& e : entries)
      value.data.push_back(parseNumber(option, trimmed(e)));
    value.cols = static_cast<int>(entries.size());
    ++value.rows;
  }
  return value;
}

// The options of import-urdf and visual-script that go together: a file and -o, and none of
// the run's.
void checkImportOptions(const CommandLine& cl) {
  const bool urdf = cl.command == "import-urdf";
  if (cl.tEnd || cl.step || cl.rtol || cl.atol || cl.maxStep || cl.all || !cl.overrides.empty() ||
      !cl.arrayOverrides.empty())
    throw InputError("ergon " + cl.command +
                     " takes none of --t-end, --step, --rtol, --atol, --max-step, --all and "
                     "--set: they are options of ergon run and ergon sweep");
  if (cl.model.empty() || cl.out.empty())
    throw InputError(
        cl.command +
        (urdf ? " needs ROBOT.urdf and -o DIR\n" : " needs MODEL.bgm and -o FILE.visual\n") +
        helpText(cl.command));
}

}  // namespace

std::pair<std::string, std::string> assignment(const std::string& option, const std::string& text) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(option + " \"" + text + "\": write NAME=VALUE");
  return {text.substr(0, eq), text.substr(eq + 1)};
}

std::string helpText(const std::string& command) {
  if (command == "run")
    return "usage: ergon run MODEL.bgm [--t-end T] [--step H] [--rtol R] [--atol A] [--max-step "
           "H]\n"
           "                 [--set NAME=VALUE ...] [--out FILE.csv] [--all] [--quiet]\n"
           "                 [--visual [--offscreen] [--trail] [--snapshot FILE.png --snapshot-at "
           "T,...]\n"
           "                           [--speed F|max] [--visualizer PROGRAM]\n"
           "                           [--visual-power E1,... [--visual-power-rates R1,...]\n"
           "                            [--visual-power-range W]]]\n"
           "Simulates the model with SUNDIALS IDA and writes CSV (header t,<names>): the model's\n"
           "declared outputs, or every variable with --all. Defaults come from the model's run\n"
           "settings. Without --out the CSV goes to standard output. A progress line is shown\n"
           "on stderr when it is a terminal. When the solver fails, the samples computed so\n"
           "far are written and the exit status is 1.\n"
           "--set NAME=VALUE replaces a parameter: a number, a vector [a,b,c] or a matrix by\n"
           "rows [[a,b],[c,d]], of the shape of the value it replaces.\n"
           "--visual starts ergon-visual with the script of the model's ipc block (a block that\n"
           "names no script gets the one ergon visual-script writes from the model) and couples "
           "it\n"
           "over named pipes: the block's inputs go out at each output time and what comes back\n"
           "(the visual model's tip: pxv, pyv, pzv for the robot) is written beside the model's\n"
           "columns. Without a display (or with --offscreen) it runs without a window;\n"
           "--snapshot and --snapshot-at make it write images at those times (without a display\n"
           "under xvfb-run), --trail draws the path of the tip. With a window the run is paced\n"
           "in real time, so that a 20 s motion takes 20 s to watch; --speed F plays it F times\n"
           "as fast (0.1 to 10), --speed max as fast as possible (the default without a window).\n"
           "--visualizer PROGRAM starts PROGRAM instead of ergon-visual, with the same arguments\n"
           "(SCRIPT --pipe DIR [--mesh-root ROOT] [--offscreen] ...; docs/protocol.md). If the\n"
           "visualizer dies or stops answering, the run goes on and those columns are empty\n"
           "from then on; a reply it gets wrong leaves that sample's columns empty.\n"
           "--visual-power E1,E2,... shows the power view: each joint's link coloured by the\n"
           "power its drive delivers, Ej x the joint's rate, Ej the names of the drives' efforts\n"
           "among the ipc block's inputs; --visual-power-rates R1,... names the rates among them\n"
           "(else ergon-visual takes difference quotients), --visual-power-range W fixes the\n"
           "colour bar to -W..W watts (ergon-visual --power, --power-rates, --power-range).\n";
  if (command == "sweep")
    return "usage: ergon sweep MODEL.bgm --out DIR [--vary NAME=A:B:N ...]\n"
           "                   [--sample NAME=uniform(A,B)|normal(MU,SIGMA) ... --runs N [--seed "
           "S]]\n"
           "                   [--jobs K] [--resume | --hdf5] [--set NAME=VALUE ...] [--t-end T]\n"
           "                   [--step H] [--rtol R] [--atol A] [--max-step H] [--all] [--quiet]\n"
           "Runs the model many times with other parameter values. --vary gives a grid: the\n"
           "Cartesian product of the --varys (N values from A to B, both included; the first\n"
           "--vary changes slowest). --sample draws --runs N runs from a generator seeded with\n"
           "--seed (default 1): the same seed gives the same values on any number of jobs.\n"
           "Writes DIR/runs/run-NNNNNN.csv, each what 'ergon run MODEL --set NAME=VALUE ...'\n"
           "writes for its values, and DIR/summary.csv: one row per run (run, the values,\n"
           "status, steps, and per column final, min and max, then the message of a run that\n"
           "failed). A run that fails does not stop the others; the exit status is then 1.\n"
           "--jobs K runs K at once on threads (default: the number of cores). --resume skips\n"
           "the runs whose files are complete (after a sweep was stopped). The progress line\n"
           "(runs done, failed, time left) is shown on stderr when it is a terminal.\n"
           "--hdf5 writes one file, DIR/sweep.h5, instead: a dataset per run (/runs/run-NNNNNN,\n"
           "its column names in the attribute columns) and the summary as a table (/summary);\n"
           "it is renamed into place when the sweep ends (no --resume).\n"
           "Under MPI: mpirun -n R ergon-sweep-mpi MODEL.bgm --out DIR ... (docs/sweeps.md);\n"
           "ergon sweep started as one of several MPI ranks refuses to run.\n";
  if (command == "compare")
    return "usage: ergon compare A.csv B.csv [--columns C1,C2,...] [--path X,Y,Z] [--json]\n"
           "Compares two runs' CSV files at A's times within B's time range (B interpolated\n"
           "linearly when the grids differ): per column (the named ones, or all the two have\n"
           "in common) the maximum and the RMS of |B - A|. With --path, the three columns are\n"
           "a path in space: the RMS and maximum distance at common times, the Hausdorff\n"
           "distance and the discrete Frechet distance between the two sampled paths.\n"
           "--json prints {\"columns\": {\"NAME\": {\"max\": ..., \"rms\": ...}, ...},\n"
           "\"path\": {\"rms\": ..., \"max\": ..., \"hausdorff\": ..., \"frechet\": ...}}.\n";
  if (command == "equations")
    return "usage: ergon equations MODEL.bgm [--set NAME=VALUE ...]\n"
           "Prints the generated equations: parameters, every unknown with its hierarchical name,\n"
           "element, kind (differential or algebraic) and start value, the equations F(t,y,y')=0\n"
           "with the element each comes from, the eliminated variables and the outputs.\n";
  if (command == "parts")
    return "usage: ergon parts [DIR]\n"
           "Writes the STL parts of the RRP robot's visual model (base, link1..link3, tip) into "
           "DIR\n"
           "(default stl/robot-rrp): the solids of the reference page, each in its link's DH "
           "frame,\n"
           "in metres; the links as binary STL, base and tip as ASCII.\n";
  if (command == "format")
    return "usage: ergon format MODEL.bgm [--check]\n"
           "Rewrites the model file in the canonical form (the form Ergon saves: fixed key order,\n"
           "2-space indentation), atomically. With --check it only reports whether the file is\n"
           "canonical (exit status 1 when it is not).\n";
  if (command == "check")
    return "usage: ergon check MODEL.bgm [--set NAME=VALUE ...]\n"
           "Validates the model and prints its structure: counts of elements, equations and\n"
           "unknowns before and after reduction, the structural index, and the causality\n"
           "diagnostics (storage in derivative causality, algebraic loops).\n";
  if (command == "import-urdf")
    return "usage: ergon import-urdf ROBOT.urdf -o DIR [--tip LINK] [--drive velocity|effort]\n"
           "                         [--motion JOINT=EXPR ...] [--gravity X,Y,Z] [--package "
           "NAME=DIR ...]\n"
           "Writes DIR/NAME.bgm (NAME: the robot's name), a model of the robot from the "
           "mechanics3d\n"
           "library: one instance per link and per joint, each moving joint J driven so that its\n"
           "position follows --motion J=EXPR (an expression of t; default 0), or with --drive "
           "effort\n"
           "by an effort source of 0 to edit. Outputs J [rad or m] and J_effort [N m or N, "
           "positive in\n"
           "the joint's positive direction] per moving joint; with --tip LINK also tip_x, tip_y,\n"
           "tip_z [m], the origin of LINK's frame in the world. Gravity defaults to 0,0,-9.81 "
           "m/s^2.\n"
           "Also writes DIR/NAME.visual, the visual script of the robot's tree with the URDF's\n"
           "visual geometry (STL meshes copied to DIR/meshes); its tip is LINK's origin (else the\n"
           "first leaf's), with a named tip at every other leaf. package:// mesh paths resolve\n"
           "through --package NAME=DIR. Nothing is written when the URDF or an option is "
           "refused.\n";
  if (command == "visual-script")
    return "usage: ergon visual-script MODEL.bgm -o FILE.visual [--tip INSTANCE.PORT]\n"
           "Writes the visual script of a model built from the mechanics3d frame library (world, "
           "body,\n"
           "revolute, prismatic, universal and cylindrical (two script joints each), fixed, "
           "branch;\n"
           "sensors, force and torque sources and cut joints pose nothing and are passed over;\n"
           "spherical and free joints are refused; at the top or inside the model's own "
           "components,\n"
           "at any depth): the tree from the world, its joints at the home pose (every joint 0)\n"
           "from the joints' axes and the frames' offsets, limits from the parameters "
           "JOINT_lower\n"
           "and JOINT_upper, and a part for every body whose 'shape' parameter names one ('box X "
           "Y Z',\n"
           "'cylinder RADIUS LENGTH', 'sphere RADIUS' or 'FILE.stl'; placed by shape_r, shape_R,\n"
           "coloured by colour; STL files are copied to meshes/ beside FILE.visual). Joints are\n"
           "named after the ipc block inputs their q reaches. The tip is the origin of\n"
           "INSTANCE.PORT (a frame that gives a pose, e.g. link3.b), else of the first leaf; "
           "every\n"
           "other leaf of the tree gets a named tip.\n";
  return "usage: ergon COMMAND [ARGS]\n"
         "Ergon: bond-graph models to DAEs, solved with SUNDIALS IDA.\n\n"
         "Commands:\n"
         "  run MODEL.bgm        simulate and write CSV\n"
         "  sweep MODEL.bgm      many runs over parameter values (grid or sampled)\n"
         "  compare A.csv B.csv  differences between two runs' CSV files\n"
         "  equations MODEL.bgm  print the generated equations\n"
         "  check MODEL.bgm      validate and print the structure\n"
         "  format MODEL.bgm     rewrite a model file in canonical form\n"
         "  massprops FILE.stl   mass, centre of mass and inertia of a closed mesh\n"
         "  parts [DIR]          write the RRP robot's STL parts\n"
         "  import-urdf ROBOT.urdf -o DIR  a URDF robot to a model and a visual script\n"
         "  visual-script MODEL.bgm -o FILE.visual  the visual script of a mechanics3d model\n"
         "  help [COMMAND]       this text, or a command's\n\n"
         "'ergon COMMAND --help' describes each command.\n";
}

CommandLine parseCommandLine(int argc, char** argv) {
  CommandLine cl;
  if (argc < 2) {
    cl.command = "help";
    return cl;
  }
  cl.command = argv[1];
  if (cl.command == "--help" || cl.command == "-h") {
    cl.command = "help";
    return cl;
  }
  auto known = [](const std::string& c) {
    return c == "run" || c == "sweep" || c == "compare" || c == "equations" || c == "check" ||
           c == "format" || c == "parts" || c == "import-urdf" || c == "visual-script";
  };
  const bool importing = cl.command == "import-urdf" || cl.command == "visual-script";
  if (!known(cl.command) && cl.command != "help")
    throw InputError("unknown command \"" + cl.command + "\" (try: ergon --help)");

  for (int i = 2; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&](const std::string& option) -> std::string {
      if (i + 1 >= argc) throw InputError(option + " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      cl.help = true;
    } else if (a == "--t-end") {
      cl.tEnd = parseNumber(a, value(a));
    } else if (a == "--step") {
      cl.step = parseNumber(a, value(a));
    } else if (a == "--rtol") {
      cl.rtol = parseNumber(a, value(a));
    } else if (a == "--atol") {
      cl.atol = parseNumber(a, value(a));
    } else if (a == "--max-step") {
      cl.maxStep = parseNumber(a, value(a));
    } else if (a == "--out" || a == "-o") {
      cl.out = value(a);
    } else if (a == "--all") {
      cl.all = true;
    } else if (a == "--visual" && cl.command == "run") {
      cl.visual = true;
    } else if (a == "--offscreen" && cl.command == "run") {
      cl.offscreen = true;
    } else if (a == "--trail" && cl.command == "run") {
      cl.trail = true;
    } else if (a == "--snapshot" && cl.command == "run") {
      cl.snapshot = value(a);
    } else if (a == "--snapshot-at" && cl.command == "run") {
      cl.snapshotAt = value(a);
    } else if (a == "--visualizer" && cl.command == "run") {
      cl.visualizer = value(a);
      if (cl.visualizer.empty()) throw InputError("--visualizer needs a program");
    } else if (a == "--visual-power" && cl.command == "run") {
      cl.visualPower = value(a);
    } else if (a == "--visual-power-rates" && cl.command == "run") {
      cl.visualPowerRates = value(a);
    } else if (a == "--visual-power-range" && cl.command == "run") {
      cl.visualPowerRange = value(a);
    } else if (a == "--speed" && cl.command == "run") {
      cl.speed = parseSpeed(value(a));
    } else if (a == "--vary" && cl.command == "sweep") {
      cl.vary.push_back(value(a));
    } else if (a == "--sample" && cl.command == "sweep") {
      cl.sample.push_back(value(a));
    } else if ((a == "--runs" || a == "--jobs") && cl.command == "sweep") {
      const std::string text = value(a);
      const double n = parseNumber(a, text);
      if (n < 1 || n > 1e9 || n != std::floor(n))
        throw InputError(a + " \"" + text + "\": give a whole number, 1 or more");
      (a == "--runs" ? cl.runs : cl.jobs) = static_cast<int>(n);
    } else if (a == "--seed" && cl.command == "sweep") {
      const std::string text = value(a);
      const double n = parseNumber(a, text);
      if (n < 0 || n > 9007199254740992.0 || n != std::floor(n))
        throw InputError(a + " \"" + text + "\": give a whole number from 0 to 2^53");
      cl.seed = static_cast<std::uint64_t>(n);
    } else if (a == "--resume" && cl.command == "sweep") {
      cl.resume = true;
    } else if (a == "--hdf5" && cl.command == "sweep") {
      cl.hdf5 = true;
    } else if (a == "--columns" && cl.command == "compare") {
      cl.columns = value(a);
    } else if (a == "--path" && cl.command == "compare") {
      cl.path = value(a);
    } else if (a == "--json" && cl.command == "compare") {
      cl.json = true;
    } else if (a == "--tip" && importing) {
      cl.tip = value(a);
    } else if (a == "--drive" && cl.command == "import-urdf") {
      cl.drive = value(a);
      if (cl.drive != "velocity" && cl.drive != "effort")
        throw InputError("--drive \"" + cl.drive + "\": give velocity or effort");
    } else if (a == "--motion" && cl.command == "import-urdf") {
      const auto [joint, text] = assignment(a, value(a));
      if (!cl.motions.emplace(joint, text).second)
        throw InputError("--motion " + joint + ": given twice");
    } else if (a == "--gravity" && cl.command == "import-urdf") {
      cl.gravity = parseGravity(value(a));
    } else if (a == "--package" && cl.command == "import-urdf") {
      const auto [name, path] = assignment(a, value(a));
      cl.packages[name] = path;
    } else if (a == "--check" && cl.command == "format") {
      cl.checkOnly = true;
    } else if (a == "--quiet" || a == "-q") {
      cl.quiet = true;
    } else if (a == "--set") {
      const auto [name, text] = assignment(a, value(a));
      cl.overrides.erase(name);
      cl.arrayOverrides.erase(name);
      if (text.find('[') != std::string::npos)
        cl.arrayOverrides[name] = parseArrayValue("--set " + name, text);
      else
        cl.overrides[name] = parseNumber("--set " + name, text);
    } else if (!a.empty() && a[0] == '-') {
      throw InputError("unknown option \"" + a + "\" for ergon " + cl.command);
    } else if (cl.command == "compare" && !cl.model.empty() && cl.second.empty()) {
      cl.second = a;
    } else if (cl.command == "help" || cl.model.empty()) {
      if (cl.command == "help")
        cl.help = true, cl.command = a;
      else
        cl.model = a;
    } else {
      throw InputError("unexpected argument \"" + a + "\" (one model at a time)");
    }
  }
  if (cl.help && cl.command != "help" && !known(cl.command))
    throw InputError("no help for \"" + cl.command +
                     "\": commands are run, sweep, compare, equations, check, format, parts, "
                     "import-urdf, visual-script");
  if (!cl.help && importing) checkImportOptions(cl);
  bool runOptions =
      cl.tEnd || cl.step || cl.rtol || cl.atol || cl.maxStep || !cl.out.empty() || cl.all;
  if (runOptions && (cl.command == "check" || cl.command == "equations" || cl.command == "format" ||
                     cl.command == "parts" || cl.command == "compare"))
    throw InputError("ergon " + cl.command +
                     " takes none of --t-end, --step, --rtol, --atol, "
                     "--max-step, --out and --all: they are options of ergon run and ergon sweep");
  if (cl.command == "compare" && (!cl.overrides.empty() || !cl.arrayOverrides.empty()))
    throw InputError("ergon compare takes no --set");
  if ((cl.offscreen || cl.trail || !cl.snapshot.empty() || !cl.snapshotAt.empty() ||
       !cl.visualizer.empty() || cl.speed) &&
      !cl.visual)
    throw InputError(
        "ergon run: --offscreen, --trail, --snapshot, --snapshot-at, --speed and --visualizer "
        "go with --visual");
  if (!cl.visualPower.empty() && !cl.visual)
    throw InputError("ergon run: --visual-power goes with --visual");
  if ((!cl.visualPowerRates.empty() || !cl.visualPowerRange.empty()) && cl.visualPower.empty())
    throw InputError(
        "ergon run: --visual-power-rates and --visual-power-range go with --visual-power");
  if (cl.snapshot.empty() != cl.snapshotAt.empty())
    throw InputError("ergon run: --snapshot FILE.png and --snapshot-at T,... go together");
  if (!cl.help && cl.command != "help" && cl.command != "parts" && cl.model.empty())
    throw InputError("ergon " + cl.command + " needs a " +
                     (cl.command == "compare" ? "CSV file" : "model file") + " (ergon " +
                     cl.command + " --help)");
  if (!cl.help && cl.command == "compare" && cl.second.empty())
    throw InputError("ergon compare needs two CSV files: ergon compare A.csv B.csv");
  if (!cl.help && cl.command == "sweep") checkSweepOptions(cl);
  return cl;
}

sim::RunRequest runRequest(const CommandLine& cl, const dae::BuiltModel& model) {
  // Solver settings: the model's defaults, then the command line.
  sim::RunRequest request = sim::defaultRequest(model);
  if (cl.tEnd) request.solver.tEnd = *cl.tEnd;
  if (cl.step) request.solver.outputStep = *cl.step;
  if (cl.rtol) request.solver.rtol = *cl.rtol;
  if (cl.atol) request.solver.atol = *cl.atol;
  if (cl.maxStep) request.solver.maxStep = *cl.maxStep;
  request.allVariables = cl.all;
  if (!cl.all && model.outputNames.empty())
    throw InputError(cl.model +
                     ": the model declares no outputs; use --all to write every variable");
  return request;
}

namespace {

// The build options of the command line.
dae::BuildOptions buildOptions(const CommandLine& cl, bool keepForListings) {
  dae::BuildOptions options;
  options.overrides = cl.overrides;
  options.arrayOverrides = cl.arrayOverrides;
  options.keepForListings = keepForListings;
  return options;
}

}  // namespace

dae::BuiltModel buildFromCommandLine(const CommandLine& cl, bool keepForListings) {
  return dae::buildModel(cl.model, buildOptions(cl, keepForListings));
}

dae::BuiltModel buildFromCommandLine(const CommandLine& cl, model::Component document,
                                     bool keepForListings) {
  return dae::buildModel(std::move(document), cl.model, buildOptions(cl, keepForListings));
}

}  // namespace ergon::cli
