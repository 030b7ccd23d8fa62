// Forward dynamics: models/robot-rrp/robot-forward.bgm is the robot of robot.bgm driven by
// effort sources (Se on each joint's drive port) whose efforts come from tables of t. The
// test writes the tables, sampled every kTableStep from the Newton-Euler reference
// (rnea.h), into a temporary directory next to a copy of the model, so that the joints
// should follow Eq. 3.
//
// Two findings shape these tests (see the comments at each):
//  * Eq. 3 is an unstable solution of the effort-driven robot (link 3 above joint 2 acts as
//    an inverted pendulum): an independent RK4 of the reference dynamics with the exact
//    efforts departs from Eq. 3 by 1e-5 after about 2.5 s and by O(1) after 4 s, from
//    round-off alone. No open-loop simulation can follow Eq. 3 for 20 s.
//  * After index reduction the bodies' momenta are algebraic and the joint rates are the
//    states (joint 1's as link 1's angular momentum about its axis, link1.inertia.p[3],
//    which the reduction keeps for it): p_init/h_init reach the others through
//    dae::transferStartValues (checked by FollowsEq3WithTheModelSettings;
//    FollowsEq3FromAConsistentStart starts the solver directly from the kinematic robot's
//    values instead). The model is on the frame components, as robot.bgm is.

#include <gtest/gtest.h>

#include <unistd.h>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "rnea.h"
#include "robot_helpers.h"

