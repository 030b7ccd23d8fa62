#include "ergon/scene/framing.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include <Eigen/Geometry>

#include "ergon/scene/joint_values.h"
#include "ergon/scene/pose.h"

namespace ergon::scene {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Poses sampled over the joint ranges, about.
constexpr double kSamples = 729.0;

// Extends `box` by point `p`.
void extend(geometry::BoundingBox& box, const Eigen::Vector3d& p) {
  if (box.empty()) {
    box.min = box.max = p;
  } else {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
}

// The eight corners of `box`.
std::vector<Eigen::Vector3d> corners(const geometry::BoundingBox& box) {
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < 8; ++i)
    out.emplace_back(i & 1 ? box.max.x() : box.min.x(), i & 2 ? box.max.y() : box.min.y(),
                     i & 4 ? box.max.z() : box.min.z());
  return out;
}

// Adds the corners of the parts' boxes placed as in `pose`, and the tips, to `points` and
// `box`.
void addPose(geometry::BoundingBox& box, std::vector<Eigen::Vector3d>& points, const Pose& pose,
             const std::vector<geometry::BoundingBox>& partBoxes) {
  for (std::size_t i = 0; i < partBoxes.size() && i < pose.partInScene.size(); ++i) {
    if (partBoxes[i].empty()) continue;
    for (const Eigen::Vector3d& c : corners(partBoxes[i])) {
      points.push_back(pose.partInScene[i] * c);
      extend(box, points.back());
    }
  }
  points.push_back(pose.tipInScene);
  points.insert(points.end(), pose.moreTipsInScene.begin(), pose.moreTipsInScene.end());
  extend(box, points.back());
}

// The values joint `j` takes in the samples: `count` spread over its range (each sample the
// joint's values). A ball joint turns its frame's z axis onto each axis direction, ±x, ±y and
// -z, and a free joint does the same at frame a's origin (its position has no range).
std::vector<std::vector<double>> jointSamples(const Joint& j, int count) {
  if (j.type == JointType::kBall || j.type == JointType::kFree) {
    const double h = std::sqrt(0.5);  // cos and sin of a quarter turn's half angle
    const std::vector<std::vector<double>> turns = {{1, 0, 0, 0}, {h, h, 0, 0},  {h, -h, 0, 0},
                                                    {h, 0, h, 0}, {h, 0, -h, 0}, {0, 1, 0, 0}};
    if (j.type == JointType::kBall) return turns;
    std::vector<std::vector<double>> out;
    for (const std::vector<double>& turn : turns) {
      out.push_back({0.0, 0.0, 0.0});
      out.back().insert(out.back().end(), turn.begin(), turn.end());
    }
    return out;
  }
  double lower = j.lower, upper = j.upper;
  if (j.type == JointType::kRevolute) {
    lower = std::max(lower, -kPi);
    upper = std::min(upper, kPi);
  } else if (!std::isfinite(lower) || !std::isfinite(upper)) {
    return {{0.0}};  // an unlimited slide: no reach to go by
  }
  std::vector<std::vector<double>> out;
  for (int k = 0; k < count; ++k)
    out.push_back({count == 1 ? 0.5 * (lower + upper) : lower + (upper - lower) * k / (count - 1)});
  return out;
}

// "Nice" spacing at least `step`: 1, 2 or 5 times a power of ten.
double niceSpacing(double step) {
  const double decade = std::pow(10.0, std::floor(std::log10(step)));
  for (double f : {1.0, 2.0, 5.0, 10.0})
    if (f * decade >= step) return f * decade;
  return 10.0 * decade;
}

}  // namespace

Reach reachOf(const Scene& scene, const std::vector<geometry::BoundingBox>& partBoxes) {
  // Home.
  Reach reach;
  const std::size_t n = scene.joints.size();
  addPose(reach.home, reach.points, poseAt(scene, homeValues(scene)), partBoxes);
  reach.all = reach.home;
  if (n == 0) return reach;

  // A grid of joint values over the ranges, about the same count per joint.
  const int perJoint = std::clamp(
      static_cast<int>(std::floor(std::pow(kSamples, 1.0 / static_cast<double>(n)))), 2, 9);
  std::vector<std::vector<std::vector<double>>> values;
  for (const Joint& j : scene.joints)
    values.push_back(jointSamples(j, perJoint));
  std::vector<std::size_t> at(n, 0);
  std::vector<double> q;
  for (;;) {
    q.clear();
    for (std::size_t i = 0; i < n; ++i)
      q.insert(q.end(), values[i][at[i]].begin(), values[i][at[i]].end());
    addPose(reach.all, reach.points, poseAt(scene, q), partBoxes);
    // The next combination (odometer order).
    std::size_t i = 0;
    while (i < n && ++at[i] == values[i].size())
      at[i++] = 0;
    if (i == n) break;
  }
  return reach;
}

