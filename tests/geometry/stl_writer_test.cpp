// STL writing: the binary layout (header, count, normals, floats, attribute), the ASCII text,
// atomic files, and refusal of bad meshes and unwritable paths.

#include "ergon/geometry/stl_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>

#include "ergon/base/error.h"
#include "ergon/base/file_io.h"
#include "ergon/geometry/primitives.h"
#include "ergon/geometry/stl_reader.h"
#include "geometry_test_util.h"

namespace ergon::geometry {
namespace {

using test::contains;
using test::inputErrorOf;

// Reads the float at byte `offset`.
float floatAt(const std::string& bytes, std::size_t offset) {
  float f;
  std::memcpy(&f, bytes.data() + offset, sizeof f);
  return f;
}

// Binary layout: 80-byte header, count, 50-byte records with unit normals.
TEST(StlWriter, BinaryLayout) {
  const TriangleMesh box = makeBox(2, 4, 6);
  const std::string bytes = binaryStlBytes(box, "my header");
  ASSERT_EQ(bytes.size(), 84u + 50u * 12u);
  EXPECT_EQ(bytes.substr(0, 9), "my header");
  EXPECT_EQ(bytes.substr(9, 71), std::string(71, '\0'));
  std::uint32_t count;
  std::memcpy(&count, bytes.data() + 80, 4);
  EXPECT_EQ(count, 12u);

  // First triangle (0, 2, 1) is on the -z face: normal (0, 0, -1), vertex 0 at (-1, -2, -3).
  EXPECT_EQ(floatAt(bytes, 84), 0.0f);
  EXPECT_EQ(floatAt(bytes, 88), 0.0f);
  EXPECT_EQ(floatAt(bytes, 92), -1.0f);
  EXPECT_EQ(floatAt(bytes, 96), -1.0f);
  EXPECT_EQ(floatAt(bytes, 100), -2.0f);
  EXPECT_EQ(floatAt(bytes, 104), -3.0f);
  EXPECT_EQ(bytes[84 + 48], '\0');
  EXPECT_EQ(bytes[84 + 49], '\0');

  // A long header is cut to 80 bytes.
  EXPECT_EQ(binaryStlBytes(box, std::string(100, 'h')).substr(0, 81),
            std::string(80, 'h') + '\x0c');
}

// ASCII text: solid NAME, one facet per triangle, endsolid NAME; line breaks in the name removed.
TEST(StlWriter, AsciiText) {
  const std::string text = asciiStlText(makeBox(1, 1, 1), "two\nlines");
  EXPECT_EQ(text.rfind("solid two lines\n  facet normal 0 0 -1\n    outer loop\n"
                       "      vertex -0.5 -0.5 -0.5\n",
                       0),
            0u);
  EXPECT_TRUE(contains(text, "    endloop\n  endfacet\nendsolid two lines\n"));
  std::size_t facets = 0;
  for (std::size_t at = text.find("facet normal"); at != std::string::npos;
       at = text.find("facet normal", at + 1))
    ++facets;
  EXPECT_EQ(facets, 12u);
  EXPECT_EQ(asciiStlText(makeBox(1, 1, 1), "").substr(0, 6), "solid\n");
}

// Files are written atomically (no temporary left beside them) and read back.
TEST(StlWriter, FilesAndNoTemporaries) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("ergon-stl-writer-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string bin = (dir / "part.stl").string(), txt = (dir / "part-ascii.stl").string();
  writeBinaryStl(makeSphere(0.1, 12, 6), bin, "sphere");
  writeAsciiStl(makeSphere(0.1, 12, 6), txt, "sphere");
  writeBinaryStl(makeBox(1, 1, 1), bin, "box");  // replaces the file
  EXPECT_EQ(readStl(bin).triangleCount(), 12u);
  EXPECT_EQ(readStl(txt).triangleCount(), 2u * 12u * 5u);
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 2u);
  std::filesystem::remove_all(dir);
}

// Bad meshes and unwritable paths are refused with the path in the message.
TEST(StlWriter, Errors) {
  TriangleMesh mesh = makeBox(1, 1, 1);
  mesh.triangles[2][0] = -1;
  EXPECT_TRUE(contains(inputErrorOf([&] { writeBinaryStl(mesh, "/tmp/x.stl"); }),
                       "/tmp/x.stl: triangle index 2 refers to vertex index -1"));
  mesh = makeBox(1, 1, 1);
  mesh.vertices[0].x() = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(contains(inputErrorOf([&] { writeAsciiStl(mesh, "/tmp/x.stl"); }),
                       "/tmp/x.stl: vertex index 0 has a NaN or infinite coordinate"));
  mesh = makeBox(1, 1, 1);
  mesh.vertices[7].z() = 1e300;
  EXPECT_TRUE(contains(inputErrorOf([&] { binaryStlBytes(mesh, "", "big"); }),
                       "big: vertex index 7 is beyond the float range of binary STL"));

  const std::string path = "/nonexistent/dir/part.stl";
  try {
    writeBinaryStl(makeBox(1, 1, 1), path);
    ADD_FAILURE() << "no error";
  } catch (const ergon::Error& e) {
    // The save names the file and the directory it cannot write in.
    EXPECT_TRUE(contains(e.what(), path + ": cannot open the directory /nonexistent/dir"))
        << e.what();
  }
}

}  // namespace
}  // namespace ergon::geometry
