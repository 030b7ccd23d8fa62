// ergon parts: the STL parts of the RRP robot's visual model, generated from the solids of the
// reference page (../shared/design/reference-robot.md), each in its own link's DH frame [m].

#include <filesystem>
#include <iostream>
#include <string>

#include "command_line.h"
#include "ergon/base/error.h"
#include "ergon/geometry/primitives.h"
#include "ergon/geometry/stl_writer.h"

namespace ergon::cli {

namespace {

constexpr double kL1 = 0.093;   // [m] height of joint 2 above joint 1
constexpr double kL2 = 0.045;   // [m] offset of the prismatic axis along link 2
constexpr int kSegments = 128;  // around each cylinder: volume exact, inertia within 1e-7

// A mesh moved by `offset` (no rotation).
geometry::TriangleMesh moved(const geometry::TriangleMesh& mesh, const Eigen::Vector3d& offset) {
  return geometry::transform(mesh, Eigen::Matrix3d::Identity(), offset);
}

}  // namespace

int partsCommand(const CommandLine& cl) {
  const std::string dir = cl.model.empty() ? "stl/robot-rrp" : cl.model;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir + ": cannot create the directory: " + ec.message());

  // Link 1: cylinder r = 0.020, h = L1, axis y1, y1 in [-L1, 0] (frame 1).
  auto link1 = moved(geometry::makeCylinder(0.020, kL1, kSegments, 1), {0.0, -kL1 / 2, 0.0});
  // Link 2: box 0.075 x 0.030 x 0.030, x2 in [-L2 - 0.015, 0.015] (frame 2).
  auto link2 = moved(geometry::makeBox(0.075, 0.030, 0.030), {-kL2 / 2, 0.0, 0.0});
  // Link 3: cylinder r = 0.008, h = 0.300, axis z3, z3 in [-0.300, 0] (frame 3, at the tip).
  auto link3 = moved(geometry::makeCylinder(0.008, 0.300, kSegments, 2), {0.0, 0.0, -0.150});
  // Visual only: a base plate under z0 = 0 (base frame) and a tip marker at the origin of frame 3.
  auto base = moved(geometry::makeBox(0.12, 0.12, 0.02), {0.0, 0.0, -0.01});
  auto tip = geometry::makeSphere(0.006, 32, 16);

  // The links binary, base and tip ASCII: the paper uses both kinds.
  const std::string header = "Ergon RRP robot part (ergon parts), metres";
  geometry::writeBinaryStl(link1, dir + "/link1.stl", header);
  geometry::writeBinaryStl(link2, dir + "/link2.stl", header);
  geometry::writeBinaryStl(link3, dir + "/link3.stl", header);
  geometry::writeAsciiStl(base, dir + "/base.stl", "base");
  geometry::writeAsciiStl(tip, dir + "/tip.stl", "tip");
  if (!cl.quiet)
    std::cerr << "ergon: wrote base.stl, link1.stl, link2.stl, link3.stl, tip.stl in " << dir
              << "\n";
  return 0;
}

}  // namespace ergon::cli