View frame(const std::vector<Eigen::Vector3d>& points, const Camera& camera, double aspect,
           double margin) {
  // The camera's axes: d from the focal point towards the camera, up made perpendicular.
  Eigen::Vector3d d = camera.position - camera.focalPoint;
  if (d.norm() == 0.0) d = Eigen::Vector3d::UnitZ();
  d.normalize();
  Eigen::Vector3d up = camera.viewUp - camera.viewUp.dot(d) * d;
  if (up.norm() < 1e-9) up = d.unitOrthogonal();
  up.normalize();
  const Eigen::Vector3d right = up.cross(d);

  // The focal point: centred on the points' extent across the view (right, up) and along it.
  Eigen::Vector3d low = Eigen::Vector3d::Constant(INFINITY), high = -low;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d c(p.dot(right), p.dot(up), p.dot(d));
    low = low.cwiseMin(c);
    high = high.cwiseMax(c);
  }
  if (points.empty()) low = high = Eigen::Vector3d::Zero();
  const Eigen::Vector3d mid = 0.5 * (low + high);
  const Eigen::Vector3d centre = mid.x() * right + mid.y() * up + mid.z() * d;

  // The nearest distance that keeps every point inside both view angles.
  const double tanV = std::tan(0.5 * camera.viewAngle * kPi / 180.0) / (1.0 + margin);
  const double tanH = tanV * aspect;
  double distance = 0.0;
  for (const Eigen::Vector3d& point : points) {
    const Eigen::Vector3d p = point - centre;
    const double z = p.dot(d);  // towards the camera
    distance =
        std::max({distance, z + std::abs(p.dot(right)) / tanH, z + std::abs(p.dot(up)) / tanV});
  }
  if (!(distance > 0.0)) distance = 1.0;
  View view;
  view.focalPoint = centre;
  view.position = centre + distance * d;
  view.viewUp = up;
  view.viewAngle = camera.viewAngle;
  return view;
}

Grid groundGrid(const Scene& scene, const Reach& reach) {
  // The ground: the base frame's x-y plane through the lowest point of the parts at home.
  const Eigen::Matrix3d r = scene.baseInScene.linear();
  const Eigen::Isometry3d sceneInBase = scene.baseInScene.inverse();
  double floor = 0.0, half = 0.0;
  Eigen::Vector2d middle = Eigen::Vector2d::Zero();
  bool first = true;
  geometry::BoundingBox footprint;
  for (const Eigen::Vector3d& c : corners(reach.all))
    extend(footprint, sceneInBase * c);
  for (const Eigen::Vector3d& c : corners(reach.home)) {
    const double z = (sceneInBase * c).z();
    floor = first ? z : std::min(floor, z);
    first = false;
  }
  if (!footprint.empty()) {
    middle = 0.5 * (footprint.min + footprint.max).head<2>();
    half = 0.5 * (footprint.max - footprint.min).head<2>().maxCoeff();
  }
  if (!(half > 0.0)) half = 0.5;

  // About ten squares across the reach, rounded to a nice spacing; an odd number of lines.
  Grid grid;
  grid.spacing = niceSpacing(2.0 * half / 10.0);
  const int halfLines = static_cast<int>(std::ceil(half / grid.spacing));
  grid.lines = 2 * halfLines + 1;
  const Eigen::Vector2d snapped = (middle / grid.spacing).array().round() * grid.spacing;
  grid.centre = scene.baseInScene * Eigen::Vector3d(snapped.x(), snapped.y(), floor);
  grid.u = r * Eigen::Vector3d::UnitX();
  grid.v = r * Eigen::Vector3d::UnitY();
  return grid;
}

}  // namespace ergon::scene
