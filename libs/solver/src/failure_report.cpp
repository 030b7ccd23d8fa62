// Diagnosis of a failed IDASolve / IDACalcIC.

#include "failure_report.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include <nvector/nvector_serial.h>

#include "sundials_check.h"

namespace ergon::solver {

namespace {

// Flags after which a non-finite residual seen during the run explains the failure.
bool isResidualFailure(int flag) {
  return flag == IDA_REP_RES_ERR || flag == IDA_RES_FAIL || flag == IDA_FIRST_RES_FAIL ||
         flag == IDA_NO_RECOVERY;
}

// Flags that a singular iteration matrix can cause.
bool isLinearFailure(int flag) {
  return flag == IDA_LSETUP_FAIL || flag == IDA_LSOLVE_FAIL || flag == IDA_NO_RECOVERY ||
         flag == IDA_CONV_FAIL;
}

// |error weight * estimated local error| per unknown; empty before the first step, when
// IDA has no local error estimate.
std::vector<double> weightedLocalErrors(void* ida, int n, SUNContext sunContext) {
  long steps = 0;
  if (IDAGetNumSteps(ida, &steps) != IDA_SUCCESS || steps <= 0) return {};
  VectorPtr weights(N_VNew_Serial(n, sunContext));
  VectorPtr errors(N_VNew_Serial(n, sunContext));
  if (!weights || !errors) return {};
  if (IDAGetErrWeights(ida, weights.get()) != IDA_SUCCESS) return {};
  if (IDAGetEstLocalErrors(ida, errors.get()) != IDA_SUCCESS) return {};
  const double* w = N_VGetArrayPointer(weights.get());
  const double* e = N_VGetArrayPointer(errors.get());
  std::vector<double> weighted(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double value = std::abs(w[i] * e[i]);
    weighted[static_cast<std::size_t>(i)] = std::isfinite(value) ? value : HUGE_VAL;
  }
  return weighted;
}

// Among `candidates` (all unknowns when empty), the one with the largest weighted local
// error; the first candidate when there is no estimate; -1 when there is nothing to choose.
int worstOf(const std::vector<double>& weighted, const std::vector<int>& candidates, int n) {
  std::vector<int> pool = candidates;
  if (pool.empty() && !weighted.empty())
    for (int i = 0; i < n; ++i)
      pool.push_back(i);
  if (pool.empty()) return -1;
  if (weighted.empty()) return pool.front();
  int worst = -1;
  double largest = 0.0;
  for (int i : pool) {
    if (weighted[static_cast<std::size_t>(i)] > largest) {
      largest = weighted[static_cast<std::size_t>(i)];
      worst = i;
    }
  }
  return worst >= 0 ? worst : (candidates.empty() ? -1 : pool.front());
}

// Unknowns that appear in equation `row` of the pattern.
std::vector<int> unknownsOfEquation(const SparsePattern& pattern, int row) {
  std::vector<int> unknowns;
  for (int column = 0; column < pattern.n; ++column)
    for (int k = pattern.columnStart[column]; k < pattern.columnStart[column + 1]; ++k)
      if (pattern.rowIndex[k] == row) unknowns.push_back(column);
  return unknowns;
}

// An unknown whose column or an equation whose row of the iteration matrix is zero at
// (t, y, y'): {column, -1} or {-1, row}; {-1, -1} when none is found (or the system throws,
// which the diagnosis then ignores).
std::pair<int, int> zeroColumnOrRow(void* ida, const DaeSystem& system, DaeWorkspace& workspace,
                                    double t, N_Vector y, N_Vector yp) {
  const SparsePattern& pattern = system.jacobianPattern();
  double cj = 0.0;  // [1/s]
  if (IDAGetCurrentCj(ida, &cj) != IDA_SUCCESS || !(cj > 0.0)) cj = 1.0;
  std::vector<double> values(static_cast<std::size_t>(pattern.nonZeros()));
  try {
    system.jacobian(workspace, t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), cj, values.data());
  } catch (...) {
    return {-1, -1};
  }
  std::vector<bool> rowUsed(static_cast<std::size_t>(pattern.n), false);
  int zeroColumn = -1;
  for (int column = 0; column < pattern.n; ++column) {
    bool used = false;
    for (int k = pattern.columnStart[column]; k < pattern.columnStart[column + 1]; ++k) {
      if (values[static_cast<std::size_t>(k)] == 0.0) continue;
      used = true;
      rowUsed[static_cast<std::size_t>(pattern.rowIndex[k])] = true;
    }
    if (!used && zeroColumn < 0) zeroColumn = column;
  }
  if (zeroColumn >= 0) return {zeroColumn, -1};
  for (int row = 0; row < pattern.n; ++row)
    if (!rowUsed[static_cast<std::size_t>(row)]) return {-1, row};
  return {-1, -1};
}

std::string describeVariable(const DaeSystem& system, int i) {
  return "'" + system.variableName(i) + "' of element '" + system.variableElement(i) + "'";
}

// Where a step's corrector or error test failed on unknown `worst`: advice when that
// unknown's error tolerance (rtol |y| + atol, from IDA's weight) is within kRoundingMargin
// units of rounding of the largest |y| among the unknowns of its equations (the size of the
// terms it is computed from): the Newton iteration of each step (its test at a fraction of
// that tolerance) then cannot get below their rounding, whatever the step (four-bar-free.bgm
// at atol 1e-15 fails at t = 2.5e-15 s so, four-bar.bgm at atol 1e-14 at 6.09 s). Empty
// otherwise.
std::string toleranceAdvice(void* ida, const SparsePattern& pattern, int flag, int worst,
                            N_Vector y, SUNContext sunContext) {
  constexpr double kRoundingMargin = 1e4;
  const int n = pattern.n;
  if ((flag != IDA_CONV_FAIL && flag != IDA_ERR_FAIL) || worst < 0 || worst >= n) return "";
  VectorPtr weights(N_VNew_Serial(n, sunContext));
  if (!weights || IDAGetErrWeights(ida, weights.get()) != IDA_SUCCESS) return "";
  const double weight = N_VGetArrayPointer(weights.get())[worst];  // [1/unit of the unknown]
  const double* values = N_VGetArrayPointer(y);
  double largest = 0.0;
  for (int k = pattern.columnStart[worst]; k < pattern.columnStart[worst + 1]; ++k)
    for (int i : unknownsOfEquation(pattern, pattern.rowIndex[k]))
      if (std::isfinite(values[i])) largest = std::max(largest, std::abs(values[i]));
  if (!(weight > 0.0) || !std::isfinite(weight) || largest == 0.0) return "";
  const double tolerance = 1.0 / weight;
  const double rounding = std::numeric_limits<double>::epsilon() * largest;
  if (tolerance > kRoundingMargin * rounding) return "";
  std::ostringstream out;
  out.precision(3);
  out << "; that unknown's error tolerance (" << tolerance
      << ") is close to the rounding of the model's values in its equations (largest |y| "
      << largest << ", rounding " << rounding
      << "), which the iteration of each step cannot get below: loosen the tolerances "
         "(--atol, the tolerance of unknowns near zero, or --rtol) by a factor of 10 or more";
  return out.str();
}

}  // namespace

