#pragma once
// The model of a robot on the EARLIER generated mechanics3d components (rigid-body,
// revolute-joint, prismatic-joint, fixed-base, free-end), kept for effort mode only: on the
// frame components the states are chosen once at the start from the momenta, and a falling
// robot reaches configurations where that choice is singular (docs/urdf.md, "Effort mode").
// Goes when the DAE layer can choose its states again during a run.

#include "ergon/urdf/bgm_writer.h"

namespace ergon::urdf {

/// The model as makeModel describes it for the earlier library: one fixed base per joint on
/// the ground, a rigid body per moving link (split into equal welded pieces where it carries
/// several joints), a fixed joint to a link with mass a revolute joint locked by a zero rate.
model::Component makeEarlierModel(const Robot& robot, const ImportSettings& settings,
                                  const std::vector<JointMotion>& motions,
                                  const VisualCoupling& visual);

}  // namespace ergon::urdf
