// models/mechanics3d-examples/sensed-arm.bgm: the frame sensor and the relative sensor
// (library:mechanics3d/frame-sensor.bgm, relative-sensor.bgm) on a prescribed motion with a
// closed-form answer: the first joint turns about z at w1, the second about the first link's y
// at w2, so th1 = th10 + w1 t, th2 = th20 + w2 t, the elbow is at E = Rz(th1) (L1, 0, 0), the
// tip's axes are R = Rz(th1) Ry(th2) and the tip is at P = E + R (L2, 0, 0). Velocities are
// the time derivatives of these expressions, written here from the derivatives of the
// rotation matrices (dRz/dt = w1 Rz'(th1), ...), the angular velocities from R' R^T.

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>

#include "mechanics3d_helpers.h"

namespace ergon::mechanics3d_test {
namespace {

// Parameters of the model file [SI units].
constexpr double kL1 = 0.5, kL2 = 0.3;       // link lengths [m]
constexpr double kTh10 = 0.2, kTh20 = -0.4;  // initial joint angles [rad]
constexpr double kW1 = 1.3, kW2 = -2.1;      // joint rates [rad/s]

using Eigen::Matrix3d;
using Eigen::Vector3d;

Matrix3d rotZ(double a) {
  Matrix3d r;
  r << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return r;
}
Matrix3d rotY(double a) {
  Matrix3d r;
  r << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return r;
}
// d/da of rotZ and rotY.
Matrix3d rotZPrime(double a) {
  Matrix3d r;
  r << -std::sin(a), -std::cos(a), 0, std::cos(a), -std::sin(a), 0, 0, 0, 0;
  return r;
}
Matrix3d rotYPrime(double a) {
  Matrix3d r;
  r << -std::sin(a), 0, std::cos(a), 0, 0, 0, -std::cos(a), 0, -std::sin(a);
  return r;
}
// The vector w of a skew-symmetric matrix W (W u = w x u).
Vector3d unskew(const Matrix3d& w) {
  return {w(2, 1), w(0, 2), w(1, 0)};
}

// The closed-form motion at time t.
struct Expected {
  Vector3d tip, tipV, tipW, rel, relV, relW, relVLocal, relWLocal, r0;
  Matrix3d tipR, relR;
};

Expected expected(double t) {
  const double th1 = kTh10 + kW1 * t, th2 = kTh20 + kW2 * t;
  const Vector3d e1(kL1, 0, 0), e2(kL2, 0, 0);
  const Matrix3d r1 = rotZ(th1), ry = rotY(th2), r1d = kW1 * rotZPrime(th1),
                 ryd = kW2 * rotYPrime(th2);
  const Matrix3d r = r1 * ry, rd = r1d * ry + r1 * ryd;
  Expected x;
  const Vector3d elbow = r1 * e1, elbowV = r1d * e1;
  x.tip = elbow + r * e2;
  x.tipV = elbowV + rd * e2;
  x.tipR = r;
  x.tipW = unskew(rd * r.transpose());
  const Vector3d elbowW = unskew(r1d * r1.transpose());
  x.r0 = x.tip - elbow;
  x.rel = ry * e2;  // R1^T (P - E)
  x.relR = ry;      // R1^T R
  x.relV = x.tipV - elbowV;
  x.relW = x.tipW - elbowW;
  x.relVLocal = ryd * e2;                      // d/dt (Ry e2)
  x.relWLocal = unskew(ryd * ry.transpose());  // Rrel' Rrel^T, elbow axes
  return x;
}

// The largest difference between the run's columns prefix1..3 and a vector along the motion.
double vectorError(const ModelRun& run, const std::string& prefix, Vector3d Expected::*member) {
  const auto t = run.column("t");
  double error = 0.0;
  for (int i = 0; i < 3; ++i) {
    const auto c = run.column(prefix + std::to_string(i + 1));
    for (size_t k = 0; k < t.size(); ++k)
      error = std::max(error, std::abs(c[k] - (expected(t[k]).*member)(i)));
  }
  return error;
}

double matrixError(const ModelRun& run, const std::string& prefix, Matrix3d Expected::*member) {
  const auto t = run.column("t");
  double error = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const auto c = run.column(prefix + std::to_string(i + 1) + std::to_string(j + 1));
      for (size_t k = 0; k < t.size(); ++k)
        error = std::max(error, std::abs(c[k] - (expected(t[k]).*member)(i, j)));
    }
  return error;
}

TEST(SensedArm, FrameSensorReadsTheTip) {
  const ModelRun run = runModel("sensed-arm.bgm");
  expectCleanRun(run);
  // Positions and orientations are the joint integrators' forward kinematics: to the
  // integration of the constant rates (rtol of the angle); velocities come from the bonds.
  const double bound = 100.0 * run.rtol();
  expectErrorBelow("frame sensor x vs closed form [m]", vectorError(run, "tip_x", &Expected::tip),
                   bound);
  expectErrorBelow("frame sensor R vs closed form", matrixError(run, "tip_R", &Expected::tipR),
                   bound);
  expectErrorBelow("frame sensor v vs closed form [m/s]",
                   vectorError(run, "tip_v", &Expected::tipV), bound);
  expectErrorBelow("frame sensor w vs closed form [rad/s]",
                   vectorError(run, "tip_w", &Expected::tipW), bound);
  // In the tip's own axes: R^T v, R^T w of the closed form.
  const auto t = run.column("t");
  double localError = 0.0;
  for (int i = 0; i < 3; ++i) {
    const auto v = run.column("tip_v_local" + std::to_string(i + 1));
    const auto w = run.column("tip_w_local" + std::to_string(i + 1));
    for (size_t k = 0; k < t.size(); ++k) {
      const Expected x = expected(t[k]);
      localError = std::max({localError, std::abs(v[k] - (x.tipR.transpose() * x.tipV)(i)),
                             std::abs(w[k] - (x.tipR.transpose() * x.tipW)(i))});
    }
  }
  expectErrorBelow("frame sensor v_local, w_local vs closed form", localError, bound);
}

TEST(SensedArm, RelativeSensorReadsTheTipFromTheElbow) {
  const ModelRun run = runModel("sensed-arm.bgm");
  expectCleanRun(run);
  const double bound = 100.0 * run.rtol();
  expectErrorBelow("relative sensor r (elbow axes) [m]", vectorError(run, "rel_r", &Expected::rel),
                   bound);
  expectErrorBelow("relative sensor r0 (base axes) [m]", vectorError(run, "rel_r0", &Expected::r0),
                   bound);
  expectErrorBelow("relative sensor Rrel", matrixError(run, "rel_R", &Expected::relR), bound);
  expectErrorBelow("relative sensor v (base axes) [m/s]",
                   vectorError(run, "rel_v", &Expected::relV), bound);
  expectErrorBelow("relative sensor w (base axes) [rad/s]",
                   vectorError(run, "rel_w", &Expected::relW), bound);
  expectErrorBelow("relative sensor v_local = dr/dt [m/s]",
                   vectorError(run, "rel_v_local", &Expected::relVLocal), bound);
  expectErrorBelow("relative sensor w_local [rad/s]",
                   vectorError(run, "rel_w_local", &Expected::relWLocal), bound);
  // In the elbow's axes the relative angular velocity is w2 about y.
  for (double w : run.column("rel_w_local2"))
    EXPECT_NEAR(w, kW2, bound);
}

}  // namespace
}  // namespace ergon::mechanics3d_test
