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

/// partMesh(part), appending the reader's warnings (a mesh that looks like millimetres, with
/// the scale to use; a truncated ASCII file) to `warnings`, each as
/// "script:line: part NAME: warning" for the user.
geometry::TriangleMesh partMeshWithWarnings(const Part& part, std::vector<std::string>& warnings);

}  // namespace ergon::scene
