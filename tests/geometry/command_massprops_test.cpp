// The `ergon massprops` command, run as a function with its output captured: the printed
// numbers for a generated STL part, --scale, --help, and one-line errors with exit status 2.

#include "command_massprops.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "ergon/geometry/mass_properties.h"
#include "ergon/geometry/primitives.h"
#include "ergon/geometry/stl_reader.h"
#include "ergon/geometry/stl_writer.h"
#include "geometry_test_util.h"

namespace ergon::cli {
namespace {

using geometry::test::contains;
using geometry::test::relativeError;

struct Result {
  int status = -1;
  std::string out, err;
};

// Runs massPropsCommand with argv = {"massprops", args...}.
Result run(const std::vector<std::string>& args) {
  std::vector<std::string> words{"massprops"};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words)
    argv.push_back(w.data());
  argv.push_back(nullptr);
  std::ostringstream out, err;
  Result r;
  r.status = massPropsCommand(static_cast<int>(words.size()), argv.data(), out, err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

// The numbers after `label` on its line of `text`.
std::vector<double> numbersAfter(const std::string& text, const std::string& label) {
  std::vector<double> values;
  const std::size_t at = text.find(label);
  if (at == std::string::npos) return values;
  std::istringstream line(text.substr(at + label.size(), text.find('\n', at) - at - label.size()));
  for (double v; line >> v;)
    values.push_back(v);
  return values;
}

// The three rows of the inertia tensor printed after its heading.
std::vector<double> inertiaRows(const std::string& text) {
  std::vector<double> values;
  std::size_t at = text.find("inertia about the centre of mass");
  if (at == std::string::npos) return values;
  std::istringstream rows(text.substr(text.find('\n', at) + 1));
  for (int i = 0; i < 9; ++i) {
    double v;
    if (rows >> v) values.push_back(v);
  }
  return values;
}

// Link 1 of the reference robot as a binary STL: the printed mass, COM and tensor match
// computeMassProperties on the same file (7 digits) and the reference table (0.5 %).
TEST(MassPropsCommand, PrintsMassProperties) {
  geometry::test::ScratchFile file("link1.stl");
  const geometry::TriangleMesh link = geometry::transform(
      geometry::makeCylinder(0.020, 0.093, 128, 1), Eigen::Matrix3d::Identity(), {0, -0.0465, 0});
  geometry::writeBinaryStl(link, file.path(), "link 1");
  const geometry::MassProperties p =
      geometry::computeMassProperties(geometry::readStl(file.path()), 2710.0);

  const Result r = run({file.path(), "--density", "2710"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_TRUE(contains(r.out, "(binary STL)"));
  EXPECT_EQ(numbersAfter(r.out, "triangles:"), std::vector<double>{512});
  EXPECT_EQ(numbersAfter(r.out, "density [kg/m^3]:"), std::vector<double>{2710});

  const std::vector<double> mass = numbersAfter(r.out, "mass [kg]:");
  ASSERT_EQ(mass.size(), 1u);
  EXPECT_LT(relativeError(mass[0], p.mass), 1e-6);
  EXPECT_LT(relativeError(mass[0], 0.31671), 0.005);
  EXPECT_LT(relativeError(numbersAfter(r.out, "volume [m^3]:").at(0), p.volume), 1e-6);
  EXPECT_LT(relativeError(numbersAfter(r.out, "surface area [m^2]:").at(0), p.surfaceArea), 1e-6);

  const std::vector<double> com = numbersAfter(r.out, "centre of mass [m]:");
  ASSERT_EQ(com.size(), 3u);
  EXPECT_NEAR(com[0], 0, 1e-9);
  EXPECT_LT(relativeError(com[1], -0.0465), 1e-6);
  EXPECT_NEAR(com[2], 0, 1e-9);

  const std::vector<double> I = inertiaRows(r.out);
  ASSERT_EQ(I.size(), 9u);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(I[static_cast<std::size_t>(3 * i + j)], p.inertia(i, j),
                  1e-6 * p.principalMoments[2]);
  }
  EXPECT_LT(relativeError(I[0], 2.5994e-4), 0.005);
  EXPECT_LT(relativeError(I[4], 6.3342e-5), 0.005);
  EXPECT_LT(relativeError(I[8], 2.5994e-4), 0.005);
  EXPECT_EQ(numbersAfter(r.out, "principal moments [kg*m^2]:").size(), 3u);
}

// A part drawn in millimetres: warned about without --scale, right with --scale 0.001.
TEST(MassPropsCommand, ScaleAndMillimetreWarning) {
  geometry::test::ScratchFile file("mm.stl");
  geometry::writeAsciiStl(geometry::makeBox(100, 50, 20), file.path(), "box in mm");

  Result r = run({file.path()});
  EXPECT_EQ(r.status, 0);
  EXPECT_TRUE(contains(
      r.err, "ergon massprops: warning: " + file.path() + ": the bounding-box diagonal is"));
  EXPECT_TRUE(contains(r.err, "use a scale of 0.001"));

  r = run({"--scale", "0.001", file.path(), "--density", "1000"});
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.err, "");
  EXPECT_TRUE(contains(r.out, "(ASCII STL)"));
  EXPECT_LT(relativeError(numbersAfter(r.out, "volume [m^3]:").at(0), 1e-4), 1e-6);
  EXPECT_LT(relativeError(numbersAfter(r.out, "mass [kg]:").at(0), 0.1), 1e-6);
}

// --help prints the usage and succeeds.
TEST(MassPropsCommand, Help) {
  const Result r = run({"--help"});
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out.rfind("usage: ergon massprops FILE.stl [--density RHO] [--scale S]\n", 0), 0u);
  EXPECT_EQ(r.err, "");
}

// Errors: exit status 2, nothing on standard output, one line on standard error naming the
// file (or the option) and the problem.
TEST(MassPropsCommand, ErrorsAreOneLine) {
  auto expectOneLine = [](const Result& r, const std::string& part) {
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.out, "");
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    EXPECT_EQ(r.err.rfind("ergon massprops: ", 0), 0u) << r.err;
    EXPECT_TRUE(contains(r.err, part));
  };

  expectOneLine(run({"/nonexistent/part.stl"}),
                "/nonexistent/part.stl: cannot open file: No such file or directory");

  // An open mesh (one triangle removed).
  geometry::test::ScratchFile open("open.stl");
  geometry::TriangleMesh box = geometry::makeBox(1, 1, 1);
  box.triangles.pop_back();
  geometry::writeBinaryStl(box, open.path());
  expectOneLine(run({open.path()}), open.path() + ": not a closed, consistently oriented surface");

  // A truncated binary file.
  geometry::test::ScratchFile truncated("truncated.stl");
  const std::string bytes = geometry::binaryStlBytes(geometry::makeBox(1, 1, 1), "box");
  geometry::test::writeBytes(truncated.path(), bytes.substr(0, bytes.size() - 3));
  expectOneLine(run({truncated.path()}), truncated.path() + ": truncated binary STL");

  // Bad command lines.
  expectOneLine(run({}), "ergon massprops needs an STL file");
  expectOneLine(run({"a.stl", "--density"}), "--density needs a value");
  expectOneLine(run({"a.stl", "--density", "heavy"}), "--density: \"heavy\" is not a number");
  expectOneLine(run({"a.stl", "--scale", "-2"}), "--scale: -2 is not positive");
  expectOneLine(run({"a.stl", "--frobnicate"}), "unknown option \"--frobnicate\"");
  expectOneLine(run({"a.stl", "b.stl"}), "unexpected argument \"b.stl\"");
}

}  // namespace
}  // namespace ergon::cli
