#pragma once
// ergon massprops: mass properties of an STL part (compiled into the ergon program).

#include <iosfwd>
#include <string>

namespace ergon::cli {

/// Density used when --density is not given [kg/m^3] (water).
inline constexpr double kDefaultDensity = 1000.0;

/// Runs `ergon massprops FILE.stl [--density RHO] [--scale S]` (argv[0] is "massprops"):
/// prints volume, surface area, mass, centre of mass and inertia tensor about the centre of
/// mass of the solid bounded by the mesh, on standard output; warnings and errors go to
/// standard error, each on one line. Returns the exit status: 0 on success (and for --help),
/// 2 for bad input (the message names the file and the problem), 3 for an internal error.
int massPropsCommand(int argc, char** argv);

/// As above, writing to `out` and `err` instead of standard output and standard error.
int massPropsCommand(int argc, char** argv, std::ostream& out, std::ostream& err);

/// The help text of `ergon massprops`.
std::string massPropsHelpText();

}  // namespace ergon::cli
