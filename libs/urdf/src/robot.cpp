#include "ergon/urdf/robot.h"

#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "ergon/base/error.h"

namespace ergon::urdf {

Pose compose(const Pose& a, const Pose& b) {
  Pose out;
  out.R = a.R * b.R;
  out.p = a.R * b.p + a.p;
  return out;
}

Eigen::Matrix3d rpyRotation(const Eigen::Vector3d& rpy) {
  Eigen::Matrix3d R = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                       Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                          .toRotationMatrix();
  // Entries within rounding of 0 or +-1 are those values: a quarter turn written as
  // 1.5707963267948966 means one, and the 2.2e-16 its cosine leaves would otherwise be a
  // coefficient in the model's equations that the reduction may solve for (dividing by it).
  constexpr double kRounding = 4.0 * std::numeric_limits<double>::epsilon();
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      double& x = R(i, k);
      if (std::fabs(x) <= kRounding) x = 0.0;
      if (std::fabs(std::fabs(x) - 1.0) <= kRounding) x = std::copysign(1.0, x);
    }
  return R;
}

Eigen::Vector4d quaternionOf(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return {q.w(), q.x(), q.y(), q.z()};
}

bool isMoving(JointType type) {
  return type != JointType::Fixed;
}

const char* typeName(JointType type) {
  switch (type) {
    case JointType::Revolute:
      return "revolute";
    case JointType::Continuous:
      return "continuous";
    case JointType::Prismatic:
      return "prismatic";
    case JointType::Fixed:
      return "fixed";
    case JointType::Spherical:
      return "spherical";
    case JointType::Free:
      return "free";
  }
  return "fixed";
}

int Robot::linkIndex(const std::string& linkName) const {
  for (size_t i = 0; i < links.size(); ++i)
    if (links[i].name == linkName) return static_cast<int>(i);
  return -1;
}

int Robot::jointIndex(const std::string& jointName) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == jointName) return static_cast<int>(i);
  return -1;
}

std::vector<int> Robot::pathTo(int link) const {
  std::vector<int> path;
  // Up the parents to the root, then reversed.
  for (int l = link; links.at(static_cast<size_t>(l)).parentJoint >= 0;) {
    const int j = links[static_cast<size_t>(l)].parentJoint;
    path.insert(path.begin(), j);
    l = joints[static_cast<size_t>(j)].parent;
  }
  return path;
}

Pose jointMotion(const Joint& joint, double q) {
  Pose motion;
  if (joint.type == JointType::Revolute || joint.type == JointType::Continuous)
    motion.R = Eigen::AngleAxisd(q, joint.axis).toRotationMatrix();
  else if (joint.type == JointType::Prismatic)
    motion.p = joint.axis * q;
  return motion;
}

std::vector<Pose> linkPoses(const Robot& robot, const std::vector<double>& q) {
  ERGON_ASSERT(q.size() == robot.joints.size());
  std::vector<Pose> poses(robot.links.size());
  // From the root outwards: each child's frame is its parent's, the joint's origin and motion.
  std::vector<int> pending{robot.root};
  while (!pending.empty()) {
    const int l = pending.back();
    pending.pop_back();
    for (int j : robot.links[static_cast<size_t>(l)].childJoints) {
      const Joint& joint = robot.joints[static_cast<size_t>(j)];
      poses[static_cast<size_t>(joint.child)] =
          compose(compose(poses[static_cast<size_t>(l)], joint.origin),
                  jointMotion(joint, q[static_cast<size_t>(j)]));
      pending.push_back(joint.child);
    }
  }
  return poses;
}

std::vector<Twist> linkTwists(const Robot& robot, const std::vector<Pose>& poses,
                              const std::vector<double>& qd) {
  ERGON_ASSERT(qd.size() == robot.joints.size());
  std::vector<Twist> twists(robot.links.size());
  // From the root outwards: the parent's twist carried to the child's origin, plus the joint's.
  std::vector<int> pending{robot.root};
  while (!pending.empty()) {
    const int l = pending.back();
    pending.pop_back();
    const Twist& parent = twists[static_cast<size_t>(l)];
    for (int j : robot.links[static_cast<size_t>(l)].childJoints) {
      const Joint& joint = robot.joints[static_cast<size_t>(j)];
      const size_t c = static_cast<size_t>(joint.child);
      const Eigen::Vector3d offset = poses[c].p - poses[static_cast<size_t>(l)].p;
      // The axis in the world: the joint frame's, which the motion leaves it in.
      const Eigen::Vector3d axis = poses[c].R * joint.axis;
      Twist& child = twists[c];
      child.angular = parent.angular;
      child.linear = parent.linear + parent.angular.cross(offset);
      if (joint.type == JointType::Revolute || joint.type == JointType::Continuous)
        child.angular += axis * qd[static_cast<size_t>(j)];
      else if (joint.type == JointType::Prismatic)
        child.linear += axis * qd[static_cast<size_t>(j)];
      pending.push_back(joint.child);
    }
  }
  return twists;
}

}  // namespace ergon::urdf
