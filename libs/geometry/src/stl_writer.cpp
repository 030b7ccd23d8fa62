#include "ergon/geometry/stl_writer.h"

#include <Eigen/Dense>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "ergon/base/error.h"
#include "ergon/base/file_io.h"

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "the binary STL writer assumes a little-endian host");

namespace ergon::geometry {

namespace {

// Unit normal of the triangle (a, b, c), counter-clockwise; zero when degenerate.
Eigen::Vector3d unitNormal(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double length = n.norm();
  return length > 0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
}

// Appends the shortest decimal text that reads back as exactly `x`.
void appendNumber(std::string& out, double x) {
  char buffer[32];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  out.append(buffer, result.ptr);
}

// Appends three numbers separated by spaces.
void appendVector(std::string& out, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) {
    out += ' ';
    appendNumber(out, v[i]);
  }
}

}  // namespace

std::string binaryStlBytes(const TriangleMesh& mesh, const std::string& header,
                           const std::string& nameForMessages) {
  checkIndicesAndFinite(mesh, nameForMessages);
  if (mesh.triangles.size() > std::numeric_limits<std::uint32_t>::max())
    throw InputError(nameForMessages + ": too many triangles for a binary STL");

  // Every vertex must fit in a float.
  constexpr double kFloatMax = std::numeric_limits<float>::max();
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (mesh.vertices[i].cwiseAbs().maxCoeff() > kFloatMax)
      throw InputError(nameForMessages + ": vertex index " + std::to_string(i) +
                       " is beyond the float range of binary STL");
  }

  // Header (80 bytes, NUL-padded) and triangle count.
  std::string out(84 + 50 * mesh.triangles.size(), '\0');
  std::memcpy(out.data(), header.data(), std::min<std::size_t>(header.size(), 80));
  const auto count = static_cast<std::uint32_t>(mesh.triangles.size());
  std::memcpy(out.data() + 80, &count, sizeof count);

  // Records: normal, three vertices (floats), zero attribute.
  char* record = out.data() + 84;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(t[2])];
    const Eigen::Vector3d n = unitNormal(a, b, c);
    float f[12];
    for (int i = 0; i < 3; ++i) {
      f[i] = static_cast<float>(n[i]);
      f[3 + i] = static_cast<float>(a[i]);
      f[6 + i] = static_cast<float>(b[i]);
      f[9 + i] = static_cast<float>(c[i]);
    }
    std::memcpy(record, f, sizeof f);
    record += 50;
  }
  return out;
}

std::string asciiStlText(const TriangleMesh& mesh, const std::string& solidName,
                         const std::string& nameForMessages) {
  checkIndicesAndFinite(mesh, nameForMessages);

  // The name must stay on the "solid" line.
  std::string name = solidName;
  for (char& ch : name) {
    if (ch == '\n' || ch == '\r') ch = ' ';
  }
  const std::string nameSuffix = name.empty() ? "" : " " + name;

  // solid, one facet per triangle, endsolid.
  std::string out = "solid" + nameSuffix + "\n";
  out.reserve(out.size() + 260 * mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(t[2])];
    out += "  facet normal";
    appendVector(out, unitNormal(a, b, c));
    out += "\n    outer loop\n";
    for (const Eigen::Vector3d* v : {&a, &b, &c}) {
      out += "      vertex";
      appendVector(out, *v);
      out += '\n';
    }
    out += "    endloop\n  endfacet\n";
  }
  out += "endsolid" + nameSuffix + "\n";
  return out;
}

void writeBinaryStl(const TriangleMesh& mesh, const std::string& path, const std::string& header) {
  writeFileAtomically(path, binaryStlBytes(mesh, header, path));
}

void writeAsciiStl(const TriangleMesh& mesh, const std::string& path,
                   const std::string& solidName) {
  writeFileAtomically(path, asciiStlText(mesh, solidName, path));
}

}  // namespace ergon::geometry
