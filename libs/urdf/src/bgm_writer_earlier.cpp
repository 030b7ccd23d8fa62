#include "bgm_writer_earlier.h"

#include <map>
#include <set>

#include <Eigen/Geometry>

#include "ergon/base/error.h"
#include "ergon/expr/builders.h"
#include "ergon/expr/resolve.h"
#include "ergon/urdf/names.h"

namespace ergon::urdf {

namespace {

constexpr const char* kRigidBody = "library:mechanics3d/rigid-body.bgm";
constexpr const char* kRevolute = "library:mechanics3d/revolute-joint.bgm";
constexpr const char* kPrismatic = "library:mechanics3d/prismatic-joint.bgm";
constexpr const char* kFixedBase = "library:mechanics3d/fixed-base.bgm";
constexpr const char* kFreeEnd = "library:mechanics3d/free-end.bgm";
constexpr const char* kOrientation[] = {"R11", "R12", "R13", "R21", "R22",
                                        "R23", "R31", "R32", "R33"};
constexpr double kColumn = 500.0;  // [diagram units] between tree levels
constexpr double kRow = 300.0;     // between branches

model::Value vectorValue(const Eigen::Vector3d& v) {
  return model::Value::array({v.x(), v.y(), v.z()});
}

model::Value matrixValue(const Eigen::Matrix3d& m) {
  model::Value rows = model::Value::array();
  for (int i = 0; i < 3; ++i)
    rows.push_back(model::Value::array({m(i, 0), m(i, 1), m(i, 2)}));
  return rows;
}

model::Endpoint end(const std::string& element, const std::string& port = "") {
  return model::Endpoint{element, port};
}

// Writes the model of one robot; the state of one makeModel call.
class ModelWriter {
 public:
  ModelWriter(const Robot& robot, const ImportSettings& settings,
              const std::vector<JointMotion>& motions)
      : robot_(robot), settings_(settings), motions_(motions) {}

  model::Component write(const VisualCoupling& visual);

 private:
  const Link& link(int l) const { return robot_.links[static_cast<size_t>(l)]; }
  const Joint& joint(int j) const { return robot_.joints[static_cast<size_t>(j)]; }
  std::string uniqueId(const std::string& wanted);
  void classifyLinks();
  double layOut(int carrier, int depth);
  void addBase();
  void addBody(int l);
  void addJoint(int j);
  void addOutputs();
  void addVisual(const VisualCoupling& visual);
  model::Element& add(const std::string& id, model::ElementKind kind, model::Point at);
  void bond(model::Endpoint from, model::Endpoint to) {
    c_.bonds.push_back(model::Bond{std::move(from), std::move(to), {}});
  }
  void signal(model::Endpoint from, model::Endpoint to) {
    c_.signals.push_back(model::SignalLink{std::move(from), std::move(to), {}});
  }

