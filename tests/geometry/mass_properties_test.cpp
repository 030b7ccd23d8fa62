// Mass properties against analytic solids (cube, moved box, prisms, cylinder, sphere), the
// reference robot's links (docs: shared/design/reference-robot.md), and an independent
// Monte-Carlo integration of a non-convex mesh.

#include "ergon/geometry/mass_properties.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "ergon/geometry/primitives.h"
#include "ergon/geometry/stl_reader.h"
#include "ergon/geometry/stl_writer.h"
#include "geometry_test_util.h"

namespace ergon::geometry {
namespace {

using test::contains;
using test::relativeError;

constexpr double kPi = 3.14159265358979323846;

// Largest entry of |a - b| relative to the largest entry of |b|.
double matrixError(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

// Inertia about the centre of a box of mass m and sides a, b, c [kg·m²].
Eigen::Matrix3d boxInertia(double m, double a, double b, double c) {
  return Eigen::Vector3d(m * (b * b + c * c) / 12, m * (a * a + c * c) / 12,
                         m * (a * a + b * b) / 12)
      .asDiagonal();
}

// A unit cube: volume 1, centre at the origin, I = m/6 on the diagonal.
TEST(MassProperties, UnitCube) {
  const MassProperties p = computeMassProperties(makeBox(1, 1, 1), 1000.0);
  EXPECT_NEAR(p.volume, 1.0, 1e-15);
  EXPECT_NEAR(p.mass, 1000.0, 1e-12);
  EXPECT_NEAR(p.surfaceArea, 6.0, 1e-14);
  EXPECT_LT(p.centreOfMass.norm(), 1e-15);
  EXPECT_LT(matrixError(p.inertia, Eigen::Matrix3d::Identity() * 1000.0 / 6.0), 1e-14);
  EXPECT_NEAR(p.principalMoments[0], 1000.0 / 6.0, 1e-12);
}

// A rotated, offset box: COM = translation, I = R I0 Rᵀ about the COM, and the tensor about
// the origin follows the parallel-axis theorem.
TEST(MassProperties, RotatedOffsetBox) {
  const double a = 0.3, b = 0.2, c = 0.1, rho = 2700.0;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  const Eigen::Vector3d t(0.5, -1.2, 2.0);
  const MassProperties p = computeMassProperties(transform(makeBox(a, b, c), R, t), rho);

  // Analytic values.
  const double m = rho * a * b * c;
  const Eigen::Matrix3d I0 = boxInertia(m, a, b, c);
  const Eigen::Matrix3d Icom = R * I0 * R.transpose();
  const Eigen::Matrix3d Iorigin =
      Icom + m * (t.squaredNorm() * Eigen::Matrix3d::Identity() - t * t.transpose());

  EXPECT_LT(relativeError(p.volume, a * b * c), 1e-13);
  EXPECT_LT(relativeError(p.mass, m), 1e-13);
  EXPECT_LT((p.centreOfMass - t).norm(), 1e-14);
  EXPECT_LT(matrixError(p.inertia, Icom), 1e-12);
  EXPECT_LT(matrixError(inertiaAbout(p, Eigen::Vector3d::Zero()), Iorigin), 1e-12);
  EXPECT_LT(relativeError(p.surfaceArea, 2 * (a * b + b * c + a * c)), 1e-13);

  // Principal moments are the box's, its principal axes the rotated box axes.
  std::vector<double> want{I0(0, 0), I0(1, 1), I0(2, 2)};
  std::sort(want.begin(), want.end());
  for (int i = 0; i < 3; ++i)
    EXPECT_LT(relativeError(p.principalMoments[i], want[i]), 1e-12);
  const Eigen::Matrix3d back =
      p.principalAxes * p.principalMoments.asDiagonal() * p.principalAxes.transpose();
  EXPECT_LT(matrixError(back, p.inertia), 1e-12);
  EXPECT_NEAR(p.principalAxes.determinant(), 1.0, 1e-12);
}

// Sign convention: a small box at (1, 2, 0) has I_xy = -m·x·y about the origin.
TEST(MassProperties, ProductOfInertiaSign) {
  const MassProperties p = computeMassProperties(
      transform(makeBox(0.1, 0.1, 0.1), Eigen::Matrix3d::Identity(), Eigen::Vector3d(1, 2, 0)),
      1000.0);
  const Eigen::Matrix3d I = inertiaAbout(p, Eigen::Vector3d::Zero());
  EXPECT_NEAR(I(0, 1), -p.mass * 1 * 2, 1e-12);
  EXPECT_NEAR(I(1, 0), I(0, 1), 0);
  EXPECT_NEAR(I(0, 2), 0, 1e-12);
}

// Far from the origin (1e6 m) the result stays exact: the sums are taken about the bbox centre.
TEST(MassProperties, FarFromOrigin) {
  const Eigen::Vector3d t(1e6, -2e6, 3e6);
  const MassProperties p =
      computeMassProperties(transform(makeBox(1, 2, 3), Eigen::Matrix3d::Identity(), t), 1.0);
  EXPECT_LT(relativeError(p.volume, 6.0), 1e-12);
  EXPECT_LT((p.centreOfMass - t).norm(), 1e-9);
  EXPECT_LT(matrixError(p.inertia, boxInertia(6.0, 1, 2, 3)), 1e-10);
}

// A hexagonal prism (inscribed, N = 6) against the exact polygon formulas: A = 3√3/2 R²,
// polar moment of area J = 5√3/8 R⁴ (so I_xx = I_yy = ρh J/2 + m h²/12, I_zz = ρ h J).
TEST(MassProperties, HexagonalPrismExact) {
  const double R = 0.05, h = 0.2, rho = 7800.0;
  const MassProperties p =
      computeMassProperties(makeCylinder(R, h, 6, 2, RoundFit::kInscribed), rho);
  const double area = 3 * std::sqrt(3.0) / 2 * R * R;
  const double J = 5 * std::sqrt(3.0) / 8 * std::pow(R, 4);
  const double m = rho * area * h;
  EXPECT_LT(relativeError(p.volume, area * h), 1e-14);
  EXPECT_LT(relativeError(p.inertia(0, 0), rho * h * J / 2 + m * h * h / 12), 1e-13);
  EXPECT_LT(relativeError(p.inertia(1, 1), rho * h * J / 2 + m * h * h / 12), 1e-13);
  EXPECT_LT(relativeError(p.inertia(2, 2), rho * h * J), 1e-13);
  EXPECT_LT(std::abs(p.inertia(0, 1)), 1e-14 * p.inertia(2, 2));
}

// Cylinders along x, y, z (N = 128, equal area) against m r²/2 and m (3r² + h²)/12.
TEST(MassProperties, CylinderAgainstAnalytic) {
  const double r = 0.05, h = 0.2, rho = 2710.0;
  const double m = rho * kPi * r * r * h;
  for (int axis = 0; axis < 3; ++axis) {
    const MassProperties p = computeMassProperties(makeCylinder(r, h, 128, axis), rho);
    const double axial = p.inertia(axis, axis);
    const double transverse = p.inertia((axis + 1) % 3, (axis + 1) % 3);
    std::printf("cylinder axis %d: mass %.2e, axial %.2e, transverse %.2e (relative errors)\n",
                axis, relativeError(p.mass, m), relativeError(axial, m * r * r / 2),
                relativeError(transverse, m * (3 * r * r + h * h) / 12));
    EXPECT_LT(relativeError(p.mass, m), 1e-13);
    EXPECT_LT(relativeError(axial, m * r * r / 2), 1e-6);
    EXPECT_LT(relativeError(transverse, m * (3 * r * r + h * h) / 12), 1e-6);
    EXPECT_NEAR(p.inertia((axis + 2) % 3, (axis + 2) % 3), transverse, 1e-12 * transverse);
    EXPECT_LT(p.centreOfMass.norm(), 1e-15);
  }
}

// Sphere (128 meridians, 64 bands, equal volume) against I = 2/5 m r².
TEST(MassProperties, SphereAgainstAnalytic) {
  const double r = 0.1, rho = 1000.0;
  const double m = rho * 4.0 / 3.0 * kPi * r * r * r;
  const MassProperties p = computeMassProperties(makeSphere(r, 128, 64), rho);
  const double want = 0.4 * m * r * r;
  std::printf("sphere 128x64: mass %.2e, Ixx %.2e, Izz %.2e, area %.2e (relative errors)\n",
              relativeError(p.mass, m), relativeError(p.inertia(0, 0), want),
              relativeError(p.inertia(2, 2), want), relativeError(p.surfaceArea, 4 * kPi * r * r));
  EXPECT_LT(relativeError(p.mass, m), 1e-12);
  for (int i = 0; i < 3; ++i)
    EXPECT_LT(relativeError(p.inertia(i, i), want), 1e-3);
  EXPECT_LT(p.centreOfMass.norm(), 1e-15);
}

// One link of the reference robot: its mesh and the table's numbers (frame i axes).
struct ReferenceLink {
  std::string name;
  TriangleMesh mesh;
  double mass;              // [kg] from the table
  Eigen::Vector3d com;      // [m]
  Eigen::Vector3d inertia;  // [kg·m²] Ixx, Iyy, Izz about the COM, from the table
  double exactMass;         // [kg] from the formulas
  Eigen::Vector3d exactInertia;
};

std::vector<ReferenceLink> referenceLinks() {
  const double rho = 2710.0, L1 = 0.093, L2 = 0.045;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  std::vector<ReferenceLink> links;

  // Link 1: cylinder r = 0.020, h = L1 along y1, y1 in [-L1, 0].
  {
    const double r = 0.020, h = L1, m = rho * kPi * r * r * h;
    const double ax = m * r * r / 2, tr = m * (3 * r * r + h * h) / 12;
    links.push_back({"link 1",
                     transform(makeCylinder(r, h, 128, 1), I, {0, -L1 / 2, 0}),
                     0.31671,
                     {0, -L1 / 2, 0},
                     {2.5994e-4, 6.3342e-5, 2.5994e-4},
                     m,
                     {tr, ax, tr}});
  }
  // Link 2: box 0.075 x 0.030 x 0.030, x2 in [-L2 - 0.015, 0.015].
  {
    const double a = 0.075, b = 0.030, m = rho * a * b * b;
    const Eigen::Matrix3d box = boxInertia(m, a, b, b);
    links.push_back({"link 2",
                     transform(makeBox(a, b, b), I, {-L2 / 2, 0, 0}),
                     0.182925,
                     {-L2 / 2, 0, 0},
                     {2.74387e-5, 9.94655e-5, 9.94655e-5},
                     m,
                     box.diagonal()});
  }
  // Link 3: cylinder r = 0.008, h = 0.300 along z3, z3 in [-0.300, 0].
  {
    const double r = 0.008, h = 0.300, m = rho * kPi * r * r * h;
    const double ax = m * r * r / 2, tr = m * (3 * r * r + h * h) / 12;
    links.push_back({"link 3",
                     transform(makeCylinder(r, h, 128, 2), I, {0, 0, -h / 2}),
                     0.163463,
                     {0, 0, -0.150},
                     {1.22859e-3, 1.22859e-3, 5.23083e-6},
                     m,
                     {tr, tr, ax}});
  }
  return links;
}

// Checks one link's mass properties against the table (0.5 %) and the formulas, printing the
// relative errors; `how` says where the mesh came from.
void checkLink(const ReferenceLink& link, const MassProperties& p, const std::string& how) {
  const double comError = (p.centreOfMass - link.com).norm() / link.com.norm();
  double tableError = 0, exactError = 0;
  for (int i = 0; i < 3; ++i) {
    tableError = std::max(tableError, relativeError(p.inertia(i, i), link.inertia[i]));
    exactError = std::max(exactError, relativeError(p.inertia(i, i), link.exactInertia[i]));
  }
  std::printf(
      "%s (%s): mass %.2e vs table, %.2e vs formula; COM %.2e; inertia %.2e vs table, "
      "%.2e vs formula (max relative errors)\n",
      link.name.c_str(), how.c_str(), relativeError(p.mass, link.mass),
      relativeError(p.mass, link.exactMass), comError, tableError, exactError);
  EXPECT_LT(relativeError(p.mass, link.mass), 0.005) << link.name;
  EXPECT_LT(comError, 0.005) << link.name;
  EXPECT_LT(tableError, 0.005) << link.name;

  // The principal moments are the diagonal (products of inertia vanish).
  std::vector<double> want(link.inertia.data(), link.inertia.data() + 3);
  std::sort(want.begin(), want.end());
  for (int i = 0; i < 3; ++i)
    EXPECT_LT(relativeError(p.principalMoments[i], want[i]), 0.005) << link.name;
  const double offDiagonal =
      std::max({std::abs(p.inertia(0, 1)), std::abs(p.inertia(0, 2)), std::abs(p.inertia(1, 2))});
  EXPECT_LT(offDiagonal, 1e-6 * p.principalMoments[2]) << link.name;
}

// The three links of the reference robot, from the primitives and through a binary STL file
// (32-bit floats), within 0.5 % of the reference table.
TEST(MassProperties, ReferenceRobotLinks) {
  for (const ReferenceLink& link : referenceLinks()) {
    checkLink(link, computeMassProperties(link.mesh, 2710.0), "mesh");
    test::ScratchFile file("link.stl");
    writeBinaryStl(link.mesh, file.path(), link.name);
    checkLink(link, computeMassProperties(readStl(file.path()), 2710.0, file.path()), "binary STL");
  }
}

// An L-shaped prism (non-convex): outline (0,0) (2,0) (2,1) (1,1) (1,3) (0,3) times `unit`,
// extruded over z in [0, height], counter-clockwise so the mesh is outward.
TriangleMesh makeLPrism(double unit, double height) {
  const double outline[6][2] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  TriangleMesh mesh;
  for (double z : {0.0, height}) {
    for (const auto& p : outline)
      mesh.vertices.emplace_back(unit * p[0], unit * p[1], z);
  }
  // Caps: fans from corner 0, which sees the whole outline; sides: two triangles per edge.
  for (int k = 1; k < 5; ++k) {
    mesh.triangles.push_back({0, k + 1, k});
    mesh.triangles.push_back({6, 6 + k, 6 + k + 1});
  }
  for (int i = 0; i < 6; ++i) {
    const int j = (i + 1) % 6;
    mesh.triangles.push_back({i, j, 6 + j});
    mesh.triangles.push_back({i, 6 + j, 6 + i});
  }
  return mesh;
}

// True when the ray from `origin` along `dir` crosses the triangle (Möller–Trumbore).
bool rayHits(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, const Eigen::Vector3d& a,
             const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a, p = dir.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-300) return false;
  const Eigen::Vector3d s = origin - a;
  const double u = s.dot(p) / det;
  if (u < 0 || u > 1) return false;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = dir.dot(q) / det;
  if (v < 0 || u + v > 1) return false;
  return e2.dot(q) / det > 0;
}

// Independent check: Monte-Carlo integration (seeded; inside test by ray casting against the
// mesh) of a rotated, offset L-shaped prism, and the exact composite of its two boxes.
TEST(MassProperties, LShapedPrismMonteCarloAndComposite) {
  const double unit = 0.1, height = 0.05, rho = 2000.0;
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, -2, 0.5).normalized()).matrix();
  const Eigen::Vector3d t(0.3, 0.1, -0.2);
  const TriangleMesh mesh = transform(makeLPrism(unit, height), R, t);
  const MassProperties p = computeMassProperties(mesh, rho);

