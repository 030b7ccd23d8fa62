#include "ergon/urdf/urdf_reader.h"

#include <tinyxml2.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "ergon/base/error.h"
#include "ergon/base/file_io.h"

namespace ergon::urdf {

namespace {

using tinyxml2::XMLElement;

// Reads one URDF document; every message starts with the file and the element's line.
class Reader {
 public:
  Reader(std::string fileName, const ReadOptions& options)
      : file_(std::move(fileName)), options_(options) {}

  Robot read(const std::string& text);

 private:
  [[noreturn]] void fail(const XMLElement* e, const std::string& what) const;
  std::string where(const XMLElement* e) const;
  std::string required(const XMLElement* e, const char* attribute) const;
  std::vector<double> numbers(const XMLElement* e, const char* attribute, size_t count,
                              const std::vector<double>& fallback) const;
  double number(const XMLElement* e, const char* attribute, double fallback) const;
  Pose origin(const XMLElement* parent) const;
  void readMaterial(const XMLElement* e);
  std::optional<Eigen::Vector4d> materialColour(const XMLElement* e) const;
  Link readLink(const XMLElement* e) const;
  Inertial readInertial(const XMLElement* e) const;
  Visual readVisual(const XMLElement* e) const;
  std::string resolveMesh(const XMLElement* e, const std::string& uri) const;
  Joint readJoint(const XMLElement* e, Robot& robot) const;
  void buildTree(Robot& robot, const std::vector<const XMLElement*>& jointElements) const;

