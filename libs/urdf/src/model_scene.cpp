#include "ergon/urdf/model_scene.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include <Eigen/LU>

#include "ergon/base/error.h"
#include "ergon/base/file_io.h"
#include "ergon/dae/flatten.h"
#include "ergon/model/component_library.h"
#include "ergon/scene/joint_values.h"

namespace ergon::urdf {

namespace {

namespace fs = std::filesystem;

// The mechanics3d frame components the walk knows, by their file's name. Passive ones
// (sensors, force and torque sources, cut joints) take their frames' poses and pose nothing:
// the scene passes over them (a cut joint only closes a loop of the tree).
enum class Part {
  World,
  Body,
  Revolute,
  Prismatic,
  Universal,
  Cylindrical,
  Fixed,
  Branch,
  Passive,
  Spherical,
  Free
};

const std::map<std::string, Part>& partsByName() {
  static const std::map<std::string, Part> parts = {
      {"world", Part::World},          {"body", Part::Body},
      {"revolute", Part::Revolute},    {"prismatic", Part::Prismatic},
      {"universal", Part::Universal},  {"cylindrical", Part::Cylindrical},
      {"fixed", Part::Fixed},          {"branch", Part::Branch},
      {"spherical", Part::Spherical},  {"free", Part::Free},
      {"frame-sensor", Part::Passive}, {"relative-sensor", Part::Passive},
      {"force", Part::Passive},        {"torque", Part::Passive},
      {"revolute-cut", Part::Passive}, {"revolute-cut-3d", Part::Passive},
      {"spherical-cut", Part::Passive}};
  return parts;
}

// One axis of a joint component as a scene joint: the signal output that carries its value
// (rad or m), the drive port, the start-value and axis parameters, revolute or prismatic.
struct JointAxis {
  const char* signal;
  const char* drive;
  const char* init;
  const char* axis;
  JointType type;
};

// The axes of a joint component, frame a to frame b in this order (a universal joint's second
// axis is in the cross's axes, a cylindrical joint's slide along its turning axis); none for
// the other parts.
std::vector<JointAxis> jointAxes(Part part) {
  switch (part) {
    case Part::Revolute:
      return {{"q", "drive", "q_init", "axis", JointType::Revolute}};
    case Part::Prismatic:
      return {{"q", "drive", "q_init", "axis", JointType::Prismatic}};
    case Part::Universal:
      return {{"q1", "drive1", "q1_init", "axis1", JointType::Revolute},
              {"q2", "drive2", "q2_init", "axis2", JointType::Revolute}};
    case Part::Cylindrical:
      return {{"q", "drive", "q_init", "axis", JointType::Revolute},
              {"d", "slide", "d_init", "axis", JointType::Prismatic}};
    default:
      return {};
  }
}

// The frames of a part that take their pose (from what they are connected to) and those that
// give one: a world gives its frame, a passive part takes all of its frames, the others take
// frame a and give the rest.
bool takesPose(Part part, const std::string& port) {
  if (part == Part::World) return false;
  return part == Part::Passive || port == "a";
}

// The instance path and the port of a frame node "PATH.PORT".
std::pair<std::string, std::string> splitFrame(const std::string& node) {
  const size_t dot = node.rfind('.');
  if (dot == std::string::npos) return {"", node};
  return {node.substr(0, dot), node.substr(dot + 1)};
}

// A model being read: its instances (in the top component and in the instances of its own
// components, at any depth), connections and evaluated parameters.
class ModelWalk {
 public:
  ModelWalk(const model::Component& document, const std::string& file)
      : doc_(document), file_(file) {
    // The parameters as the model is built with them (the flattening evaluates them all, and
    // refuses a component that contains itself or nests too deep before the walk below).
    library_.addDocument(file, document);
    flat_ = dae::flatten(document, file, library_);
    collect(document, file, "");
  }

