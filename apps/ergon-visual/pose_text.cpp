#include "pose_text.h"

#include <iomanip>
#include <set>
#include <sstream>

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
  for (std::size_t i = 0; i < scene.joints.size() && i < joints.size(); ++i) {
    const scene::Joint& j = scene.joints[i];
    text << j.index << " " << j.name << " = ";
    if (j.type == scene::JointType::kRevolute)
      text << fixed(joints[i] * 180.0 / kPi, 2) << " deg";
    else
      text << fixed(joints[i], 4) << " m";
    if (flagged.count(j.index) != 0) text << "  OUTSIDE LIMITS";
    text << "\n";
  }
  text << "tip (base frame) = (" << fixed(pose.tipInBase.x(), 4) << ", "
       << fixed(pose.tipInBase.y(), 4) << ", " << fixed(pose.tipInBase.z(), 4) << ") m";
  return text.str();
}

}  // namespace ergon::visual
