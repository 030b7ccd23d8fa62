// STL reading: binary and ASCII round trips, detection of binary files whose header starts
// with "solid", vertex welding, every error (with file name and line or triangle number in the
// message), the size limit and the millimetre warning.

#include "ergon/geometry/stl_reader.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>

#include "ergon/geometry/primitives.h"
#include "ergon/geometry/stl_writer.h"
#include "geometry_test_util.h"

namespace ergon::geometry {
namespace {

using test::contains;
using test::inputErrorOf;

// A mesh with arbitrary (not round) coordinates.
TriangleMesh oddMesh() {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 1, 0).normalized()).matrix();
  return transform(makeCylinder(0.0123, 0.0456, 16, 1), R, {0.1, -0.2, 0.3});
}

// The error message parseStl gives for `bytes` named "bad.stl".
std::string parseError(const std::string& bytes) {
  return inputErrorOf([&] { parseStl(bytes, "bad.stl", 1.0); });
}

// An ASCII facet with the given vertex lines (already formatted).
std::string facet(const std::string& vertices) {
  return "  facet normal 0 0 1\n    outer loop\n" + vertices + "    endloop\n  endfacet\n";
}
const std::string kThreeVertices = "      vertex 0 0 0\n      vertex 1 0 0\n      vertex 0 1 0\n";

// Binary round trip: the same triangles as floats, shared vertices welded again.
TEST(StlReader, BinaryRoundTrip) {
  const TriangleMesh mesh = oddMesh();
  test::ScratchFile file("round.stl");
  writeBinaryStl(mesh, file.path(), "odd part");
  StlInfo info;
  const TriangleMesh back = readStl(file.path(), 1.0, &info);
  EXPECT_TRUE(info.binary);
  EXPECT_EQ(info.solidName, "odd part");
  EXPECT_TRUE(info.warnings.empty());
  ASSERT_EQ(back.triangleCount(), mesh.triangleCount());
  EXPECT_EQ(back.vertexCount(), mesh.vertexCount());
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    for (std::size_t k = 0; k < 3; ++k) {
      const Eigen::Vector3d& want = mesh.vertices[static_cast<std::size_t>(mesh.triangles[t][k])];
      const Eigen::Vector3d& got = back.vertices[static_cast<std::size_t>(back.triangles[t][k])];
      for (int i = 0; i < 3; ++i)
        EXPECT_EQ(got[i], static_cast<double>(static_cast<float>(want[i])));
    }
  }
}

// ASCII round trip: coordinates come back exactly (shortest round-trip decimal text).
TEST(StlReader, AsciiRoundTrip) {
  const TriangleMesh mesh = oddMesh();
  test::ScratchFile file("round-ascii.stl");
  writeAsciiStl(mesh, file.path(), "odd part");
  StlInfo info;
  const TriangleMesh back = readStl(file.path(), 1.0, &info);
  EXPECT_FALSE(info.binary);
  EXPECT_EQ(info.solidName, "odd part");
  EXPECT_TRUE(info.warnings.empty());
  ASSERT_EQ(back.triangleCount(), mesh.triangleCount());
  EXPECT_EQ(back.vertexCount(), mesh.vertexCount());
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    for (std::size_t k = 0; k < 3; ++k)
      EXPECT_EQ(back.vertices[static_cast<std::size_t>(back.triangles[t][k])],
                mesh.vertices[static_cast<std::size_t>(mesh.triangles[t][k])]);
  }
}

// A binary file whose header starts with "solid" (as some exporters write) is read as binary.
TEST(StlReader, BinaryStartingWithSolid) {
  const std::string bytes = binaryStlBytes(makeBox(1, 2, 3), "solid box exported as binary");
  ASSERT_EQ(bytes.compare(0, 5, "solid"), 0);
  StlInfo info;
  const TriangleMesh mesh = parseStl(bytes, "box.stl", 1.0, &info);
  EXPECT_TRUE(info.binary);
  EXPECT_EQ(info.solidName, "solid box exported as binary");
  EXPECT_EQ(mesh.triangleCount(), 12u);
  EXPECT_EQ(mesh.vertexCount(), 8u);
  EXPECT_EQ(mesh.boundingBox().size(), Eigen::Vector3d(1, 2, 3));
}