  Robot robot() {
    robot_.name = doc_.name.empty() ? fs::path(file_).stem().string() : doc_.name;
    robot_.file = file_;
    robot_.root = addLink("world frame", -1);
    nameJointsAfterIpcInputs();
    // Each group of connected frames (joined directly or through the bundles of the model's
    // own components) gives the pose of its one giving frame to the frames that take it.
    std::map<std::string, std::vector<std::string>> takers;  // giver frame -> taker instances
    std::map<std::string, std::vector<std::string>> groups;  // group -> its frames, in order
    std::vector<std::string> groupOrder;
    for (const std::string& node : frameNodes_) {
      const std::string root = find(node);
      if (groups.count(root) == 0) groupOrder.push_back(root);
      groups[root].push_back(node);
    }
    for (const std::string& root : groupOrder) {
      std::vector<std::string> givers, taking, known;
      std::string unknown;
      for (const std::string& node : groups[root]) {
        const auto [path, port] = splitFrame(node);
        auto it = parts_.find(path);
        if (it == parts_.end()) {
          if (otherInstances_.count(path) != 0 && unknown.empty()) unknown = path;
          continue;  // else a bundle of one of the model's own components: a wire through it
        }
        known.push_back(node);
        (takesPose(it->second, port) ? taking : givers).push_back(node);
      }
      if (known.empty()) continue;
      if (!unknown.empty())
        fail(unknown, "connected to " + known.front() +
                          ", but not a mechanics3d frame component the scene knows (world, "
                          "body, revolute, prismatic, universal, cylindrical, spherical, free, "
                          "fixed, branch; "
                          "sensors, forces, torques and cut joints are passed over)");
      if (givers.size() > 1)
        fail(splitFrame(givers[1]).first, "the connection of " + givers[0] + " and " + givers[1] +
                                              " joins two frames that both give a pose");
      if (givers.empty() && taking.size() > 1)
        fail(splitFrame(taking[1]).first, "the connection of " + taking[0] + " and " + taking[1] +
                                              " joins two frames that both take a pose");
      for (const std::string& t : taking)
        if (!givers.empty()) takers[givers[0]].push_back(splitFrame(t).first);
    }
    // From every world outwards: each instance whose frame a takes a pose adds its frames.
    std::vector<std::pair<std::string, int>> pending;  // (giver frame, its link), in order
    for (const std::string& id : order_) {
      if (parts_.at(id) != Part::World) continue;
      Joint placement = fixedJoint(id, vector3(id, "x0"), rotation(id, "R0"));
      pending.emplace_back(id + ".frame", addJoint(placement, robot_.root, id, id + ".frame"));
    }
    if (pending.empty())
      throw InputError(file_ + ": no instance of mechanics3d/world.bgm: the scene needs a base");
    std::map<std::string, bool> reached;
    for (size_t k = 0; k < pending.size(); ++k) {
      const auto [frame, link] = pending[k];
      for (const auto& id : takers[frame]) {
        reached[id] = true;
        for (auto& given : addInstance(id, link))
          pending.push_back(std::move(given));
      }
    }
    for (const std::string& id : order_)
      if (parts_.at(id) != Part::World && !reached[id])
        robot_.warnings.push_back(file_ + ": instance " + id +
                                  " is not connected to a world: left out of the scene");
    return robot_;
  }

  // The link of the frame "INSTANCE.PORT" (a frame that gives a pose), -1 when none.
  int linkOfFrame(const std::string& frame) const {
    auto it = frameLinks_.find(frame);
    return it == frameLinks_.end() ? -1 : it->second;
  }

 private:
  [[noreturn]] void fail(const std::string& instance, const std::string& problem) const {
    throw InputError(file_ + ": instance " + instance + ": " + problem);
  }
  [[noreturn]] void failParameter(const std::string& instance, const std::string& parameter,
                                  const std::string& problem) const {
    fail(instance, "parameter " + parameter + ": " + problem);
  }

  // Records the mechanics3d instances of `component` (loaded from `file`) under the path
  // `prefix` ("" at the top, "arm." inside the instance arm), its connections, the signals
  // that may carry a joint's q to an ipc block, and recurses into the instances of the model's
  // own components.
  void collect(const model::Component& component, const std::string& file,
               const std::string& prefix) {
    for (const auto& e : component.elements) {
      const std::string path = prefix + e.id;
      if (e.kind == model::ElementKind::SignalOutput) outputPorts_.insert(path);
      if (e.kind != model::ElementKind::Component || !e.has("ref")) continue;
      const auto& ref = e.properties.at("ref");
      if (!ref.is_string()) continue;
      const auto resolved = library_.resolve(ref.get<std::string>(), component, file);
      const fs::path where = resolved.file;
      if (where.parent_path().filename() == "mechanics3d") {
        // A frame component by the file its reference names, or another of the library's.
        const auto it = partsByName().find(where.stem().string());
        if (it == partsByName().end()) {
          otherInstances_.insert(path);
          continue;
        }
        parts_[path] = it->second;
        owners_[path] = &component;
        prefixes_[path] = prefix;
        order_.push_back(path);
      } else if (resolved.component) {
        collect(*resolved.component, resolved.file, path + ".");
      }
    }
    // A connection's end is "instance.bundle" or, for the component's own bundle, "bundle":
    // either way PREFIX + its text names the same frame as the view from outside does.
    for (const auto& c : component.connections) {
      const std::string from = prefix + c.from.text();
      const std::string to = prefix + c.to.text();
      for (const std::string& node : {from, to})
        if (seenNodes_.insert(node).second) frameNodes_.push_back(node);
      join(from, to);
    }
    for (const auto& sg : component.signals) {
      signalEdges_[prefix + sg.from.text()].push_back(prefix + sg.to.text());
      const model::Element* to = component.findElement(sg.to.element);
      if (to && to->kind == model::ElementKind::Ipc) ipcInputs_[prefix + sg.to.text()] = sg.to.port;
    }
  }

