#include "ergon/scene/pose.h"

#include <cmath>
#include <cstddef>
#include <string>

#include "ergon/base/error.h"
#include "ergon/scene/joint_values.h"

namespace ergon::scene {

Eigen::Isometry3d jointMotion(const Joint& joint, double q) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  if (joint.type == JointType::kPrismatic) {
    // Translation by q [m] along the axis.
    motion.translation() = q * joint.axis;
  } else {
    // Rotation by q [rad] about the axis through the point: x' = R (x - p) + p.
    const Eigen::Matrix3d r = Eigen::AngleAxisd(q, joint.axis).toRotationMatrix();
    motion.linear() = r;
    motion.translation() = joint.point - r * joint.point;
  }
  return motion;
}

Eigen::Isometry3d jointMotion(const Joint& joint, const double* values) {
  if (joint.type == JointType::kRevolute || joint.type == JointType::kPrismatic)
    return jointMotion(joint, values[0]);
  // The quaternion (w, x, y, z): the last four values, normalised.
  const double* q = joint.type == JointType::kFree ? values + 3 : values;
  Eigen::Quaterniond turn(q[0], q[1], q[2], q[3]);
  const double length = turn.norm();
  if (!(length >= 1e-12))
    throw InputError("joint " + std::to_string(joint.index) + " (" + joint.name +
                     "): the quaternion (" + std::to_string(q[0]) + ", " + std::to_string(q[1]) +
                     ", " + std::to_string(q[2]) + ", " + std::to_string(q[3]) +
                     ") is no rotation (its length is below 1e-12)");
  turn.coeffs() /= length;
  // Turned about the point in frame a's axes F, then moved by F r (a free joint).
  const Eigen::Matrix3d r = joint.frame * turn.toRotationMatrix() * joint.frame.transpose();
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.linear() = r;
  motion.translation() = joint.point - r * joint.point;
  if (joint.type == JointType::kFree)
    motion.translation() += joint.frame * Eigen::Vector3d(values[0], values[1], values[2]);
  return motion;
}

Pose poseAt(const Scene& scene, const std::vector<double>& jointValues) {
  // Each joint's count of finite values (one for revolute and prismatic joints).
  const std::size_t n = scene.joints.size();
  const std::size_t count = static_cast<std::size_t>(valueCount(scene));
  if (jointValues.size() != count)
    throw InputError(scene.source + ": " + std::to_string(jointValues.size()) +
                     " joint values given for a robot with " + std::to_string(n) + " joints" +
                     (count == n ? "" : " (" + std::to_string(count) + " values)"));
  std::vector<std::size_t> first(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    first[i + 1] = first[i] + static_cast<std::size_t>(valueCount(scene.joints[i].type));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = first[i]; k < first[i + 1]; ++k)
      if (!std::isfinite(jointValues[k]))
        throw InputError(
            scene.source + ": the value " +
            (first[i + 1] - first[i] > 1 ? std::to_string(k - first[i] + 1) + " " : std::string()) +
            "of joint " + std::to_string(i + 1) + " (" + scene.joints[i].name +
            ") is not a finite number");

  // Product of exponentials down the tree (each joint after the link it hangs on, which the
  // script numbers before it), and the joints outside their limits.
  Pose pose;
  pose.linkInBase.reserve(n + 1);
  pose.linkInBase.push_back(Eigen::Isometry3d::Identity());
  for (std::size_t i = 0; i < n; ++i) {
    const Joint& joint = scene.joints[i];
    const double* values = jointValues.data() + first[i];
    const int parent = joint.parent == kPreviousLink ? static_cast<int>(i) : joint.parent;
    if (parent < 0 || static_cast<std::size_t>(parent) > i)
      throw InputError(scene.source + ": joint " + std::to_string(i + 1) + " (" + joint.name +
                       ") hangs on link " + std::to_string(parent) +
                       ", which is not the base or a joint before it");
    Eigen::Isometry3d motion;
    try {
      motion = jointMotion(joint, values);
    } catch (const InputError& e) {
      throw InputError(scene.source + ": " + e.what());
    }
    pose.linkInBase.push_back(pose.linkInBase[static_cast<std::size_t>(parent)] * motion);
    // Only revolute and prismatic joints have limits.
    if (first[i + 1] - first[i] != 1) continue;
    const double q = values[0];
    if (q < joint.lower - kLimitTolerance || q > joint.upper + kLimitTolerance)
      pose.outsideLimits.push_back({joint.index, joint.name, q, joint.lower, joint.upper});
  }

  // The same transforms seen from the scene frame.
  pose.linkInScene.reserve(n + 1);
  for (const Eigen::Isometry3d& t : pose.linkInBase)
    pose.linkInScene.push_back(scene.baseInScene * t);

  // Parts ride on their links; the tip on its link.
  pose.partInBase.reserve(scene.parts.size());
  pose.partInScene.reserve(scene.parts.size());
  for (const Part& part : scene.parts) {
    if (part.link < 0 || static_cast<std::size_t>(part.link) > n)
      throw InputError(part.where + ": part " + part.name + ": link " + std::to_string(part.link) +
                       " does not exist");
    const Eigen::Isometry3d inBase =
        pose.linkInBase[static_cast<std::size_t>(part.link)] * part.placement;
    pose.partInBase.push_back(inBase);
    pose.partInScene.push_back(scene.baseInScene * inBase);
  }
  if (scene.tipLink < 0 || static_cast<std::size_t>(scene.tipLink) > n)
    throw InputError(scene.source + ": tip: link " + std::to_string(scene.tipLink) +
                     " does not exist");
  pose.tipInBase = pose.linkInBase[static_cast<std::size_t>(scene.tipLink)] * scene.tip;
  pose.tipInScene = scene.baseInScene * pose.tipInBase;
  for (const Tip& tip : scene.moreTips) {
    if (tip.link < 0 || static_cast<std::size_t>(tip.link) > n)
      throw InputError(scene.source + ": tip " + tip.name + ": link " + std::to_string(tip.link) +
                       " does not exist");
    pose.moreTipsInBase.push_back(pose.linkInBase[static_cast<std::size_t>(tip.link)] * tip.point);
    pose.moreTipsInScene.push_back(scene.baseInScene * pose.moreTipsInBase.back());
  }
  return pose;
}

}  // namespace ergon::scene
