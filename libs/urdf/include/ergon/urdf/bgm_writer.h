#pragma once
// The bond-graph model of a robot description, wired from the frame components of the
// mechanics3d library (world, body, revolute, prismatic, fixed, branch; docs/mechanics3d.md):
// the one file that knows how those components connect.

#include <string>
#include <vector>

#include "ergon/model/document.h"
#include "ergon/urdf/import_settings.h"
#include "ergon/urdf/joint_motion.h"
#include "ergon/urdf/robot.h"

namespace ergon::urdf {

/// The ipc block that couples the model to its visual script: the script's file name
/// (relative to the model), the joints it moves, in its order, and its tips' names (the tip
/// first; VisualScript::tips).
struct VisualCoupling {
  std::string script;
  std::vector<int> joints;
  std::vector<std::string> tips;
};

/// The values the ipc block asks ergon-visual for: the tip as px, py, pz, then each further tip
/// NAME as NAME_x, NAME_y, NAME_z [m, base frame] (docs/protocol.md).
model::Value tipReturns(const VisualCoupling& visual);

/// The model: a world at the root link's frame; a body per link with mass that a moving joint
/// moves (body axes = link axes, frames a and b at the link's origin); per moving joint a
/// revolute (also continuous) or prismatic joint, hung from its parent's frame through a fixed
/// offset of its origin (unless the identity) and driven by a flow source of its rate
/// (velocity) or an effort source (effort); per fixed joint a fixed offset, whose frame b is
/// the child's frame when the child has no mass or is fixed to the root, else carries a
/// revolute joint locked by a zero rate and the child's body; a branch where a link frame
/// carries several joints. In effort mode a <mimic> joint is driven through its joint's source
/// (a 1-junction at that joint's drive, a TF of the multiplier to the mimic's drive), starting
/// at multiplier q + offset. Outputs J and J_effort per moving joint, tip_x/y/z with a tip
/// link, and an output per return of the ipc block (px -> pxv = visual.px, NAME_x ->
/// NAME_xv) [m]. Throws InputError for a massless link that a moving joint moves, a robot that
/// does not move at all, mimics that follow each other in a cycle, or an output name taken
/// twice.
model::Component makeModel(const Robot& robot, const ImportSettings& settings,
                           const std::vector<JointMotion>& motions, const VisualCoupling& visual);

}  // namespace ergon::urdf
