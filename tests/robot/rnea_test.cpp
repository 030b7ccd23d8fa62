// Checks of the independent inverse dynamics (rnea.h) before it serves as the reference of
// the bond-graph model: the link solids against the reference table, the DH kinematics
// against Eq. 2 and the home pose, the static efforts against gravity loads worked out by
// hand, and the dynamic efforts against a Lagrangian formulation (Euler-Lagrange equations
// by differentiating the kinetic and potential energies) and the energy balance.

#include <gtest/gtest.h>

#include <complex>

#include "rnea.h"
#include "robot_helpers.h"

namespace ergon::robot_test {
namespace {

using Complex = std::complex<double>;
using Vector3c = Eigen::Matrix<Complex, 3, 1>;

TEST(RobotReference, LinkSolidsMatchTheReferenceTable) {
  // The printed values of the reference page (5 or 6 significant digits).
  const auto links = linkSolids();
  const double mass[3] = {0.31671, 0.182925, 0.163463};                             // [kg]
  const double inertia[3][3] = {{2.5994e-4, 6.3342e-5, 2.5994e-4},                  // [kg m^2]
                                {2.74387e-5, 9.94655e-5, 9.94655e-5},
                                {1.22859e-3, 1.22859e-3, 5.23083e-6}};
  const Eigen::Vector3d com[3] = {{0.0, -kL1 / 2, 0.0}, {-kL2 / 2, 0.0, 0.0}, {0.0, 0.0, -0.150}};  // [m]
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE("link " + std::to_string(i + 1));
    EXPECT_NEAR(links[i].mass, mass[i], 1e-5 * mass[i]);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(links[i].inertia(k, k), inertia[i][k], 1e-5 * inertia[i][k]);
    EXPECT_TRUE(links[i].inertia.isDiagonal(0.0));
    EXPECT_LT((links[i].com - com[i]).norm(), 1e-15);
  }
}

TEST(RobotReference, DhKinematicsGiveEq2AndTheHomePose) {
  // Home pose: joint axes +z0 through the origin, +x0 through (0, 0, L1), +y0; tip (0, 0.2, 0.138).
  const Frames<double> home = dhFrames<double>(Eigen::Vector3d::Zero());
  EXPECT_LT((home.R[0].col(2) - Eigen::Vector3d(0, 0, 1)).norm(), 1e-15);
  EXPECT_LT((home.R[1].col(2) - Eigen::Vector3d(1, 0, 0)).norm(), 1e-15);
  EXPECT_LT((home.o[1] - Eigen::Vector3d(0, 0, kL1)).norm(), 1e-15);
  EXPECT_LT((home.R[2].col(2) - Eigen::Vector3d(0, 1, 0)).norm(), 1e-15);
  EXPECT_LT((home.R[2].col(0) - Eigen::Vector3d(0, 0, 1)).norm(), 1e-15);  // link 2 points up
  EXPECT_LT((home.o[3] - Eigen::Vector3d(0, 0.2, 0.138)).norm(), 1e-15);
  // The origin of frame 3 is the tip of Eq. 2 at any pose.
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d q(-3.0 + 0.03 * k, 1.5 * std::sin(0.7 * k), -0.15 + 0.001 * k);
    worst = std::max(worst, (dhFrames<double>(q).o[3] - tipEq2(q)).norm());
  }
  report("DH origin 3 vs Eq. 2 [m]", worst);
  EXPECT_LT(worst, 1e-15);
}

