#include "ergon/scene/pose.h"

#include <cmath>
#include <cstddef>
#include <string>

#include "ergon/base/error.h"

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

Pose poseAt(const Scene& scene, const std::vector<double>& jointValues) {
  // One finite value per joint.
  const std::size_t n = scene.joints.size();
  if (jointValues.size() != n)
    throw InputError(scene.source + ": " + std::to_string(jointValues.size()) +
                     " joint values given for a robot with " + std::to_string(n) + " joints");
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(jointValues[i]))
      throw InputError(scene.source + ": the value of joint " + std::to_string(i + 1) + " (" +
                       scene.joints[i].name + ") is not a finite number");

  // Product of exponentials down the tree (each joint after the link it hangs on, which the
  // script numbers before it), and the joints outside their limits.
  Pose pose;
  pose.linkInBase.reserve(n + 1);
  pose.linkInBase.push_back(Eigen::Isometry3d::Identity());
  for (std::size_t i = 0; i < n; ++i) {
    const Joint& joint = scene.joints[i];
    const double q = jointValues[i];
    const int parent = joint.parent == kPreviousLink ? static_cast<int>(i) : joint.parent;
    if (parent < 0 || static_cast<std::size_t>(parent) > i)
      throw InputError(scene.source + ": joint " + std::to_string(i + 1) + " (" + joint.name +
                       ") hangs on link " + std::to_string(parent) +
                       ", which is not the base or a joint before it");
    pose.linkInBase.push_back(pose.linkInBase[static_cast<std::size_t>(parent)] *
                              jointMotion(joint, q));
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