  // Union-find over frame nodes: the representative of `node`'s group, and joining two.
  std::string find(const std::string& node) {
    auto it = unionParent_.find(node);
    if (it == unionParent_.end() || it->second == node) return node;
    const std::string root = find(it->second);
    unionParent_[node] = root;
    return root;
  }
  void join(const std::string& a, const std::string& b) {
    const std::string ra = find(a), rb = find(b);
    if (ra != rb) unionParent_[rb] = ra;
  }

  // Parameter values of an instance, checked for their shape.
  double scalar(const std::string& instance, const std::string& name) const {
    auto it = flat_.parameters.find(instance + "." + name);
    if (it == flat_.parameters.end()) failParameter(instance, name, "expected a number");
    return it->second;
  }
  Eigen::Vector3d vector3(const std::string& instance, const std::string& name) const {
    auto it = flat_.arrayParameters.find(instance + "." + name);
    if (it == flat_.arrayParameters.end() || it->second.rows != 3 || it->second.cols != 1)
      failParameter(instance, name, "expected a vector of 3 numbers");
    return {it->second.data[0], it->second.data[1], it->second.data[2]};
  }
  Eigen::Matrix3d rotation(const std::string& instance, const std::string& name) const {
    auto it = flat_.arrayParameters.find(instance + "." + name);
    if (it == flat_.arrayParameters.end() || it->second.rows != 3 || it->second.cols != 3)
      failParameter(instance, name, "expected a 3x3 matrix");
    Eigen::Matrix3d R;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        R(r, c) = it->second.data[static_cast<size_t>(3 * r + c)];
    if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-9 || R.determinant() < 0)
      failParameter(instance, name, "is not a rotation (orthonormal, determinant 1)");
    return R;
  }
  Eigen::Vector3d unitAxis(const std::string& instance, const std::string& name) const {
    const Eigen::Vector3d a = vector3(instance, name);
    if (std::abs(a.norm() - 1.0) > 1e-9)
      failParameter(instance, name,
                    "is not a unit vector (its length is " + std::to_string(a.norm()) + ")");
    return a;
  }

  int addLink(const std::string& name, int parentJoint) {
    Link link;
    link.name = name;
    link.parentJoint = parentJoint;
    robot_.links.push_back(link);
    return static_cast<int>(robot_.links.size()) - 1;
  }
  static Joint fixedJoint(const std::string& name, const Eigen::Vector3d& p,
                          const Eigen::Matrix3d& R) {
    Joint j;
    j.name = name;
    j.type = JointType::Fixed;
    j.origin.p = p;
    j.origin.R = R;
    return j;
  }
  // Adds `joint` from `parent` to a new link `childName`, the link of the frame `frame`
  // ("INSTANCE.PORT"; default the link's name); returns the new link.
  int addJoint(Joint joint, int parent, const std::string& childName, std::string frame = "") {
    joint.parent = parent;
    const int j = static_cast<int>(robot_.joints.size());
    joint.child = addLink(childName, j);
    robot_.links[static_cast<size_t>(parent)].childJoints.push_back(j);
    const int child = joint.child;
    robot_.joints.push_back(std::move(joint));
    frameLinks_[frame.empty() ? childName : frame] = child;
    return child;
  }

