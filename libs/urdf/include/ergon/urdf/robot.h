#pragma once
// The kinematic and inertial description of a robot read from URDF: links, joints and the tree,
// with every frame as a rigid transform. Independent of how a model is wired from it.
//
// Frames (docs/urdf.md): each link has its own frame; a joint's origin places the joint frame
// in the parent link's frame, and the child link's frame is the joint frame moved by the joint
// (rotated about or slid along the axis by the joint value). The root link's frame is the world
// frame. Units SI: metres, radians, kilograms.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace ergon::urdf {

/// A rigid transform from a child frame to a parent frame: x_parent = R x_child + p.
struct Pose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  ///< [m] the child frame's origin, parent coords
};

/// `a` then `b`: the frame of `b`'s child in `a`'s parent frame.
Pose compose(const Pose& a, const Pose& b);
/// The rotation of URDF's rpy [rad]: about the fixed x by roll, then fixed y by pitch, then fixed
/// z by yaw, R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d rpyRotation(const Eigen::Vector3d& rpy);
/// The unit quaternion (w, x, y, z), w >= 0, of a rotation matrix.
Eigen::Vector4d quaternionOf(const Eigen::Matrix3d& R);

/// Mass properties of a link (URDF `<inertial>`), in the link's frame.
struct Inertial {
  double mass = 0.0;                                  ///< [kg]; 0: a massless frame
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< [m] centre of mass, link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< [kg m^2] about the centre of mass,
                                                      ///< in link axes (R_i I R_iᵀ of the
                                                      ///< `<inertial>` origin's rotation R_i)
  int line = 0;                                       ///< of `<inertial>`; 0: none given
};

/// The shape of a visual (URDF `<geometry>`), in the visual's own frame.
struct Geometry {
  enum class Kind { Box, Cylinder, Sphere, Mesh };
  Kind kind = Kind::Box;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();   ///< [m] box sides along x, y, z
  double radius = 0.0;                              ///< [m] cylinder, sphere
  double length = 0.0;                              ///< [m] cylinder, along its z, centred
  std::string meshFile;                             ///< mesh: the resolved path, which exists
  std::string meshUri;                              ///< mesh: the filename as the URDF gives it
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();  ///< mesh: per-axis scale of its vertices
};

/// One `<visual>` of a link.
struct Visual {
  std::string name;
  Pose origin;  ///< the visual's frame in the link's frame
  Geometry geometry;
  std::optional<Eigen::Vector4d> rgba;  ///< colour and opacity in [0, 1], from `<material>`
  int line = 0;
};

struct Link {
  std::string name;
  int line = 0;
  Inertial inertial;
  std::vector<Visual> visuals;
  int parentJoint = -1;          ///< index into Robot::joints; -1 for the root
  std::vector<int> childJoints;  ///< in the order of the file
};

/// Spherical and Free are not URDF's (its `floating` is refused): they are the mechanics3d
/// ball and free joints of a model's scene (ergon visual-script), posed by a quaternion (and a
/// position); jointMotion and linkPoses leave them at home (identity).
enum class JointType { Revolute, Continuous, Prismatic, Fixed, Spherical, Free };

/// Joint limits (URDF `<limit>`): lower and upper [rad or m] for revolute and prismatic
/// joints; effort [N m or N] and velocity [rad/s or m/s] as given (0 when absent).
struct Limits {
  std::optional<double> lower, upper;
  double effort = 0.0;
  double velocity = 0.0;
};

/// URDF `<mimic>`: value = multiplier * value(joint) + offset.
struct Mimic {
  std::string joint;
  double multiplier = 1.0;
  double offset = 0.0;  ///< [rad or m]
};

struct Joint {
  std::string name;
  int line = 0;
  JointType type = JointType::Fixed;
  int parent = -1;  ///< index into Robot::links
  int child = -1;
  Pose origin;  ///< the joint frame (the child's frame at joint value 0) in the parent's frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  ///< unit, joint frame: positive rotation
                                                    ///< by the right-hand rule, or translation
  Limits limits;
  std::optional<Mimic> mimic;
};

/// True for the joints that move (revolute, continuous, prismatic).
bool isMoving(JointType type);
/// "revolute", "continuous", "prismatic", "fixed", "spherical" or "free".
const char* typeName(JointType type);

/// A robot: a tree of links joined by joints, rooted at the one link that is no joint's child.
struct Robot {
  std::string name;
  std::string file;  ///< the URDF it was read from (for messages)
  std::vector<Link> links;
  std::vector<Joint> joints;
  int root = -1;
  std::vector<std::string> warnings;  ///< what was read but is not used, one line each

  /// Index of the link or joint of that name, -1 when there is none.
  int linkIndex(const std::string& linkName) const;
  int jointIndex(const std::string& jointName) const;
  /// The joints from the root to `link`, root side first.
  std::vector<int> pathTo(int link) const;
};

/// The child link's frame in the joint frame for joint value `q` [rad or m]: a rotation by q
/// about the axis (revolute, continuous), a translation by q along it (prismatic), identity
/// (fixed, spherical and free: their home).
Pose jointMotion(const Joint& joint, double q);
/// Every link's frame in the world (root) frame, for joint values `q` (one per joint, by index;
/// fixed joints' values are ignored).
std::vector<Pose> linkPoses(const Robot& robot, const std::vector<double>& q);

/// The velocity of a link frame in the world frame: angular velocity [rad/s] and the velocity
/// of the frame's origin [m/s].
struct Twist {
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();
};

/// Every link's twist for joint values `q` and rates `qd` (one each per joint, by index), the
/// root at rest; `poses` are linkPoses(robot, q).
std::vector<Twist> linkTwists(const Robot& robot, const std::vector<Pose>& poses,
                              const std::vector<double>& qd);

}  // namespace ergon::urdf
