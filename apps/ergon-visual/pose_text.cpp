#include "pose_text.h"

#include <iomanip>
#include <set>
#include <sstream>

namespace ergon::visual {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

std::string poseText(const scene::Scene& scene, const std::vector<double>& joints,
                     const scene::Pose& pose, const std::string& headline) {
  std::set<int> flagged;
  for (const scene::LimitViolation& v : pose.outsideLimits)
    flagged.insert(v.joint);
  std::ostringstream text;
  text << std::fixed;
  if (!headline.empty()) text << headline << "\n";
  for (std::size_t i = 0; i < scene.joints.size() && i < joints.size(); ++i) {
    const scene::Joint& j = scene.joints[i];
    text << j.index << " " << j.name << " = ";
    if (j.type == scene::JointType::kRevolute)
      text << std::setprecision(2) << joints[i] * 180.0 / kPi << " deg";
    else
      text << std::setprecision(4) << joints[i] << " m";
    if (flagged.count(j.index) != 0) text << "  OUTSIDE LIMITS";
    text << "\n";
  }
  text << std::setprecision(4) << "tip (base frame) = (" << pose.tipInBase.x() << ", "
       << pose.tipInBase.y() << ", " << pose.tipInBase.z() << ") m";
  return text.str();
}

}  // namespace ergon::visual
