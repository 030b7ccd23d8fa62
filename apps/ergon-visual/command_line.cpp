#include "command_line.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "ergon/base/error.h"

namespace ergon::visual {
namespace {

// A finite number written in full in `text`, else InputError naming `what`.
double parseNumber(const std::string& text, const std::string& what) {
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value))
    throw InputError("ergon-visual: " + what + ": '" + text + "' is not a finite number");
  return value;
}

// Comma-separated numbers ("0.1,-0.2,0.05").
std::vector<double> parseList(const std::string& text, const std::string& what) {
  std::vector<double> values;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ','))
    values.push_back(parseNumber(item, what));
  if (values.empty() || text.back() == ',')
    throw InputError("ergon-visual: " + what + ": expected numbers separated by commas, got '" +
                     text + "'");
  return values;
}

// "A,B,C": names separated by commas, none empty.
std::vector<std::string> parseNames(const std::string& text, const std::string& what) {
  std::vector<std::string> names;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ','))
    names.push_back(item);
  if (names.empty() || text.back() == ',' ||
      std::find(names.begin(), names.end(), std::string()) != names.end())
    throw InputError("ergon-visual: " + what + ": expected names separated by commas, got '" +
                     text + "'");
  return names;
}

// "WxH" with both in 16 .. 8192.
void parseSize(const std::string& text, Options& options) {
  const std::size_t x = text.find('x');
  const auto bad = [&] {
    return InputError("ergon-visual: --size: expected WIDTHxHEIGHT (16..8192), got '" + text + "'");
  };
  if (x == std::string::npos) throw bad();
  const double w = parseNumber(text.substr(0, x), "--size");
  const double h = parseNumber(text.substr(x + 1), "--size");
  if (w != std::floor(w) || h != std::floor(h) || w < 16 || h < 16 || w > 8192 || h > 8192)
    throw bad();
  options.width = static_cast<int>(w);
  options.height = static_cast<int>(h);
}

}  // namespace

Options parseCommandLine(const std::vector<std::string>& args) {
  Options options;
  // Each option with its value; the one positional argument is the script.
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw InputError("ergon-visual: " + a + " needs a value");
      return args[++i];
    };
    if (a == "--help" || a == "-h") {
      options.help = true;
    } else if (a == "--mesh-root") {
      options.meshRoot = value();
    } else if (a == "--offscreen") {
      options.offscreen = true;
    } else if (a == "--trail") {
      options.trail = true;
    } else if (a == "--snapshot") {
      options.snapshot = value();
    } else if (a == "--joints") {
      options.joints = parseList(value(), "--joints");
    } else if (a == "--pipe") {
      options.pipe = value();
    } else if (a == "--replay") {
      // One file or more: the arguments up to the next option (once the script is given;
      // before it, the next argument is the script).
      options.replay.push_back(value());
      while (!options.script.empty() && i + 1 < args.size() && !args[i + 1].empty() &&
             args[i + 1][0] != '-')
        options.replay.push_back(args[++i]);
    } else if (a == "--power") {
      options.power = parseNames(value(), "--power");
    } else if (a == "--power-rates") {
      options.powerRates = parseNames(value(), "--power-rates");
    } else if (a == "--power-range") {
      options.powerRange = parseNumber(value(), "--power-range");
      if (options.powerRange <= 0)
        throw InputError("ergon-visual: --power-range must be a power > 0 [W]");
    } else if (a == "--snapshot-at") {
      for (double t : parseList(value(), "--snapshot-at"))
        options.snapshotTimes.push_back(t);
    } else if (a == "--size") {
      parseSize(value(), options);
    } else if (a == "--connect-timeout") {
      options.connectTimeout = parseNumber(value(), "--connect-timeout");
      if (options.connectTimeout <= 0 || options.connectTimeout > 3600)
        throw InputError("ergon-visual: --connect-timeout must lie in (0, 3600] s");
    } else if (!a.empty() && a[0] == '-') {
      throw InputError("ergon-visual: unknown option '" + a + "'");
    } else if (options.script.empty()) {
      options.script = a;
    } else {
      throw InputError("ergon-visual: more than one script given ('" + options.script + "', '" + a +
                       "')");
    }
  }
  if (options.help) return options;

  // Combinations that make sense.
  if (options.script.empty()) throw InputError("ergon-visual: no script given");
  if (!options.replay.empty() && !options.pipe.empty())
    throw InputError("ergon-visual: --replay and --pipe exclude each other");
  if (!options.power.empty() && options.replay.empty() && options.pipe.empty())
    throw InputError(
        "ergon-visual: --power goes with --replay FILE or --pipe DIR (the efforts come from the "
        "file's columns or the simulation's values)");
  if (!options.powerRates.empty() && (options.power.empty() || options.pipe.empty()))
    throw InputError("ergon-visual: --power-rates goes with --pipe DIR and --power E1,E2,...");
  if (!options.powerRates.empty() && options.powerRates.size() != options.power.size())
    throw InputError("ergon-visual: --power-rates: " + std::to_string(options.powerRates.size()) +
                     " rates for " + std::to_string(options.power.size()) + " efforts (--power)");
  if (options.powerRange > 0 && options.power.empty())
    throw InputError("ergon-visual: --power-range goes with --power");
  if (!options.replay.empty() && !options.joints.empty())
    throw InputError("ergon-visual: --replay and --joints exclude each other");
  if (!options.snapshotTimes.empty() &&
      ((options.pipe.empty() && options.replay.empty()) || options.snapshot.empty()))
    throw InputError(
        "ergon-visual: --snapshot-at needs --pipe DIR or --replay FILE, and --snapshot FILE");
  if (!options.snapshotTimes.empty() && !options.replay.empty() && !options.offscreen)
    throw InputError("ergon-visual: --replay with --snapshot-at needs --offscreen");
  if (options.offscreen && options.snapshot.empty() && options.pipe.empty())
    throw InputError(options.replay.empty()
                         ? "ergon-visual: --offscreen needs --snapshot FILE or --pipe DIR"
                         : "ergon-visual: --replay with --offscreen needs --snapshot FILE");
  std::sort(options.snapshotTimes.begin(), options.snapshotTimes.end());
  return options;
}