TEST(RobotReference, StaticEffortsAreTheGravityLoads) {
  // At rest, by hand: tau1 = 0 (vertical axis); with the link-3 COM at distance D - 0.15 m
  // behind the tip along z2 (D = L3 + d3) and the link-2 COM at L2/2 along x2,
  //   V = g [m2 (L1 + L2/2 cos th2) + m3 (L1 + L2 cos th2 + (D - 0.15) sin th2)] + const,
  //   tau2 = dV/dth2 = g [-m2 L2/2 sin th2 + m3 (-L2 sin th2 + (D - 0.15) cos th2)],
  //   F3 = dV/dd3 = g m3 sin th2.
  const auto links = linkSolids();
  const double m2 = links[1].mass, m3 = links[2].mass;  // [kg]
  double worst = 0.0;
  for (double th1 : {0.0, 1.0, -2.5}) {
    for (double th2 : {0.0, -0.3, -kPi / 6, 0.8, 2.0}) {
      for (double d3 : {0.0, -0.15, 0.05}) {
        const Eigen::Vector3d q(th1, th2, d3);
        const double D = kL3 + d3;  // [m]
        const Eigen::Vector3d expected(
            0.0, kGravity * (-m2 * kL2 / 2 * std::sin(th2) + m3 * (-kL2 * std::sin(th2) + (D - 0.15) * std::cos(th2))),
            kGravity * m3 * std::sin(th2));
        worst = std::max(worst, (rnea(q, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()) - expected).cwiseAbs().maxCoeff());
      }
    }
  }
  report("RNEA static vs hand gravity loads [N or N m]", worst);
  EXPECT_LT(worst, 1e-15);
  // Home pose: tau2 = m3 g (L3 - 0.15) holds the slider against gravity.
  const Eigen::Vector3d home = rnea(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_NEAR(home(1), m3 * kGravity * 0.05, 1e-15);
}

// Lagrangian of the robot, L = T - V, with the velocities from complex-step derivatives of
// the DH kinematics along qd (exact to rounding): v_C = d/dt c(q), [w]x = dR/dt R^T.
double lagrangian(const Eigen::Vector3d& q, const Eigen::Vector3d& qd) {
  const double h = 1e-30;  // complex step
  const Vector3c qc = q.cast<Complex>() + Complex(0.0, h) * qd.cast<Complex>();
  const Frames<Complex> f = dhFrames<Complex>(qc);
  const auto links = linkSolids();
  double T = 0.0, V = 0.0;  // [J]
  for (int i = 0; i < 3; ++i) {
    const Eigen::Matrix3d R = f.R[i + 1].real();
    const Eigen::Matrix3d Rdot = f.R[i + 1].imag() / h;
    const Vector3c c = f.o[i + 1] + f.R[i + 1] * links[i].com.cast<Complex>();
    const Eigen::Vector3d v = c.imag() / h;
    const Eigen::Matrix3d W = Rdot * R.transpose();
    const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
    const Eigen::Matrix3d I = R * links[i].inertia * R.transpose();
    T += 0.5 * links[i].mass * v.squaredNorm() + 0.5 * w.dot(I * w);
    V += links[i].mass * kGravity * c.real()(2);
  }
  return T - V;
}

// Generalised forces Q_j = d/dt dL/dqd_j - dL/dq_j along Eq. 3 at time t. L is quadratic in
// qd, so the central difference in qd is exact; the q and t derivatives are Richardson-
// extrapolated central differences.
Eigen::Vector3d lagrangeEfforts(double t) {
  auto momentum = [](const Eigen::Vector3d& q, const Eigen::Vector3d& qd, int j) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(j);
    return (lagrangian(q, qd + e) - lagrangian(q, qd - e)) / 2.0;
  };
  auto richardson = [](const std::function<double(double)>& fn, double h) {
    const double coarse = (fn(h) - fn(-h)) / (2 * h);
    const double fine = (fn(h / 2) - fn(-h / 2)) / h;
    return (4 * fine - coarse) / 3;
  };
  const JointState s = trajectory(t);
  Eigen::Vector3d Q;
  for (int j = 0; j < 3; ++j) {
    const double dpdt = richardson([&](double dt) {
      const JointState sj = trajectory(t + dt);
      return momentum(sj.q, sj.qd, j);
    }, 1e-3);
    const double dLdq = richardson([&](double dq) {
      return lagrangian(s.q + dq * Eigen::Vector3d::Unit(j), s.qd);
    }, 1e-3);
    Q(j) = dpdt - dLdq;
  }
  return Q;
}

// Total energy T + V [J] along Eq. 3: L(q, 0) = -V and T = L(q, qd) - L(q, 0).
double energy(double t) {
  const JointState s = trajectory(t);
  const double L = lagrangian(s.q, s.qd);
  const double minusV = lagrangian(s.q, Eigen::Vector3d::Zero());
  const double T = L - minusV;
  return T - minusV;
}

TEST(RobotReference, RneaAgreesWithTheLagrangianAlongEq3) {
  // Every 0.05 s over the 20 s run, per joint, relative to the signal's peak.
  Eigen::Vector3d worst = Eigen::Vector3d::Zero(), peak = Eigen::Vector3d::Zero();
  for (int k = 0; k <= 400; ++k) {
    const double t = 0.05 * k;  // [s]
    const Eigen::Vector3d a = referenceEfforts(t), b = lagrangeEfforts(t);
    worst = worst.cwiseMax((a - b).cwiseAbs());
    peak = peak.cwiseMax(a.cwiseAbs());
  }
  const char* names[3] = {"tau1", "tau2", "F3"};
  for (int j = 0; j < 3; ++j) {
    report(std::string("RNEA vs Lagrange, ") + names[j] + " relative to peak", worst(j) / peak(j));
    EXPECT_LT(worst(j), 1e-7 * peak(j)) << names[j];
  }
}

TEST(RobotReference, RneaPowerIsTheRateOfEnergy) {
  // tau . qd = dE/dt (central difference, Richardson-extrapolated) every 0.05 s.
  double worst = 0.0, peak = 0.0;  // [W]
  for (int k = 0; k <= 400; ++k) {
    const double t = 0.05 * k, h = 1e-3;  // [s]
    const double coarse = (energy(t + h) - energy(t - h)) / (2 * h);
    const double fine = (energy(t + h / 2) - energy(t - h / 2)) / h;
    const double dEdt = (4 * fine - coarse) / 3;
    const double power = referenceEfforts(t).dot(trajectory(t).qd);
    worst = std::max(worst, std::abs(power - dEdt));
    peak = std::max(peak, std::abs(power));
  }
  report("RNEA power vs dE/dt, relative to peak power", worst / peak);
  EXPECT_LT(worst, 1e-7 * peak);
}

TEST(RobotReference, RneaAtTheStartMatchesTheReferencePage) {
  // tau2(0) ~ +0.0806 N m (mostly holding the slider against gravity).
  const Eigen::Vector3d e0 = referenceEfforts(0.0);
  report("RNEA tau2(0) [N m]", e0(1));
  EXPECT_NEAR(e0(1), 0.0806, 0.00005);
}

}  // namespace
}  // namespace ergon::robot_test
