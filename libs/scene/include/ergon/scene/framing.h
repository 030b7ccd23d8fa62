#pragma once
// Framing the view of a robot: the space its parts take at home and over their reach (joint
// values across their limits), the camera that fits it, and a ground grid under it. No VTK:
// ergon-visual's RobotView turns these into a camera, grid lines and a scale label.

#include <vector>

#include <Eigen/Core>

#include "ergon/geometry/mesh.h"
#include "ergon/scene/scene.h"

namespace ergon::scene {

/// What the robot can occupy, in scene coordinates [m].
struct Reach {
  geometry::BoundingBox home;  ///< the parts at the home pose
  geometry::BoundingBox all;   ///< the parts and the tips over the sampled joint ranges, and home
  /// The points `all` bounds: the corners of every part's box and the tips, at every pose.
  std::vector<Eigen::Vector3d> points;
};

/// The parts' boxes (`partBoxes`, dim parts, each in its part's own coordinates, e.g.
/// TriangleMesh::boundingBox()) placed at home and at joint values spread over every joint's
/// limits (a revolute joint without limits: -180°..180°; a prismatic one: its home only; a
/// ball or free joint: its frame z axis turned onto ±x, ±y and -z, at home for a free one),
/// about 700 poses in all.
Reach reachOf(const Scene& scene, const std::vector<geometry::BoundingBox>& partBoxes);

/// A camera: where it is, what it looks at, which way is up, its vertical view angle.
struct View {
  Eigen::Vector3d position;    ///< [m] scene coordinates
  Eigen::Vector3d focalPoint;  ///< [m] scene coordinates
  Eigen::Vector3d viewUp;      ///< unit, perpendicular to the view direction
  double viewAngle = 30.0;     ///< [deg] vertical
};

/// The camera that looks along the direction of `camera` (from its position to its focal
/// point, with its up and view angle) at `points` [m] (scene coordinates, not empty): its
/// focal point where the points' extent across the view is centred, at the nearest distance
/// at which every point lies inside a view of width/height `aspect`, with `margin` (0.05:
/// 5 %) to spare on the tighter side.
View frame(const std::vector<Eigen::Vector3d>& points, const Camera& camera, double aspect,
           double margin = 0.05);

/// A square grid on the ground under a robot.
struct Grid {
  Eigen::Vector3d centre;  ///< [m] scene coordinates, on the ground plane
  Eigen::Vector3d u, v;    ///< unit directions of the lines, in the ground plane
  double spacing = 0.1;    ///< [m] between lines: 1, 2 or 5 times a power of ten
  int lines = 11;          ///< per direction (odd: one through the centre)
};

/// The ground grid under `reach`: in the base frame's x-y plane at the lowest point of the
/// parts at home (the floor the base stands on), centred under the reach, covering it, with
/// about ten squares across.
Grid groundGrid(const Scene& scene, const Reach& reach);

}  // namespace ergon::scene