std::string usage() {
  return "usage: ergon-visual SCRIPT.visual [options]\n"
         "       ergon-visual SCRIPT.visual --replay RESULTS.csv [MORE.csv ...] [--offscreen\n"
         "                    --snapshot FILE [--snapshot-at T,...]]\n"
         "  --mesh-root DIR      directory every mesh must lie in (default: the current one)\n"
         "  --joints q1,q2,...   joint values [rad, m] to show (default: home)\n"
         "  --offscreen          render without a window (needs --snapshot or --pipe)\n"
         "  --snapshot FILE.png  write the rendered image ({i}, {t}: index, time)\n"
         "  --pipe DIR           couple to the simulation whose session directory is DIR\n"
         "  --replay FILE.csv    replay what 'ergon run' wrote (header t,<names>): each joint\n"
         "                       from the column of its name (else the first n after t);\n"
         "                       more files after it: ghosts (translucent, own colours, each\n"
         "                       with its tip trail) under the same time slider\n"
         "  --power E1,E2,...    power view: each joint's link coloured by the power its drive\n"
         "                       delivers (effort Ej x the joint's rate), a colour bar in\n"
         "                       watts; one effort per joint: with --replay a column, with\n"
         "                       --pipe a value the simulation sends, named in its HELLO\n"
         "  --power-rates R1,... with --pipe --power: the joints' rates, values it sends\n"
         "                       (default: difference quotients of the last two steps)\n"
         "  --power-range W      with --power: the colour bar from -W to +W [W] (default: the\n"
         "                       largest |power| of the file, or seen so far when coupled)\n"
         "  --snapshot-at T,...  with --pipe: snapshots at the first steps with t >= T;\n"
         "                       with --replay: at t = T (interpolated, clamped to the file)\n"
         "  --size WxH           window size in pixels (default 800x600)\n"
         "  --trail              show the tip trail (the path the tip has drawn) from the\n"
         "                       start; in the window the key t shows or hides it, c clears it\n"
         "  --connect-timeout S  wait for the simulation [s] (default 10)\n"
         "keys (interactive): 1..9 select a joint, arrows change it, 0 home, r reset view,\n"
         "  t show/hide the tip trail, c clear it, p replay a coupled session that has ended,\n"
         "  m reload the parts that look like millimetres at scale 0.001 (and print the\n"
         "  script line that keeps it), q quit\n"
         "replay: --offscreen --snapshot FILE writes the last row, with --snapshot-at the\n"
         "  given times (file names as with --pipe); in a window the replay plays at real\n"
         "  time: space play/pause, the slider at the bottom picks the time, left/right\n"
         "  step one row while paused, r reset view, t tip trail, c clear it, m millimetre\n"
         "  parts at scale 0.001, q quit\n";
}

std::string snapshotFileName(const std::string& pattern, std::size_t index, std::size_t count,
                             double t) {
  std::string name = pattern;
  bool placeholder = false;
  const auto replace = [&](const std::string& key, const std::string& with) {
    for (std::size_t at = name.find(key); at != std::string::npos; at = name.find(key, at)) {
      name.replace(at, key.size(), with);
      at += with.size();
      placeholder = true;
    }
  };
  std::ostringstream time;
  time << t;
  replace("{i}", std::to_string(index + 1));
  replace("{t}", time.str());
  if (!placeholder && count > 1) {
    const std::size_t slash = name.find_last_of('/');
    std::size_t dot = name.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) dot = name.size();
    name.insert(dot, "-" + std::to_string(index + 1));
  }
  return name;
}

}  // namespace ergon::visual