// Scale multiplies the coordinates; -0 and +0 weld into one vertex; keywords in any case;
// several solids in one file are merged.
TEST(StlReader, ScaleWeldingCaseAndSolids) {
  const std::string text = "solid a\n" + facet("vertex -0 0 0\nvertex 1 0 0\nvertex 0 1 0\n") +
                           "endsolid a\nSOLID b\n FACET NORMAL 0 0 1\n OUTER LOOP\n"
                           " VERTEX 0 0 0\n VERTEX 0 1 0\n VERTEX 0 0 1\n ENDLOOP\n ENDFACET\n"
                           "ENDSOLID b\n";
  StlInfo info;
  const TriangleMesh mesh = parseStl(text, "two.stl", 2.0, &info);
  EXPECT_FALSE(info.binary);
  EXPECT_EQ(info.solidName, "a");
  EXPECT_EQ(mesh.triangleCount(), 2u);
  EXPECT_EQ(mesh.vertexCount(), 4u);
  EXPECT_EQ(mesh.vertices[1], Eigen::Vector3d(2, 0, 0));
  EXPECT_TRUE(info.warnings.empty());
}

// A missing "endsolid" is only a warning.
TEST(StlReader, MissingEndsolidWarns) {
  StlInfo info;
  parseStl("solid x\n" + facet(kThreeVertices), "x.stl", 1.0, &info);
  ASSERT_EQ(info.warnings.size(), 1u);
  EXPECT_TRUE(contains(info.warnings[0], "x.stl: no 'endsolid'"));
}

// A large bounding box (diagonal over 10 m) warns about millimetres; a scale of 0.001 fixes it.
TEST(StlReader, MillimetreWarning) {
  const std::string bytes = binaryStlBytes(makeBox(100, 50, 20), "box in mm");
  StlInfo info;
  parseStl(bytes, "mm.stl", 1.0, &info);
  ASSERT_EQ(info.warnings.size(), 1u);
  EXPECT_TRUE(contains(info.warnings[0], "mm.stl: the bounding-box diagonal is 113.578"));
  EXPECT_TRUE(contains(info.warnings[0], "probably in millimetres"));
  EXPECT_TRUE(contains(info.warnings[0], "use a scale of 0.001"));

  const TriangleMesh mesh = parseStl(bytes, "mm.stl", 0.001, &info);
  EXPECT_TRUE(info.warnings.empty());
  EXPECT_LT((mesh.boundingBox().size() - Eigen::Vector3d(0.1, 0.05, 0.02)).norm(), 1e-12);
}

// Truncated or over-long binary files: the size does not match the triangle count.
TEST(StlReader, BinarySizeMismatch) {
  std::string bytes = binaryStlBytes(makeBox(1, 1, 1), "box");
  std::string truncated = bytes.substr(0, bytes.size() - 10);
  std::string message = parseError(truncated);
  EXPECT_TRUE(contains(message,
                       "bad.stl: truncated binary STL: the header announces 12 "
                       "triangles (684 bytes) but the file has 674 bytes"));
  EXPECT_TRUE(contains(message, "triangle 12 of 12 is incomplete"));

  message = parseError(bytes.substr(0, 84 + 50 * 3 + 7));
  EXPECT_TRUE(contains(message, "triangle 4 of 12 is incomplete"));

  message = parseError(bytes + "xx");
  EXPECT_TRUE(contains(message, "bad.stl: binary STL size does not match its triangle count"));
  EXPECT_TRUE(contains(message, "(2 extra bytes)"));

  message = parseError("abc");
  EXPECT_TRUE(contains(message,
                       "bad.stl: not a binary STL either: a binary STL has at least 84 "
                       "bytes"));
}