  std::string file_;
  const ReadOptions& options_;
  std::map<std::string, Eigen::Vector4d> materials_;  ///< named colours of the robot
};

// The file and line of an element, and the element with its name attribute.
std::string Reader::where(const XMLElement* e) const {
  std::string text = file_ + ":" + std::to_string(e->GetLineNum()) + ": <" + e->Name();
  if (const char* name = e->Attribute("name")) text += " name=\"" + std::string(name) + "\"";
  return text + ">";
}

void Reader::fail(const XMLElement* e, const std::string& what) const {
  throw InputError(where(e) + ": " + what);
}

std::string Reader::required(const XMLElement* e, const char* attribute) const {
  const char* value = e->Attribute(attribute);
  if (!value) fail(e, std::string("missing attribute '") + attribute + "'");
  return value;
}

// `count` finite numbers separated by blanks; `fallback` when the attribute is absent (an empty
// fallback: required).
std::vector<double> Reader::numbers(const XMLElement* e, const char* attribute, size_t count,
                                    const std::vector<double>& fallback) const {
  const char* value = e->Attribute(attribute);
  if (!value) {
    if (fallback.empty()) fail(e, std::string("missing attribute '") + attribute + "'");
    return fallback;
  }
  std::vector<double> out;
  const char* s = value;
  while (true) {
    while (*s == ' ' || *s == '\t' || *s == '\n' || *s == '\r')
      ++s;
    if (*s == '\0') break;
    char* end = nullptr;
    const double v = std::strtod(s, &end);
    if (end == s || !std::isfinite(v) ||
        (*end != '\0' && *end != ' ' && *end != '\t' && *end != '\n' && *end != '\r'))
      fail(e, std::string("attribute ") + attribute + "=\"" + value + "\": not " +
                  std::to_string(count) + " numbers");
    out.push_back(v);
    s = end;
  }
  if (out.size() != count)
    fail(e, std::string("attribute ") + attribute + "=\"" + value + "\": " +
                std::to_string(out.size()) + " numbers, expected " + std::to_string(count));
  return out;
}

double Reader::number(const XMLElement* e, const char* attribute, double fallback) const {
  return numbers(e, attribute, 1, {fallback})[0];
}

// The `<origin xyz rpy>` child of `parent` (identity when absent).
Pose Reader::origin(const XMLElement* parent) const {
  Pose pose;
  if (const XMLElement* o = parent->FirstChildElement("origin")) {
    const auto xyz = numbers(o, "xyz", 3, {0.0, 0.0, 0.0});
    const auto rpy = numbers(o, "rpy", 3, {0.0, 0.0, 0.0});
    pose.p = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
    pose.R = rpyRotation(Eigen::Vector3d(rpy[0], rpy[1], rpy[2]));
  }
  return pose;
}

// A `<material>` with a colour, by name (robot level, or first defined in a visual).
std::optional<Eigen::Vector4d> Reader::materialColour(const XMLElement* e) const {
  if (const XMLElement* c = e->FirstChildElement("color")) {
    const auto rgba = numbers(c, "rgba", 4, {});
    for (double v : rgba)
      if (v < 0.0 || v > 1.0) fail(c, "rgba components must lie in [0, 1]");
    return Eigen::Vector4d(rgba[0], rgba[1], rgba[2], rgba[3]);
  }
  if (const char* name = e->Attribute("name")) {
    auto it = materials_.find(name);
    if (it != materials_.end()) return it->second;
  }
  return std::nullopt;
}

void Reader::readMaterial(const XMLElement* e) {
  const std::string name = required(e, "name");
  if (auto colour = materialColour(e)) materials_[name] = *colour;
}

// A mesh filename: package://NAME/rest through --package, file:// absolute, else relative to
// the URDF's directory. The file must exist.
std::string Reader::resolveMesh(const XMLElement* e, const std::string& uri) const {
  namespace fs = std::filesystem;
  std::string path;
  const std::string packageScheme = "package://";
  const std::string fileScheme = "file://";
  if (uri.rfind(packageScheme, 0) == 0) {
    const std::string rest = uri.substr(packageScheme.size());
    const size_t slash = rest.find('/');
    const std::string package = rest.substr(0, slash);
    auto it = options_.packages.find(package);
    if (it == options_.packages.end())
      fail(e, "mesh '" + uri + "': package '" + package + "' is not known (give --package " +
                  package + "=DIR)");
    path = (fs::path(it->second) / (slash == std::string::npos ? "" : rest.substr(slash + 1)))
               .string();
  } else if (uri.rfind(fileScheme, 0) == 0) {
    path = uri.substr(fileScheme.size());
  } else if (uri.find("://") != std::string::npos) {
    fail(e, "mesh '" + uri + "': only package://, file:// and relative paths are read");
  } else {
    path = (fs::path(file_).parent_path() / uri).string();
  }
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) fail(e, "mesh file '" + path + "' does not exist");
  return path;
}

Inertial Reader::readInertial(const XMLElement* e) const {
  Inertial in;
  in.line = e->GetLineNum();
  const Pose frame = origin(e);
  const XMLElement* m = e->FirstChildElement("mass");
  if (!m) fail(e, "missing <mass>");
  in.mass = number(m, "value", std::nan(""));
  if (std::isnan(in.mass)) fail(m, "missing attribute 'value'");
  if (in.mass < 0.0) fail(m, "negative mass");
  const XMLElement* i = e->FirstChildElement("inertia");
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  if (i) {
    const char* keys[] = {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"};
    double v[6];
    for (int k = 0; k < 6; ++k)
      v[k] = number(i, keys[k], 0.0);
    I << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
  } else if (in.mass > 0.0) {
    fail(e, "missing <inertia> for a positive mass");
  }
  // A massive link needs a positive-definite inertia; a massless one none at all.
  const XMLElement* at = i ? i : e;
  if (in.mass > 0.0) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I, Eigen::EigenvaluesOnly);
    if (eig.eigenvalues().minCoeff() <= 0.0) {
      std::ostringstream text;
      text << "the inertia tensor is not positive definite (principal moments "
           << eig.eigenvalues().transpose() << " kg m^2)";
      fail(at, text.str());
    }
  } else if (!I.isZero(0.0)) {
    fail(at, "a non-zero inertia with mass 0");
  }
  in.com = frame.p;
  in.inertia = frame.R * I * frame.R.transpose();
  return in;
}

