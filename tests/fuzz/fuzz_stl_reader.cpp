// libFuzzer entry point for the STL reader (libs/geometry): parse arbitrary bytes as STL;
// when they parse, the mesh must be sound (triangles, indices in range, finite and welded
// vertices), must survive the writer and the reader again unchanged (binary or ASCII, as read),
// and the topology check and mass properties must either work or refuse with an InputError.
// Any other exception, a crash or a mismatch aborts.

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <string_view>
#include <tuple>

#include "ergon/base/error.h"
#include "ergon/geometry/mass_properties.h"
#include "ergon/geometry/mesh.h"
#include "ergon/geometry/mesh_check.h"
#include "ergon/geometry/stl_reader.h"
#include "ergon/geometry/stl_writer.h"

namespace {

using namespace ergon;
using namespace ergon::geometry;

// The name the inputs are read under.
const char kName[] = "fuzz.stl";

// Aborts with a message: libFuzzer (or fuzz_replay) records the input.
[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz_stl_reader: %s\n", what.c_str());
  std::abort();
}

// The mesh of a reader's result is sound: triangles, indices in range, finite vertices, no two
// vertices with the same coordinates (welding).
void checkSound(const TriangleMesh& mesh, const char* which) {
  if (mesh.triangles.empty()) fail(std::string(which) + ": a mesh without triangles was accepted");
  try {
    checkIndicesAndFinite(mesh, kName);
  } catch (const InputError& e) {
    fail(std::string(which) + ": the reader returned a broken mesh: " + e.what());
  }
  if (mesh.vertices.size() > 3 * mesh.triangles.size())
    fail(std::string(which) + ": more vertices than triangle corners");
  std::set<std::tuple<double, double, double>> seen;
  for (const auto& v : mesh.vertices)
    if (!seen.emplace(v.x(), v.y(), v.z()).second)
      fail(std::string(which) + ": two vertices with the same coordinates (not welded)");
}

// Two meshes are the same: the same vertices (bit for bit up to the sign of zero) and triangles.
bool sameMesh(const TriangleMesh& a, const TriangleMesh& b) {
  if (a.vertices.size() != b.vertices.size() || a.triangles != b.triangles) return false;
  for (std::size_t i = 0; i < a.vertices.size(); ++i)
    if (a.vertices[i] != b.vertices[i]) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);

  // Parse: refusing the input with InputError is fine.
  StlInfo info;
  TriangleMesh mesh;
  try {
    mesh = parseStl(bytes, kName, 1.0, &info);
  } catch (const InputError&) {
    return 0;
  }
  checkSound(mesh, "parse");

  // Round trip in the kind it was read as: the same mesh again. A binary file's floats always
  // fit; ASCII doubles beyond the float range cannot be written as binary, so ASCII goes back
  // as ASCII.
  std::string written;
  try {
    written = info.binary ? binaryStlBytes(mesh, "fuzz round trip", kName)
                          : asciiStlText(mesh, "fuzz round trip", kName);
  } catch (const InputError& e) {
    fail(std::string("the writer refused a mesh the reader accepted: ") + e.what());
  }
  StlInfo againInfo;
  TriangleMesh again;
  try {
    again = parseStl(written, kName, 1.0, &againInfo);
  } catch (const InputError& e) {
    fail(std::string("the written STL does not read back: ") + e.what());
  }
  if (againInfo.binary != info.binary) fail("the written STL reads back as the other kind");
  if (!sameMesh(mesh, again)) fail("write and read again changed the mesh");

  // Scaled reading: the same triangles, each vertex scaled (or an InputError on overflow).
  try {
    const TriangleMesh scaled = parseStl(bytes, kName, 0.001, nullptr);
    if (scaled.triangles != mesh.triangles || scaled.vertices.size() != mesh.vertices.size())
      fail("a scaled read has other triangles");
  } catch (const InputError& e) {
    fail(std::string("a scaled read refused what the plain read accepted: ") + e.what());
  }

  // Topology and, for a closed outward mesh, mass properties: results or an InputError.
  MeshCheck check;
  try {
    check = checkClosedOriented(mesh, kName);
  } catch (const InputError& e) {
    fail(std::string("the topology check refused a mesh the reader accepted: ") + e.what());
  }
  if (check.triangles != mesh.triangles.size()) fail("the topology check miscounted triangles");
  if (check.closedOrientedOutward()) {
    try {
      const MassProperties props = computeMassProperties(mesh, 1000.0, kName);
      const double diagonal = mesh.boundingBox().diagonal();
      // Within moderate sizes nothing overflows or underflows: the results are finite.
      if (diagonal > 1e-3 && diagonal < 1e3 &&
          (!std::isfinite(props.mass) || !props.inertia.allFinite()))
        fail("non-finite mass properties of a closed mesh of moderate size");
    } catch (const InputError&) {
      // Refused (e.g. a volume that cancels to nothing): fine.
    }
  }
  return 0;
}
