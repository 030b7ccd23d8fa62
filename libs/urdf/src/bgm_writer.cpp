#include "ergon/urdf/bgm_writer.h"

#include <algorithm>
#include <functional>
#include <map>
#include <set>

#include <Eigen/Geometry>

#include "ergon/base/error.h"
#include "ergon/urdf/names.h"

namespace ergon::urdf {

namespace {

constexpr const char* kWorld = "library:mechanics3d/world.bgm";
constexpr const char* kBody = "library:mechanics3d/body.bgm";
constexpr const char* kRevolute = "library:mechanics3d/revolute.bgm";
constexpr const char* kPrismatic = "library:mechanics3d/prismatic.bgm";
constexpr const char* kFixed = "library:mechanics3d/fixed.bgm";
constexpr const char* kBranch = "library:mechanics3d/branch.bgm";
constexpr int kBranchOutputs = 3;  // b1, b2, b3 of branch.bgm
constexpr double kStep = 200.0;    // [diagram units] between instances along a chain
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

bool isIdentity(const Pose& pose) {
  return pose.p.isZero(0.0) && pose.R.isIdentity(0.0);
}

// Where the writer is in the diagram: the column of the next instance and its row.
struct Place {
  double x = 0.0;
  double y = 0.0;
  model::Point next() {
    const model::Point at{x, y};
    x += kStep;
    return at;
  }
};

// Writes the model of one robot; the state of one makeModel call.
//
// Every link frame is a frame bundle that gives its pose with bonds in (power into what
// carries the link): the world's `frame` for the root, a body's `b` for a link with mass (its
// frames a and b both at the link's origin, body axes = link axes), a fixed offset's `b` for a
// link without mass on a fixed joint. A joint hangs from its parent's link frame through a
// fixed offset (its origin, unless the identity) and gives its child's link frame (the joint
// frame moved by q) to the child's body.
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
  void checkLinks() const;
  model::Element& add(const std::string& wanted, const char* ref, model::Point at);
  void connect(model::Endpoint from, model::Endpoint to) {
    c_.connections.push_back(model::Connection{std::move(from), std::move(to), {}});
  }
  void bond(model::Endpoint from, model::Endpoint to) {
    c_.bonds.push_back(model::Bond{std::move(from), std::move(to), {}});
  }
  void signal(model::Endpoint from, model::Endpoint to) {
    c_.signals.push_back(model::SignalLink{std::move(from), std::move(to), {}});
  }
  void addChildren(int l, const model::Endpoint& frame, Place at, bool onGround);
  std::vector<model::Endpoint> split(int l, const model::Endpoint& frame, size_t count, Place& at);
  void addJoint(int j, model::Endpoint from, Place at, bool onGround);
  std::string addBody(int l, model::Point at);
  void addDrive(int j, const std::string& id, model::Point at);
  int leaderOf(int j) const;
  void addMimicCouplings();
  void addOutputs();
  void addVisual(const VisualCoupling& visual);

