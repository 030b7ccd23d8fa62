#include "command_line.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "ergon/base/error.h"
#include "ergon/sim/paced_exchange.h"

namespace ergon::cli {

namespace {

double parseNumber(const std::string& option, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw InputError(option + ": \"" + text + "\" is not a number");
  return v;
}

// The pacing speed of --speed: "max" (0, as fast as possible) or a number in
// [kMinSpeed, kMaxSpeed] model seconds per wall second.
double parseSpeed(const std::string& text) {
  if (text == "max") return 0.0;
  const double v = parseNumber("--speed", text);
  if (v < sim::kMinSpeed || v > sim::kMaxSpeed)
    throw InputError("--speed \"" + text + "\": give a factor from 0.1 to 10, or max");
  return v;
}

}  // namespace

std::string helpText(const std::string& command) {
  if (command == "run")
    return "usage: ergon run MODEL.bgm [--t-end T] [--step H] [--rtol R] [--atol A] [--max-step "
           "H]\n"
           "                 [--set NAME=VALUE ...] [--out FILE.csv] [--all] [--quiet]\n"
           "                 [--visual [--offscreen] [--trail] [--snapshot FILE.png --snapshot-at "
           "T,...]\n"
           "                           [--speed F|max] [--visualizer PROGRAM]]\n"
           "Simulates the model with SUNDIALS IDA and writes CSV (header t,<names>): the model's\n"
           "declared outputs, or every variable with --all. Defaults come from the model's run\n"
           "settings. Without --out the CSV goes to standard output. A progress line is shown\n"
           "on stderr when it is a terminal. When the solver fails, the samples computed so\n"
           "far are written and the exit status is 1.\n"
           "--visual starts ergon-visual with the script of the model's ipc block and couples it\n"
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
           "from then on; a reply it gets wrong leaves that sample's columns empty.\n";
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
  return "usage: ergon COMMAND [ARGS]\n"
         "Ergon: bond-graph models to DAEs, solved with SUNDIALS IDA.\n\n"
         "Commands:\n"
         "  run MODEL.bgm        simulate and write CSV\n"
         "  equations MODEL.bgm  print the generated equations\n"
         "  check MODEL.bgm      validate and print the structure\n"
         "  format MODEL.bgm     rewrite a model file in canonical form\n"
         "  massprops FILE.stl   mass, centre of mass and inertia of a closed mesh\n"
         "  parts [DIR]          write the RRP robot's STL parts\n"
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
  if (cl.command != "run" && cl.command != "equations" && cl.command != "check" &&
      cl.command != "format" && cl.command != "parts" && cl.command != "help")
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
    } else if (a == "--speed" && cl.command == "run") {
      cl.speed = parseSpeed(value(a));
    } else if (a == "--check" && cl.command == "format") {
      cl.checkOnly = true;
    } else if (a == "--quiet" || a == "-q") {
      cl.quiet = true;
    } else if (a == "--set") {
      std::string s = value(a);
      size_t eq = s.find('=');
      if (eq == std::string::npos || eq == 0)
        throw InputError("--set \"" + s + "\": write NAME=VALUE");
      cl.overrides[s.substr(0, eq)] = parseNumber("--set " + s.substr(0, eq), s.substr(eq + 1));
    } else if (!a.empty() && a[0] == '-') {
      throw InputError("unknown option \"" + a + "\" for ergon " + cl.command);
    } else if (cl.command == "help" || cl.model.empty()) {
      if (cl.command == "help")
        cl.help = true, cl.command = a;
      else
        cl.model = a;
    } else {
      throw InputError("unexpected argument \"" + a + "\" (one model at a time)");
    }
  }
  if (cl.help && cl.command != "help" && cl.command != "run" && cl.command != "equations" &&
      cl.command != "check" && cl.command != "format" && cl.command != "parts")
    throw InputError("no help for \"" + cl.command + "\": commands are run, equations, check");
  bool runOptions =
      cl.tEnd || cl.step || cl.rtol || cl.atol || cl.maxStep || !cl.out.empty() || cl.all;
  if (runOptions && (cl.command == "check" || cl.command == "equations" || cl.command == "format" ||
                     cl.command == "parts"))
    throw InputError("ergon " + cl.command +
                     " takes only --set; --t-end, --step, --rtol, --atol, "
                     "--max-step, --out and --all are options of ergon run");
  if ((cl.offscreen || cl.trail || !cl.snapshot.empty() || !cl.snapshotAt.empty() ||
       !cl.visualizer.empty() || cl.speed) &&
      !cl.visual)
    throw InputError(
        "ergon run: --offscreen, --trail, --snapshot, --snapshot-at, --speed and --visualizer "
        "go with --visual");
  if (cl.snapshot.empty() != cl.snapshotAt.empty())
    throw InputError("ergon run: --snapshot FILE.png and --snapshot-at T,... go together");
  if (!cl.help && cl.command != "help" && cl.command != "parts" && cl.model.empty())
    throw InputError("ergon " + cl.command + " needs a model file (ergon " + cl.command +
                     " --help)");
  return cl;
}

dae::BuiltModel buildFromCommandLine(const CommandLine& cl, bool keepForListings) {
  dae::BuildOptions options;
  options.overrides = cl.overrides;
  options.keepForListings = keepForListings;
  return dae::buildModel(cl.model, options);
}

}  // namespace ergon::cli
