#pragma once
// The bond-graph model of a robot description, wired from today's mechanics3d library
// (rigid-body, revolute-joint, prismatic-joint, fixed-base, free-end; docs/mechanics3d.md).
// The one file that knows how those components connect: the frame-connector library of
// issue 12 replaces this writer, not the description.

#include <string>
#include <vector>

#include "ergon/model/document.h"
#include "ergon/urdf/import_settings.h"
#include "ergon/urdf/joint_motion.h"
#include "ergon/urdf/robot.h"

namespace ergon::urdf {

/// The ipc block that couples the model to its visual script: the script's file name
/// (relative to the model) and the joints it moves, in its order.
struct VisualCoupling {
  std::string script;
  std::vector<int> joints;
};

/// The model: one instance per link (a fixed base for the root and the links fixed to it; a
/// rigid body for every other link with mass, split into equal pieces welded by junctions where
/// it carries several joints) and per joint (a revolute or prismatic joint; a fixed joint to a
/// link with mass is a revolute joint locked by a zero rate, one to a massless link a frame on
/// its parent), each moving joint driven by a flow source of its rate (velocity) or an effort
/// source (effort). Outputs J and J_effort per moving joint, tip_x/y/z with a tip link.
/// Throws InputError for a massless link that a moving joint moves, or a robot that does not
/// move at all.
model::Component makeModel(const Robot& robot, const ImportSettings& settings,
                           const std::vector<JointMotion>& motions, const VisualCoupling& visual);

}  // namespace ergon::urdf