  const Robot& robot_;
  const ImportSettings& settings_;
  const std::vector<JointMotion>& motions_;
  model::Component c_;
  std::set<std::string> ids_;
  std::vector<Pose> world_;               // per link: its frame in the world at the start
  std::vector<Twist> twist_;              // per link: its twist at the start pose
  std::vector<model::Endpoint> frame_;    // per link: the bundle that gives its frame
  std::vector<std::string> jointId_;      // per moving joint
  std::vector<std::string> effortOf_;     // per moving joint: its J_effort expression
  std::vector<double> q0_;                // per joint: its start value [rad or m]
  std::vector<model::Point> drivePlace_;  // per moving joint: where its drive is drawn
  double nextRow_ = 0.0;                  // the first row no branch uses yet
};

// An element id not taken yet: `wanted`, else wanted_2, wanted_3, ...
std::string ModelWriter::uniqueId(const std::string& wanted) {
  std::string id = identifierOf(wanted);
  for (int k = 2; ids_.count(id) != 0; ++k)
    id = identifierOf(wanted) + "_" + std::to_string(k);
  ids_.insert(id);
  return id;
}

// An instance of a library component.
model::Element& ModelWriter::add(const std::string& wanted, const char* ref, model::Point at) {
  model::Element e;
  e.id = uniqueId(wanted);
  e.kind = model::ElementKind::Component;
  e.position = at;
  e.properties["ref"] = ref;
  c_.elements.push_back(std::move(e));
  return c_.elements.back();
}

// A joint's child is a body (a joint gives its frame to a body's frame a), so a moving joint
// needs a child with mass; and something must move.
void ModelWriter::checkLinks() const {
  bool moves = false;
  for (const Joint& jt : robot_.joints) {
    if (!isMoving(jt.type)) continue;
    moves = true;
    const Link& child = link(jt.child);
    if (child.inertial.mass <= 0.0)
      throw InputError(robot_.file + ":" + std::to_string(child.line) + ": <link name=\"" +
                       child.name + "\">: no mass, but " + typeName(jt.type) + " joint '" +
                       jt.name +
                       "' moves it: a moving link needs a mass and a positive-definite inertia");
  }
  if (!moves)
    throw InputError(robot_.file + ": robot '" + robot_.name +
                     "': no link moves (nothing but fixed joints, or no joints)");
}

// The frames that link l's child joints hang from: its own frame for one child, else the
// outputs of branch instances (b1, b2, b3; the last output of a full branch carries the next
// branch).
std::vector<model::Endpoint> ModelWriter::split(int l, const model::Endpoint& frame, size_t count,
                                                Place& at) {
  std::vector<model::Endpoint> out;
  model::Endpoint from = frame;
  while (out.size() + 1 < count) {
    const std::string id = add(link(l).name + "_branch", kBranch, at.next()).id;
    connect(from, end(id, "a"));
    const size_t left = count - out.size();
    const int used = left > kBranchOutputs ? kBranchOutputs - 1 : static_cast<int>(left);
    for (int k = 1; k <= used; ++k)
      out.push_back(end(id, "b" + std::to_string(k)));
    if (left > kBranchOutputs) {
      from = end(id, "b" + std::to_string(kBranchOutputs));
    } else {
      return out;
    }
  }
  out.push_back(from);
  return out;
}

// The subtree below link l, whose frame `frame` gives: each child joint with its child, the
// first on l's row, the others on rows of their own. `onGround`: l does not move (the root and
// the links fixed to it).
void ModelWriter::addChildren(int l, const model::Endpoint& frame, Place at, bool onGround) {
  frame_[static_cast<size_t>(l)] = frame;
  const auto& joints = link(l).childJoints;
  if (joints.empty()) {
    nextRow_ = std::max(nextRow_, at.y + kRow);
    return;
  }
  const std::vector<model::Endpoint> from = split(l, frame, joints.size(), at);
  for (size_t k = 0; k < joints.size(); ++k) {
    Place child = at;
    if (k > 0) child.y = nextRow_;
    addJoint(joints[k], from[k], child, onGround);
  }
}

// Joint j hanging from `from`, its parent's frame: the fixed offset of its origin (a fixed
// joint's offset is the joint itself), then for a moving joint the revolute or prismatic
// joint (axis as in URDF, in the joint frame) with its drive and the child's body; for a fixed
// joint to a link with mass off the ground, a revolute joint locked by a zero rate (the offset
// cannot give a pose to a body: both give the pose with bonds in); a link without mass, or one
// fixed to the ground, is the offset's frame b.
void ModelWriter::addJoint(int j, model::Endpoint from, Place at, bool onGround) {
  const Joint& jt = joint(j);
  const Link& child = link(jt.child);
  if (!isMoving(jt.type) || !isIdentity(jt.origin)) {
    model::Element& e = add(isMoving(jt.type) ? jt.name + "_origin" : jt.name, kFixed, at.next());
    e.overrides["r"] = vectorValue(jt.origin.p);
    e.overrides["R0"] = matrixValue(jt.origin.R);
    connect(from, end(e.id, "a"));
    from = end(e.id, "b");
  }
  if (!isMoving(jt.type) && (onGround || child.inertial.mass <= 0.0)) {
    addChildren(jt.child, from, at, onGround);
    return;
  }

  const char* ref = jt.type == JointType::Prismatic ? kPrismatic : kRevolute;
  const model::Point jointAt = at.next();
  model::Element& e = add(isMoving(jt.type) ? jt.name : jt.name + "_weld", ref, jointAt);
  e.overrides["axis"] = vectorValue(isMoving(jt.type) ? jt.axis : Eigen::Vector3d::UnitZ());
  e.overrides["q_init"] = isMoving(jt.type) ? q0_[static_cast<size_t>(j)] : 0.0;
  const std::string id = e.id;
  connect(from, end(id, "a"));
  addDrive(j, id, model::Point{jointAt.x, jointAt.y + 150.0});
  const std::string body = addBody(jt.child, at.next());
  connect(end(id, "b"), end(body, "a"));
  addChildren(jt.child, end(body, "b"), at, false);
}

// The source at joint j's drive port: the joint rate (velocity), an effort (effort), or zero
// rate (a locked fixed joint). In effort mode a <mimic> joint has none: addMimicCouplings
// bonds it to its joint's source.
void ModelWriter::addDrive(int j, const std::string& id, model::Point at) {
  const Joint& jt = joint(j);
  if (isMoving(jt.type) && settings_.drive == Drive::Effort && jt.mimic) {
    jointId_[static_cast<size_t>(j)] = id;
    drivePlace_[static_cast<size_t>(j)] = at;
    return;
  }
  const std::string source = uniqueId(jt.name + (isMoving(jt.type) ? "_drive" : "_lock"));
  model::Element e;
  e.id = source;
  e.position = at;
  if (!isMoving(jt.type)) {
    e.kind = model::ElementKind::Sf;
    e.properties["f"] = 0.0;
  } else if (settings_.drive == Drive::Velocity) {
    e.kind = model::ElementKind::Sf;
    e.properties["f"] = motions_[static_cast<size_t>(j)].rate;
  } else {
    e.kind = model::ElementKind::Se;
    e.properties["e"] = 0.0;
  }
  c_.elements.push_back(std::move(e));
  bond(end(source), end(id, "drive"));
  if (isMoving(jt.type)) {
    jointId_[static_cast<size_t>(j)] = id;
    effortOf_[static_cast<size_t>(j)] = source + ".e";
    drivePlace_[static_cast<size_t>(j)] = at;
  }
}

// The joint a <mimic> joint j follows (URDF: a moving joint other than j), -1 for none. A
// chain of mimics that comes back to j is refused.
int ModelWriter::leaderOf(int j) const {
  const auto& mimic = joint(j).mimic;
  if (!mimic) return -1;
  int leader = robot_.jointIndex(mimic->joint);
  for (size_t steps = 0; leader >= 0 && joint(leader).mimic; ++steps) {
    if (steps > robot_.joints.size() || leader == j)
      throw InputError(robot_.file + ":" + std::to_string(joint(j).line) + ": <joint name=\"" +
                       joint(j).name + "\">: its <mimic> joints follow each other in a cycle");
    leader = robot_.jointIndex(joint(leader).mimic->joint);
  }
  return robot_.jointIndex(mimic->joint);
}

// Effort mode: every <mimic> joint F of joint L is driven through L's drive, value(F) =
// multiplier value(L) + offset: a 1-junction `L_coupling` at L's drive port (the common rate
// q_L') and from it a TF `F_mimic` of modulus multiplier to F's drive port (q_F' = multiplier
// q_L', and the effort at the junction multiplier tau_F), so that L's effort source drives both
// (it supplies tau_L + multiplier tau_F); the offset is in the start values. F_effort is the
// TF's effort at F's drive port, tau_F.
void ModelWriter::addMimicCouplings() {
  if (settings_.drive != Drive::Effort) return;
  std::map<int, std::string> junction;  // a joint that others mimic -> the 1-junction at its drive
  for (size_t f = 0; f < robot_.joints.size(); ++f) {
    const int l = leaderOf(static_cast<int>(f));
    if (l < 0 || junction.count(l) != 0) continue;
    const size_t leader = static_cast<size_t>(l);
    model::Element e;
    e.id = uniqueId(joint(l).name + "_coupling");
    e.kind = model::ElementKind::OneJunction;
    e.position = model::Point{drivePlace_[leader].x - 75.0, drivePlace_[leader].y};
    for (model::Bond& b : c_.bonds)
      if (b.to.element == jointId_[leader] && b.to.port == "drive") b.to = end(e.id, "");
    bond(end(e.id, ""), end(jointId_[leader], "drive"));
    junction[l] = e.id;
    c_.elements.push_back(std::move(e));
  }
  for (size_t f = 0; f < robot_.joints.size(); ++f) {
    const int l = leaderOf(static_cast<int>(f));
    if (l < 0) continue;
    model::Element e;
    e.id = uniqueId(joint(static_cast<int>(f)).name + "_mimic");
    e.kind = model::ElementKind::TF;
    e.position = drivePlace_[f];
    e.properties["m"] = joint(static_cast<int>(f)).mimic->multiplier;
    bond(end(junction.at(l), ""), end(e.id, "p1"));
    auto own = junction.find(static_cast<int>(f));
    bond(end(e.id, "p2"), own != junction.end() ? end(own->second, "") : end(jointId_[f], "drive"));
    effortOf_[f] = e.id + ".e2";
    c_.elements.push_back(std::move(e));
  }
}

// Link l's body: body axes = the link's axes, frames a and b at the link's origin (ra = rb = -c
// from the centre of mass c), J the tensor in link axes; the start momenta m v_C (world) and
// J w (body axes) of the start velocities, so that the start is consistent.
std::string ModelWriter::addBody(int l, model::Point at) {
  const Inertial& in = link(l).inertial;
  const Pose& pose = world_[static_cast<size_t>(l)];
  const Twist& v = twist_[static_cast<size_t>(l)];
  model::Element& e = add(link(l).name, kBody, at);
  e.overrides["m"] = in.mass;
  e.overrides["J"] = matrixValue(in.inertia);
  e.overrides["g"] = model::Value::array({"g_x", "g_y", "g_z"});
  e.overrides["ra"] = vectorValue(-in.com);
  e.overrides["rb"] = vectorValue(-in.com);
  e.overrides["p_init"] = vectorValue(in.mass * (v.linear + v.angular.cross(pose.R * in.com)));
  e.overrides["h_init"] = vectorValue(in.inertia * pose.R.transpose() * v.angular);
  return e.id;
}

// J and J_effort for every moving joint; tip_x, tip_y, tip_z: the tip link's frame's x.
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
    c_.outputs.push_back({name, jointId_[j] + ".q", linear ? "m" : "rad"});
    c_.outputs.push_back({name + "_effort", effortOf_[j], linear ? "N" : "N*m"});
  }
  if (settings_.tipLink.empty()) return;
  const int tip = robot_.linkIndex(settings_.tipLink);
  if (tip < 0) throw InputError("--tip " + settings_.tipLink + ": the robot has no such link");
  const model::Endpoint& frame = frame_[static_cast<size_t>(tip)];
  const char* names[] = {"tip_x", "tip_y", "tip_z"};
  for (int i = 0; i < 3; ++i)
    c_.outputs.push_back(
        {names[i], frame.element + "." + frame.port + ".x[" + std::to_string(i + 1) + "]", "m"});
}