FailureReport reportFailure(void* ida, const char* function, int flag, N_Vector y, N_Vector yp,
                            RunContext& context, SUNContext sunContext) {
  const DaeSystem& system = *context.system;
  const int n = system.size();
  FailureReport report;
  double reached = 0.0;  // [s]
  IDAGetCurrentTime(ida, &reached);
  report.time = reached;
  const std::vector<double> weighted = weightedLocalErrors(ida, n, sunContext);

  // What failed, when.
  std::ostringstream out;
  out.precision(10);
  out << "solver failed at t = " << reached << " s: " << function << " returned "
      << describeIdaFlag(flag);

  const bool residualNaN =
      context.nanRow >= 0 && (isResidualFailure(flag) || context.nanTime > reached);
  if (residualNaN) {
    // The equation whose residual is not finite, and the unknowns involved.
    out << "; the residual of equation " << context.nanRow << " (element '"
        << system.equationElement(context.nanRow) << "') is not finite at t = " << context.nanTime
        << " s";
    if (context.nanVariable >= 0) {
      out << " where unknown " << describeVariable(system, context.nanVariable) << " is not finite";
      report.worstVariable = context.nanVariable;
    } else {
      const std::vector<int> involved =
          unknownsOfEquation(system.jacobianPattern(), context.nanRow);
      report.worstVariable = worstOf(weighted, involved, n);
      if (report.worstVariable >= 0)
        out << "; it involves unknown " << describeVariable(system, report.worstVariable);
    }
  } else {
    // A zero column (unknown in no equation) or zero row of the iteration matrix.
    std::pair<int, int> zero{-1, -1};
    if (isLinearFailure(flag))
      zero = zeroColumnOrRow(ida, system, *context.workspace, reached, y, yp);
    if (zero.first >= 0) {
      report.worstVariable = zero.first;
      out << "; the iteration matrix is singular: unknown " << describeVariable(system, zero.first)
          << " appears in no equation";
    } else if (zero.second >= 0) {
      out << "; the iteration matrix is singular: equation " << zero.second << " (element '"
          << system.equationElement(zero.second) << "') depends on no unknown";
    }
    // Otherwise the unknown with the largest weighted local error.
    if (report.worstVariable < 0) {
      report.worstVariable = worstOf(weighted, {}, n);
      if (report.worstVariable >= 0)
        out << "; largest weighted local error in unknown "
            << describeVariable(system, report.worstVariable);
    }
  }

  out << toleranceAdvice(ida, system.jacobianPattern(), flag, report.worstVariable, y, sunContext);
  // IDA's own last error message.
  if (!context.errors.empty()) out << " [" << context.errors.back() << "]";
  report.message = out.str();
  return report;
}

}  // namespace ergon::solver
