#pragma once
// The values that pose a scene's joints, one vector for all joints in joint order: one value
// for a revolute [rad] or prismatic [m] joint, four for a ball joint (the unit quaternion
// w, x, y, z), seven for a free joint (x, y, z [m], then the quaternion). Their names (what a
// simulation sends them under, docs/protocol.md) and their home values.

#include <string>
#include <vector>

#include "ergon/scene/scene.h"

namespace ergon::scene {

/// How many values a joint of `type` takes: 1 (revolute, prismatic), 4 (ball), 7 (free).
int valueCount(JointType type);

/// The total number of values of the scene's joints (the size poseAt expects).
int valueCount(const Scene& scene);

/// The index of the first value of joint `joint` (0-based) in the scene's value vector.
int firstValue(const Scene& scene, int joint);

/// What each value of a joint of `type` adds to the joint's name: "" for revolute and
/// prismatic joints, "_qw", "_qx", "_qy", "_qz" for a ball joint, "_x", "_y", "_z", "_qw",
/// "_qx", "_qy", "_qz" for a free joint.
const std::vector<std::string>& valueSuffixes(JointType type);

/// The names of the scene's values in order: each joint's name with its suffixes ("theta1",
/// "ball_qw", ...): the names a simulation sends them under and a results file's columns.
std::vector<std::string> valueNames(const Scene& scene);

/// The values at the home pose: 0 for every revolute, prismatic and position value, the
/// identity quaternion (1, 0, 0, 0) for every ball and free joint.
std::vector<double> homeValues(const Scene& scene);

}  // namespace ergon::scene
