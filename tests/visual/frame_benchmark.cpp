// Benchmark: frame times of ergon-visual's scene (RobotView), rendered off screen. Two
// scenes: the RRP robot of models/robot-rrp/robot.visual moving along Eq. 3, and one part of
// one million triangles (a UV sphere written as binary STL). Needs an X display (xvfb-run).
// Usage: frame_benchmark [FRAMES]   (default 300)
//        frame_benchmark --write-sphere FILE.stl   (the million-triangle sphere, binary STL)
//        frame_benchmark --first-frame FILE.stl [--full] [--offscreen] [--sequential]
//          the first frame of a window showing FILE.stl as one part, in this fresh process (its
//          OpenGL start-up included): by stage, drawn coarse first (Detail::CoarseFirst, as
//          ergon-visual's windows do) then whole, or whole at once with --full; the meshes read
//          while the window opens (openWindow, as ergon-visual does), or with --sequential
//          read first and the window opened after

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <time.h>
#include <unistd.h>

#include "coarse_mesh.h"
#include "ergon/base/display.h"
#include "ergon/geometry/primitives.h"
#include "ergon/geometry/stl_reader.h"
#include "ergon/geometry/stl_writer.h"
#include "ergon/scene/pose.h"
#include "ergon/scene/script_parser.h"
#include "part_meshes.h"
#include "robot_view.h"
#include "window_start.h"

#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>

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

// The one-part scene of `stl` (its directory the mesh root).
ergon::scene::Scene onePart(const std::filesystem::path& stl) {
  const std::string script =
      "robot ball\njoint 1 revolute axis 0 0 1 point 0 0 0\npart ball file " +
      stl.filename().string() + " link 1 colour 0.8 0.8 0.85 opacity 1\ntip 0 0 0.1\n";
  return ergon::scene::parseScriptText(script, "sphere.visual", stl.parent_path());
}

