#pragma once
// The triangle mesh of a scene part, in the part's own coordinates.

#include <string>
#include <vector>

#include "ergon/geometry/mesh.h"
#include "ergon/geometry/stl_reader.h"
#include "ergon/scene/scene.h"

namespace ergon::scene {

/// The mesh of `part` in its own coordinates [m], scaled by part.scale (per axis): its STL file
/// read with geometry::readStl (from part.resolvedPath), or its primitive tessellated (equal-volume
/// fit, part.segments facets around). Place it with Pose::partInBase / partInScene. Throws
/// InputError "script:line: part NAME: problem" when the file cannot be read. Fills `info` for a
/// file part when given.
geometry::TriangleMesh partMesh(const Part& part, geometry::StlInfo* info = nullptr);

/// True when `mesh`, the mesh of the file part `part` at its scale (partMesh), is so large
/// that the file is most likely in millimetres (bounding-box diagonal over
/// geometry::kLargeMeshDiagonal [m], the reader's check): partMesh warns then, with the scale
/// to use (0.001 times the part's). False for primitives (their sizes are the script's).
bool looksLikeMillimetres(const Part& part, const geometry::TriangleMesh& mesh);

/// partMesh(part), appending the reader's warnings (a mesh that looks like millimetres, with
/// the scale to use; a truncated ASCII file) to `warnings`, each as
/// "script:line: part NAME: warning" for the user.
geometry::TriangleMesh partMeshWithWarnings(const Part& part, std::vector<std::string>& warnings);

}  // namespace ergon::scene
