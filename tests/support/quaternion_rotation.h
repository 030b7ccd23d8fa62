#pragma once
// The rotation of a quaternion written out by hand, independent of Eigen's quaternion class:
// the oracle of the tests of ball and free joints.

#include <Eigen/Dense>

#include <cmath>

namespace ergon::test {

/// The rotation of the quaternion (w, x, y, z) after dividing it by its length, entry by
/// entry (the textbook formula).
inline Eigen::Matrix3d rotationOfQuaternion(double w, double x, double y, double z) {
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  w /= n;
  x /= n;
  y /= n;
  z /= n;
  Eigen::Matrix3d r;
  r << 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),  //
      2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),   //
      2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y);
  return r;
}

}  // namespace ergon::test
