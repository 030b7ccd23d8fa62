// The algebraic unknowns as functions of the states (see algebraic_unknowns.h): Newton on
// F(t, y, y') = 0 over the algebraic y and the differential y', and the tolerances the
// states' tolerances induce in the algebraic unknowns.

#include "algebraic_unknowns.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Sparse>

namespace ergon::solver {

namespace {

// Newton iterations at most for a sample, and the correction (relative to the point) that
// ends them.
constexpr int kMaxIterations = 20;
constexpr double kConverged = 1e-14;
// A step whose largest component is below this (relative to the point) is rounding.
constexpr double kRounding = 1e-12;
// The smallest fraction of a Newton step the line search tries.
constexpr double kSmallestFraction = 1.0 / 1024.0;

using SparseMatrix = Eigen::SparseMatrix<double>;

// F's Jacobian at (t, y, yp) in two parts over the pattern: the columns of the unknowns
// F = 0 is solved for (dF/dy' for a differential unknown, dF/dy for an algebraic one), and
// dF/dy for the differential unknowns (the states' influence).
struct JacobianParts {
  SparseMatrix free;
  SparseMatrix states;
};

JacobianParts jacobianParts(const DaeSystem& system, DaeWorkspace& workspace, double t,
                            const double* y, const double* yp) {
  const int n = system.size();
  const auto& ids = system.differentialIds();
  const auto& pattern = system.jacobianPattern();
  std::vector<double> dy(static_cast<size_t>(pattern.nonZeros()));
  std::vector<double> dyp(dy.size());
  system.jacobian(workspace, t, y, yp, 0.0, dy.data());   // dF/dy
  system.jacobian(workspace, t, y, yp, 1.0, dyp.data());  // dF/dy + dF/dy'
  std::vector<Eigen::Triplet<double>> free, states;
  for (int c = 0; c < n; ++c) {
    const bool differential = ids[static_cast<size_t>(c)] != 0.0;
    for (int k = pattern.columnStart[static_cast<size_t>(c)];
         k < pattern.columnStart[static_cast<size_t>(c) + 1]; ++k) {
      const auto kk = static_cast<size_t>(k);
      const int row = pattern.rowIndex[kk];
      free.emplace_back(row, c, differential ? dyp[kk] - dy[kk] : dy[kk]);
      if (differential) states.emplace_back(row, c, dy[kk]);
    }
  }
  JacobianParts parts{SparseMatrix(n, n), SparseMatrix(n, n)};
  parts.free.setFromTriplets(free.begin(), free.end());
  parts.states.setFromTriplets(states.begin(), states.end());
  return parts;
}

// The largest |F_i| at (t, y, yp).
double residualSize(const DaeSystem& system, DaeWorkspace& workspace, double t,
                    const std::vector<double>& y, const std::vector<double>& yp,
                    std::vector<double>& r) {
  system.residual(workspace, t, y.data(), yp.data(), r.data());
  double size = 0.0;
  for (double v : r)
    size = std::isfinite(v) ? std::max(size, std::fabs(v)) : INFINITY;
  return size;
}

}  // namespace

struct ConsistentSample::Data {
  const DaeSystem& system;
  std::unique_ptr<DaeWorkspace> workspace;
  std::vector<double> residual;
};

ConsistentSample::ConsistentSample(const DaeSystem& system)
    : data_(new Data{system, system.makeWorkspace(),
                     std::vector<double>(static_cast<size_t>(system.size()))}) {}

ConsistentSample::~ConsistentSample() = default;

void ConsistentSample::holdRelations(const double* modes) {
  data_->system.holdRelations(*data_->workspace, modes);
}

bool ConsistentSample::correct(double t, std::vector<double>& y, std::vector<double>& yp) {
  const DaeSystem& system = data_->system;
  const int n = system.size();
  const auto& ids = system.differentialIds();
  std::vector<double>& r = data_->residual;
  std::vector<double> y1 = y, yp1 = yp;
  double size1 = residualSize(system, *data_->workspace, t, y1, yp1, r);
  const double size0 = size1;
  bool converged = size1 == 0.0;
  for (int iteration = 0; iteration < kMaxIterations && !converged; ++iteration) {
    system.residual(*data_->workspace, t, y1.data(), yp1.data(), r.data());
    const JacobianParts parts = jacobianParts(system, *data_->workspace, t, y1.data(), yp1.data());
    Eigen::SparseLU<SparseMatrix> lu(parts.free);
    if (lu.info() != Eigen::Success) break;
    const Eigen::VectorXd step = lu.solve(-Eigen::Map<const Eigen::VectorXd>(r.data(), n));
    if (lu.info() != Eigen::Success || !step.allFinite()) break;
    // Line search: the full step, else halved until the largest residual decreases.
    std::vector<double> y2, yp2;
    double size2 = INFINITY;
    for (double fraction = 1.0; fraction >= kSmallestFraction; fraction *= 0.5) {
      y2 = y1;
      yp2 = yp1;
      for (int c = 0; c < n; ++c) {
        const auto cc = static_cast<size_t>(c);
        (ids[cc] != 0.0 ? yp2[cc] : y2[cc]) += fraction * step[c];
      }
      size2 = residualSize(system, *data_->workspace, t, y2, yp2, r);
      if (size2 < size1) break;
    }
    if (!(size2 < size1)) {
      // No decrease: converged when the step is below rounding already.
      double largest = 0.0, scale = 1.0;
      for (int c = 0; c < n; ++c) {
        const auto cc = static_cast<size_t>(c);
        largest = std::max(largest, std::fabs(step[c]));
        scale = std::max(scale, std::fabs(ids[cc] != 0.0 ? yp1[cc] : y1[cc]));
      }
      converged = largest <= kRounding * scale;
      break;
    }
    y1 = std::move(y2);
    yp1 = std::move(yp2);
    size1 = size2;
    double largest = 0.0, scale = 1.0;
    for (int c = 0; c < n; ++c) {
      const auto cc = static_cast<size_t>(c);
      largest = std::max(largest, std::fabs(step[c]));
      scale = std::max(scale, std::fabs(ids[cc] != 0.0 ? yp1[cc] : y1[cc]));
    }
    converged = largest <= kConverged * scale || size1 == 0.0;
  }
  // Kept when converged or at least closer to F = 0 than before.
  if (converged || size1 < size0) {
    y = y1;
    yp = yp1;
  }
  return converged;
}

std::vector<double> stateInducedTolerances(const DaeSystem& system, double t,
                                           const std::vector<double>& y,
                                           const std::vector<double>& yp, double rtol,
                                           double atol) {
  const int n = system.size();
  const auto& ids = system.differentialIds();
  if (std::all_of(ids.begin(), ids.end(), [](double id) { return id != 0.0; })) return {};
  auto workspace = system.makeWorkspace();
  const JacobianParts parts = jacobianParts(system, *workspace, t, y.data(), yp.data());
  Eigen::SparseLU<SparseMatrix> lu(parts.free);
  if (lu.info() != Eigen::Success) return {};
  // dz/dx_j = -(free part)^-1 dF/dx_j, column by column; |dz/dx_j| times x_j's tolerance
  // summed over the states.
  std::vector<double> induced(static_cast<size_t>(n), 0.0);
  for (int j = 0; j < n; ++j) {
    if (ids[static_cast<size_t>(j)] == 0.0 || parts.states.col(j).nonZeros() == 0) continue;
    const Eigen::VectorXd column = -Eigen::VectorXd(parts.states.col(j));
    const Eigen::VectorXd sensitivity = lu.solve(column);
    if (lu.info() != Eigen::Success || !sensitivity.allFinite()) return {};
    const double tolerance = rtol * std::fabs(y[static_cast<size_t>(j)]) + atol;
    for (int i = 0; i < n; ++i)
      if (ids[static_cast<size_t>(i)] == 0.0)
        induced[static_cast<size_t>(i)] += std::fabs(sensitivity[i]) * tolerance;
  }
  std::vector<double> tolerances(static_cast<size_t>(n), atol);
  for (int i = 0; i < n; ++i)
    if (ids[static_cast<size_t>(i)] == 0.0)
      tolerances[static_cast<size_t>(i)] = std::max(atol, induced[static_cast<size_t>(i)]);
  return tolerances;
}

}  // namespace ergon::solver
