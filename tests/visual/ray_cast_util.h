#pragma once
// Where the parts of a scene should appear in a snapshot: boxes in the base frame, projected and
// ray-cast through the viewer's camera, and the pixels of a part's primary colour matched against
// them (the snapshot tests of URDF meshes and of trees).

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "ergon/scene/framing.h"
#include "ergon/scene/part_mesh.h"
#include "ergon/scene/scene.h"
#include "visual_image_util.h"
#include "visual_test_util.h"

namespace ergon::visual::test {

// A part: a box of sides `size` [m] centred at `centre` with axes R, in the base frame.
struct Box {
  Eigen::Vector3d centre, size;
  Eigen::Matrix3d R;
};

// A point in the scene projected through a perspective camera onto a width x height image
// [pixels, from the bottom left, as Image stores rows]: the vertical view angle spans the
// height.
inline Eigen::Vector2d project(const scene::View& view, const Eigen::Vector3d& x, int width,
                               int height) {
  const Eigen::Vector3d d = (view.focalPoint - view.position).normalized();
  const Eigen::Vector3d up = (view.viewUp - view.viewUp.dot(d) * d).normalized();
  const Eigen::Vector3d right = d.cross(up);
  const Eigen::Vector3d v = x - view.position;
  const double scale = 0.5 * height / (v.dot(d) * std::tan(0.5 * view.viewAngle * kPi / 180.0));
  return {0.5 * width + v.dot(right) * scale, 0.5 * height + v.dot(up) * scale};
}

// The ray through pixel (x, y) of a width x height image (from the bottom left, as Image stores
// rows) of a perspective camera whose vertical view angle spans the height: its direction.
inline Eigen::Vector3d rayThrough(const scene::View& view, double x, double y, int width,
                                  int height) {
  const Eigen::Vector3d d = (view.focalPoint - view.position).normalized();
  const Eigen::Vector3d up = (view.viewUp - view.viewUp.dot(d) * d).normalized();
  const Eigen::Vector3d right = d.cross(up);
  const double perPixel = std::tan(0.5 * view.viewAngle * kPi / 180.0) / (0.5 * height);
  return d + (x - 0.5 * width) * perPixel * right + (y - 0.5 * height) * perPixel * up;
}

// Where the ray from `origin` along `direction` (scene frame) enters `box` (base frame, the
// base in the scene at `base`): its parameter, or infinity when it misses (slabs, box axes).
inline double entry(const Eigen::Isometry3d& base, const Box& box, const Eigen::Vector3d& origin,
                    const Eigen::Vector3d& direction) {
  const Eigen::Matrix3d toBox = (base.linear() * box.R).transpose();
  const Eigen::Vector3d o = toBox * (origin - base * box.centre), v = toBox * direction;
  double near = 0.0, far = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const double h = 0.5 * box.size[i];
    if (v[i] == 0.0) {
      if (std::abs(o[i]) > h) return std::numeric_limits<double>::infinity();
      continue;
    }
    const double t1 = (-h - o[i]) / v[i], t2 = (h - o[i]) / v[i];
    near = std::max(near, std::min(t1, t2));
    far = std::min(far, std::max(t1, t2));
  }
  return near <= far ? near : std::numeric_limits<double>::infinity();
}

// Where a part is expected (the nearest box along each pixel's ray is its box: the parts
// ray-cast by the test) and where it is seen (channel `c` clearly leads the other two: a lit
// part of that primary colour), above the text rows and away from the labels of the base
// frame's axes (within 24 pixels of `labels`, drawn over the parts): how many pixels each, how
// many both, and the centres of both.
struct Match {
  int expected = 0, seen = 0, both = 0;
  Eigen::Vector2d expectedCentre = Eigen::Vector2d::Zero(), seenCentre = Eigen::Vector2d::Zero();
};
inline Match match(const Image& image, int c, const scene::View& view,
                   const Eigen::Isometry3d& base, const std::vector<Box>& boxes,
                   const std::vector<Eigen::Vector2d>& labels) {
  Match m;
  for (int y = kTextRows; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const Eigen::Vector2d centre(x + 0.5, y + 0.5);
      if (std::any_of(labels.begin(), labels.end(),
                      [&](const Eigen::Vector2d& l) { return (l - centre).norm() < 24.0; }))
        continue;
      const Eigen::Vector3d ray =
          rayThrough(view, centre.x(), centre.y(), image.width, image.height);
      int nearest = -1;
      double best = std::numeric_limits<double>::infinity();
      for (size_t b = 0; b < boxes.size(); ++b) {
        const double t = entry(base, boxes[b], view.position, ray);
        if (t < best) best = t, nearest = static_cast<int>(b);
      }
      const bool want = nearest == c;
      const unsigned char* p = image.at(x, y);
      const bool seen = p[c] > 60 && p[c] > 2 * p[(c + 1) % 3] && p[c] > 2 * p[(c + 2) % 3];
      if (want) m.expectedCentre += centre, ++m.expected;
      if (seen) m.seenCentre += centre, ++m.seen;
      m.both += want && seen;
    }
  if (m.expected > 0) m.expectedCentre /= m.expected;
  if (m.seen > 0) m.seenCentre /= m.seen;
  return m;
}

// The camera ergon-visual takes for `s` (which has a camera statement): the script's direction,
// framed on the reach of the parts' meshes at 800x600 pixels.
inline scene::View viewerCamera(const scene::Scene& s) {
  std::vector<geometry::BoundingBox> meshBoxes;
  for (const auto& part : s.parts)
    meshBoxes.push_back(scene::partMesh(part).boundingBox());
  return scene::frame(scene::reachOf(s, meshBoxes).points, *s.camera, 800.0 / 600.0);
}

// Where the labels x0, y0, z0 at the tips of the base frame's axes (0.1 m long) are drawn in
// an 800x600 image [pixels].
inline std::vector<Eigen::Vector2d> axisLabels(const scene::View& view, const scene::Scene& s) {
  std::vector<Eigen::Vector2d> labels;
  for (int i = 0; i < 3; ++i)
    labels.push_back(project(view, s.baseInScene * (0.1 * Eigen::Vector3d::Unit(i)), 800, 600));
  return labels;
}

}  // namespace ergon::visual::test
