// Benchmark (run by hand; nothing asserted): writes a binary STL of about a million triangles
// (a UV sphere) to /tmp, then times readStl, checkClosedOriented and computeMassProperties.
// usage: stl_load_benchmark [SEGMENTS RINGS [REPEATS]]  (default 1000 501 5: 1,000,000 triangles)

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "ergon/geometry/mass_properties.h"
#include "ergon/geometry/mesh_check.h"
#include "ergon/geometry/primitives.h"
#include "ergon/geometry/stl_reader.h"
#include "ergon/geometry/stl_writer.h"

namespace {

// Seconds taken by f(), the best of `repeats` runs.
template <typename F>
double bestTime(int repeats, F&& f) {
  double best = 1e300;
  for (int i = 0; i < repeats; ++i) {
    const auto start = std::chrono::steady_clock::now();
    f();
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    best = std::min(best, elapsed.count());
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ergon::geometry;
  try {
    const int segments = argc > 2 ? std::atoi(argv[1]) : 1000;
    const int rings = argc > 2 ? std::atoi(argv[2]) : 501;
    const int repeats = argc > 3 ? std::max(1, std::atoi(argv[3])) : 5;

    // The test file, in /tmp, unique to this process.
    const TriangleMesh sphere = makeSphere(0.1, segments, rings);
    const std::string path = "/tmp/ergon-stl-benchmark-" + std::to_string(::getpid()) + ".stl";
    writeBinaryStl(sphere, path, "benchmark sphere");
    std::printf("%zu triangles, %zu vertices, file %s (%.1f MB)\n", sphere.triangleCount(),
                sphere.vertexCount(), path.c_str(), (84 + 50.0 * sphere.triangleCount()) / 1e6);

    // Timings (best of the repeats; the file is in the page cache after the first run).
    TriangleMesh mesh;
    const double tRead = bestTime(repeats, [&] { mesh = readStl(path); });
    MeshCheck check;
    const double tCheck = bestTime(repeats, [&] { check = checkClosedOriented(mesh); });
    MassProperties props;
    const double tMass = bestTime(repeats, [&] { props = computeMassProperties(mesh, 1000.0); });
    std::remove(path.c_str());

    std::printf("readStl:               %.3f s (%zu vertices after welding)\n", tRead,
                mesh.vertexCount());
    std::printf("checkClosedOriented:   %.3f s (closed and outward: %s)\n", tCheck,
                check.closedOrientedOutward() ? "yes" : "no");
    std::printf("computeMassProperties: %.3f s (includes the check; volume %.9g m^3)\n", tMass,
                props.volume);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stl_load_benchmark: %s\n", e.what());
    return 1;
  }
}