  const Robot& robot_;
  const ImportSettings& settings_;
  const std::vector<JointMotion>& motions_;
  model::Component c_;
  std::set<std::string> ids_;
  std::vector<Pose> world_;      // per link: its frame in the world at the start pose
  std::vector<Twist> twist_;     // per link: its twist at the start pose
  std::vector<int> carrier_;     // per link: the link whose body carries it (root: ground)
  std::vector<Pose> inCarrier_;  // per link: its frame in its carrier's link frame
  std::vector<std::vector<int>> attached_;        // per carrier: the joints to bodies it carries
  std::vector<std::vector<std::string>> pieces_;  // per carrier: its instances, one per joint
  std::vector<model::Point> place_;               // per carrier: where its first piece goes
  std::vector<std::string> jointId_, driveId_;    // per joint
  double nextRow_ = 0.0;
};

// An element id not taken yet: `wanted`, else wanted_2, wanted_3, ...
std::string ModelWriter::uniqueId(const std::string& wanted) {
  std::string id = identifierOf(wanted);
  for (int k = 2; ids_.count(id) != 0; ++k)
    id = identifierOf(wanted) + "_" + std::to_string(k);
  ids_.insert(id);
  return id;
}

model::Element& ModelWriter::add(const std::string& id, model::ElementKind kind, model::Point at) {
  model::Element e;
  e.id = id;
  e.kind = kind;
  e.position = at;
  c_.elements.push_back(std::move(e));
  return c_.elements.back();
}

// Which body carries each link: the root and every link fixed to it are the ground; a link with
// mass is a body of its own; a massless link fixed to another is a frame on that one's carrier.
// The joints whose child is a body are attached to the carrier of their parent.
void ModelWriter::classifyLinks() {
  const size_t n = robot_.links.size();
  carrier_.assign(n, robot_.root);
  inCarrier_.assign(n, Pose{});
  attached_.assign(n, {});
  std::vector<int> pending{robot_.root};
  while (!pending.empty()) {
    const int l = pending.back();
    pending.pop_back();
    for (int j : link(l).childJoints) {
      const Joint& jt = joint(j);
      const int child = jt.child;
      const bool onGround = carrier_[static_cast<size_t>(l)] == robot_.root;
      const Pose viaParent = compose(inCarrier_[static_cast<size_t>(l)], jt.origin);
      if (jt.type == JointType::Fixed && (onGround || link(child).inertial.mass <= 0.0)) {
        // Fixed to the ground, or a massless frame: rides on the parent's carrier.
        carrier_[static_cast<size_t>(child)] = carrier_[static_cast<size_t>(l)];
        inCarrier_[static_cast<size_t>(child)] = viaParent;
      } else if (link(child).inertial.mass <= 0.0) {
        throw InputError(robot_.file + ":" + std::to_string(link(child).line) + ": <link name=\"" +
                         link(child).name + "\">: no mass, but " + typeName(jt.type) + " joint '" +
                         jt.name +
                         "' moves it: a moving link needs a mass and a positive-definite inertia");
      } else {
        carrier_[static_cast<size_t>(child)] = child;
        attached_[static_cast<size_t>(carrier_[static_cast<size_t>(l)])].push_back(j);
      }
      pending.push_back(child);
    }
  }
  if (attached_[static_cast<size_t>(robot_.root)].empty())
    throw InputError(robot_.file + ": robot '" + robot_.name +
                     "': no link moves (nothing but fixed joints, or no joints)");
}

// Diagram positions: carriers by depth from left to right, each branch a row of its own; a
// carrier sits at the row of its first branch. Returns the carrier's row [diagram units].
double ModelWriter::layOut(int carrier, int depth) {
  double row = nextRow_;
  const auto& joints = attached_[static_cast<size_t>(carrier)];
  for (size_t k = 0; k < joints.size(); ++k) {
    const double childRow = layOut(joint(joints[k]).child, depth + 1);
    if (k == 0) row = childRow;
  }
  if (joints.empty()) nextRow_ += kRow;
  place_[static_cast<size_t>(carrier)] = model::Point{kColumn * depth, row};
  return row;
}

// The ground: one fixed base per joint it carries (each holds its joint's parent side still).
void ModelWriter::addBase() {
  const int root = robot_.root;
  const auto& joints = attached_[static_cast<size_t>(root)];
  for (size_t k = 0; k < joints.size(); ++k) {
    const model::Point at = place_[static_cast<size_t>(joint(joints[k]).child)];
    model::Element& e =
        add(uniqueId(link(root).name), model::ElementKind::Component, model::Point{0.0, at.y});
    e.properties["ref"] = kFixedBase;
    pieces_[static_cast<size_t>(root)].push_back(e.id);
  }
}

// A link's body: rigid-body instances with the link's axes as body axes (origin at its centre
// of mass), point a at the link's origin (where its parent joint attaches), point b at the
// k-th joint it carries; several pieces share mass and inertia equally and are welded by two
// 1-junctions on the parent joint's side (common velocity of point a, common angular velocity).
void ModelWriter::addBody(int l) {
  const Inertial& in = link(l).inertial;
  const auto& joints = attached_[static_cast<size_t>(l)];
  const size_t count = std::max<size_t>(1, joints.size());
  const Pose& pose = world_[static_cast<size_t>(l)];
  const Eigen::Vector4d q = quaternionOf(pose.R);
  const model::Point at = place_[static_cast<size_t>(l)];
  for (size_t k = 0; k < count; ++k) {
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    double y = at.y;
    if (k < joints.size()) {
      const Joint& jt = joint(joints[k]);
      b = compose(inCarrier_[static_cast<size_t>(jt.parent)], jt.origin).p - in.com;
      y = place_[static_cast<size_t>(jt.child)].y;
    }
    model::Element& e =
        add(uniqueId(link(l).name), model::ElementKind::Component, model::Point{at.x, y});
    e.properties["ref"] = kRigidBody;
    e.overrides["m"] = in.mass / static_cast<double>(count);
    e.overrides["J"] = matrixValue(in.inertia / static_cast<double>(count));
    e.overrides["g"] = model::Value::array({"g_x", "g_y", "g_z"});
    e.overrides["ra"] = vectorValue(-in.com);
    e.overrides["rb"] = vectorValue(b);
    e.overrides["r_init"] = vectorValue(pose.p + pose.R * in.com);
    e.overrides["q_init"] = model::Value::array({q[0], q[1], q[2], q[3]});
    // The start momenta of the start velocities: m v_C (world), J w (body axes).
    const Twist& v = twist_[static_cast<size_t>(l)];
    const Eigen::Vector3d arm = pose.R * in.com;
    const double share = 1.0 / static_cast<double>(count);
    e.overrides["p_init"] = vectorValue(share * in.mass * (v.linear + v.angular.cross(arm)));
    e.overrides["h_init"] = vectorValue(share * in.inertia * pose.R.transpose() * v.angular);
    pieces_[static_cast<size_t>(l)].push_back(e.id);
  }
  // A leaf's point b and rotational port b carry nothing.
  if (joints.empty()) {
    const std::string body = pieces_[static_cast<size_t>(l)][0];
    const std::string force = uniqueId(link(l).name + "_end_force");
    add(force, model::ElementKind::Component, model::Point{at.x + 200.0, at.y}).properties["ref"] =
        kFreeEnd;
    const std::string torque = uniqueId(link(l).name + "_end_torque");
    add(torque, model::ElementKind::Component, model::Point{at.x + 200.0, at.y + 80.0})
        .properties["ref"] = kFreeEnd;
    bond(end(force, "p"), end(body, "b"));
    bond(end(torque, "p"), end(body, "rb"));
  }
}

// A joint to a body: a revolute or prismatic joint component between the parent's carrier
// piece and the child's body, its axis in the carrier's body axes, driven (moving joints) or
// locked by a zero rate (fixed joints).
void ModelWriter::addJoint(int j) {
  const Joint& jt = joint(j);
  const int parentCarrier = carrier_[static_cast<size_t>(jt.parent)];
  const auto& siblings = attached_[static_cast<size_t>(parentCarrier)];
  const size_t k =
      static_cast<size_t>(std::find(siblings.begin(), siblings.end(), j) - siblings.begin());
  const std::string parentPiece = pieces_[static_cast<size_t>(parentCarrier)][k];
  const bool onGround = parentCarrier == robot_.root;
  const model::Point at = place_[static_cast<size_t>(jt.child)];
  const model::Point jointAt{at.x - kColumn / 2, at.y};

  model::Element& e = add(uniqueId(jt.name), model::ElementKind::Component, jointAt);
  jointId_[static_cast<size_t>(j)] = e.id;
  e.properties["ref"] = jt.type == JointType::Prismatic ? kPrismatic : kRevolute;
  const Eigen::Matrix3d toCarrier = inCarrier_[static_cast<size_t>(jt.parent)].R * jt.origin.R;
  e.overrides["axis"] = vectorValue(isMoving(jt.type) ? Eigen::Vector3d(toCarrier * jt.axis)
                                                      : Eigen::Vector3d::UnitZ());
  e.overrides["q_init"] = isMoving(jt.type) ? motions_[static_cast<size_t>(j)].start : 0.0;
  const std::string id = e.id;

  // Parent side: the carrier piece's point b and rotational port b (the base's p and r).
  bond(end(id, "pa"), end(parentPiece, onGround ? "p" : "b"));
  bond(end(id, "ra"), end(parentPiece, onGround ? "r" : "rb"));
  for (const char* r : kOrientation)
    signal(end(parentPiece, r), end(id, r));

  // Child side: its body's point a and rotational port a, through junctions for pieces.
  const auto& childPieces = pieces_[static_cast<size_t>(jt.child)];
  if (childPieces.size() == 1) {
    bond(end(id, "pb"), end(childPieces[0], "a"));
    bond(end(id, "rb"), end(childPieces[0], "ra"));
  } else {
    const std::string pa = uniqueId(link(jt.child).name + "_weld_a");
    add(pa, model::ElementKind::OneJunction, model::Point{jointAt.x + 120.0, at.y - 60.0}).dim = 3;
    const std::string ra = uniqueId(link(jt.child).name + "_weld_ra");
    add(ra, model::ElementKind::OneJunction, model::Point{jointAt.x + 120.0, at.y + 60.0}).dim = 3;
    bond(end(id, "pb"), end(pa));
    bond(end(id, "rb"), end(ra));
    for (const auto& piece : childPieces) {
      bond(end(pa), end(piece, "a"));
      bond(end(ra), end(piece, "ra"));
    }
  }

  // The drive: the joint rate (velocity), an effort (effort), or zero rate (fixed).
  const std::string source = uniqueId(jt.name + (isMoving(jt.type) ? "_drive" : "_lock"));
  driveId_[static_cast<size_t>(j)] = source;
  const model::Point sourceAt{jointAt.x, jointAt.y + 150.0};
  if (!isMoving(jt.type)) {
    add(source, model::ElementKind::Sf, sourceAt).properties["f"] = 0.0;
  } else if (settings_.drive == Drive::Velocity) {
    add(source, model::ElementKind::Sf, sourceAt).properties["f"] =
        motions_[static_cast<size_t>(j)].rate;
  } else {
    add(source, model::ElementKind::Se, sourceAt).properties["e"] = 0.0;
  }
  bond(end(source), end(id, "drive"));
}

// J and J_effort for every moving joint; tip_x, tip_y, tip_z of the tip link's origin.
void ModelWriter::addOutputs() {
  std::map<std::string, std::string> jointOf;  // output name -> its joint
  for (size_t j = 0; j < robot_.joints.size(); ++j) {
    const Joint& jt = robot_.joints[j];
    if (!isMoving(jt.type)) continue;
    const bool linear = jt.type == JointType::Prismatic;
    const std::string name = identifierOf(jt.name);
    // Two joints whose names differ only in characters an identifier cannot hold.
    if (!jointOf.emplace(name, jt.name).second)
      throw InputError(robot_.file + ":" + std::to_string(jt.line) + ": <joint name=\"" + jt.name +
                       "\">: its output name '" + name + "' is joint '" + jointOf[name] +
                       "''s too; rename one");
    c_.outputs.push_back({name, jointId_[j] + ".value", linear ? "m" : "rad"});
    c_.outputs.push_back({name + "_effort", driveId_[j] + ".e", linear ? "N" : "N*m"});
  }
  if (settings_.tipLink.empty()) return;
  const int tip = robot_.linkIndex(settings_.tipLink);
  if (tip < 0) throw InputError("--tip " + settings_.tipLink + ": the robot has no such link");
  const int carrier = carrier_[static_cast<size_t>(tip)];
  const Eigen::Vector3d d = inCarrier_[static_cast<size_t>(tip)].p;
  const char* names[] = {"tip_x", "tip_y", "tip_z"};
  for (int i = 0; i < 3; ++i) {
    // On the ground a constant; on a body x_a + R d, point a being its link's origin.
    expr::ExprPtr value = expr::constant(d[i]);
    if (carrier != robot_.root) {
      const std::string body = pieces_[static_cast<size_t>(carrier)][0];
      value = expr::symbol(body + ".xa" + std::to_string(i + 1));
      for (int k = 0; k < 3; ++k)
        if (d[k] != 0.0)
          value = expr::add(value, expr::mul(expr::symbol(body + "." + kOrientation[3 * i + k]),
                                             expr::constant(d[k])));
    }
    c_.outputs.push_back({names[i], expr::toString(value), "m"});
  }
}

// The ipc block that sends the visual script's joints to ergon-visual (ergon run --visual) and
// asks for every tip of the script (tipReturns).
void ModelWriter::addVisual(const VisualCoupling& visual) {
  if (visual.script.empty() || visual.joints.empty()) return;
  model::Element& e =
      add(uniqueId("visual"), model::ElementKind::Ipc, model::Point{kColumn * 2, nextRow_ + kRow});
  e.properties["script"] = visual.script;
  e.properties["returns"] = tipReturns(visual);
  const std::string id = e.id;
  for (int j : visual.joints) {
    const std::string name = identifierOf(joint(j).name);
    c_.elements.back().inputs.push_back(name);
    signal(end(jointId_[static_cast<size_t>(j)], "value"), end(id, name));
  }
}

model::Component ModelWriter::write(const VisualCoupling& visual) {
  c_.name = robot_.name;
  c_.description = "The robot '" + robot_.name + "' imported from " + robot_.file +
                   " (ergon import-urdf; docs/urdf.md): " +
                   (settings_.drive == Drive::Velocity
                        ? "each moving joint driven along its motion by a flow source of its rate"
                        : "each moving joint driven by an effort source") +
                   "; outputs the joint positions and the efforts the drives supply.";
  // Gravity and the joints' limits (documentation: the model does not enforce them).
  const char* axes[] = {"g_x", "g_y", "g_z"};
  for (int i = 0; i < 3; ++i)
    c_.parameters.push_back({axes[i], settings_.gravity[i], "m/s^2", "gravity, world frame"});
  for (const Joint& jt : robot_.joints) {
    const char* unit = jt.type == JointType::Prismatic ? "m" : "rad";
    if (jt.limits.lower)
      c_.parameters.push_back({identifierOf(jt.name) + "_lower", *jt.limits.lower, unit,
                               "lower limit of joint " + jt.name + " (URDF; not enforced)"});
    if (jt.limits.upper)
      c_.parameters.push_back({identifierOf(jt.name) + "_upper", *jt.limits.upper, unit,
                               "upper limit of joint " + jt.name + " (URDF; not enforced)"});
  }

  // The start pose: every joint at its motion's value at t = 0, moving at its rate then when
  // the drives prescribe velocities (effort drives start at rest).
  std::vector<double> q0(robot_.joints.size(), 0.0), qd0(robot_.joints.size(), 0.0);
  for (size_t j = 0; j < q0.size(); ++j) {
    q0[j] = motions_[j].start;
    if (settings_.drive == Drive::Velocity) qd0[j] = motions_[j].startRate;
  }
  world_ = linkPoses(robot_, q0);
  twist_ = linkTwists(robot_, world_, qd0);
  classifyLinks();
  place_.assign(robot_.links.size(), model::Point{});
  pieces_.assign(robot_.links.size(), {});
  jointId_.assign(robot_.joints.size(), "");
  driveId_.assign(robot_.joints.size(), "");
  layOut(robot_.root, 0);

  // Instances: the base, the bodies in tree order with the joints that carry them.
  addBase();
  std::vector<int> order;
  std::vector<int> pending{robot_.root};
  while (!pending.empty()) {
    const int carrier = pending.back();
    pending.pop_back();
    const auto& joints = attached_[static_cast<size_t>(carrier)];
    for (auto it = joints.rbegin(); it != joints.rend(); ++it)
      pending.push_back(joint(*it).child);
    if (carrier != robot_.root) order.push_back(carrier);
  }
  for (int l : order)
    addBody(l);
  for (int l : order)
    addJoint(link(l).parentJoint);
  addOutputs();
  addVisual(visual);
  c_.run.tEnd = settings_.tEnd;
  c_.run.step = 0.01;
  c_.run.rtol = 1e-10;
  c_.run.atol = 1e-11;
  c_.run.present = true;
  return std::move(c_);
}

}  // namespace

model::Component makeEarlierModel(const Robot& robot, const ImportSettings& settings,
                                  const std::vector<JointMotion>& motions,
                                  const VisualCoupling& visual) {
  ERGON_ASSERT(motions.size() == robot.joints.size());
  return ModelWriter(robot, settings, motions).write(visual);
}

}  // namespace ergon::urdf
