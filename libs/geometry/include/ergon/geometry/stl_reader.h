#pragma once
// Reading STL files (binary and ASCII) into a welded TriangleMesh.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ergon/geometry/mesh.h"

namespace ergon::geometry {

/// Largest STL file accepted [bytes] (2 GiB, about 43 million binary triangles).
inline constexpr std::uint64_t kMaxStlBytes = std::uint64_t{2} << 30;

/// Bounding-box diagonal [m] above which a warning suggests that the file is in millimetres.
inline constexpr double kLargeMeshDiagonal = 10.0;

/// What readStl/parseStl learned about a file besides its mesh.
struct StlInfo {
  bool binary = false;                ///< binary (true) or ASCII (false) STL
  std::string solidName;              ///< ASCII: the name after "solid"; binary: the 80-byte
                                      ///< header as text (up to the first NUL, trimmed)
  std::vector<std::string> warnings;  ///< one line each, naming the file (e.g. units)
};

/// Reads the STL file at `path` (binary or ASCII, detected from the content) and welds
/// vertices with identical stored coordinates. Vertex coordinates are multiplied by `scale`
/// (e.g. 0.001 for a file in millimetres; the result is in metres).
/// Throws InputError naming the file and the place (ASCII line, binary triangle number) for an
/// unreadable, truncated or malformed file, NaN or infinite coordinates, a file without
/// triangles or one larger than kMaxStlBytes. Fills `info` when given.
TriangleMesh readStl(const std::string& path, double scale = 1.0, StlInfo* info = nullptr);

/// Parses STL content held in memory; `nameForMessages` names it in errors and warnings.
/// Same detection, welding, scaling and errors as readStl.
TriangleMesh parseStl(std::string_view bytes, const std::string& nameForMessages, double scale,
                      StlInfo* info = nullptr);

}  // namespace ergon::geometry
