#pragma once
// Scene: what a visual script (docs/visual-script.md) describes — a robot's base frame in the
// 3D scene, its joints at the home pose, the parts attached to its links, the tip point, the
// camera and the lights. Plain data; parseScript fills it, poseAt moves it.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace ergon::scene {

/// Kind of a joint.
enum class JointType {
  kRevolute,   ///< rotation about the axis through the point; joint value in [rad]
  kPrismatic,  ///< translation along the axis; joint value in [m]
  /// A ball joint: frame b turns about the point relative to frame a; 4 values, the unit
  /// quaternion (w, x, y, z) of b's axes relative to a's, in a's axes (normalised when used).
  kBall,
  /// A free (6-DOF) joint: 7 values, b's origin relative to a's in a's axes (x, y, z) [m], then
  /// a ball joint's quaternion (w, x, y, z).
  kFree,
};

/// Joint::parent of a joint that hangs on the link of the joint before it (a chain).
inline constexpr int kPreviousLink = -1;

/// One joint of the robot's tree (a serial chain when every joint hangs on the one before),
/// described at the home pose (all joint values zero) in the robot's base frame O0X0Y0Z0.
struct Joint {
  int index = 0;  ///< 1-based number in the script; link `index` is the link it moves
  /// The link it hangs on: 0 the base, else a joint number below `index`; kPreviousLink (the
  /// default of a joint made in code): index - 1, the chain. The parser always sets it.
  int parent = kPreviousLink;
  std::string name;                                ///< for messages and the limit flag ("theta1")
  JointType type = JointType::kRevolute;           ///< revolute, prismatic, ball or free
  Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};  ///< unit direction, base frame at home;
                                                   ///< positive values by the right-hand rule
                                                   ///< (revolute) or along it (prismatic)
  Eigen::Vector3d point{Eigen::Vector3d::Zero()};  ///< [m] a point on the axis, base frame
                                                   ///< (kBall, kFree: frame a's origin)
  /// kBall, kFree: the axes of the joint's frame a at home in the base frame (columns x, y, z),
  /// which the quaternion and the position are given in. Unused by revolute and prismatic ones.
  Eigen::Matrix3d frame{Eigen::Matrix3d::Identity()};
  /// [rad] or [m] lower limit (revolute and prismatic joints; ball and free ones have none)
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();  ///< [rad] or [m] upper limit
  int line = 0;                                            ///< script line that declared it
};

/// The shape of a part: a mesh file or a primitive solid centred at the part's origin.
enum class PartShape {
  kFile,      ///< STL file (binary or ASCII), read with geometry::readStl
  kBox,       ///< box with sides `sides` along the part's x, y, z
  kCylinder,  ///< cylinder of `radius` and `height` along the part's z axis
  kSphere,    ///< sphere of `radius`
};

/// A visible part attached rigidly to one link.
struct Part {
  std::string name;                    ///< unique within the scene
  PartShape shape = PartShape::kFile;  ///< file or primitive
  std::string file;                    ///< kFile: the path as written in the script
  std::filesystem::path resolvedPath;  ///< kFile: absolute canonical path, inside the mesh
                                       ///< root and an existing regular file when parsed
  Eigen::Vector3d sides{Eigen::Vector3d::Zero()};  ///< [m] kBox: sides along x, y, z
  double radius = 0.0;                             ///< [m] kCylinder, kSphere
  double height = 0.0;                             ///< [m] kCylinder, along the part's z axis
  /// kCylinder: facets around the axis; kSphere: meridians (latitude bands: segments / 2).
  int segments = 64;
  /// 0 = the base (fixed), i = the link moved by joint i.
  int link = 0;
  /// Pose of the part's own coordinates in the base frame at the home pose:
  /// x_base = placement · x_part [m]. For a part modelled in its link's DH frame, the pose of
  /// that DH frame at home.
  Eigen::Isometry3d placement{Eigen::Isometry3d::Identity()};
  /// Multiplies the part's own coordinates along its x, y and z axes (mesh vertices, primitive
  /// sizes) before placement; (0.001, 0.001, 0.001) for a file in millimetres. Positive.
  Eigen::Vector3d scale{Eigen::Vector3d::Ones()};
  Eigen::Vector3d colour{0.8, 0.8, 0.8};  ///< RGB, each in [0, 1]
  double opacity = 1.0;                   ///< 0 (invisible) .. 1 (opaque)
  int line = 0;                           ///< script line that declared it
  std::string where;                      ///< "script:line", for messages
  std::string statement;                  ///< that line as written (without its line break)
};

/// The camera, in the scene frame (origin at the centre of the scene, x to the right, y up,
/// z out of the screen).
struct Camera {
  Eigen::Vector3d position{0.0, 0.0, 1.0};              ///< [m] eye point
  Eigen::Vector3d focalPoint{Eigen::Vector3d::Zero()};  ///< [m] point looked at
  Eigen::Vector3d viewUp{Eigen::Vector3d::UnitY()};     ///< up direction (not along the view)
  double viewAngle = 30.0;                              ///< [deg] vertical view angle, in (0, 180)
};

/// How a light is attached (VTK's light types).
enum class LightType {
  kScene,   ///< fixed in the scene frame
  kCamera,  ///< position and focal point in camera coordinates, moves with the camera
  kHead,    ///< at the camera, shining at the focal point
};

/// A directional light shining from `position` towards `focalPoint`.
struct Light {
  LightType type = LightType::kScene;                   ///< scene, camera or head light
  Eigen::Vector3d position{0.0, 0.0, 1.0};              ///< [m] scene frame (kScene)
  Eigen::Vector3d focalPoint{Eigen::Vector3d::Zero()};  ///< [m] scene frame (kScene)
  Eigen::Vector3d colour{1.0, 1.0, 1.0};                ///< RGB, each in [0, 1]
  double intensity = 1.0;                               ///< >= 0, 1 = VTK's default
  int line = 0;                                         ///< script line that declared it
};

/// A further tip point, reported back under its name (NAME_x, NAME_y, NAME_z).
struct Tip {
  std::string name;                                ///< an identifier, unique among the tips
  Eigen::Vector3d point{Eigen::Vector3d::Zero()};  ///< [m] base frame at home
  int link = 0;                                    ///< the link carrying it (0 = the base)
  int line = 0;                                    ///< script line that declared it
};

/// Everything a visual script describes.
struct Scene {
  std::string source;     ///< the script's name for messages (its path)
  std::string robotName;  ///< name given in the `robot` statement
  /// Pose of the base frame O0X0Y0Z0 in the scene frame: x_scene = baseInScene · x_base [m].
  Eigen::Isometry3d baseInScene{Eigen::Isometry3d::Identity()};
  std::vector<Joint> joints;  ///< in script order; joints[i].index == i + 1, parents first
  std::vector<Part> parts;    ///< in script order
  /// The tip: the first `tip` statement, returned as px, py, pz.
  Eigen::Vector3d tip{Eigen::Vector3d::Zero()};  ///< [m] tip point, base frame at home
  int tipLink = 0;                               ///< link carrying the tip (default: the last one)
  std::string tipName;                           ///< its name ("" none): also NAME_x, ...
  std::vector<Tip> moreTips;                     ///< the further tips, each named, in order
  std::optional<Camera> camera;                  ///< none: the viewer frames the scene itself
  std::vector<Light> lights;                     ///< none: the viewer's default lighting
  std::optional<Eigen::Vector3d> background;     ///< RGB in [0, 1]; none: viewer default

  /// Number of joints (= number of moving links).
  int jointCount() const { return static_cast<int>(joints.size()); }
};

}  // namespace ergon::scene
