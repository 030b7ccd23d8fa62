// libFuzzer entry point for the visual script parser (libs/scene): parse arbitrary bytes as a
// script placed beside the robot's (so that its mesh paths can name the repository's STL
// files); when they parse, the scene must hold what the parser promises (joints numbered in
// order, unit axes, links and the tip on existing links, mesh files inside the mesh root) and
// the kinematics must place it at the home pose and at other joint values. Only InputError is
// an acceptable failure of the parser; any other exception, a crash or a broken promise aborts.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "ergon/base/error.h"
#include "ergon/scene/part_mesh.h"
#include "ergon/scene/pose.h"
#include "ergon/scene/script_parser.h"

#ifndef ERGON_FUZZ_SCRIPT_DIR
#define ERGON_FUZZ_SCRIPT_DIR "."
#endif
#ifndef ERGON_FUZZ_MESH_ROOT
#define ERGON_FUZZ_MESH_ROOT ""
#endif

namespace {

using namespace ergon;
using namespace ergon::scene;
namespace fs = std::filesystem;

// Primitives with more facets than this are not tessellated here (a 1024-segment sphere is a
// million triangles: correct, but it would slow the fuzzer down without finding more).
constexpr int kMaxMeshedSegments = 48;

// Aborts with a message: libFuzzer (or fuzz_replay) records the input.
[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz_visual_script: %s\n", what.c_str());
  std::abort();
}

// True when `path` lies strictly inside `root` (both absolute and normal).
bool inside(const fs::path& path, const fs::path& root) {
  const fs::path rel = path.lexically_relative(root);
  return !rel.empty() && rel != "." && *rel.begin() != "..";
}

// The promises of parseScriptText about a scene it returned.
void checkScene(const Scene& scene, const fs::path& meshRoot) {
  // Joints numbered 1, 2, ... with unit axes and ordered limits.
  const int n = scene.jointCount();
  for (int i = 0; i < n; ++i) {
    const Joint& j = scene.joints[static_cast<std::size_t>(i)];
    if (j.index != i + 1)
      fail("joint " + std::to_string(i + 1) + " has the number " + std::to_string(j.index));
    if (!(std::abs(j.axis.norm() - 1.0) < 1e-12))
      fail("joint " + std::to_string(i + 1) + ": axis not unit length");
    if (!j.point.allFinite()) fail("joint " + std::to_string(i + 1) + ": point not finite");
    if (j.lower > j.upper) fail("joint " + std::to_string(i + 1) + ": limits out of order");
  }
  // Parts with distinct names on existing links; files inside the mesh root.
  std::set<std::string> names;
  for (const Part& p : scene.parts) {
    if (!names.insert(p.name).second) fail("two parts named " + p.name);
    if (p.link < 0 || p.link > n) fail("part " + p.name + " on link " + std::to_string(p.link));
    if (!(p.scale.array() > 0.0).all() || !(p.opacity >= 0.0 && p.opacity <= 1.0))
      fail("part " + p.name + ": scale or opacity out of range");
    if (p.shape == PartShape::kFile && !inside(p.resolvedPath, meshRoot))
      fail("part " + p.name + ": mesh " + p.resolvedPath.string() + " outside the mesh root");
  }
  if (scene.tipLink < 0 || scene.tipLink > n)
    fail("the tip is on link " + std::to_string(scene.tipLink));
}

// The pose at `values` (dim n): computed without an exception, one transform per link and
// part, the limit flags naming existing joints.
void checkPose(const Scene& scene, const std::vector<double>& values) {
  Pose pose;
  try {
    pose = poseAt(scene, values);
  } catch (const Error& e) {
    fail(std::string("poseAt refused finite joint values of a parsed scene: ") + e.what());
  }
  const std::size_t n = scene.joints.size();
  if (pose.linkInBase.size() != n + 1 || pose.linkInScene.size() != n + 1 ||
      pose.partInBase.size() != scene.parts.size() || pose.partInScene.size() != scene.parts.size())
    fail("poseAt returned the wrong number of transforms");
  for (const LimitViolation& v : pose.outsideLimits)
    if (v.joint < 1 || v.joint > static_cast<int>(n))
      fail("a limit flag names joint " + std::to_string(v.joint));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  ScriptOptions options;
  options.meshRoot = ERGON_FUZZ_MESH_ROOT;
  static const fs::path meshRoot = fs::weakly_canonical(
      fs::absolute(options.meshRoot.empty() ? fs::path(ERGON_FUZZ_SCRIPT_DIR) : options.meshRoot));

  // Parse: refusing the input with InputError is fine.
  Scene scene;
  try {
    scene = parseScriptText(text, "fuzz.visual", ERGON_FUZZ_SCRIPT_DIR, options);
  } catch (const InputError&) {
    return 0;
  }
  checkScene(scene, meshRoot);

  // The kinematics at home, at moderate values and at values far outside any limit.
  const std::size_t n = scene.joints.size();
  checkPose(scene, std::vector<double>(n, 0.0));
  std::vector<double> values(n);
  for (std::size_t i = 0; i < n; ++i)
    values[i] = 0.25 * static_cast<double>(i + 1) - 0.6;
  checkPose(scene, values);
  checkPose(scene, std::vector<double>(n, 1e6));

  // The primitives' meshes (files are the STL reader's fuzz target): made, or an InputError.
  for (const Part& p : scene.parts) {
    if (p.shape == PartShape::kFile || p.segments > kMaxMeshedSegments) continue;
    try {
      const geometry::TriangleMesh mesh = partMesh(p);
      if (mesh.triangles.empty()) fail("part " + p.name + ": a primitive without triangles");
    } catch (const InputError&) {
      // Refused (e.g. a size that overflows when scaled): fine.
    }
  }
  return 0;
}
