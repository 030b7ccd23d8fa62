#pragma once
// The meshes of a visual script's parts as a view draws them, read with the project's reader
// (scene::partMesh, geometry::readStl; no VTK): at once, or on a worker thread while a window
// and its OpenGL context start, so that a window's first frame waits for the longer of the
// two instead of their sum (docs/performance.md, session 14).

#include <Eigen/Core>
#include <cstddef>
#include <future>
#include <string>
#include <vector>

#include "ergon/geometry/mesh.h"
#include "ergon/scene/scene.h"

namespace ergon::visual {

/// Parts with more triangles than this are drawn first from a coarse mesh (coarse_mesh.h) of
/// about kCoarseTriangles triangles in a view made with Detail::CoarseFirst.
inline constexpr std::size_t kProgressiveTriangles = 200000;
inline constexpr std::size_t kCoarseTriangles = 20000;

/// What a view's first frame draws: every mesh whole (snapshots, benchmarks), or the large
/// ones (over kProgressiveTriangles) from a coarse level of detail until
/// RobotView::showFullDetail() (windows: a first frame soon, the full meshes on the next).
enum class Detail { Full, CoarseFirst };

/// One part's mesh [m, the part's own coordinates] as read, its coarse level of detail when
/// it is drawn coarse first (else no triangles) with the coarse mesh's unit vertex normals
/// (vertexNormals, dim coarse.vertices), the reader's warnings for the user
/// ("script:line: part NAME: ...") and whether the part looks like millimetres
/// (scene::looksLikeMillimetres: one of the warnings says so, with the scale to use).
struct PartMesh {
  geometry::TriangleMesh mesh;
  geometry::TriangleMesh coarse;
  std::vector<Eigen::Vector3f> coarseNormals;
  std::vector<std::string> warnings;
  bool millimetres = false;
};

/// Reads every part of `scene` in order (dim scene.parts), with the coarse meshes `detail`
/// asks for. Throws InputError naming the script line when a part cannot be read.
std::vector<PartMesh> readPartMeshes(const scene::Scene& scene, Detail detail);

/// readPartMeshes on a worker thread of its own, started when made. The worker touches
/// nothing but the scene (read only) and the meshes it makes; take() joins it and hands the
/// meshes over (or throws its InputError), so whatever uses them (VTK) runs after the join,
/// on the caller's thread. Destroying a reader not taken waits for its worker.
class PartMeshReader {
 public:
  /// Starts reading `scene`'s parts (`scene` must outlive the reader or take()).
  PartMeshReader(const scene::Scene& scene, Detail detail);
  ~PartMeshReader();
  PartMeshReader(const PartMeshReader&) = delete;
  PartMeshReader& operator=(const PartMeshReader&) = delete;

  /// Waits for the worker and returns the meshes, once (InputError as readPartMeshes).
  std::vector<PartMesh> take();

 private:
  std::future<std::vector<PartMesh>> meshes_;
};

}  // namespace ergon::visual
