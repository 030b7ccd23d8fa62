#pragma once
// Scene kinematics: link, part and tip placements for given joint values, by the product of
// exponentials over the joint axes at the home pose, and the joints outside their limits.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "ergon/scene/scene.h"

namespace ergon::scene {

/// A joint whose value lies outside its limits (for the viewer's red flag).
struct LimitViolation {
  int joint = 0;       ///< 1-based joint index
  std::string name;    ///< the joint's name
  double value = 0.0;  ///< [rad] or [m] the offending value
  double lower = 0.0;  ///< [rad] or [m] its lower limit
  double upper = 0.0;  ///< [rad] or [m] its upper limit
};

/// The scene at given joint values. Link transforms are displacements from the home pose:
/// a point fixed to link i at x_home (base frame, home pose) is at linkInBase[i] · x_home.
struct Pose {
  /// (dim n + 1) T_i = T_parent(i) · exp([axis_i, point_i] q_i), T_0 = identity (parent(i) the
  /// link joint i hangs on: i - 1 in a chain); base frame [m].
  std::vector<Eigen::Isometry3d> linkInBase;
  /// (dim n + 1) baseInScene · T_i: base-frame home coordinates to scene coordinates [m].
  std::vector<Eigen::Isometry3d> linkInScene;
  /// (dim parts) T_link · placement: a part's own coordinates to the base frame [m]. The
  /// part's scale is not included (it applies to the mesh, see partMesh).
  std::vector<Eigen::Isometry3d> partInBase;
  /// (dim parts) baseInScene · partInBase: a part's own coordinates to the scene [m] (VTK's
  /// actor user matrix, after scaling the mesh).
  std::vector<Eigen::Isometry3d> partInScene;
  Eigen::Vector3d tipInBase{Eigen::Vector3d::Zero()};   ///< [m] tip point, base frame
  Eigen::Vector3d tipInScene{Eigen::Vector3d::Zero()};  ///< [m] tip point, scene frame
  std::vector<Eigen::Vector3d> moreTipsInBase;   ///< (dim moreTips) [m] the further tips, base
  std::vector<Eigen::Vector3d> moreTipsInScene;  ///< (dim moreTips) [m] the same, scene frame
  std::vector<LimitViolation> outsideLimits;     ///< joints with value < lower or > upper
};

/// [rad] or [m] how far a joint value may pass a limit and still count as within it: the
/// rounding of a value reached in steps (85 arrow-key steps of 2° make -170° only up to
/// about 1e-14 rad), far below anything visible.
inline constexpr double kLimitTolerance = 1e-12;

/// exp([axis, point] q): the rigid motion of a revolute or prismatic joint `joint` by `q` in
/// the base frame — for a revolute joint the rotation by q [rad] about the axis through the
/// point (right-hand rule), for a prismatic one the translation by q [m] along the axis.
Eigen::Isometry3d jointMotion(const Joint& joint, double q);

/// The rigid motion of any joint in the base frame at home, from its valueCount(joint.type)
/// values at `values`: a revolute or prismatic joint's as above; a ball joint's
/// x ↦ F R(q) Fᵀ (x − p) + p, with F = joint.frame (frame a's axes at home), p = joint.point
/// and R(q) the rotation of the quaternion q = (w, x, y, z) normalised; a free joint's the same
/// rotation followed by the translation F r, r = (x, y, z) [m] in frame a's axes. Throws
/// InputError naming the joint when a quaternion's length is below 1e-12 (no rotation).
Eigen::Isometry3d jointMotion(const Joint& joint, const double* values);

/// The scene at `jointValues` (dim valueCount(scene) in joint order, see joint_values.h:
/// [rad] for revolute and [m] for prismatic joints, a quaternion for a ball joint, a position
/// [m] and a quaternion for a free one). Throws InputError when the count differs from the
/// scene's, a value is NaN or infinite or a quaternion is zero. Values outside the limits by
/// more than kLimitTolerance are used as given and listed in outsideLimits.
Pose poseAt(const Scene& scene, const std::vector<double>& jointValues);

}  // namespace ergon::scene
