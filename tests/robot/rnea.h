#pragma once
// An independent model of the reference RRP robot (../shared/design/reference-robot.md beside the checkout),
// written from the reference page only: the DH table, the link solids, Eq. 2 (tip) and
// Eq. 3 (trajectory), and a recursive Newton-Euler inverse dynamics in the base frame.
// Nothing here reads the .bgm files; the tests compare the bond-graph model against it.

#include <Eigen/Dense>

#include <array>
#include <cmath>

namespace ergon::robot_test {

// Geometry and material of the reference page.
constexpr double kL1 = 0.093;      // [m] height of joint 2 above joint 1 (DH d1)
constexpr double kL2 = 0.045;      // [m] DH a2
constexpr double kL3 = 0.2;        // [m] joint 3 to the tip at d3 = 0
constexpr double kGravity = 9.81;  // [m/s^2] along -z0
constexpr double kRho = 2710.0;    // [kg/m^3] aluminium
constexpr double kPi = 3.14159265358979323846;

// Trajectory of Eq. 3: q_i(t) = A_i sin(w t).
constexpr double kAmplitude[3] = {-160.0 * kPi / 180.0, -30.0 * kPi / 180.0, -0.150};  // [rad, rad, m]
constexpr double kOmega = kPi / 10.0;                                                   // [rad/s]

/// Joint values, rates and accelerations (theta1 [rad], theta2 [rad], d3 [m] and derivatives).
struct JointState {
  Eigen::Vector3d q, qd, qdd;
};

/// Eq. 3 and its analytic derivatives at time t [s].
JointState trajectory(double t);

/// One link's solid, in the link's own DH frame i.
struct LinkSolid {
  double mass = 0.0;        ///< [kg]
  Eigen::Vector3d com;      ///< [m] centre of mass, frame i
  Eigen::Matrix3d inertia;  ///< [kg m^2] about the centre of mass, axes of frame i
};

/// The three links of the reference table, from the solid formulas (rho = 2710 kg/m^3).
std::array<LinkSolid, 3> linkSolids();

/// Rotation (frame i -> base) and origin [m] of the DH frames 0..3.
template <typename S>
struct Frames {
  std::array<Eigen::Matrix<S, 3, 3>, 4> R;
  std::array<Eigen::Matrix<S, 3, 1>, 4> o;
};

/// Direct kinematics with the DH table, A = Rz(theta) Tz(d) Tx(a) Rx(alpha). Templated on the
/// scalar so that a check can differentiate it with complex steps.
template <typename S>
Frames<S> dhFrames(const Eigen::Matrix<S, 3, 1>& q) {
  using M3 = Eigen::Matrix<S, 3, 3>;
  using V3 = Eigen::Matrix<S, 3, 1>;
  // DH rows: a [m], cos/sin of alpha (pi/2, pi/2, 0 written exactly), d [m], theta [rad].
  const double a[3] = {0.0, kL2, 0.0};
  const double ca[3] = {0.0, 0.0, 1.0};
  const double sa[3] = {1.0, 1.0, 0.0};
  const S d[3] = {S(kL1), S(0.0), S(kL3) + q(2)};
  const S theta[3] = {S(kPi / 2) + q(0), S(kPi / 2) + q(1), S(0.0)};
  Frames<S> f;
  f.R[0] = M3::Identity();
  f.o[0] = V3::Zero();
  for (int i = 0; i < 3; ++i) {
    using std::cos;
    using std::sin;
    const S ct = cos(theta[i]);
    const S st = sin(theta[i]);
    M3 A;
    A << ct, -st * ca[i], st * sa[i],
         st, ct * ca[i], -ct * sa[i],
         S(0.0), S(sa[i]), S(ca[i]);
    const V3 p(S(a[i]) * ct, S(a[i]) * st, d[i]);
    f.o[i + 1] = f.o[i] + f.R[i] * p;
    f.R[i + 1] = f.R[i] * A;
  }
  return f;
}

/// Tip P in the base frame [m] from the closed form of Eq. 2.
Eigen::Vector3d tipEq2(const Eigen::Vector3d& q);

/// Recursive Newton-Euler inverse dynamics, vectors in the base frame, gravity -z0:
/// the joint efforts (tau1 [N m], tau2 [N m], F3 [N]) that produce q, qd, qdd, positive in the
/// positive joint directions.
Eigen::Vector3d rnea(const Eigen::Vector3d& q, const Eigen::Vector3d& qd, const Eigen::Vector3d& qdd);

/// rnea() along Eq. 3 at time t [s].
inline Eigen::Vector3d referenceEfforts(double t) {
  const JointState s = trajectory(t);
  return rnea(s.q, s.qd, s.qdd);
}

}  // namespace ergon::robot_test
