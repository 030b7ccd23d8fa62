// ergon import-urdf: a URDF robot to a bond-graph model and a visual script (docs/urdf.md).
// Parses its own arguments (like massprops): its options are its own.

#include <iostream>
#include <string>
#include <vector>

#include "command_line.h"
#include "ergon/base/error.h"
#include "ergon/base/number_text.h"
#include "ergon/urdf/urdf_import.h"

namespace ergon::cli {

namespace {

constexpr const char* kUsage =
    "usage: ergon import-urdf ROBOT.urdf -o DIR [--tip LINK] [--drive velocity|effort]\n"
    "                         [--motion JOINT=EXPR ...] [--gravity X,Y,Z] [--package NAME=DIR "
    "...]\n"
    "Writes DIR/NAME.bgm (NAME: the robot's name), a model of the robot from the mechanics3d\n"
    "library: one instance per link and per joint, each moving joint J driven so that its\n"
    "position follows --motion J=EXPR (an expression of t; default 0), or with --drive effort\n"
    "by an effort source of 0 to edit. Outputs J [rad or m] and J_effort [N m or N, positive in\n"
    "the joint's positive direction] per moving joint; with --tip LINK also tip_x, tip_y,\n"
    "tip_z [m], the origin of LINK's frame in the world. Gravity defaults to 0,0,-9.81 m/s^2.\n"
    "Also writes DIR/NAME.visual, the visual script of the chain to the tip with the URDF's\n"
    "visual geometry (STL meshes copied to DIR/meshes). package:// mesh paths resolve through\n"
    "--package NAME=DIR. Nothing is written when the URDF or an option is refused.\n";

// NAME=VALUE of an option; throws naming the option when there is no '='.
std::pair<std::string, std::string> assignment(const std::string& option, const std::string& text) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(option + " \"" + text + "\": give NAME=VALUE");
  return {text.substr(0, eq), text.substr(eq + 1)};
}

// X,Y,Z [m/s^2].
Eigen::Vector3d gravityOf(const std::string& text) {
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

}  // namespace

int importUrdfCommand(int argc, char** argv) {
  std::string input, dir;
  urdf::ReadOptions read;
  urdf::ImportSettings settings;
  // The arguments: one URDF file and the options.
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw InputError(a + " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (a == "-o" || a == "--out") {
      dir = value();
    } else if (a == "--tip") {
      settings.tipLink = value();
    } else if (a == "--drive") {
      const std::string d = value();
      if (d != "velocity" && d != "effort")
        throw InputError("--drive \"" + d + "\": give velocity or effort");
      settings.drive = d == "velocity" ? urdf::Drive::Velocity : urdf::Drive::Effort;
    } else if (a == "--motion") {
      const auto [joint, text] = assignment(a, value());
      if (!settings.motions.emplace(joint, text).second)
        throw InputError("--motion " + joint + ": given twice");
    } else if (a == "--gravity") {
      settings.gravity = gravityOf(value());
    } else if (a == "--package") {
      const auto [name, path] = assignment(a, value());
      read.packages[name] = path;
    } else if (!a.empty() && a[0] == '-') {
      throw InputError("import-urdf: unknown option " + a + " (try: ergon import-urdf --help)");
    } else if (input.empty()) {
      input = a;
    } else {
      throw InputError("import-urdf: one URDF file only (\"" + a + "\")");
    }
  }
  if (input.empty() || dir.empty())
    throw InputError(std::string("import-urdf needs ROBOT.urdf and -o DIR\n") + kUsage);

  // Everything is made and checked before the first file is written.
  const urdf::ImportOutput output = urdf::importUrdf(input, read, settings);
  for (const auto& w : output.warnings)
    std::cerr << "ergon: warning: " << w << "\n";
  for (const auto& note : urdf::writeImport(output, dir))
    std::cerr << "ergon: note: " << note << "\n";
  std::cerr << "ergon: wrote " << dir << "/" << output.modelFile << " and "
            << output.files.size() - 1 << " more file(s)\n";
  return 0;
}

}  // namespace ergon::cli
