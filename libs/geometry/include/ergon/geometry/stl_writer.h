#pragma once
// Writing TriangleMesh as binary or ASCII STL (atomically: a crash never leaves a partial file).

#include <string>

#include "ergon/geometry/mesh.h"

namespace ergon::geometry {

/// The binary STL image of `mesh`: `header` (cut to 80 bytes, padded with NULs), triangle
/// count, and per triangle the unit normal computed from the vertices (zero for a degenerate
/// triangle), the three vertices as 32-bit floats [m] and a zero attribute.
/// Throws InputError (naming `nameForMessages`) for bad indices, NaN/infinite coordinates or
/// coordinates beyond the float range. A header starting with "solid" is written as given
/// (readStl copes with it; some other readers take such files for ASCII).
std::string binaryStlBytes(const TriangleMesh& mesh, const std::string& header,
                           const std::string& nameForMessages = "mesh");

/// The ASCII STL text of `mesh` under `solidName` (line breaks in it become spaces);
/// coordinates [m] are written with the shortest text that reads back as the same double.
std::string asciiStlText(const TriangleMesh& mesh, const std::string& solidName,
                         const std::string& nameForMessages = "mesh");

/// Writes `mesh` as a binary STL file at `path` (see binaryStlBytes), atomically.
/// Throws InputError for a bad mesh, ergon::Error naming the path when writing fails.
void writeBinaryStl(const TriangleMesh& mesh, const std::string& path,
                    const std::string& header = "");

/// Writes `mesh` as an ASCII STL file at `path` (see asciiStlText), atomically.
void writeAsciiStl(const TriangleMesh& mesh, const std::string& path,
                   const std::string& solidName = "");

}  // namespace ergon::geometry