// A truncated binary file with a "solid" header: neither ASCII nor binary, and both are said.
TEST(StlReader, TruncatedBinaryStartingWithSolid) {
  const std::string bytes = binaryStlBytes(makeBox(1, 1, 1), "solid box\n");
  const std::string message = parseError(bytes.substr(0, bytes.size() - 1));
  EXPECT_TRUE(contains(message, "bad.stl: line 2: expected 'facet' or 'endsolid'"));
  EXPECT_TRUE(contains(message, "; truncated binary STL: the header announces 12 triangles"));
}

// NaN and infinite coordinates in binary files name the triangle and vertex.
TEST(StlReader, BinaryNonFiniteCoordinates) {
  std::string bytes = binaryStlBytes(makeBox(1, 1, 1), "box");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::string withNan = bytes;
  std::memcpy(withNan.data() + 84 + 50 * 4 + 12 + 12 + 4, &nan, 4);  // triangle 5, vertex 2, y
  EXPECT_TRUE(contains(parseError(withNan),
                       "bad.stl: triangle 5 of 12: vertex 2 has a NaN or infinite coordinate"));
  const float inf = std::numeric_limits<float>::infinity();
  std::string withInf = bytes;
  std::memcpy(withInf.data() + 84 + 50 * 11 + 12 + 24, &inf, 4);  // triangle 12, vertex 3, x
  EXPECT_TRUE(contains(parseError(withInf),
                       "triangle 12 of 12: vertex 3 has a NaN or infinite "
                       "coordinate (inf, "));
}

// Files without triangles are errors, binary or ASCII.
TEST(StlReader, EmptyMesh) {
  std::string empty(84, '\0');
  EXPECT_TRUE(contains(parseError(empty), "bad.stl: no triangles (empty mesh)"));
  EXPECT_TRUE(contains(parseError("solid nothing\nendsolid nothing\n"),
                       "bad.stl: no triangles (empty mesh)"));
}

// Malformed ASCII: each message names the file and the line.
TEST(StlReader, MalformedAscii) {
  // Unexpected token (line 6).
  EXPECT_TRUE(contains(parseError("solid t\n  facet normal 0 0 1\n    outer loop\n"
                                  "      vertex 0 0 0\n      vertex 1 0 0\n      vertec 0 1 0\n"
                                  "    endloop\n  endfacet\nendsolid t\n"),
                       "bad.stl: line 6: expected 'vertex' or 'endloop', found 'vertec'"));
  // Missing endloop (line 6 holds endfacet).
  EXPECT_TRUE(contains(parseError("solid t\n  facet normal 0 0 1\n    outer loop\n" +
                                  kThreeVertices + "  endfacet\nendsolid t\n"),
                       "bad.stl: line 7: missing 'endloop' in the facet of line 2 (found "
                       "'endfacet')"));
  // Missing endfacet (line 8 starts the next facet).
  EXPECT_TRUE(
      contains(parseError("solid t\n  facet normal 0 0 1\n    outer loop\n" + kThreeVertices +
                          "    endloop\n" + facet(kThreeVertices) + "endsolid t\n"),
               "bad.stl: line 8: missing 'endfacet' in the facet of line 2 (found "
               "'facet')"));
  // A facet with 2 vertices, one with 4.
  EXPECT_TRUE(
      contains(parseError("solid t\n" + facet("vertex 0 0 0\nvertex 1 0 0\n") + "endsolid t\n"),
               "bad.stl: line 6: the facet of line 2 has 2 vertices; a facet needs 3"));
  EXPECT_TRUE(
      contains(parseError("solid t\n" + facet(kThreeVertices + "vertex 1 1 1\n") + "endsolid t\n"),
               "bad.stl: line 7: the facet of line 2 has more than 3 vertices"));
  // Bad numbers (a vertex coordinate, a normal component).
  EXPECT_TRUE(contains(parseError("solid t\n" +
                                  facet("vertex 0 0 0\nvertex 1 0.5.1 0\n"
                                        "vertex 0 1 0\n") +
                                  "endsolid t\n"),
                       "bad.stl: line 5: bad number '0.5.1' (expected a vertex coordinate)"));
  EXPECT_TRUE(contains(parseError("solid t\n facet normal 0 x 1\n"),
                       "bad.stl: line 2: bad number 'x' (expected a normal component)"));
  // Missing keywords after facet.
  EXPECT_TRUE(contains(parseError("solid t\n facet 0 0 1\n"),
                       "bad.stl: line 2: expected 'normal' after 'facet', found '0'"));
  EXPECT_TRUE(contains(parseError("solid t\n facet normal 0 0 1\n loop\n"),
                       "bad.stl: line 3: expected 'outer' after 'facet normal', found 'loop'"));
  // Garbage between facets, and after endsolid.
  EXPECT_TRUE(contains(parseError("solid t\n" + facet(kThreeVertices) + "hello\n"),
                       "bad.stl: line 9: expected 'facet' or 'endsolid', found 'hello'"));
  EXPECT_TRUE(contains(parseError("solid t\n" + facet(kThreeVertices) + "endsolid t\nmore\n"),
                       "bad.stl: line 10: expected 'solid' or the end of the file, found 'more'"));
  // The end of the file inside a facet.
  EXPECT_TRUE(contains(parseError("solid t\n facet normal 0 0 1\n outer loop\n vertex 0 0 0\n"),
                       "bad.stl: line 4: the facet of line 2 has 1 vertex; a facet needs 3"));
  EXPECT_TRUE(contains(parseError("solid t\n facet normal 0 0 1\n outer loop\n" + kThreeVertices),
                       "missing 'endloop' in the facet of line 2 (found the end of the file)"));
  EXPECT_TRUE(contains(parseError("solid t\n facet normal 0 0"),
                       "bad.stl: line 2: unexpected end of the file, expected a normal component"));
}