  // Exact composite: box A = [0,2]x[0,1], box B = [0,1]x[1,3] (times unit), parallel axes.
  struct Part {
    double m;
    Eigen::Vector3d c;
    Eigen::Matrix3d I;
  };
  const Part parts[2] = {{rho * 2 * unit * unit * height,
                          {unit, unit / 2, height / 2},
                          boxInertia(rho * 2 * unit * unit * height, 2 * unit, unit, height)},
                         {rho * 2 * unit * unit * height,
                          {unit / 2, 2 * unit, height / 2},
                          boxInertia(rho * 2 * unit * unit * height, unit, 2 * unit, height)}};
  const double m = parts[0].m + parts[1].m;
  const Eigen::Vector3d c = (parts[0].m * parts[0].c + parts[1].m * parts[1].c) / m;
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  for (const Part& part : parts) {
    const Eigen::Vector3d d = part.c - c;
    I += part.I + part.m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  EXPECT_LT(relativeError(p.mass, m), 1e-13);
  EXPECT_LT((p.centreOfMass - (R * c + t)).norm(), 1e-15);
  EXPECT_LT(matrixError(p.inertia, R * I * R.transpose()), 1e-12);

  // Monte Carlo: uniform points in a box around the local outline, mapped by (R, t); a point
  // is inside when a ray from it crosses the surface an odd number of times.
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> ux(-0.01, 0.21), uy(-0.01, 0.31), uz(-0.005, 0.055);
  const double sampleVolume = 0.22 * 0.32 * 0.06;
  const Eigen::Vector3d dir = Eigen::Vector3d(0.5377, 0.8128, 0.2245).normalized();
  const int n = 400000;
  std::vector<Eigen::Vector3d> inside;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d x = R * Eigen::Vector3d(ux(rng), uy(rng), uz(rng)) + t;
    int hits = 0;
    for (const auto& tri : mesh.triangles)
      hits += rayHits(x, dir, mesh.vertices[static_cast<std::size_t>(tri[0])],
                      mesh.vertices[static_cast<std::size_t>(tri[1])],
                      mesh.vertices[static_cast<std::size_t>(tri[2])]);
    if (hits % 2 == 1) inside.push_back(x);
  }
  const double volume = sampleVolume * static_cast<double>(inside.size()) / n;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& x : inside)
    mean += x;
  mean /= static_cast<double>(inside.size());
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  for (const auto& x : inside)
    S += (x - mean) * (x - mean).transpose();
  S *= volume / static_cast<double>(inside.size());
  const Eigen::Matrix3d Imc = rho * (S.trace() * Eigen::Matrix3d::Identity() - S);

  // Statistical errors are about 0.1 % here; allow 1 %.
  const double size = mesh.boundingBox().diagonal();
  std::printf(
      "Monte Carlo (%d points): volume %.2e, COM %.2e of the size, inertia %.2e "
      "(relative errors)\n",
      n, relativeError(volume, p.volume), (mean - p.centreOfMass).norm() / size,
      matrixError(Imc, p.inertia));
  EXPECT_LT(relativeError(volume, p.volume), 0.01);
  EXPECT_LT((mean - p.centreOfMass).norm() / size, 0.01);
  EXPECT_LT(matrixError(Imc, p.inertia), 0.01);
}

// Density must be positive and finite; the message names the mesh.
TEST(MassProperties, RejectsBadDensity) {
  for (double rho : {0.0, -1.0, std::nan("")}) {
    const std::string message =
        test::inputErrorOf([&] { computeMassProperties(makeBox(1, 1, 1), rho, "part.stl"); });
    EXPECT_TRUE(contains(message, "part.stl: the density must be a positive finite number"));
  }
}

}  // namespace
}  // namespace ergon::geometry
