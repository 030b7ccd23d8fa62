#pragma once
// The paper's RRP robot as shared/design/reference-robot.md fixes it, for the tests of its
// visual model: the DH lengths, Eq. 2 (the tip), Eq. 3 (the trajectory) and the DH frames.
// (tests/robot/rnea.h has its own, templated copy of the kinematics for the Newton-Euler
// oracle, which must not share code with what it checks.)

#include <Eigen/Geometry>

#include <cmath>
#include <vector>

namespace ergon::test {

constexpr double kPi = 3.14159265358979323846;
constexpr double kL1 = 0.093;  // [m] DH d1
constexpr double kL2 = 0.045;  // [m] DH a2
constexpr double kL3 = 0.2;    // [m] joint 3 to the tip at d3 = 0

/// Paper Eq. 2: the tip in the base frame [m] for θ1, θ2 [rad] and d3 [m].
inline Eigen::Vector3d tipEq2(double t1, double t2, double d3) {
  const double d = kL3 + d3;
  return {(kL2 * std::sin(t2) - d * std::cos(t2)) * std::sin(t1),
          (-kL2 * std::sin(t2) + d * std::cos(t2)) * std::cos(t1),
          kL1 + kL2 * std::cos(t2) + d * std::sin(t2)};
}

/// Paper Eq. 3: the joint values (θ1, θ2 [rad], d3 [m]) at time t [s].
inline std::vector<double> trajectoryEq3(double t) {
  const double s = std::sin(kPi * t / 10.0);
  return {-160.0 * kPi / 180.0 * s, -30.0 * kPi / 180.0 * s, -0.150 * s};
}

/// Standard DH transform A = Rz(θ) Tz(d) Tx(a) Rx(α) (a, d [m]; α, θ [rad]).
inline Eigen::Isometry3d dh(double a, double alpha, double d, double theta) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()) *
                           Eigen::Translation3d(0, 0, d) * Eigen::Translation3d(a, 0, 0) *
                           Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
}

/// DH frames 1..3 in the base frame (paper Table 1) for joint values q (θ1, θ2 [rad], d3 [m]).
inline std::vector<Eigen::Isometry3d> dhFrames(const std::vector<double>& q) {
  const Eigen::Isometry3d f1 = dh(0, kPi / 2, kL1, kPi / 2 + q[0]);
  const Eigen::Isometry3d f2 = f1 * dh(kL2, kPi / 2, 0, kPi / 2 + q[1]);
  const Eigen::Isometry3d f3 = f2 * dh(0, 0, kL3 + q[2], 0);
  return {f1, f2, f3};
}

}  // namespace ergon::test
