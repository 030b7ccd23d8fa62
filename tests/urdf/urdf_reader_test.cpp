// The URDF reader: what it reads into the description (frames, inertia rotated into link axes,
// joints, tree, visuals, materials) and every error it names by file and line.

#include "ergon/urdf/urdf_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "ergon/base/error.h"
#include "error_checks.h"
#include "temp_dir.h"

namespace ergon::urdf {
namespace {

// The message of the InputError that parsing `text` throws ("" when it parses).
std::string errorOf(const std::string& text, const ReadOptions& options = {}) {
  try {
    parseUrdf(text, "t.urdf", options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A robot element around `body`.
std::string robot(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n" + body + "</robot>\n";
}

const char* kLink =
    "<link name=\"%s\"><inertial><mass value=\"1\"/>"
    "<inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
    "</inertial></link>\n";

std::string link(const std::string& name) {
  std::string text = kLink;
  return text.replace(text.find("%s"), 2, name);
}

std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child) {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
         "\"/><child link=\"" + child + "\"/><axis xyz=\"0 0 1\"/></joint>\n";
}

TEST(UrdfReader, ReadsFramesInertiaJointsAndTree) {
  const std::string text = robot(
      "<material name=\"blue\"><color rgba=\"0 0 1 0.5\"/></material>\n"
      "<link name=\"base\"/>\n"
      "<link name=\"arm\">\n"
      "  <inertial><origin xyz=\"0.1 0.2 0.3\" rpy=\"0 0 1.5707963267948966\"/>"
      "<mass value=\"2\"/>"
      "<inertia ixx=\"1\" ixy=\"0.1\" ixz=\"0\" iyy=\"2\" iyz=\"0\" izz=\"3\"/></inertial>\n"
      "  <visual><origin xyz=\"0 0 0.5\"/><geometry><box size=\"0.1 0.2 0.3\"/></geometry>"
      "<material name=\"blue\"/></visual>\n"
      "  <visual><geometry><cylinder radius=\"0.05\" length=\"1\"/></geometry>"
      "<material name=\"red\"><color rgba=\"1 0 0 1\"/></material></visual>\n"
      "  <collision><geometry><sphere radius=\"1\"/></geometry></collision>\n"
      "</link>\n"
      "<joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"arm\"/>"
      "<origin xyz=\"0 0 1\" rpy=\"0.1 0.2 0.3\"/><axis xyz=\"0 0 2\"/>"
      "<limit lower=\"-1\" upper=\"2\" effort=\"10\" velocity=\"3\"/>"
      "<dynamics damping=\"0\" friction=\"0\"/></joint>\n"
      "<transmission name=\"t\"><joint name=\"j1\"><hardwareInterface>x</hardwareInterface>"
      "</joint></transmission>\n<gazebo reference=\"arm\"/>\n");
  const Robot r = parseUrdf(text, "t.urdf");
  EXPECT_EQ(r.name, "r");
  ASSERT_EQ(r.links.size(), 2u);
  ASSERT_EQ(r.joints.size(), 1u);
  EXPECT_EQ(r.root, 0);
  EXPECT_TRUE(r.warnings.empty());
  // Inertia rotated by +90 degrees about z: x and y swap, the product changes sign.
  const Inertial& in = r.links[1].inertial;
  EXPECT_DOUBLE_EQ(in.mass, 2.0);
  EXPECT_TRUE(in.com.isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
  Eigen::Matrix3d expected;
  expected << 2, -0.1, 0, -0.1, 1, 0, 0, 0, 3;
  EXPECT_LT((in.inertia - expected).norm(), 1e-15);
  // The joint: rpy as Rz(yaw) Ry(pitch) Rx(roll), unit axis, limits.
  const Joint& j = r.joints[0];
  EXPECT_EQ(j.type, JointType::Revolute);
  EXPECT_EQ(j.parent, 0);
  EXPECT_EQ(j.child, 1);
  const double cr = std::cos(0.1), sr = std::sin(0.1), cp = std::cos(0.2), sp = std::sin(0.2),
               cy = std::cos(0.3), sy = std::sin(0.3);
  Eigen::Matrix3d Rz, Ry, Rx;
  Rz << cy, -sy, 0, sy, cy, 0, 0, 0, 1;
  Ry << cp, 0, sp, 0, 1, 0, -sp, 0, cp;
  Rx << 1, 0, 0, 0, cr, -sr, 0, sr, cr;
  EXPECT_LT((j.origin.R - Rz * Ry * Rx).norm(), 1e-15);
  EXPECT_TRUE(j.origin.p.isApprox(Eigen::Vector3d(0, 0, 1)));
  EXPECT_TRUE(j.axis.isApprox(Eigen::Vector3d(0, 0, 1)));
  EXPECT_EQ(*j.limits.lower, -1.0);
  EXPECT_EQ(*j.limits.upper, 2.0);
  EXPECT_EQ(j.limits.effort, 10.0);
  // Visuals with their materials (by name and inline).
  ASSERT_EQ(r.links[1].visuals.size(), 2u);
  const Visual& box = r.links[1].visuals[0];
  EXPECT_EQ(box.geometry.kind, Geometry::Kind::Box);
  EXPECT_TRUE(box.geometry.size.isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
  EXPECT_TRUE(box.origin.p.isApprox(Eigen::Vector3d(0, 0, 0.5)));
  ASSERT_TRUE(box.rgba);
  EXPECT_TRUE(box.rgba->isApprox(Eigen::Vector4d(0, 0, 1, 0.5)));
  EXPECT_EQ(r.links[1].visuals[1].geometry.kind, Geometry::Kind::Cylinder);
  EXPECT_TRUE(r.links[1].visuals[1].rgba->isApprox(Eigen::Vector4d(1, 0, 0, 1)));
  // The massless base link.
  EXPECT_EQ(r.links[0].inertial.mass, 0.0);
}

// Quarter turns written as 1.5707963267948966 are exact: the entries that are 0 and +-1 in
// theory are those numbers (not the 6e-17 and 2.2e-16 cos(pi/2) leaves), and a general
// rotation is Rz Ry Rx to rounding.
TEST(UrdfReader, QuarterTurnsAreExact) {
  const double q = 1.5707963267948966;
  Eigen::Matrix3d expected;
  expected << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  EXPECT_EQ(rpyRotation(Eigen::Vector3d(q, 0, 0)), expected);
  expected << 0, 0, 1, 0, 1, 0, -1, 0, 0;
  EXPECT_EQ(rpyRotation(Eigen::Vector3d(0, q, 0)), expected);
  expected << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  EXPECT_EQ(rpyRotation(Eigen::Vector3d(q, 0, q)), expected);
  // -pi/2 and pi.
  expected << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  EXPECT_EQ(rpyRotation(Eigen::Vector3d(-q, 0, 0)), expected);
  expected << -1, 0, 0, 0, -1, 0, 0, 0, 1;
  EXPECT_EQ(rpyRotation(Eigen::Vector3d(0, 0, M_PI)), expected);
  // Nothing else moves: a rotation by 1e-9 keeps its small entries.
  const Eigen::Matrix3d small = rpyRotation(Eigen::Vector3d(1e-9, 0, 0));
  EXPECT_EQ(small(2, 1), std::sin(1e-9));
}

TEST(UrdfReader, ForwardKinematicsComposesOriginsAndMotions) {
  const std::string text =
      robot(link("a") + link("b") + link("c") +
            "<joint name=\"j1\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>"
            "<origin xyz=\"0 0 1\"/><axis xyz=\"0 0 1\"/></joint>\n"
            "<joint name=\"j2\" type=\"prismatic\"><parent link=\"b\"/><child link=\"c\"/>"
            "<origin xyz=\"1 0 0\"/><axis xyz=\"1 0 0\"/></joint>\n");
  const Robot r = parseUrdf(text, "t.urdf");
  const auto poses = linkPoses(r, {M_PI / 2, 0.5});
  // Joint 1 turns b by 90 degrees about z: b's x is the world y; c slides 1.5 along it.
  EXPECT_LT((poses[2].p - Eigen::Vector3d(0, 1.5, 1)).norm(), 1e-15);
  EXPECT_EQ(r.pathTo(2), (std::vector<int>{0, 1}));
}

TEST(UrdfReader, MalformedXmlNamesTheLine) {
  const std::string message = errorOf("<robot name=\"r\">\n<link name=\"a\">\n</robot>\n");
  EXPECT_TRUE(test::contains(message, "t.urdf:")) << message;
  EXPECT_TRUE(test::contains(message, "malformed XML")) << message;
}

TEST(UrdfReader, MissingParentOrChildLink) {
  const std::string message = errorOf(robot(link("a") + joint("j", "fixed", "nope", "a")));
  EXPECT_TRUE(test::contains(message, "t.urdf:4: <parent>: parent link 'nope' does not exist"))
      << message;
  const std::string child = errorOf(robot(link("a") + joint("j", "fixed", "a", "gone")));
  EXPECT_TRUE(test::contains(child, "t.urdf:4: <child>: child link 'gone' does not exist"))
      << child;
}

TEST(UrdfReader, Cycle) {
  // a -> b -> c -> b: b has two parents.
  const std::string twoParents =
      errorOf(robot(link("a") + link("b") + link("c") + joint("j1", "revolute", "a", "b") +
                    joint("j2", "revolute", "b", "c") + joint("j3", "revolute", "c", "b")));
  EXPECT_TRUE(test::contains(twoParents, "t.urdf:8: <joint name=\"j3\">: link 'b' has a parent"))
      << twoParents;
  // a is the root, b -> c -> b is a cycle off the tree.
  const std::string cycle =
      errorOf(robot(link("a") + link("b") + link("c") + joint("j2", "revolute", "b", "c") +
                    joint("j3", "revolute", "c", "b")));
  EXPECT_TRUE(test::contains(cycle, "the joints make a cycle")) << cycle;
  // Every link with a parent: no root at all.
  const std::string ring = errorOf(robot(link("a") + link("b") + joint("j1", "revolute", "a", "b") +
                                         joint("j2", "revolute", "b", "a")));
  EXPECT_TRUE(test::contains(ring, "cycle")) << ring;
}

TEST(UrdfReader, TwoRoots) {
  const std::string message = errorOf(robot(link("a") + link("b")));
  EXPECT_TRUE(test::contains(message, "t.urdf:4: <link name=\"b\">: a second root link"))
      << message;
}

TEST(UrdfReader, NonPositiveDefiniteInertia) {
  const std::string message = errorOf(
      robot("<link name=\"a\">\n<inertial><mass value=\"1\"/>\n"
            "<inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"2\" ixz=\"0\" iyz=\"0\"/></inertial>"
            "</link>\n"));
  EXPECT_TRUE(test::contains(message,
                             "t.urdf:5: <inertia>: the inertia tensor is not positive "
                             "definite"))
      << message;
}

TEST(UrdfReader, MeshFiles) {
  test::TempDir dir;
  std::ofstream(dir.file("part.stl")) << "solid x\nendsolid x\n";
  const std::string visual =
      "<link name=\"a\"><visual><geometry><mesh filename=\"%s\" scale=\"0.001 0.001 "
      "0.001\"/></geometry></visual></link>\n";
  auto with = [&](const std::string& uri) {
    std::string text = visual;
    return robot(text.replace(text.find("%s"), 2, uri));
  };
  // Relative to the URDF, and through --package.
  const Robot rel = parseUrdf(with("part.stl"), dir.file("r.urdf"));
  EXPECT_EQ(rel.links[0].visuals[0].geometry.meshFile, dir.file("part.stl"));
  EXPECT_TRUE(rel.links[0].visuals[0].geometry.scale.isApprox(Eigen::Vector3d::Constant(0.001)));
  ReadOptions options;
  options.packages["pkg"] = dir.path();
  const Robot pkg = parseUrdf(with("package://pkg/part.stl"), "elsewhere/r.urdf", options);
  EXPECT_EQ(pkg.links[0].visuals[0].geometry.meshFile, dir.path() + "/part.stl");
  // Missing files and unknown packages.
  const std::string missing = errorOf(with("gone.stl"));
  EXPECT_TRUE(test::contains(missing, "t.urdf:3: <mesh>: mesh file 'gone.stl' does not exist"))
      << missing;
  const std::string unknown = errorOf(with("package://other/part.stl"), options);
  EXPECT_TRUE(test::contains(unknown, "package 'other' is not known (give --package other=DIR)"))
      << unknown;
}

TEST(UrdfReader, UnsupportedAndUnknownJointTypes) {
  for (const std::string type : {"floating", "planar"}) {
    const std::string message = errorOf(robot(link("a") + link("b") + joint("j", type, "a", "b")));
    EXPECT_TRUE(test::contains(
        message, "t.urdf:5: <joint name=\"j\">: joint type '" + type + "' is not supported"))
        << message;
  }
  const std::string unknown = errorOf(robot(link("a") + link("b") + joint("j", "hinge", "a", "b")));
  EXPECT_TRUE(test::contains(unknown, "unknown joint type 'hinge'")) << unknown;
}

TEST(UrdfReader, MalformedNumbersAndNonZeroDamping) {
  const std::string message =
      errorOf(robot(link("a") + link("b") +
                    "<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>\n"
                    "<origin xyz=\"0 0\"/></joint>\n"));
  EXPECT_TRUE(test::contains(message, "t.urdf:6: <origin>: attribute xyz=\"0 0\": 2 numbers"))
      << message;
  const Robot damped =
      parseUrdf(robot(link("a") + link("b") +
                      "<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>"
                      "<dynamics damping=\"0.5\"/></joint>\n"),
                "t.urdf");
  ASSERT_EQ(damped.warnings.size(), 1u);
  EXPECT_TRUE(test::contains(damped.warnings[0], "damping and friction are not modelled"));
}

}  // namespace
}  // namespace ergon::urdf
