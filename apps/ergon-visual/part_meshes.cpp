#include "part_meshes.h"

#include <utility>

#include "coarse_mesh.h"
#include "ergon/base/error.h"
#include "ergon/scene/part_mesh.h"

namespace ergon::visual {

std::vector<PartMesh> readPartMeshes(const scene::Scene& scene, Detail detail) {
  // Each part's mesh with the reader's warnings (and whether it looks like millimetres); a
  // large one's coarse level of detail and its normals too.
  std::vector<PartMesh> parts;
  parts.reserve(scene.parts.size());
  for (const scene::Part& part : scene.parts) {
    PartMesh data;
    data.mesh = scene::partMeshWithWarnings(part, data.warnings);
    data.millimetres = scene::looksLikeMillimetres(part, data.mesh);
    if (detail == Detail::CoarseFirst && data.mesh.triangles.size() > kProgressiveTriangles) {
      data.coarse = coarseMesh(data.mesh, kCoarseTriangles);
      data.coarseNormals = vertexNormals(data.coarse);
    }
    parts.push_back(std::move(data));
  }
  return parts;
}

PartMeshReader::PartMeshReader(const scene::Scene& scene, Detail detail)
    : meshes_(std::async(std::launch::async,
                         [&scene, detail] { return readPartMeshes(scene, detail); })) {}

PartMeshReader::~PartMeshReader() {
  // The worker ends before the scene it reads can go (an exception it threw is dropped).
  if (meshes_.valid()) meshes_.wait();
}

std::vector<PartMesh> PartMeshReader::take() {
  ERGON_ASSERT(meshes_.valid());
  return meshes_.get();
}

}  // namespace ergon::visual