Visual Reader::readVisual(const XMLElement* e) const {
  Visual v;
  v.line = e->GetLineNum();
  if (const char* name = e->Attribute("name")) v.name = name;
  v.origin = origin(e);
  const XMLElement* g = e->FirstChildElement("geometry");
  if (!g) fail(e, "missing <geometry>");
  const XMLElement* shape = g->FirstChildElement();
  if (!shape) fail(g, "empty <geometry>");
  const std::string kind = shape->Name();
  // One shape; sizes must be positive.
  auto positive = [&](double x, const char* what) {
    if (!(x > 0.0)) fail(shape, std::string(what) + " must be positive");
    return x;
  };
  if (kind == "box") {
    const auto s = numbers(shape, "size", 3, {});
    v.geometry.kind = Geometry::Kind::Box;
    v.geometry.size =
        Eigen::Vector3d(positive(s[0], "size"), positive(s[1], "size"), positive(s[2], "size"));
  } else if (kind == "cylinder") {
    v.geometry.kind = Geometry::Kind::Cylinder;
    v.geometry.radius = positive(numbers(shape, "radius", 1, {})[0], "radius");
    v.geometry.length = positive(numbers(shape, "length", 1, {})[0], "length");
  } else if (kind == "sphere") {
    v.geometry.kind = Geometry::Kind::Sphere;
    v.geometry.radius = positive(numbers(shape, "radius", 1, {})[0], "radius");
  } else if (kind == "mesh") {
    v.geometry.kind = Geometry::Kind::Mesh;
    v.geometry.meshUri = required(shape, "filename");
    v.geometry.meshFile = resolveMesh(shape, v.geometry.meshUri);
    const auto s = numbers(shape, "scale", 3, {1.0, 1.0, 1.0});
    v.geometry.scale =
        Eigen::Vector3d(positive(s[0], "scale"), positive(s[1], "scale"), positive(s[2], "scale"));
  } else {
    fail(shape, "unknown geometry (box, cylinder, sphere or mesh)");
  }
  if (const XMLElement* m = e->FirstChildElement("material")) v.rgba = materialColour(m);
  return v;
}

Link Reader::readLink(const XMLElement* e) const {
  Link link;
  link.name = required(e, "name");
  link.line = e->GetLineNum();
  if (const XMLElement* in = e->FirstChildElement("inertial")) link.inertial = readInertial(in);
  for (const XMLElement* v = e->FirstChildElement("visual"); v; v = v->NextSiblingElement("visual"))
    link.visuals.push_back(readVisual(v));
  return link;
}

Joint Reader::readJoint(const XMLElement* e, Robot& robot) const {
  Joint joint;
  joint.name = required(e, "name");
  joint.line = e->GetLineNum();
  // The type: floating and planar are refused (no component holds them).
  const std::string type = required(e, "type");
  if (type == "revolute") {
    joint.type = JointType::Revolute;
  } else if (type == "continuous") {
    joint.type = JointType::Continuous;
  } else if (type == "prismatic") {
    joint.type = JointType::Prismatic;
  } else if (type == "fixed") {
    joint.type = JointType::Fixed;
  } else if (type == "floating" || type == "planar") {
    fail(e, "joint type '" + type +
                "' is not supported (revolute, continuous, prismatic and fixed joints are)");
  } else {
    fail(e, "unknown joint type '" + type + "'");
  }
  // Parent and child links, which must exist.
  for (const char* end : {"parent", "child"}) {
    const XMLElement* x = e->FirstChildElement(end);
    if (!x) fail(e, std::string("missing <") + end + ">");
    const std::string linkName = required(x, "link");
    const int l = robot.linkIndex(linkName);
    if (l < 0) fail(x, std::string(end) + " link '" + linkName + "' does not exist");
    (std::string(end) == "parent" ? joint.parent : joint.child) = l;
  }
  if (joint.parent == joint.child) fail(e, "the parent and the child are the same link");
  joint.origin = origin(e);
  // Axis (default x), normalised.
  if (const XMLElement* a = e->FirstChildElement("axis")) {
    const auto xyz = numbers(a, "xyz", 3, {1.0, 0.0, 0.0});
    Eigen::Vector3d axis(xyz[0], xyz[1], xyz[2]);
    if (isMoving(joint.type) && axis.norm() < 1e-12) fail(a, "the axis has zero length");
    if (axis.norm() >= 1e-12) joint.axis = axis.normalized();
  }
  if (const XMLElement* l = e->FirstChildElement("limit")) {
    if (l->Attribute("lower")) joint.limits.lower = number(l, "lower", 0.0);
    if (l->Attribute("upper")) joint.limits.upper = number(l, "upper", 0.0);
    joint.limits.effort = number(l, "effort", 0.0);
    joint.limits.velocity = number(l, "velocity", 0.0);
    if (joint.limits.lower && joint.limits.upper && *joint.limits.lower > *joint.limits.upper)
      fail(l, "lower limit above the upper limit");
  }
  // A continuous joint has no position limits.
  if (joint.type == JointType::Continuous) joint.limits.lower = joint.limits.upper = std::nullopt;
  if (const XMLElement* m = e->FirstChildElement("mimic")) {
    Mimic mimic;
    mimic.joint = required(m, "joint");
    mimic.multiplier = number(m, "multiplier", 1.0);
    mimic.offset = number(m, "offset", 0.0);
    joint.mimic = mimic;
  }
  // Damping and friction are not modelled: zero is silent, anything else a warning.
  if (const XMLElement* d = e->FirstChildElement("dynamics")) {
    if (number(d, "damping", 0.0) != 0.0 || number(d, "friction", 0.0) != 0.0)
      robot.warnings.push_back(where(d) + ": damping and friction are not modelled (ignored)");
  }
  return joint;
}