  // The frames instance `id` adds under `link` (its frame a's), as (frame, link) pairs of the
  // frames that give a pose on.
  std::vector<std::pair<std::string, int>> addInstance(const std::string& id, int link) {
    switch (parts_.at(id)) {
      case Part::Body: {
        const int a = addJoint(
            fixedJoint(id + ".a", Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity()), link, id);
        addShape(id, a);
        const Eigen::Vector3d ab = vector3(id, "rb") - vector3(id, "ra");
        return {{id + ".b",
                 addJoint(fixedJoint(id + ".b", ab, Eigen::Matrix3d::Identity()), a, id + ".b")}};
      }
      case Part::Revolute:
      case Part::Prismatic:
      case Part::Universal:
      case Part::Cylindrical: {
        // One scene joint per axis, each on the link of the one before (a universal joint's
        // cross, a cylindrical joint's slid frame), the last giving frame b.
        const std::vector<JointAxis> axes = jointAxes(parts_.at(id));
        for (size_t k = 0; k < axes.size(); ++k) {
          const bool last = k + 1 == axes.size();
          const std::string frame = last ? id + ".b" : id + "." + axes[k].signal;
          link = addJoint(axisJoint(id, axes[k], axes.size() > 1), link, frame);
        }
        return {{id + ".b", link}};
      }
      case Part::Spherical:
      case Part::Free: {
        // A ball or free joint at frame a (the link's frame): its values are the quaternion
        // output quat (and the position r), named after the ipc inputs they reach.
        const bool free = parts_.at(id) == Part::Free;
        Joint j = fixedJoint(turningJointName(id, free), Eigen::Vector3d::Zero(),
                             Eigen::Matrix3d::Identity());
        j.type = free ? JointType::Free : JointType::Spherical;
        return {{id + ".b", addJoint(j, link, id + ".b")}};
      }
      case Part::Passive:
        return {};  // poses nothing: a sensor, a force or torque, a cut joint closing a loop
      case Part::Fixed:
        return {{id + ".b",
                 addJoint(fixedJoint(id, vector3(id, "r"), rotation(id, "R0")), link, id + ".b")}};
      case Part::Branch:
        for (const char* port : {"b1", "b2", "b3"})
          frameLinks_[id + "." + port] = link;
        return {{id + ".b1", link}, {id + ".b2", link}, {id + ".b3", link}};
      case Part::World:
        break;
    }
    fail(id, "a world cannot hang from another frame");
  }

  // The scene joint of one axis of the joint instance `id`: about or along the axis
  // parameter (frame a's axes, or the cross's for a universal joint's second), named after the
  // ipc input its value reaches, else after its path (with the signal's name when the
  // instance has several axes: "wrist.q1"); rigid at its start value when its drive is a flow
  // source of zero and its value reaches no ipc block.
  Joint axisJoint(const std::string& id, const JointAxis& axis, bool several) const {
    const std::string signal = id + "." + axis.signal;
    auto ipc = ipcNames_.find(signal);
    const std::string path = several ? signal : id;
    Joint j = fixedJoint(ipc == ipcNames_.end() ? path : ipc->second, Eigen::Vector3d::Zero(),
                         Eigen::Matrix3d::Identity());
    j.axis = unitAxis(id, axis.axis);
    j.type = axis.type;
    if (locked(id, axis.drive) && ipc == ipcNames_.end()) {
      // Held still at its start value and sent to no ipc block: rigid, where it is held.
      j.origin = jointMotion(j, scalar(id, axis.init));
      j.type = JointType::Fixed;
    } else {
      limits(several ? id + "_" + axis.signal : id, j);
    }
    return j;
  }

  // The ipc input the signal `signal` ("PATH.q") reaches, directly or out through its
  // components' output ports (whose inside and outside views have one name); "" when none.
  std::string ipcInputReached(const std::string& signal) const {
    std::vector<std::string> frontier = {signal};
    for (size_t k = 0; k < frontier.size(); ++k) {
      auto edges = signalEdges_.find(frontier[k]);
      if (edges == signalEdges_.end()) continue;
      for (const std::string& to : edges->second) {
        auto ipc = ipcInputs_.find(to);
        if (ipc != ipcInputs_.end()) return ipc->second;
        if (outputPorts_.count(to) != 0) frontier.push_back(to);
      }
    }
    return "";
  }

  // The ipc input each joint axis's value reaches ("PATH.q" -> "theta1").
  void nameJointsAfterIpcInputs() {
    for (const std::string& id : order_)
      for (const JointAxis& axis : jointAxes(parts_.at(id))) {
        const std::string signal = id + "." + axis.signal;
        const std::string input = ipcInputReached(signal);
        if (!input.empty()) ipcNames_[signal] = input;
      }
  }

