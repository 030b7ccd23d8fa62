#include "ergon/urdf/visual_writer.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <set>

#include "ergon/base/error.h"
#include "ergon/urdf/names.h"

namespace ergon::urdf {

namespace {

// Shortest text that reads back as exactly `v`.
std::string numberText(double v) {
  if (v == 0.0) return "0";
  char buffer[40];
  char* last = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
  return std::string(buffer, last);
}

std::string vectorText(const Eigen::Vector3d& v) {
  return numberText(v.x()) + " " + numberText(v.y()) + " " + numberText(v.z());
}

bool isStl(const std::string& path) {
  if (path.size() < 4) return false;
  std::string tail = path.substr(path.size() - 4);
  std::transform(tail.begin(), tail.end(), tail.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return tail == ".stl";
}

// The link the script's chain ends at: the tip, else the first leaf down the first children.
int chainEnd(const Robot& robot, const std::string& tipLink) {
  if (!tipLink.empty()) {
    const int tip = robot.linkIndex(tipLink);
    if (tip < 0) throw InputError("--tip " + tipLink + ": the robot has no such link");
    return tip;
  }
  int l = robot.root;
  while (!robot.links[static_cast<size_t>(l)].childJoints.empty())
    l = robot.joints[static_cast<size_t>(robot.links[static_cast<size_t>(l)].childJoints[0])].child;
  return l;
}

}  // namespace

VisualScript makeVisualScript(const Robot& robot, const ImportSettings& settings,
                              const std::string& writtenBy) {
  VisualScript out;
  const int endLink = chainEnd(robot, settings.tipLink);
  // The script's joints: every moving joint of the tree, depth first from the root (children
  // in the file's order), so that each comes after the joint its link hangs on.
  std::vector<int> stack = {robot.root};
  while (!stack.empty()) {
    const int l = stack.back();
    stack.pop_back();
    const auto& children = robot.links[static_cast<size_t>(l)].childJoints;
    for (auto it = children.rbegin(); it != children.rend(); ++it)
      stack.push_back(robot.joints[static_cast<size_t>(*it)].child);
    const int parentJoint = robot.links[static_cast<size_t>(l)].parentJoint;
    if (parentJoint >= 0 && isMoving(robot.joints[static_cast<size_t>(parentJoint)].type))
      out.joints.push_back(parentJoint);
  }
  const std::vector<Pose> home = linkPoses(robot, std::vector<double>(robot.joints.size(), 0.0));

  // The script's link of each robot link: the number of the last moving joint on its path
  // (0: the base, which nothing moves).
  auto scriptLink = [&](int l) {
    int number = 0;
    for (int j : robot.pathTo(l)) {
      auto it = std::find(out.joints.begin(), out.joints.end(), j);
      if (it != out.joints.end()) number = static_cast<int>(it - out.joints.begin()) + 1;
    }
    return number;
  };

  // The tips: the tip link's origin, then that of every other leaf a joint moves, each named
  // after its link (made unique).
  std::vector<std::pair<int, std::string>> tips;  // (link, name)
  std::set<std::string> tipNames;
  auto addTip = [&](int l) {
    std::string name = identifierOf(robot.links[static_cast<size_t>(l)].name);
    while (tipNames.count(name) != 0)
      name += "_";
    tipNames.insert(name);
    tips.emplace_back(l, name);
  };
  addTip(endLink);
  for (size_t l = 0; l < robot.links.size(); ++l)
    if (static_cast<int>(l) != endLink && robot.links[l].childJoints.empty() &&
        scriptLink(static_cast<int>(l)) > 0)
      addTip(static_cast<int>(l));
  for (const auto& tip : tips)
    out.tips.push_back(tip.second);

  std::string& s = out.text;
  s += "# Visual model of the robot '" + robot.name + "', written by " + writtenBy + " from\n# " +
       robot.file +
       " (docs/urdf.md, docs/visual-script.md). Lengths in metres, angles in degrees;\n"
       "# everything in the base frame (the root link's) at the home pose, every joint 0.\n\n";
  s += "# The base frame in the scene: z up the screen.\n";
  s += "robot " + fileNameOf(robot.name) + " rotation -90 1 0 0\n\n";

  // Joints: the tree's moving joints, the link each hangs on, axis and a point on it at home.
  s += "# Joints of the tree, numbered from the root; each hangs on its parent link (0: the\n"
       "# base, i: the link after joint i).\n";
  for (size_t i = 0; i < out.joints.size(); ++i) {
    const Joint& jt = robot.joints[static_cast<size_t>(out.joints[i])];
    const Pose frame = compose(home[static_cast<size_t>(jt.parent)], jt.origin);
    const bool prismatic = jt.type == JointType::Prismatic;
    const bool free = jt.type == JointType::Free;
    const bool turns = free || jt.type == JointType::Spherical;
    s += "joint " + std::to_string(i + 1) +
         (turns ? (free ? " free" : " ball") : (prismatic ? " prismatic" : " revolute")) +
         " name " + identifierOf(jt.name) + " parent " + std::to_string(scriptLink(jt.parent));
    if (turns) {
      // A ball or free joint: frame a at home (its origin and axes), which its values use.
      s += " point " + vectorText(frame.p) + " axes " + vectorText(frame.R.col(0)) + " " +
           vectorText(frame.R.col(1)) + "\n";
      continue;
    }
    s += " axis " + vectorText(frame.R * jt.axis) + " point " + vectorText(frame.p);
    if (jt.limits.lower && jt.limits.upper) {
      const double unit = prismatic ? 1.0 : 180.0 / M_PI;
      s += " limits " + numberText(*jt.limits.lower * unit) + " " +
           numberText(*jt.limits.upper * unit);
    }
    s += "\n";
  }

  // Parts: each visual of each link, placed at home.
  s += "\n# Parts: the visuals of the links, placed in the base frame at home.\n";
  std::set<std::string> partNames;
  for (size_t l = 0; l < robot.links.size(); ++l) {
    const Link& link = robot.links[l];
    const int number = scriptLink(static_cast<int>(l));
    for (size_t v = 0; v < link.visuals.size(); ++v) {
      const Visual& visual = link.visuals[v];
      std::string name =
          fileNameOf(link.name + (link.visuals.size() > 1 ? "_" + std::to_string(v + 1) : ""));
      while (partNames.count(name) != 0)
        name += "_";
      std::string shape;
      const Geometry& g = visual.geometry;
      switch (g.kind) {
        case Geometry::Kind::Box:
          shape = "box " + vectorText(g.size);
          break;
        case Geometry::Kind::Cylinder:
          shape = "cylinder " + numberText(g.radius) + " " + numberText(g.length);
          break;
        case Geometry::Kind::Sphere:
          shape = "sphere " + numberText(g.radius);
          break;
        case Geometry::Kind::Mesh: {
          const std::string where = robot.file + ":" + std::to_string(visual.line) + ": link '" +
                                    link.name + "': mesh '" + g.meshUri + "'";
          if (!isStl(g.meshFile)) {
            out.warnings.push_back(where + " is not STL: left out of the visual script");
            continue;
          }
          const std::string copy = "meshes/" + name + ".stl";
          out.meshes.emplace_back(g.meshFile, copy);
          shape = "file " + copy;
          // One factor when the scale is uniform, else one per axis.
          if (g.scale.x() != g.scale.y() || g.scale.x() != g.scale.z())
            shape += " scale " + vectorText(g.scale);
          else if (g.scale.x() != 1.0)
            shape += " scale " + numberText(g.scale.x());
          break;
        }
      }
      partNames.insert(name);
      const Pose placement = compose(home[l], visual.origin);
      s += "part " + name + " " + shape + " link " + std::to_string(number) + " position " +
           vectorText(placement.p) + " axes " + vectorText(placement.R.col(0)) + " " +
           vectorText(placement.R.col(1));
      if (visual.rgba) {
        const Eigen::Vector4d& c = *visual.rgba;
        s += " colour " + numberText(c[0]) + " " + numberText(c[1]) + " " + numberText(c[2]) +
             " opacity " + numberText(c[3]);
      }
      s += "\n";
    }
  }

  // The tips: the tip link's origin (px, py, pz), then the other leaves', at home.
  s += "\n# The tip: the origin of link '" + robot.links[static_cast<size_t>(endLink)].name +
       "' at home" + (tips.size() > 1 ? "; then the other ends of the tree" : "") + ".\n";
  for (const auto& [l, name] : tips)
    s += "tip " + vectorText(home[static_cast<size_t>(l)].p) + " link " +
         std::to_string(scriptLink(l)) + " name " + name + "\n";
  return out;
}

}  // namespace ergon::urdf