// Parents and children, the root (the one link that is no joint's child) and the check that
// every link is reached from it (else the joints make a cycle).
void Reader::buildTree(Robot& robot, const std::vector<const XMLElement*>& jointElements) const {
  for (size_t j = 0; j < robot.joints.size(); ++j) {
    Joint& joint = robot.joints[j];
    Link& child = robot.links[static_cast<size_t>(joint.child)];
    if (child.parentJoint >= 0)
      fail(jointElements[j], "link '" + child.name + "' has a parent already (joint '" +
                                 robot.joints[static_cast<size_t>(child.parentJoint)].name +
                                 "'); a link has one parent");
    child.parentJoint = static_cast<int>(j);
    robot.links[static_cast<size_t>(joint.parent)].childJoints.push_back(static_cast<int>(j));
  }
  for (size_t l = 0; l < robot.links.size(); ++l) {
    if (robot.links[l].parentJoint >= 0) continue;
    if (robot.root >= 0)
      throw InputError(file_ + ":" + std::to_string(robot.links[l].line) + ": <link name=\"" +
                       robot.links[l].name + "\">: a second root link (the first is '" +
                       robot.links[static_cast<size_t>(robot.root)].name +
                       "'); the links must form one tree");
    robot.root = static_cast<int>(l);
  }
  if (robot.root < 0)
    fail(jointElements.front(), "the joints make a cycle: every link has a parent");
  // Links not reached from the root lie on a cycle.
  std::vector<bool> reached(robot.links.size(), false);
  std::vector<int> pending{robot.root};
  while (!pending.empty()) {
    const int l = pending.back();
    pending.pop_back();
    reached[static_cast<size_t>(l)] = true;
    for (int j : robot.links[static_cast<size_t>(l)].childJoints)
      pending.push_back(robot.joints[static_cast<size_t>(j)].child);
  }
  for (size_t l = 0; l < robot.links.size(); ++l)
    if (!reached[l])
      fail(jointElements[static_cast<size_t>(robot.links[l].parentJoint)],
           "the joints make a cycle through link '" + robot.links[l].name + "'");
}

Robot Reader::read(const std::string& text) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    throw InputError(file_ + ":" + std::to_string(doc.ErrorLineNum()) +
                     ": malformed XML: " + doc.ErrorStr());
  const XMLElement* top = doc.RootElement();
  if (!top || std::string(top->Name()) != "robot")
    throw InputError(file_ + ": the top element is not <robot>");
  Robot robot;
  robot.file = file_;
  robot.name = required(top, "name");
  // Materials first (a visual may name one defined later), then links, then joints.
  for (const XMLElement* m = top->FirstChildElement("material"); m;
       m = m->NextSiblingElement("material"))
    readMaterial(m);
  for (const XMLElement* l = top->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    Link link = readLink(l);
    if (robot.linkIndex(link.name) >= 0) fail(l, "a second link of this name");
    robot.links.push_back(std::move(link));
  }
  if (robot.links.empty()) fail(top, "no <link>");
  std::vector<const XMLElement*> jointElements;
  for (const XMLElement* j = top->FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint")) {
    Joint joint = readJoint(j, robot);
    if (robot.jointIndex(joint.name) >= 0) fail(j, "a second joint of this name");
    robot.joints.push_back(std::move(joint));
    jointElements.push_back(j);
  }
  buildTree(robot, jointElements);
  // A mimic names an existing moving joint.
  for (size_t j = 0; j < robot.joints.size(); ++j) {
    const auto& mimic = robot.joints[j].mimic;
    if (!mimic) continue;
    const int m = robot.jointIndex(mimic->joint);
    if (m < 0 || !isMoving(robot.joints[static_cast<size_t>(m)].type) || m == static_cast<int>(j))
      fail(jointElements[j], "mimic joint '" + mimic->joint + "' is not another moving joint");
  }
  return robot;
}

}  // namespace

Robot parseUrdf(const std::string& text, const std::string& fileName, const ReadOptions& options) {
  return Reader(fileName, options).read(text);
}

Robot readUrdf(const std::string& path, const ReadOptions& options) {
  return parseUrdf(readFile(path), path, options);
}

}  // namespace ergon::urdf
