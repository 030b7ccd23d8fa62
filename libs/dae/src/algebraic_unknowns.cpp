// The algebraic unknowns as functions of the states (see algebraic_unknowns.h): Newton on
// F(t, y, y') = 0 over the algebraic y and the differential y'.

#include "ergon/dae/algebraic_unknowns.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace ergon::dae {

namespace {
// Newton iterations at most, and the correction (relative to the point) that ends them.
constexpr int kMaxIterations = 6;
constexpr double kConverged = 1e-15;
}  // namespace

ConsistentSample::ConsistentSample(const CompiledDae& dae)
    : dae_(dae),
      workspace_(dae.makeWorkspace()),
      residual_(static_cast<size_t>(dae.size())),
      dy_(static_cast<size_t>(dae.jacobianPattern().nonZeros())),
      dyp_(dy_.size()) {}

void ConsistentSample::correct(double t, std::vector<double>& y, std::vector<double>& yp) {
  const int n = dae_.size();
  const auto& ids = dae_.differentialIds();
  const auto& pattern = dae_.jacobianPattern();
  std::vector<double> y1 = y, yp1 = yp;
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    dae_.residual(*workspace_, t, y1.data(), yp1.data(), residual_.data());
    dae_.jacobian(*workspace_, t, y1.data(), yp1.data(), 0.0, dy_.data());   // dF/dy
    dae_.jacobian(*workspace_, t, y1.data(), yp1.data(), 1.0, dyp_.data());  // + dF/dy'
    // Column c: dF/dy_c for an algebraic unknown, dF/dy'_c for a differential one.
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n);
    for (int c = 0; c < n; ++c) {
      const bool differential = ids[static_cast<size_t>(c)] != 0.0;
      for (int k = pattern.columnStart[static_cast<size_t>(c)];
           k < pattern.columnStart[static_cast<size_t>(c) + 1]; ++k) {
        const auto kk = static_cast<size_t>(k);
        J(pattern.rowIndex[kk], c) = differential ? dyp_[kk] - dy_[kk] : dy_[kk];
      }
    }
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(J);
    const Eigen::VectorXd step = lu.solve(-Eigen::Map<Eigen::VectorXd>(residual_.data(), n));
    if (!step.allFinite()) return;
    double size = 0.0, scale = 1.0;
    for (int c = 0; c < n; ++c) {
      const auto cc = static_cast<size_t>(c);
      double& value = ids[cc] != 0.0 ? yp1[cc] : y1[cc];
      value += step[c];
      size = std::max(size, std::fabs(step[c]));
      scale = std::max(scale, std::fabs(value));
    }
    if (size <= kConverged * scale) {
      y = y1;
      yp = yp1;
      return;
    }
  }
  // Not converged to rounding: kept when the residual did become small, else left alone.
  dae_.residual(*workspace_, t, y1.data(), yp1.data(), residual_.data());
  const double after = Eigen::Map<Eigen::VectorXd>(residual_.data(), n).lpNorm<Eigen::Infinity>();
  dae_.residual(*workspace_, t, y.data(), yp.data(), residual_.data());
  const double before = Eigen::Map<Eigen::VectorXd>(residual_.data(), n).lpNorm<Eigen::Infinity>();
  if (std::isfinite(after) && after < before) {
    y = y1;
    yp = yp1;
  }
}

}  // namespace ergon::dae
