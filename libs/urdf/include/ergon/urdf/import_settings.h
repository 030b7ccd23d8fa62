#pragma once
// What `ergon import-urdf` asks of the generated model besides the robot itself.

#include <map>
#include <string>

#include <Eigen/Core>

namespace ergon::urdf {

/// How the moving joints are driven: their positions prescribed (a flow source of the joint
/// rate, the effort it supplies an output), or an effort source each (forward dynamics).
enum class Drive { Velocity, Effort };

struct ImportSettings {
  Drive drive = Drive::Velocity;
  /// Joint name -> its position [rad or m] as an expression of t (--motion J=EXPR); a moving
  /// joint not named is held at 0 (or follows its mimic joint). In effort mode only the value
  /// at t = 0 is used: the start pose.
  std::map<std::string, std::string> motions;
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  ///< [m/s^2], world (root link) frame
  std::string tipLink;                       ///< --tip LINK: outputs tip_x, tip_y, tip_z
  double tEnd = 10.0;                        ///< [s] the model's run settings
};

}  // namespace ergon::urdf
