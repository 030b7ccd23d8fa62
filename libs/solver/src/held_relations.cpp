// The modes of a run's held relations (see held_relations.h).

#include "held_relations.h"

#include <cmath>
#include <cstddef>

namespace ergon::solver {

namespace {

// The hysteresis relative to a relation's operand size (the rest is atol).
constexpr double kRelativeHysteresis = 1e-9;

}  // namespace

HeldModes::HeldModes(const DaeSystem& system, double atol)
    : system_(system),
      atol_(atol),
      modes_(static_cast<std::size_t>(system.relationCount()), 0.0),
      offsets_(modes_.size(), 0.0),
      values_(modes_.size()),
      g_(modes_.size()),
      scales_(modes_.size()) {}

double HeldModes::hysteresis(double scale) const {
  return kRelativeHysteresis * std::fabs(scale) + atol_;
}

// Every mode from the relations' values at the point.
bool HeldModes::takeValues(DaeWorkspace& ws, double t, const double* y, const double* yp) {
  if (modes_.empty()) return false;
  system_.evaluateRelations(ws, t, y, yp, values_.data(), nullptr, nullptr);
  bool changed = false;
  for (std::size_t k = 0; k < modes_.size(); ++k) {
    changed = changed || modes_[k] != values_[k];
    modes_[k] = values_[k];
    offsets_[k] = 0.0;
  }
  return changed;
}

// The crossed relations to the side of their crossing.
bool HeldModes::switchCrossed(const int* crossed) {
  bool changed = false;
  for (std::size_t k = 0; k < modes_.size(); ++k) {
    if (crossed[k] == 0) continue;
    const double value = system_.relationValueOnSide(static_cast<int>(k), crossed[k]);
    changed = changed || modes_[k] != value;
    modes_[k] = value;
    offsets_[k] = 0.0;
  }
  return changed;
}

// Event iteration: the relations clearly on the other side of their zero.
bool HeldModes::switchPastHysteresis(DaeWorkspace& ws, double t, const double* y,
                                     const double* yp) {
  if (modes_.empty()) return false;
  system_.evaluateRelations(ws, t, y, yp, values_.data(), g_.data(), scales_.data());
  bool changed = false;
  for (std::size_t k = 0; k < modes_.size(); ++k) {
    if (values_[k] == modes_[k] || !(std::fabs(g_[k]) > hysteresis(scales_[k]))) continue;
    modes_[k] = values_[k];
    offsets_[k] = 0.0;
    changed = true;
  }
  return changed;
}

// The relations at their zero at the start, from just past it.
bool HeldModes::switchAtStart(DaeWorkspace& ws, double t, const double* y, const double* yp,
                              double tPast, const double* yPast) {
  if (modes_.empty()) return false;
  system_.evaluateRelations(ws, t, y, yp, nullptr, g_.data(), scales_.data());
  std::vector<double> atZero(modes_.size());
  for (std::size_t k = 0; k < modes_.size(); ++k)
    atZero[k] = std::fabs(g_[k]) <= hysteresis(scales_[k]) ? 1.0 : 0.0;
  system_.evaluateRelations(ws, tPast, yPast, yp, values_.data(), nullptr, nullptr);
  bool changed = false;
  for (std::size_t k = 0; k < modes_.size(); ++k) {
    if (atZero[k] == 0.0 || values_[k] == modes_[k]) continue;
    modes_[k] = values_[k];
    offsets_[k] = 0.0;
    changed = true;
  }
  return changed;
}

// A root function whose held side disagrees with the sign of g is moved by the hysteresis.
void HeldModes::settle(DaeWorkspace& ws, double t, const double* y, const double* yp) {
  if (modes_.empty()) return;
  system_.evaluateRelations(ws, t, y, yp, nullptr, g_.data(), scales_.data());
  for (std::size_t k = 0; k < modes_.size(); ++k) {
    const int side = system_.relationSide(static_cast<int>(k), modes_[k]);
    const bool against = (side > 0 && g_[k] < 0.0) || (side < 0 && g_[k] > 0.0);
    offsets_[k] = against ? side * std::fmax(hysteresis(scales_[k]), 2.0 * std::fabs(g_[k])) : 0.0;
  }
}

void HeldModes::roots(DaeWorkspace& ws, double t, const double* y, const double* yp, double* r) {
  if (modes_.empty()) return;
  system_.evaluateRelations(ws, t, y, yp, nullptr, r, nullptr);
  for (std::size_t k = 0; k < modes_.size(); ++k)
    r[k] += offsets_[k];
}

}  // namespace ergon::solver