  // The scene name of the ball (or free) joint `id`: NAME when its values reach ipc inputs
  // NAME_qw, NAME_qx, ... (the quaternion quat[1..4], for a free joint after the position
  // r[1..3] as NAME_x, NAME_y, NAME_z: scene::valueSuffixes), else its path. An entry that
  // reaches an input of another name is refused, naming both.
  std::string turningJointName(const std::string& id, bool free) const {
    std::vector<std::string> signals;
    if (free)
      for (const char* r : {"r[1]", "r[2]", "r[3]"})
        signals.push_back(id + "." + r);
    for (const char* q : {"quat[1]", "quat[2]", "quat[3]", "quat[4]"})
      signals.push_back(id + "." + q);
    const std::vector<std::string>& suffixes =
        scene::valueSuffixes(free ? scene::JointType::kFree : scene::JointType::kBall);
    std::string name;
    size_t named = 0;  // the entry that gave the name
    for (size_t k = 0; k < signals.size(); ++k) {
      const std::string input = ipcInputReached(signals[k]);
      if (input.empty()) continue;
      const std::string& suffix = suffixes[k];
      const bool fits = input.size() > suffix.size() &&
                        input.compare(input.size() - suffix.size(), suffix.size(), suffix) == 0;
      const std::string stem = fits ? input.substr(0, input.size() - suffix.size()) : "";
      if (!fits || (!name.empty() && stem != name))
        fail(id, signals[k] + " reaches the ipc input " + input + ", expected " +
                     (name.empty() ? "NAME" : name) + suffix +
                     (name.empty()
                          ? ""
                          : " (as " + signals[named] + " reaches " + name + suffixes[named] + ")") +
                     ": a " + (free ? "free" : "ball") + " joint's values go to NAME" +
                     suffixes.front() + " ... NAME" + suffixes.back());
      if (name.empty()) {
        name = stem;
        named = k;
      }
    }
    return name.empty() ? id : name;
  }

  // Whether the drive port `port` of a joint is bonded to a flow source of zero (a weld), in
  // the component that holds the joint.
  bool locked(const std::string& path, const std::string& port) const {
    const model::Component& owner = *owners_.at(path);
    const std::string id = path.substr(prefixes_.at(path).size());
    for (const auto& b : owner.bonds) {
      const model::Endpoint* other = nullptr;
      if (b.to.element == id && b.to.port == port) other = &b.from;
      if (b.from.element == id && b.from.port == port) other = &b.to;
      if (!other) continue;
      const model::Element* source = owner.findElement(other->element);
      if (!source || source->kind != model::ElementKind::Sf || !source->has("f")) return false;
      const auto& f = source->properties.at("f");
      return (f.is_number() && f.get<double>() == 0.0) || (f.is_string() && f == "0");
    }
    return false;
  }

  // The parameters NAME_lower and NAME_upper [rad or m] of the component that holds the joint
  // (NAME: the path of the joint, "wrist" or "wrist_q1" for an axis of several; the top
  // component's for a joint at the top), when both are there.
  void limits(const std::string& name, Joint& joint) const {
    auto lower = flat_.parameters.find(name + "_lower");
    auto upper = flat_.parameters.find(name + "_upper");
    if (lower == flat_.parameters.end() || upper == flat_.parameters.end()) return;
    if (lower->second > upper->second)
      throw InputError(file_ + ": parameter " + name + "_lower is above " + name + "_upper");
    joint.limits.lower = lower->second;
    joint.limits.upper = upper->second;
  }

