// Benchmark: frame times of ergon-visual's scene (RobotView), rendered off screen. Two
// scenes: the RRP robot of models/robot-rrp/robot.visual moving along Eq. 3, and one part of
// one million triangles (a UV sphere written as binary STL). Needs an X display (xvfb-run).
// Usage: frame_benchmark [FRAMES]   (default 300)

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "ergon/base/display.h"
#include "ergon/geometry/primitives.h"
#include "ergon/geometry/stl_reader.h"
#include "ergon/geometry/stl_writer.h"
#include "ergon/scene/pose.h"
#include "ergon/scene/script_parser.h"
#include "robot_view.h"

#include <vtkPolyData.h>

namespace {

using Clock = std::chrono::steady_clock;

// Renders `frames` frames, the joints along the paper's Eq. 3 when the scene has three
// joints; prints the median, 99th percentile and mean frame time.
void timeFrames(const char* what, const ergon::scene::Scene& scene, int frames) {
  ergon::visual::RobotView view(scene, 800, 600, true);
  const double pi = 3.14159265358979323846;
  std::vector<double> ms;
  for (int k = 0; k <= frames; ++k) {
    const double t = 20.0 * k / frames;
    std::vector<double> q(scene.joints.size(), 0.0);
    if (q.size() == 3) {
      const double s = std::sin(pi * t / 10);
      q = {-160.0 * pi / 180 * s, -30.0 * pi / 180 * s, -0.15 * s};
    }
    const auto t0 = Clock::now();
    view.setPose(ergon::scene::poseAt(scene, q));
    view.render();
    const double elapsed = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    if (k > 0) ms.push_back(elapsed);  // the first frame uploads the meshes
  }
  std::sort(ms.begin(), ms.end());
  double mean = 0.0;
  for (double m : ms)
    mean += m / static_cast<double>(ms.size());
  std::printf("| %s | %d | %.2f | %.2f | %.2f |\n", what, frames, ms[ms.size() / 2],
              ms[std::min(ms.size() - 1, ms.size() * 99 / 100)], mean);
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(10, std::atoi(argv[1])) : 300;
  if (!ergon::displayAvailable()) {
    std::fprintf(stderr, "frame_benchmark: needs an X display (run it under xvfb-run -a)\n");
    return 1;
  }
  const std::filesystem::path repo = ERGON_VISUAL_REPO_DIR;
  std::printf("| scene | frames | median [ms] | p99 [ms] | mean [ms] |\n|---|---|---|---|---|\n");

  // The robot.
  ergon::scene::ScriptOptions options;
  options.meshRoot = repo;
  const ergon::scene::Scene robot =
      ergon::scene::parseScript((repo / "models/robot-rrp/robot.visual").string(), options);
  timeFrames("RRP robot (5 STL parts)", robot, frames);

  // One part of a million triangles: 1000 meridians x 501 rings.
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "ergon-frame-benchmark";
  std::filesystem::create_directories(dir);
  const ergon::geometry::TriangleMesh sphere = ergon::geometry::makeSphere(0.1, 1000, 501);
  ergon::geometry::writeBinaryStl(sphere, (dir / "sphere.stl").string());
  const std::string script =
      "robot ball\njoint 1 revolute axis 0 0 1 point 0 0 0\n"
      "part ball file sphere.stl link 1 colour 0.8 0.8 0.85 opacity 1\n"
      "tip 0 0 0.1\n";
  const ergon::scene::Scene big = ergon::scene::parseScriptText(script, "sphere.visual", dir);
  char name[64];
  std::snprintf(name, sizeof name, "one part, %zu triangles", sphere.triangles.size());
  timeFrames(name, big, frames);

  // The first frame of the big part, by stage, against the read alone (what `ergon massprops`
  // reads): the STL read (readStl), the whole view (read, VTK data, normals), the first render.
  {
    const auto t0 = Clock::now();
    const ergon::geometry::TriangleMesh read =
        ergon::geometry::readStl((dir / "sphere.stl").string());
    const auto t1 = Clock::now();
    const auto polyData = ergon::visual::toPolyData(read);
    const auto t2 = Clock::now();
    ergon::visual::RobotView view(big, 800, 600, true);
    const auto t3 = Clock::now();
    view.render();
    const auto t4 = Clock::now();
    auto ms = [](Clock::time_point a, Clock::time_point b) {
      return std::chrono::duration<double, std::milli>(b - a).count();
    };
    std::printf(
        "\nfirst frame of the %zu-triangle part [ms]: readStl %.0f; toPolyData %.0f; "
        "RobotView (read + VTK data + grid) %.0f; first render %.0f; view + render %.0f "
        "= %.2f x the read (%lld VTK cells)\n",
        read.triangles.size(), ms(t0, t1), ms(t1, t2), ms(t2, t3), ms(t3, t4), ms(t2, t4),
        ms(t2, t4) / ms(t0, t1), static_cast<long long>(polyData->GetNumberOfCells()));
  }
  std::filesystem::remove_all(dir);
  return 0;
}