// NaN, infinite and out-of-range coordinates in ASCII files name the line.
TEST(StlReader, AsciiNonFiniteCoordinates) {
  EXPECT_TRUE(contains(parseError("solid t\n" +
                                  facet("vertex 0 0 0\nvertex nan 0 0\n"
                                        "vertex 0 1 0\n") +
                                  "endsolid t\n"),
                       "bad.stl: line 5: vertex has a NaN or infinite coordinate (nan, 0, 0)"));
  EXPECT_TRUE(contains(parseError("solid t\n" +
                                  facet("vertex 0 0 -inf\nvertex 1 0 0\n"
                                        "vertex 0 1 0\n") +
                                  "endsolid t\n"),
                       "bad.stl: line 4: vertex has a NaN or infinite coordinate (0, 0, -inf)"));
  EXPECT_TRUE(contains(parseError("solid t\n" +
                                  facet("vertex 0 0 0\nvertex 1 0 0\n"
                                        "vertex 0 1e999 0\n") +
                                  "endsolid t\n"),
                       "bad.stl: line 6: a vertex coordinate '1e999' is out of range"));
}

// Files: a missing file, a directory, a file over the 2 GiB limit (sparse, so it costs no
// disk space; refused before reading), and a bad scale.
TEST(StlReader, FileErrors) {
  const std::string missing = "/nonexistent/dir/part.stl";
  EXPECT_TRUE(contains(inputErrorOf([&] { readStl(missing); }),
                       missing + ": cannot open file: No such file or directory"));
  const std::string dir = std::filesystem::temp_directory_path().string();
  EXPECT_TRUE(contains(inputErrorOf([&] { readStl(dir); }), dir + ": is a directory"));

  test::ScratchFile huge("huge.stl");
  test::writeBytes(huge.path(), "solid huge\n");
  std::filesystem::resize_file(huge.path(), kMaxStlBytes + 1);
  EXPECT_TRUE(contains(inputErrorOf([&] { readStl(huge.path()); }),
                       huge.path() + ": file is 2147483649 bytes, over the limit of 2147483648 "
                                     "bytes (2 GiB)"));

  EXPECT_TRUE(contains(inputErrorOf([&] { parseStl("solid", "s.stl", -1.0); }),
                       "s.stl: the scale must be a positive finite number (got -1)"));
}

}  // namespace
}  // namespace ergon::geometry
