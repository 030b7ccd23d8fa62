#pragma once
// Hand-written DaeSystems for the solver tests: residual and Jacobian given as lambdas.

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ergon/solver/dae_system.h"
#include "ergon/solver/ida_solver.h"

namespace ergon::solver::test {

using ResidualFn = std::function<void(double t, const double* y, const double* yp, double* r)>;
using JacobianFn =
    std::function<void(double t, const double* y, const double* yp, double cj, double* values)>;

/// A DaeSystem built from lambdas, a CSC pattern and the differential flags.
class LambdaSystem : public DaeSystem {
 public:
  LambdaSystem(SparsePattern pattern, std::vector<double> ids, ResidualFn residual,
               JacobianFn jacobian)
      : pattern_(std::move(pattern)),
        ids_(std::move(ids)),
        residual_(std::move(residual)),
        jacobian_(std::move(jacobian)) {}

  int size() const override { return pattern_.n; }
  std::unique_ptr<DaeWorkspace> makeWorkspace() const override {
    return std::make_unique<DaeWorkspace>();
  }
  void residual(DaeWorkspace& /*ws*/, double t, const double* y, const double* yp,
                double* r) const override {
    residual_(t, y, yp, r);
  }
  const SparsePattern& jacobianPattern() const override { return pattern_; }
  void jacobian(DaeWorkspace& /*ws*/, double t, const double* y, const double* yp, double cj,
                double* values) const override {
    jacobian_(t, y, yp, cj, values);
  }
  const std::vector<double>& differentialIds() const override { return ids_; }
  std::string variableName(int i) const override { return "x" + std::to_string(i); }
  std::string variableElement(int i) const override { return "element" + std::to_string(i); }
  std::string equationElement(int i) const override { return "equation" + std::to_string(i); }

 private:
  SparsePattern pattern_;
  std::vector<double> ids_;
  ResidualFn residual_;
  JacobianFn jacobian_;
};

/// Dense n x n pattern (every entry present), column-major.
inline SparsePattern densePattern(int n) {
  SparsePattern pattern;
  pattern.n = n;
  for (int column = 0; column < n; ++column) {
    pattern.columnStart.push_back(column * n);
    for (int row = 0; row < n; ++row)
      pattern.rowIndex.push_back(row);
  }
  pattern.columnStart.push_back(n * n);
  return pattern;
}

/// The samples a run delivered.
struct Samples {
  std::vector<double> t;               ///< [s]
  std::vector<std::vector<double>> y;  ///< y[k] at t[k]
  std::vector<std::vector<double>> yp;
  SampleSink sink(int n) {
    return [this, n](double time, const double* values, const double* rates) {
      t.push_back(time);
      y.emplace_back(values, values + n);
      yp.emplace_back(rates, rates + n);
    };
  }
};

/// y' = -k y with k [1/s], the exact solution y0 exp(-k t).
inline LambdaSystem decaySystem(double k) {
  SparsePattern pattern{1, {0, 1}, {0}};
  return LambdaSystem(
      pattern, {1.0},
      [k](double, const double* y, const double* yp, double* r) { r[0] = yp[0] + k * y[0]; },
      [k](double, const double*, const double*, double cj, double* v) { v[0] = k + cj; });
}

/// Index-1 DAE: x' = -x + z, 0 = z - 2x (so x = x0 e^t, z = 2 x); x differential, z
/// algebraic.
inline LambdaSystem index1System() {
  return LambdaSystem(
      densePattern(2), {1.0, 0.0},
      [](double, const double* y, const double* yp, double* r) {
        r[0] = yp[0] + y[0] - y[1];
        r[1] = y[1] - 2.0 * y[0];
      },
      [](double, const double*, const double*, double cj, double* v) {
        v[0] = 1.0 + cj;  // dr0/dx
        v[1] = -2.0;      // dr1/dx
        v[2] = -1.0;      // dr0/dz
        v[3] = 1.0;       // dr1/dz
      });
}

}  // namespace ergon::solver::test
