#include "rnea.h"

namespace ergon::robot_test {

JointState trajectory(double t) {
  JointState s;
  for (int i = 0; i < 3; ++i) {
    s.q(i) = kAmplitude[i] * std::sin(kOmega * t);
    s.qd(i) = kAmplitude[i] * kOmega * std::cos(kOmega * t);
    s.qdd(i) = -kAmplitude[i] * kOmega * kOmega * std::sin(kOmega * t);
  }
  return s;
}

std::array<LinkSolid, 3> linkSolids() {
  std::array<LinkSolid, 3> links;
  // Link 1: solid cylinder r = 0.020 m, h = L1, axis y1, y1 in [-L1, 0].
  {
    const double r = 0.020, h = kL1;                      // [m]
    const double m = kRho * kPi * r * r * h;              // [kg]
    const double axial = m * r * r / 2;                   // [kg m^2]
    const double transverse = m * (3 * r * r + h * h) / 12;
    links[0].mass = m;
    links[0].com = Eigen::Vector3d(0.0, -h / 2, 0.0);
    links[0].inertia = Eigen::Vector3d(transverse, axial, transverse).asDiagonal();
  }
  // Link 2: box 0.075 x 0.030 x 0.030 m along x2, x2 in [-L2 - 0.015, 0.015].
  {
    const double a = 0.075, b = 0.030, c = 0.030;         // [m]
    const double m = kRho * a * b * c;                    // [kg]
    links[1].mass = m;
    links[1].com = Eigen::Vector3d(-kL2 / 2, 0.0, 0.0);
    links[1].inertia =
        Eigen::Vector3d(m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12)
            .asDiagonal();
  }
  // Link 3: solid cylinder r = 0.008 m, h = 0.300 m, axis z3, z3 in [-0.300, 0].
  {
    const double r = 0.008, h = 0.300;                    // [m]
    const double m = kRho * kPi * r * r * h;              // [kg]
    const double axial = m * r * r / 2;                   // [kg m^2]
    const double transverse = m * (3 * r * r + h * h) / 12;
    links[2].mass = m;
    links[2].com = Eigen::Vector3d(0.0, 0.0, -h / 2);
    links[2].inertia = Eigen::Vector3d(transverse, transverse, axial).asDiagonal();
  }
  return links;
}

Eigen::Vector3d tipEq2(const Eigen::Vector3d& q) {
  const double s1 = std::sin(q(0)), c1 = std::cos(q(0));
  const double s2 = std::sin(q(1)), c2 = std::cos(q(1));
  const double D = kL3 + q(2);  // [m]
  return Eigen::Vector3d((kL2 * s2 - D * c2) * s1, (-kL2 * s2 + D * c2) * c1, kL1 + kL2 * c2 + D * s2);
}

Eigen::Vector3d rnea(const Eigen::Vector3d& q, const Eigen::Vector3d& qd, const Eigen::Vector3d& qdd) {
  const Frames<double> f = dhFrames<double>(q);
  const auto links = linkSolids();
  const Eigen::Vector3d gravity(0.0, 0.0, -kGravity);  // [m/s^2]
  const bool revolute[3] = {true, true, false};

  // Forward recursion: angular velocity and acceleration of each link, acceleration of its
  // frame origin o_i and of its centre of mass, all in the base frame. Joint i moves along
  // or about z_{i-1} through o_{i-1}.
  Eigen::Vector3d w = Eigen::Vector3d::Zero();     // [rad/s]
  Eigen::Vector3d wd = Eigen::Vector3d::Zero();    // [rad/s^2]
  Eigen::Vector3d ao = Eigen::Vector3d::Zero();    // [m/s^2] acceleration of o_{i-1}
  std::array<Eigen::Vector3d, 3> omega, omegaDot, aCom, com;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d z = f.R[i].col(2);
    const Eigen::Vector3d r = f.o[i + 1] - f.o[i];  // [m] o_{i-1} -> o_i
    if (revolute[i]) {
      wd = wd + z * qdd(i) + w.cross(z * qd(i));
      w = w + z * qd(i);
      ao = ao + wd.cross(r) + w.cross(w.cross(r));
    } else {
      ao = ao + wd.cross(r) + w.cross(w.cross(r)) + 2.0 * w.cross(z * qd(i)) + z * qdd(i);
    }
    com[i] = f.o[i + 1] + f.R[i + 1] * links[i].com;
    const Eigen::Vector3d s = com[i] - f.o[i + 1];
    aCom[i] = ao + wd.cross(s) + w.cross(w.cross(s));
    omega[i] = w;
    omegaDot[i] = wd;
  }

  // Backward recursion: force f_i and moment n_i (about o_{i-1}) that link i-1 exerts on
  // link i; the tip is free. The joint effort is the component along the joint axis.
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // [N] f_{i+1}
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // [N m] n_{i+1}, about o_i
  Eigen::Vector3d efforts;
  for (int i = 2; i >= 0; --i) {
    const Eigen::Matrix3d I = f.R[i + 1] * links[i].inertia * f.R[i + 1].transpose();  // [kg m^2]
    const Eigen::Vector3d F = links[i].mass * (aCom[i] - gravity);                       // [N]
    const Eigen::Vector3d N = I * omegaDot[i] + omega[i].cross(I * omega[i]);             // [N m]
    moment = moment + (f.o[i + 1] - f.o[i]).cross(force) + (com[i] - f.o[i]).cross(F) + N;
    force = force + F;
    const Eigen::Vector3d z = f.R[i].col(2);
    efforts(i) = revolute[i] ? z.dot(moment) : z.dot(force);
  }
  return efforts;
}

}  // namespace ergon::robot_test
