#pragma once
// The text shown under the robot in the window and in snapshots.

#include <string>
#include <vector>

#include "ergon/scene/pose.h"
#include "ergon/scene/scene.h"

namespace ergon::visual {

/// The text shown under the robot: `headline`, then one line per joint (revolute in degrees,
/// prismatic in metres, a ball joint's turn as degrees about an axis, a free joint's position
/// and turn; "outside limits" when flagged in `pose`), then the tip in the base frame.
/// `joints` are the scene's values (dim scene::valueCount).
std::string poseText(const scene::Scene& scene, const std::vector<double>& joints,
                     const scene::Pose& pose, const std::string& headline);

}  // namespace ergon::visual