// [ms] since this process started (its start time in /proc, in clock ticks since boot, against
// CLOCK_BOOTTIME): library loading included, to 10 ms.
double msSinceProcessStart() {
  std::ifstream stat("/proc/self/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  std::istringstream fields(text.substr(text.rfind(')') + 2));
  std::string field;
  for (int k = 3; k <= 22 && fields >> field; ++k) {
  }
  timespec now{};
  clock_gettime(CLOCK_BOOTTIME, &now);
  const double startMs = std::stod(field) * 1000.0 / static_cast<double>(sysconf(_SC_CLK_TCK));
  return static_cast<double>(now.tv_sec) * 1000.0 + static_cast<double>(now.tv_nsec) / 1e6 -
         startMs;
}

// The first frame of a window on `stl`, by stage [ms], from the start of this process's work:
// as ergon-visual's windows start (the meshes read on a worker while the window opens,
// window_start.h), or with `sequential` the read first and the window after it; off screen,
// the view made and rendered without an interactor (as snapshots are).
int firstFrame(const std::filesystem::path& stl, bool full, bool offscreen, bool sequential) {
  auto ms = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  const auto t0 = Clock::now();
  const ergon::scene::Scene scene = onePart(stl);
  const ergon::visual::Detail detail =
      full ? ergon::visual::Detail::Full : ergon::visual::Detail::CoarseFirst;
  ergon::visual::OpenedWindow opened;
  std::unique_ptr<ergon::visual::RobotView> offscreenView;
  double readMs = 0.0;                     // the read alone, when it is not overlapped
  ergon::visual::WindowStartTimes stages;  // openWindow's stages
  if (offscreen) {
    offscreenView = std::make_unique<ergon::visual::RobotView>(scene, 800, 600, true, detail);
  } else {
    ergon::visual::PartMeshReader reader(scene, detail);
    if (sequential) {
      std::vector<ergon::visual::PartMesh> meshes = reader.take();
      readMs = ms(t0, Clock::now());
      opened.window = ergon::visual::makeRenderWindow(scene, 800, 600, false);
      opened.interactor = vtkSmartPointer<vtkRenderWindowInteractor>::New();
      opened.interactor->SetRenderWindow(opened.window);
      opened.interactor->Initialize();
      opened.view =
          std::make_unique<ergon::visual::RobotView>(scene, opened.window, std::move(meshes));
    } else {
      opened = ergon::visual::openWindow(scene, 800, 600, reader, &stages);
    }
  }
  ergon::visual::RobotView& view = offscreen ? *offscreenView : *opened.view;
  const auto t1 = Clock::now();
  const std::size_t firstTriangles = view.drawnTriangles();
  view.render();
  const auto t2 = Clock::now();
  std::printf(
      "first frame (%s, %s, %zu triangles drawn): view (%s) %.0f ms; "
      "first render %.0f ms; total %.0f ms\n",
      full ? "whole mesh" : "coarse first",
      offscreen ? "off screen"
                : (sequential ? "read, then the window" : "read while the window opens"),
      firstTriangles, offscreen ? "read, VTK data" : "read, window opened, VTK data", ms(t0, t1),
      ms(t1, t2), ms(t0, t2));
  if (sequential) std::printf("of which the read (readPartMeshes) %.0f ms\n", readMs);
  if (!offscreen && !sequential)
    std::printf(
        "of which: window and context made %.0f ms; stand-ins and \"reading\" frame drawn "
        "%.0f ms; waiting for the meshes %.0f ms; VTK data %.0f ms\n",
        ms(t0, stages.opened), ms(stages.opened, stages.waiting), ms(stages.waiting, stages.read),
        ms(stages.read, t1));
  std::printf("first frame %.0f ms after the process started (its libraries loaded)\n",
              msSinceProcessStart());
  if (view.showFullDetail()) {
    view.render();
    const auto t3 = Clock::now();
    std::printf(
        "next frame (%zu triangles drawn): %.0f ms; whole mesh shown %.0f ms after "
        "the start\n",
        view.drawnTriangles(), ms(t2, t3), ms(t0, t3));
  }

  // The view's stages again, one by one (warm now): the read, the coarse mesh, the VTK data.
  const auto r0 = Clock::now();
  const ergon::geometry::TriangleMesh mesh = ergon::geometry::readStl(stl.string());
  const auto r1 = Clock::now();
  const ergon::geometry::TriangleMesh coarse =
      ergon::visual::coarseMesh(mesh, ergon::visual::kCoarseTriangles);
  const auto r2 = Clock::now();
  const std::vector<Eigen::Vector3f> normals = ergon::visual::vertexNormals(coarse);
  const auto r3 = Clock::now();
  const auto coarseData = ergon::visual::toPolyData(coarse, normals);
  const auto r4 = Clock::now();
  const auto fullData = ergon::visual::toPolyData(mesh);
  const auto r5 = Clock::now();
  std::printf(
      "stages (warm): readStl %.0f ms; coarseMesh %.0f ms (%zu triangles); its vertexNormals "
      "%.0f ms; toPolyData coarse (with those normals) %.0f ms; toPolyData whole %.0f ms\n",
      ms(r0, r1), ms(r1, r2), coarse.triangles.size(), ms(r2, r3), ms(r3, r4), ms(r4, r5));
  return coarseData && fullData ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  // The million-triangle sphere as a file, and the first frame of a window on a file.
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "--write-sphere" && argc > 2) {
    ergon::geometry::writeBinaryStl(ergon::geometry::makeSphere(0.1, 1000, 501), argv[2]);
    return 0;
  }
  if (!ergon::displayAvailable()) {
    std::fprintf(stderr, "frame_benchmark: needs an X display (run it under xvfb-run -a)\n");
    return 1;
  }
  if (mode == "--first-frame" && argc > 2) {
    bool full = false, offscreen = false, sequential = false;
    for (int i = 3; i < argc; ++i) {
      full = full || std::string(argv[i]) == "--full";
      offscreen = offscreen || std::string(argv[i]) == "--offscreen";
      sequential = sequential || std::string(argv[i]) == "--sequential";
    }
    return firstFrame(std::filesystem::absolute(argv[2]), full, offscreen, sequential);
  }
  const int frames = argc > 1 ? std::max(10, std::atoi(argv[1])) : 300;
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
  const ergon::scene::Scene big = onePart(dir / "sphere.stl");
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
