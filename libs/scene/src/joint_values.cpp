#include "ergon/scene/joint_values.h"

#include <cstddef>

namespace ergon::scene {

int valueCount(JointType type) {
  return static_cast<int>(valueSuffixes(type).size());
}

int valueCount(const Scene& scene) {
  return firstValue(scene, scene.jointCount());
}

int firstValue(const Scene& scene, int joint) {
  // The counts of the joints before it.
  int first = 0;
  for (int j = 0; j < joint && j < scene.jointCount(); ++j)
    first += valueCount(scene.joints[static_cast<std::size_t>(j)].type);
  return first;
}

const std::vector<std::string>& valueSuffixes(JointType type) {
  static const std::vector<std::string> scalar = {""};
  static const std::vector<std::string> ball = {"_qw", "_qx", "_qy", "_qz"};
  static const std::vector<std::string> free = {"_x", "_y", "_z", "_qw", "_qx", "_qy", "_qz"};
  switch (type) {
    case JointType::kBall:
      return ball;
    case JointType::kFree:
      return free;
    case JointType::kRevolute:
    case JointType::kPrismatic:
      break;
  }
  return scalar;
}

std::vector<std::string> valueNames(const Scene& scene) {
  std::vector<std::string> names;
  for (const Joint& joint : scene.joints)
    for (const std::string& suffix : valueSuffixes(joint.type))
      names.push_back(joint.name + suffix);
  return names;
}

std::vector<double> homeValues(const Scene& scene) {
  // Zeros, with the quaternion's w = 1: the last four values of a ball or free joint.
  std::vector<double> values;
  for (const Joint& joint : scene.joints) {
    const int n = valueCount(joint.type);
    values.resize(values.size() + static_cast<std::size_t>(n), 0.0);
    if (joint.type == JointType::kBall || joint.type == JointType::kFree)
      values[values.size() - 4] = 1.0;
  }
  return values;
}

}  // namespace ergon::scene
