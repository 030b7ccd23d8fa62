#include "command_massprops.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <new>

#include "ergon/base/error.h"
#include "ergon/base/number_text.h"
#include "ergon/geometry/mass_properties.h"
#include "ergon/geometry/mesh_check.h"
#include "ergon/geometry/stl_reader.h"

namespace ergon::cli {

namespace {

// A positive finite number given to `option`; InputError otherwise.
double parsePositive(const std::string& option, const std::string& text) {
  const double v = parseNumber(option, text);
  if (!(v > 0)) throw InputError(option + ": " + text + " is not positive");
  return v;
}

// A number with 7 significant digits.
std::string num(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.7g", x);
  return buffer;
}

// A tensor entry in exponent notation, 7 significant digits, in aligned columns.
std::string entry(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%15.6e", x);
  return buffer;
}

// The parsed command line of ergon massprops.
struct Options {
  std::string file;
  double density = kDefaultDensity;  // [kg/m^3]
  double scale = 1.0;                // file units to metres
  bool help = false;
};

Options parseOptions(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw InputError(a + " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      o.help = true;
    } else if (a == "--density") {
      o.density = parsePositive(a, value());
    } else if (a == "--scale") {
      o.scale = parsePositive(a, value());
    } else if (!a.empty() && a[0] == '-') {
      throw InputError("unknown option \"" + a + "\" for ergon massprops (ergon massprops --help)");
    } else if (o.file.empty()) {
      o.file = a;
    } else {
      throw InputError("unexpected argument \"" + a + "\" (one STL file at a time)");
    }
  }
  if (!o.help && o.file.empty())
    throw InputError("ergon massprops needs an STL file (ergon massprops --help)");
  return o;
}

}  // namespace

std::string massPropsHelpText() {
  return "usage: ergon massprops FILE.stl [--density RHO] [--scale S]\n"
         "Mass properties of the homogeneous solid bounded by a closed, consistently oriented\n"
         "triangle mesh (binary or ASCII STL): volume [m^3], surface area [m^2], mass [kg],\n"
         "centre of mass [m] and the inertia tensor about the centre of mass [kg*m^2] in the\n"
         "axes of the file (products of inertia Ixy = -integral of rho*x*y dV), with its\n"
         "principal moments.\n"
         "  --density RHO  density in kg/m^3 (default 1000)\n"
         "  --scale S      multiplies the file's coordinates to give metres (0.001 for a file\n"
         "                 in millimetres; default 1)\n"
         "An open or inconsistently oriented mesh is an error (exit status 2).\n";
}

int massPropsCommand(int argc, char** argv) {
  return massPropsCommand(argc, argv, std::cout, std::cerr);
}

int massPropsCommand(int argc, char** argv, std::ostream& out, std::ostream& err) {
  try {
    const Options o = parseOptions(argc, argv);
    if (o.help) {
      out << massPropsHelpText();
      return 0;
    }

    // Read the mesh and integrate; warnings first, on standard error.
    geometry::StlInfo info;
    const geometry::TriangleMesh mesh = geometry::readStl(o.file, o.scale, &info);
    const geometry::MeshCheck check = geometry::checkClosedOriented(mesh, o.file);
    const geometry::MassProperties p = geometry::computeMassProperties(mesh, o.density, o.file);
    for (const std::string& w : info.warnings)
      err << "ergon massprops: warning: " << w << "\n";
    if (check.degenerateTriangles > 0)
      err << "ergon massprops: warning: " << o.file << ": " << check.degenerateTriangles
          << " degenerate (zero-area) triangles\n";

    // The report, one quantity per line with its unit.
    out << "file:                 " << o.file << " (" << (info.binary ? "binary" : "ASCII")
        << " STL)\n";
    out << "triangles:            " << mesh.triangleCount() << "\n";
    out << "vertices:             " << mesh.vertexCount() << "\n";
    out << "scale:                " << num(o.scale) << "\n";
    out << "density [kg/m^3]:     " << num(o.density) << "\n";
    out << "volume [m^3]:         " << num(p.volume) << "\n";
    out << "surface area [m^2]:   " << num(p.surfaceArea) << "\n";
    out << "mass [kg]:            " << num(p.mass) << "\n";
    out << "centre of mass [m]:   " << num(p.centreOfMass.x()) << " " << num(p.centreOfMass.y())
        << " " << num(p.centreOfMass.z()) << "\n";
    out << "inertia about the centre of mass [kg*m^2] (file axes):\n";
    for (int r = 0; r < 3; ++r)
      out << " " << entry(p.inertia(r, 0)) << entry(p.inertia(r, 1)) << entry(p.inertia(r, 2))
          << "\n";
    out << "principal moments [kg*m^2]: " << num(p.principalMoments[0]) << " "
        << num(p.principalMoments[1]) << " " << num(p.principalMoments[2]) << "\n";
    return 0;
  } catch (const InternalError& e) {
    err << "ergon massprops: " << e.what() << " (this is a bug in Ergon)\n";
    return 3;
  } catch (const Error& e) {
    err << "ergon massprops: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    err << "ergon massprops: out of memory\n";
    return 2;
  } catch (const std::exception& e) {
    err << "ergon massprops: " << e.what() << "\n";
    return 3;
  }
}

}  // namespace ergon::cli