namespace ergon::robot_test {
namespace {

namespace fs = std::filesystem;

// [s] sampling of the effort tables (the model interpolates them by cubic splines).
constexpr double kTableStep = 1e-4;
constexpr double kHorizon =
    1.5;                        // [s] how long the joints can follow Eq. 3 within 1e-5 (see below)
constexpr double kTEnd = 20.0;  // [s]
const char* const kEffortFiles[3] = {"tau1", "tau2", "F3"};
const char* const kJoints[3] = {"theta1", "theta2", "d3"};

/// A copy of robot-forward.bgm in a fresh temporary directory, with its effort tables
/// forward-efforts/{tau1,tau2,F3}.csv ("t,value", piecewise linear) from rnea().
/// Removed again at destruction.
class ForwardModelCopy {
 public:
  ForwardModelCopy() {
    dir_ = fs::temp_directory_path() / ("ergon-robot-forward-" + std::to_string(::getpid()) + "-" +
                                        std::to_string(counter()++));
    fs::create_directories(dir_ / "forward-efforts");
    fs::copy_file(modelPath("robot-rrp/robot-forward.bgm"), dir_ / "robot-forward.bgm");
    // The efforts at t_k = k * kTableStep, shortest round-trip text.
    const auto n = static_cast<long>(std::llround(kTEnd / kTableStep));
    std::vector<std::ofstream> out;
    for (const char* name : kEffortFiles) {
      out.emplace_back(dir_ / "forward-efforts" / (std::string(name) + ".csv"));
      out.back() << "t,value\n";
    }
    char buffer[64];
    for (long k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) * kTableStep;
      const Eigen::Vector3d e = referenceEfforts(t);
      for (int j = 0; j < 3; ++j) {
        auto r1 = std::to_chars(buffer, buffer + sizeof buffer, t);
        *r1.ptr++ = ',';
        auto r2 = std::to_chars(r1.ptr, buffer + sizeof buffer, e(j));
        *r2.ptr++ = '\n';
        out[static_cast<size_t>(j)].write(buffer, r2.ptr - buffer);
      }
    }
  }
  ~ForwardModelCopy() {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  ForwardModelCopy(const ForwardModelCopy&) = delete;
  ForwardModelCopy& operator=(const ForwardModelCopy&) = delete;

  std::string file() const { return (dir_ / "robot-forward.bgm").string(); }
  /// The library of the repository: the copy has no models/library above it.
  static dae::BuildOptions options() {
    dae::BuildOptions o;
    o.libraryDirs = {std::string(ERGON_MODELS_DIR) + "/library"};
    return o;
  }

 private:
  static int& counter() {
    static int c = 0;
    return c;
  }
  fs::path dir_;
};

/// The kinematic robot's every variable over its run (t = 0 is the first row).
RobotRun kinematicRunAll() {
  return runModel(modelPath("robot-rrp/robot.bgm"), {},
                  [](sim::RunRequest& r) { r.allVariables = true; });
}

/// Index of the solved unknown named `name` in a built model, -1 if none.
int unknownIndex(const dae::BuiltModel& model, const std::string& name) {
  for (int i = 0; i < model.dae->size(); ++i)
    if (model.dae->variableName(i) == name) return i;
  return -1;
}

/// Reference forward dynamics, independent of Ergon: M(q) q'' = tau(t) - b(q, q'), with M and
/// b from rnea() (gravity included in b), integrated by classical RK4 with step h [s] from
/// the Eq. 3 state at t = 0 plus `dq0` on the joint values. Returns the largest joint error
/// |q - q_Eq3| [rad or m] over [0, t] at every `sample` [s].
std::vector<double> referenceForwardErrors(double h, double sample, const Eigen::Vector3d& dq0) {
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  auto rate = [](double t, const Vector6d& x) {
    const Eigen::Vector3d q = x.head<3>(), qd = x.tail<3>(), zero = Eigen::Vector3d::Zero();
    const Eigen::Vector3d gravity = rnea(q, zero, zero);
    Eigen::Matrix3d M;
    for (int j = 0; j < 3; ++j)
      M.col(j) = rnea(q, zero, Eigen::Vector3d::Unit(j)) - gravity;
    Vector6d d;
    d.head<3>() = qd;
    d.tail<3>() = M.ldlt().solve(referenceEfforts(t) - rnea(q, qd, zero));
    return d;
  };
  const JointState s0 = trajectory(0.0);
  Vector6d x;
  x << s0.q + dq0, s0.qd;
  const auto steps = static_cast<long>(std::llround(kTEnd / h));
  const auto every = static_cast<long>(std::llround(sample / h));
  std::vector<double> worst{dq0.cwiseAbs().maxCoeff()};
  double running = worst.front();
  for (long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * h;
    const Vector6d k1 = rate(t, x), k2 = rate(t + h / 2, x + h / 2 * k1),
                   k3 = rate(t + h / 2, x + h / 2 * k2), k4 = rate(t + h, x + h * k3);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    const double e = (x.head<3>() - trajectory(t + h).q).cwiseAbs().maxCoeff();
    running = std::isfinite(e) ? std::max(running, e) : INFINITY;
    if ((k + 1) % every == 0) worst.push_back(running);
  }
  return worst;
}

/// Largest |q - q_Eq3| over the samples with t <= tMax, from sampled joint columns.
double jointErrorUpTo(const std::vector<double>& t, const std::array<std::vector<double>, 3>& q,
                      double tMax) {
  double worst = 0.0;
  for (size_t i = 0; i < t.size() && t[i] <= tMax + 1e-12; ++i)
    for (int j = 0; j < 3; ++j)
      worst = std::max(worst, std::abs(q[static_cast<size_t>(j)][i] - trajectory(t[i]).q(j)));
  return worst;
}

/// First sample time at which |q - q_Eq3| exceeds `bound` (t_end + 1 if never).
double firstExceeding(const std::vector<double>& t, const std::array<std::vector<double>, 3>& q,
                      double bound) {
  for (size_t i = 0; i < t.size(); ++i)
    for (int j = 0; j < 3; ++j)
      if (!(std::abs(q[static_cast<size_t>(j)][i] - trajectory(t[i]).q(j)) <= bound)) return t[i];
  return kTEnd + 1.0;
}

TEST(RobotForward, Eq3IsAnUnstableSolutionOfTheEffortDrivenRobot) {
  // Independent of Ergon: RK4 (h = 1e-3 s) of the reference dynamics with the exact efforts.
  // From the exact start, only round-off and the RK4 truncation perturb the motion.
  const std::vector<double> exact = referenceForwardErrors(1e-3, 0.5, Eigen::Vector3d::Zero());
  ASSERT_EQ(exact.size(), 41u);
  report("reference RK4, exact start: joint error over 0..1 s", exact[2]);
  report("reference RK4, exact start: joint error over 0..2 s", exact[4]);
  report("reference RK4, exact start: joint error over 0..3 s", exact[6]);
  report("reference RK4, exact start: joint error over 0..20 s", exact[40]);
  // It follows Eq. 3 closely at first ...
  EXPECT_LT(exact[4], 1e-5);
  // ... and a perturbation of 1e-12 rad on theta2(0) grows by more than 1e6 within 2 s
  // (an unstable mode with a growth rate near 10/s): 1e-5 over 20 s is out of reach of any
  // open-loop forward simulation (the round-off alone reaches O(1) before 5 s).
  const std::vector<double> perturbed =
      referenceForwardErrors(1e-3, 0.5, Eigen::Vector3d(0.0, 1e-12, 0.0));
  report("reference RK4, theta2(0) + 1e-12 rad: joint error over 0..2 s", perturbed[4]);
  report("reference RK4, theta2(0) + 1e-12 rad: growth factor over 2 s", perturbed[4] / 1e-12);
  EXPECT_GT(perturbed[4], 1e6 * 1e-12);
  EXPECT_GT(exact[40], 1e-2);
}

TEST(RobotForward, ModelMatchesTheKinematicRobotAtTheStart) {
  // The same bodies as robot.bgm, and p_init/h_init (the momenta of Eq. 3 at t = 0 written in
  // the model) equal to the kinematic robot's momenta at t = 0.
  ForwardModelCopy copy;
  const dae::BuiltModel forward = dae::buildModel(copy.file(), ForwardModelCopy::options());
  const RobotRun kinematic = kinematicRunAll();
  expectFullRobotRun(kinematic);
  for (const char* p :
       {"link1.m", "link2.m", "link3.m", "joint1.q_init", "joint2.q_init", "joint3.q_init"}) {
    SCOPED_TRACE(p);
    ASSERT_TRUE(forward.flat.parameters.count(p));
    EXPECT_EQ(forward.flat.parameters.at(p), kinematic.model.flat.parameters.at(p));
  }
  double worst = 0.0;
  int compared = 0;
  for (int i = 1; i <= 3; ++i) {
    for (const char* storage : {"mass", "inertia"}) {
      for (int k = 1; k <= 3; ++k) {
        const std::string name =
            "link" + std::to_string(i) + "." + storage + ".p[" + std::to_string(k) + "]";
        SCOPED_TRACE(name);
        const int index = unknownIndex(forward, name);
        ASSERT_GE(index, 0);
        const double given = forward.dae->startValues()[static_cast<size_t>(index)];
        // Both robots are built from body.bgm: the same names.
        const double expected = kinematic.column(name).front();
        worst = std::max(worst, std::abs(given - expected));
        EXPECT_NEAR(given, expected, 1e-15);
        ++compared;
      }
    }
  }
  report("forward model p_init/h_init vs kinematic momenta at t = 0, max [kg m/s or kg m^2/s]",
         worst);
  EXPECT_EQ(compared, 18);
}

// The ordinary path, as `ergon run`: the index reduction makes 17 body momenta algebraic
// and keeps the joint rates as states (joint2.ax.f1, joint3.ax.f1 without a given start, and
// link1.inertia.p[3] for joint 1); the model's p_init/h_init reach them through
// dae::transferStartValues. The bound is 1e-5 over the first
// 1.5 s, not 20 s: Eq. 3 is unstable (Eq3IsAnUnstableSolutionOfTheEffortDrivenRobot).
TEST(RobotForward, FollowsEq3WithTheModelSettings) {
  ForwardModelCopy copy;
  const RobotRun run = runModel(copy.file(), ForwardModelCopy::options());
  expectFullRobotRun(run);
  const auto t = run.column("t");
  const std::array<std::vector<double>, 3> q{run.column("theta1"), run.column("theta2"),
                                             run.column("d3")};
  report("forward model, standard start: joint error over 0..1.5 s",
         jointErrorUpTo(t, q, kHorizon));
  report("forward model, standard start: joint error over 0..20 s", jointErrorUpTo(t, q, kTEnd));
  EXPECT_LE(jointErrorUpTo(t, q, kHorizon), 1e-5);
}

TEST(RobotForward, FollowsEq3FromAConsistentStart) {
  // Works around the start problem above: the solver gets, for every unknown of the
  // forward model that the kinematic robot also has, that robot's value at t = 0 (the
  // joint rates of Eq. 3 among them); dummy derivatives start at 0. IDACalcIC then corrects
  // the algebraic unknowns and the derivatives from there. Model run settings otherwise.
  ForwardModelCopy copy;
  const dae::BuiltModel forward = dae::buildModel(copy.file(), ForwardModelCopy::options());
  const RobotRun kinematic = kinematicRunAll();
  expectFullRobotRun(kinematic);
  std::vector<double> y0 = forward.dae->startValues();
  int taken = 0;
  const auto& columns = kinematic.result.table.columns;
  for (int i = 0; i < forward.dae->size(); ++i) {
    auto it = std::find(columns.begin(), columns.end(), forward.dae->variableName(i));
    if (it == columns.end()) continue;
    y0[static_cast<size_t>(i)] =
        kinematic.result.table.rows.front()[static_cast<size_t>(it - columns.begin())];
    ++taken;
  }
  report("forward model unknowns started from the kinematic robot", taken);
  // The joint rates are among them: those of joints 2 and 3 and link 1's angular momentum
  // about joint 1's axis, all three states of the forward model.
  for (const char* rate : {"joint2.ax.f1", "joint3.ax.f1", "link1.inertia.p[3]"}) {
    const int index = unknownIndex(forward, rate);
    ASSERT_GE(index, 0) << rate;
    EXPECT_EQ(forward.dae->differentialIds()[static_cast<size_t>(index)], 1.0) << rate;
  }
  // Integrate, sampling the declared outputs every 0.01 s.
  const sim::RunRequest request = sim::defaultRequest(forward);
  dae::OutputEvaluator outputs(forward.outputExpressions, forward.solvedSystem.tables);
  std::vector<double> values(static_cast<size_t>(outputs.size()));
  std::vector<double> t;
  std::map<std::string, std::vector<double>> columnsOut;
  auto sink = [&](double time, const double* y, const double* yp) {
    outputs.evaluate(time, y, yp, values.data());
    t.push_back(time);
    for (size_t k = 0; k < values.size(); ++k)
      columnsOut[forward.outputNames[k]].push_back(values[k]);
  };
  const std::vector<double> yp0(y0.size(), 0.0);
  const solver::RunResult result = solver::integrate(*forward.dae, y0, yp0, request.solver, sink);
  report("forward model run: steps", static_cast<double>(result.statistics.steps));
  // Not asserted Finished over 20 s: the motion leaves Eq. 3 (instability) and may end anywhere.
  const std::array<std::vector<double>, 3> q{columnsOut["theta1"], columnsOut["theta2"],
                                             columnsOut["d3"]};
  ASSERT_GE(t.size(), 201u) << result.message;
  EXPECT_TRUE(result.warnings.empty()) << result.warnings.front();
  // The joint efforts are the table values.
  double effortError = 0.0;
  for (size_t i = 0; i < t.size(); ++i)
    for (int j = 0; j < 3; ++j)
      effortError = std::max(effortError,
                             std::abs(columnsOut[kEffortFiles[j]][i] - referenceEfforts(t[i])(j)));
  report("forward model: |effort - RNEA| at the samples", effortError);
  EXPECT_LE(effortError, 1e-12);
  // Joint errors: 1e-5 over 20 s is out of reach (Eq3IsAnUnstableSolutionOfTheEffortDrivenRobot);
  // the bound holds over the first kHorizon seconds, while the unstable mode amplifies the
  // solver's and the tables' errors by about 1e4 per second.
  const double errorHorizon = jointErrorUpTo(t, q, kHorizon);
  report("forward model, consistent start: joint error over 0..1 s", jointErrorUpTo(t, q, 1.0));
  report("forward model, consistent start: joint error over 0..1.5 s", errorHorizon);
  report("forward model, consistent start: joint error over 0..2 s", jointErrorUpTo(t, q, 2.0));
  report("forward model, consistent start: joint error over 0..20 s", jointErrorUpTo(t, q, kTEnd));
  report("forward model, consistent start: first t with joint error > 1e-5 [s]",
         firstExceeding(t, q, 1e-5));
  report("forward model run: status (0 finished, 1 failed)",
         result.status == solver::RunStatus::Finished ? 0 : 1);
  EXPECT_LE(errorHorizon, 1e-5);
}

}  // namespace
}  // namespace ergon::robot_test