// The ipc block that sends the visual script's joints to ergon-visual (ergon run --visual) and
// asks for every tip of the script (tipReturns), and an output of each return, named as the
// RRP robot names its visual tip (px -> pxv = visual.px, right_hand_x -> right_hand_xv) [m,
// world frame]: the visual tips are columns of a run with --visual (without, they are left out
// with a note).
void ModelWriter::addVisual(const VisualCoupling& visual) {
  if (visual.script.empty() || visual.joints.empty()) return;
  model::Element e;
  e.id = uniqueId("visual");
  e.kind = model::ElementKind::Ipc;
  e.position = model::Point{2 * kStep, nextRow_};
  e.properties["script"] = visual.script;
  e.properties["returns"] = tipReturns(visual);
  for (int j : visual.joints) {
    const std::string name = identifierOf(joint(j).name);
    e.inputs.push_back(name);
    signal(end(jointId_[static_cast<size_t>(j)], "q"), end(e.id, name));
  }
  std::set<std::string> taken;
  for (const model::Output& o : c_.outputs)
    taken.insert(o.name);
  for (const auto& r : e.properties["returns"]) {
    const std::string name = r.get<std::string>() + "v";
    if (!taken.insert(name).second)
      throw InputError(robot_.file + ": the output '" + name + "' of the visual tip '" +
                       r.get<std::string>() + "' is also a joint's output; rename the joint");
    c_.outputs.push_back({name, e.id + "." + r.get<std::string>(), "m"});
  }
  c_.elements.push_back(std::move(e));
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
  checkLinks();

  // The start pose: every joint at its motion's value at t = 0, moving at its rate then when
  // the drives prescribe velocities (effort drives start at rest).
  // In effort mode a <mimic> joint starts where its joint puts it (multiplier q + offset,
  // following a chain of mimics), whatever its own motion says.
  std::vector<double> qd0(robot_.joints.size(), 0.0);
  q0_.assign(robot_.joints.size(), 0.0);
  for (size_t j = 0; j < q0_.size(); ++j) {
    q0_[j] = motions_[j].start;
    if (settings_.drive == Drive::Velocity) qd0[j] = motions_[j].startRate;
  }
  if (settings_.drive == Drive::Effort) {
    std::function<double(int)> start = [&](int j) {
      const int l = leaderOf(j);
      if (l < 0) return motions_[static_cast<size_t>(j)].start;
      return joint(j).mimic->multiplier * start(l) + joint(j).mimic->offset;
    };
    for (size_t j = 0; j < q0_.size(); ++j)
      q0_[j] = start(static_cast<int>(j));
  }
  world_ = linkPoses(robot_, q0_);
  twist_ = linkTwists(robot_, world_, qd0);
  frame_.assign(robot_.links.size(), model::Endpoint{});
  jointId_.assign(robot_.joints.size(), "");
  effortOf_.assign(robot_.joints.size(), "");
  drivePlace_.assign(robot_.joints.size(), model::Point{});

  // The world at the root link's frame, then the tree from it.
  Place at;
  const std::string base = add(link(robot_.root).name, kWorld, at.next()).id;
  addChildren(robot_.root, end(base, "frame"), at, true);
  addMimicCouplings();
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

model::Value tipReturns(const VisualCoupling& visual) {
  model::Value returns = model::Value::array({"px", "py", "pz"});
  for (size_t k = 1; k < visual.tips.size(); ++k)
    for (const char* axis : {"_x", "_y", "_z"})
      returns.push_back(visual.tips[k] + axis);
  return returns;
}

model::Component makeModel(const Robot& robot, const ImportSettings& settings,
                           const std::vector<JointMotion>& motions, const VisualCoupling& visual) {
  ERGON_ASSERT(motions.size() == robot.joints.size());
  return ModelWriter(robot, settings, motions).write(visual);
}

}  // namespace ergon::urdf
