#pragma once
// The triangle mesh of a scene part, in the part's own coordinates.

#include "ergon/geometry/mesh.h"
#include "ergon/geometry/stl_reader.h"
#include "ergon/scene/scene.h"

namespace ergon::scene {

/// The mesh of `part` in its own coordinates [m], scaled by part.scale: its STL file read with
/// geometry::readStl (from part.resolvedPath), or its primitive tessellated (equal-volume fit,
/// part.segments facets around). Place it with Pose::partInBase / partInScene.
/// Throws InputError "script:line: part NAME: problem" when the file cannot be read.
/// Fills `info` for a file part when given.
geometry::TriangleMesh partMesh(const Part& part, geometry::StlInfo* info = nullptr);

}  // namespace ergon::scene
