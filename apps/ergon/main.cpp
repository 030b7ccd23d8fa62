// ergon: the command-line front end (run, sweep, compare, equations, check, ...). Links neither Qt
// nor VTK.

#include <cstdio>
#include <exception>
#include <iostream>

#include <string>

#include "command_line.h"
#include "command_massprops.h"
#include "ergon/base/error.h"

int main(int argc, char** argv) {
  using namespace ergon::cli;
  // massprops has its own argument parsing (libs/geometry/cli).
  if (argc >= 2 && std::string(argv[1]) == "massprops") return massPropsCommand(argc - 1, argv + 1);
  try {
    CommandLine cl = parseCommandLine(argc, argv);
    if (cl.command == "help" || cl.help) {
      std::cout << helpText(cl.command == "help" ? "" : cl.command);
      return 0;
    }
    if (cl.command == "run") return runCommand(cl, argv[0]);
    if (cl.command == "sweep") return sweepCommand(cl);
    if (cl.command == "compare") return compareCommand(cl);
    if (cl.command == "equations") return equationsCommand(cl);
    if (cl.command == "check") return checkCommand(cl);
    if (cl.command == "format") return formatCommand(cl);
    if (cl.command == "parts") return partsCommand(cl);
    if (cl.command == "import-urdf") return importUrdfCommand(cl);
    if (cl.command == "visual-script") return visualScriptCommand(cl);
    return 2;
  } catch (const ergon::InternalError& e) {
    std::cerr << "ergon: " << e.what() << " (this is a bug in Ergon)\n";
    return 3;
  } catch (const ergon::Error& e) {
    std::cerr << "ergon: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "ergon: " << e.what() << "\n";
    return 3;
  }
}
