#include "pose_text.h"

#include <Eigen/Geometry>

#include <iomanip>
#include <set>
#include <sstream>

#include "ergon/scene/joint_values.h"

namespace ergon::visual {
namespace {

constexpr double kPi = 3.14159265358979323846;

// `value` with `digits` decimals; a value that rounds to zero is written without a sign
// ("0.00", never "-0.00").
std::string fixed(double value, int digits) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(digits) << value;
  std::string s = text.str();
  if (s.size() > 1 && s[0] == '-' && s.find_first_not_of("0.", 1) == std::string::npos)
    s.erase(0, 1);
  return s;
}

}  // namespace

std::string poseText(const scene::Scene& scene, const std::vector<double>& joints,
                     const scene::Pose& pose, const std::string& headline) {
  std::set<int> flagged;
  for (const scene::LimitViolation& v : pose.outsideLimits)
    flagged.insert(v.joint);
  std::ostringstream text;
  if (!headline.empty()) text << headline << "\n";
  std::size_t at = 0;  // the joint's first value
  for (const scene::Joint& j : scene.joints) {
    const std::size_t count = static_cast<std::size_t>(scene::valueCount(j.type));
    if (at + count > joints.size()) break;
    const double* q = joints.data() + at;
    at += count;
    text << j.index << " " << j.name << " = ";
    if (j.type == scene::JointType::kRevolute) {
      text << fixed(q[0] * 180.0 / kPi, 2) << " deg";
    } else if (j.type == scene::JointType::kPrismatic) {
      text << fixed(q[0], 4) << " m";
    } else {
      // A free joint's position, then the turn as an angle about an axis (frame a's axes).
      if (j.type == scene::JointType::kFree) {
        text << "(" << fixed(q[0], 4) << ", " << fixed(q[1], 4) << ", " << fixed(q[2], 4)
             << ") m, ";
        q += 3;
      }
      const Eigen::AngleAxisd turn(Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized());
      text << fixed(turn.angle() * 180.0 / kPi, 2) << " deg about (" << fixed(turn.axis().x(), 3)
           << ", " << fixed(turn.axis().y(), 3) << ", " << fixed(turn.axis().z(), 3) << ")";
    }
    if (flagged.count(j.index) != 0) text << "  OUTSIDE LIMITS";
    text << "\n";
  }
  text << "tip (base frame) = (" << fixed(pose.tipInBase.x(), 4) << ", "
       << fixed(pose.tipInBase.y(), 4) << ", " << fixed(pose.tipInBase.z(), 4) << ") m";
  return text.str();
}

}  // namespace ergon::visual
