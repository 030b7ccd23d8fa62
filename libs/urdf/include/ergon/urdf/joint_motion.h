#pragma once
// The prescribed motion of each moving joint (--motion J=EXPR): its position as an expression
// of t, its rate (the symbolic time derivative) and its start value.

#include <map>
#include <string>
#include <vector>

#include "ergon/urdf/robot.h"

namespace ergon::urdf {

struct JointMotion {
  std::string position;    ///< [rad or m] expression of t (the model's expression language)
  std::string rate;        ///< [rad/s or m/s] d position / dt, as text
  double start = 0.0;      ///< [rad or m] position at t = 0
  double startRate = 0.0;  ///< [rad/s or m/s] rate at t = 0
};

/// One motion per joint (by index; fixed joints hold 0): the given expressions (of t only; pi
/// and e allowed), a mimic joint multiplier * its joint's motion + offset, the others 0.
/// Throws InputError for a motion naming no joint or a fixed one, or an expression that does
/// not parse or names anything but t.
std::vector<JointMotion> jointMotions(const Robot& robot,
                                      const std::map<std::string, std::string>& given);

}  // namespace ergon::urdf
