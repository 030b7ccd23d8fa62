#pragma once
// The scene of a model built from the mechanics3d frame library (ergon visual-script): the
// robot description read from the model's own instances, connections and parameters, and its
// visual script, so that the kinematics is written once (docs/urdf.md, "The scene from a
// model").

#include <string>

#include "ergon/model/document.h"
#include "ergon/urdf/robot.h"
#include "ergon/urdf/visual_writer.h"

namespace ergon::urdf {

struct ModelSceneOptions {
  /// "INSTANCE.PORT": the frame whose origin is the script's tip (a frame that gives a pose:
  /// a body's b, a joint's b, ...); "": the end of the chain (the first leaf down the first
  /// connection of each frame).
  std::string tip;
};

/// The robot description of the top component `document` (loaded from `file`, which locates
/// its references and the STL files its bodies name): one link per frame of the world,
/// joint, body and fixed instances (a branch's frames are its frame a's), one joint per
/// instance and axis (a universal joint: two revolute joints, q1 about axis1 then q2 about
/// axis2 on the cross; a cylindrical joint: a revolute joint q and a prismatic joint d on its
/// axis; a spherical or free joint: a ball or free joint at its frame a, fed its output quat
/// and, for a free joint, r). Sensors, forces, torques and cut joints pose nothing and are
/// passed over. Moving joints are named after the ipc block input their value reaches (else
/// after the instance, "INSTANCE.q1" for one of several axes; a ball joint NAME when its quat
/// reaches NAME_qw .. NAME_qz, a free joint when its r and quat reach NAME_x .. NAME_qz); a
/// joint whose drive is a flow source of 0 and whose value reaches no ipc block is rigid at
/// its start value. Parameters: world x0, R0; body ra, rb and shape, shape_r, shape_R, colour
/// (the visual); the joints' axis (axis1, axis2); fixed r, R0; the holding component's
/// INSTANCE_lower, INSTANCE_upper (INSTANCE_q1_lower, ... for one of several axes) [rad or m]
/// are a joint's limits. Throws InputError naming the instance and parameter for bad input.
Robot robotOfModel(const model::Component& document, const std::string& file);

/// The visual script of the model (makeVisualScript of robotOfModel, the tip as `options`
/// says). Throws InputError for bad input.
VisualScript modelVisualScript(const model::Component& document, const std::string& file,
                               const ModelSceneOptions& options = {});

/// Writes `script` to `file` and the meshes it names beside it (meshes/PART.stl), each
/// atomically; the directories are made when missing.
void writeVisualScript(const VisualScript& script, const std::string& file);

}  // namespace ergon::urdf