  // The visual of a body: its shape text, placement and colour.
  void addShape(const std::string& id, int link) {
    auto text = flat_.textParameters.find(id + ".shape");
    if (text == flat_.textParameters.end()) {
      if (flat_.parameters.count(id + ".shape") || flat_.arrayParameters.count(id + ".shape"))
        failParameter(id, "shape", "expected text in single quotes, such as 'box 0.1 0.2 0.3'");
      return;
    }
    std::istringstream words(text->second);
    std::string kind;
    if (!(words >> kind)) return;  // '': no shape
    Visual visual;
    visual.name = id;
    Geometry& g = visual.geometry;
    auto numbers = [&](size_t n) {
      std::vector<double> v;
      double x = 0.0;
      while (words >> x)
        v.push_back(x);
      if (v.size() != n || !words.eof() ||
          std::any_of(v.begin(), v.end(), [](double d) { return !(d > 0.0) || !std::isfinite(d); }))
        failParameter(id, "shape",
                      "'" + text->second + "': " + kind + " takes " + std::to_string(n) +
                          " positive number" + (n > 1 ? "s" : "") + " [m]");
      return v;
    };
    std::string tail = text->second;
    std::transform(tail.begin(), tail.end(), tail.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    const bool stl = tail.size() > 4 && tail.compare(tail.size() - 4, 4, ".stl") == 0;
    if (kind == "box") {
      const auto v = numbers(3);
      g.kind = Geometry::Kind::Box;
      g.size = {v[0], v[1], v[2]};
    } else if (kind == "cylinder") {
      const auto v = numbers(2);
      g.kind = Geometry::Kind::Cylinder;
      g.radius = v[0];
      g.length = v[1];
    } else if (kind == "sphere") {
      g.kind = Geometry::Kind::Sphere;
      g.radius = numbers(1)[0];
    } else if (stl) {
      g.kind = Geometry::Kind::Mesh;
      g.meshUri = text->second;
      const fs::path path = fs::path(file_).parent_path() / text->second;
      std::error_code ec;
      if (!fs::is_regular_file(path, ec))
        failParameter(id, "shape", "'" + text->second + "': no such file (" + path.string() + ")");
      g.meshFile = path.string();
    } else {
      failParameter(id, "shape",
                    "'" + text->second +
                        "': give 'box X Y Z', 'cylinder RADIUS LENGTH', 'sphere RADIUS' or an "
                        "STL file 'FILE.stl'");
    }
    visual.origin.p = vector3(id, "shape_r");
    visual.origin.R = rotation(id, "shape_R");
    const Eigen::Vector3d colour = vector3(id, "colour");
    if ((colour.array() < 0.0).any() || (colour.array() > 1.0).any())
      failParameter(id, "colour", "red, green and blue must lie in [0, 1]");
    visual.rgba = Eigen::Vector4d(colour.x(), colour.y(), colour.z(), 1.0);
    robot_.links[static_cast<size_t>(link)].visuals.push_back(visual);
  }

  const model::Component& doc_;
  std::string file_;
  model::ComponentLibrary library_;
  dae::FlatModel flat_;
  std::map<std::string, Part> parts_;  ///< mechanics3d frame instances by path ("arm.link2")
  std::vector<std::string> order_;     ///< their paths in the order of the walk
  std::map<std::string, const model::Component*> owners_;  ///< path -> component holding it
  std::map<std::string, std::string> prefixes_;            ///< path -> its component's prefix
  std::set<std::string> otherInstances_;  ///< instances of other mechanics3d components
  std::vector<std::string> frameNodes_;   ///< every connection's ends, in order, once each
  std::set<std::string> seenNodes_;
  std::map<std::string, std::string> unionParent_;               ///< frame groups (union-find)
  std::map<std::string, std::vector<std::string>> signalEdges_;  ///< from -> to, full paths
  std::map<std::string, std::string> ipcInputs_;  ///< "PATH.visual.theta1" -> "theta1"
  std::set<std::string> outputPorts_;             ///< the paths of components' output ports
  std::map<std::string, std::string> ipcNames_;   ///< "PATH.q" of a joint -> ipc input
  std::map<std::string, int> frameLinks_;         ///< "INSTANCE.PORT" -> link
  Robot robot_;
};

}  // namespace

Robot robotOfModel(const model::Component& document, const std::string& file) {
  return ModelWalk(document, file).robot();
}

VisualScript modelVisualScript(const model::Component& document, const std::string& file,
                               const ModelSceneOptions& options) {
  ModelWalk walk(document, file);
  const Robot robot = walk.robot();
  ImportSettings settings;
  if (!options.tip.empty()) {
    const int tip = walk.linkOfFrame(options.tip);
    if (tip < 0)
      throw InputError(file + ": --tip " + options.tip +
                       ": no frame of that name gives a pose (give INSTANCE.PORT, such as "
                       "link3.b)");
    settings.tipLink = robot.links[static_cast<size_t>(tip)].name;
  }
  VisualScript script = makeVisualScript(robot, settings, "ergon visual-script");
  script.warnings.insert(script.warnings.begin(), robot.warnings.begin(), robot.warnings.end());
  return script;
}

void writeVisualScript(const VisualScript& script, const std::string& file) {
  std::error_code ec;
  const fs::path dir = fs::path(file).parent_path();
  for (const auto& [from, to] : script.meshes) {
    const fs::path target = dir / to;
    fs::create_directories(target.parent_path(), ec);
    if (ec)
      throw InputError(target.parent_path().string() +
                       ": cannot create the directory: " + ec.message());
    writeFileAtomically(target.string(), readFile(from));
  }
  if (!dir.empty()) fs::create_directories(dir, ec);
  writeFileAtomically(file, script.text);
}

}  // namespace ergon::urdf
