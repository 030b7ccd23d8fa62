// Oracle check of robot_mujoco_benchmark's CSV: its joints against Eq. 3, its efforts against
// the tests' recursive Newton-Euler (tests/robot/rnea.cpp) within 1e-8 of each effort's peak,
// its tip against Eq. 2 within 1e-9 m. Given `ergon run`'s CSV of models/robot-rrp/robot.bgm
// as well, it checks that every MuJoCo column is there under the same name with the same
// meaning: efforts within 1e-6 of the peak (the bound of tests/robot/efforts_test.cpp), joints
// and tip within 1e-6 m or rad. Prints the largest errors; exit status 1 on a failed check.
// Usage: robot_mujoco_check MUJOCO.csv [ERGON.csv]

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

#include "csv_table.h"
#include "rnea.h"

namespace {

using ergon::bench::CsvTable;

// The columns of the MuJoCo program, in its order.
const char* const kColumns[] = {"t",    "theta1", "theta2", "d3", "tau1",
                                "tau2", "F3",     "px",     "py", "pz"};

/// Prints one measured error against its limit; false if over it (or not finite).
bool verdict(const std::string& what, double error, double limit) {
  const bool pass = std::isfinite(error) && error <= limit;
  std::printf("%-34s %.3e (limit %.3e)%s\n", what.c_str(), error, limit, pass ? "" : "  FAILED");
  return pass;
}

/// MuJoCo's CSV against Eq. 3, the RNEA efforts and Eq. 2.
bool checkAgainstOracles(const CsvTable& mujoco) {
  bool ok = true;
  if (mujoco.rows.size() != 2001) {
    std::printf("%zu rows instead of 2001\n", mujoco.rows.size());
    return false;
  }
  for (int c = 0; c < 10; ++c)
    if (mujoco.column(kColumns[c]) != c) {
      std::printf("column %d is not %s\n", c, kColumns[c]);
      return false;
    }
  // Largest errors over the samples, and the efforts' peaks.
  double timeError = 0.0, jointError = 0.0, tipError = 0.0;  // [s], [rad or m], [m]
  double effortError[3] = {0, 0, 0}, peak[3] = {0, 0, 0};    // [N m, N m, N]
  for (std::size_t k = 0; k < mujoco.rows.size(); ++k) {
    const auto& row = mujoco.rows[k];
    const double t = row[0];  // [s]
    timeError = std::max(timeError, std::abs(t - 0.01 * static_cast<double>(k)));
    const ergon::robot_test::JointState s = ergon::robot_test::trajectory(t);
    const Eigen::Vector3d efforts = ergon::robot_test::rnea(s.q, s.qd, s.qdd);
    const Eigen::Vector3d tip = ergon::robot_test::tipEq2(s.q);
    for (int j = 0; j < 3; ++j) {
      jointError = std::max(jointError, std::abs(row[1 + j] - s.q(j)));
      effortError[j] = std::max(effortError[j], std::abs(row[4 + j] - efforts(j)));
      peak[j] = std::max(peak[j], std::abs(efforts(j)));
      tipError = std::max(tipError, std::abs(row[7 + j] - tip(j)));
    }
  }
  ok = verdict("t against 0.01 k [s]", timeError, 1e-12) && ok;
  ok = verdict("joints against Eq. 3 [rad, m]", jointError, 1e-14) && ok;
  for (int j = 0; j < 3; ++j)
    ok = verdict(std::string(kColumns[4 + j]) + " against RNEA / peak", effortError[j] / peak[j],
                 1e-8) &&
         ok;
  ok = verdict("tip against Eq. 2 [m]", tipError, 1e-9) && ok;
  return ok;
}

/// MuJoCo's columns against the same names in `ergon run`'s CSV.
bool checkAgainstErgon(const CsvTable& mujoco, const CsvTable& ergon) {
  if (ergon.rows.size() != mujoco.rows.size()) {
    std::printf("ergon: %zu rows, MuJoCo: %zu\n", ergon.rows.size(), mujoco.rows.size());
    return false;
  }
  bool ok = true;
  for (int c = 0; c < 10; ++c) {
    const int e = ergon.column(kColumns[c]);
    if (e < 0) {
      std::printf("ergon's CSV has no column %s\n", kColumns[c]);
      ok = false;
      continue;
    }
    // Largest difference, relative to the peak for the efforts.
    double error = 0.0, peak = 0.0;
    for (std::size_t k = 0; k < mujoco.rows.size(); ++k) {
      error =
          std::max(error, std::abs(mujoco.rows[k][c] - ergon.rows[k][static_cast<std::size_t>(e)]));
      peak = std::max(peak, std::abs(mujoco.rows[k][c]));
    }
    const bool effort = c >= 4 && c <= 6;
    ok = verdict(std::string(kColumns[c]) + (effort ? " ergon - MuJoCo / peak" : " ergon - MuJoCo"),
                 effort ? error / peak : error, c == 0 ? 1e-12 : 1e-6) &&
         ok;
  }
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: robot_mujoco_check MUJOCO.csv [ERGON.csv]\n");
    return 2;
  }
  try {
    const CsvTable mujoco = ergon::bench::readCsv(argv[1]);
    bool ok = checkAgainstOracles(mujoco);
    if (argc == 3) ok = checkAgainstErgon(mujoco, ergon::bench::readCsv(argv[2])) && ok;
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "robot_mujoco_check: %s\n", e.what());
    return 2;
  }
}
