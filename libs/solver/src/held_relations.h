#pragma once
// The modes of a run's held relations (discontinuity locking, DaeSystem::relationCount): the
// value of each relation of the unknowns that the residual and the Jacobian read between
// events, and the root functions that find where one switches.
//
// - At the start every relation takes its value at the consistent start point (the start
//   values are made consistent with the modes, the modes taken again there, until they agree).
// - A relation switches at a zero crossing of its switching function g, to the side the
//   crossing went (not by evaluating the relation there, where g is 0 to rounding).
// - After the restart's consistent values the others are looked at again (event iteration):
//   one switches only when its g has passed its zero by more than the hysteresis
//   eps = kRelativeHysteresis |operands| + atol in the other direction (an algebraic unknown
//   that jumped at the event), so that a relation sitting at its threshold does not switch
//   back and forth.
// - A relation left on the other side of its zero within the hysteresis has the root function
//   g + s eps (s the side of its held value), so that it switches when g has passed the zero
//   by eps; every other root function is g itself, whose zeros are the exact switching points.

#include <vector>

#include "ergon/solver/dae_system.h"

namespace ergon::solver {

class HeldModes {
 public:
  /// The modes of `system`'s relations (none when it has none); atol [unit of the unknowns]
  /// is the hysteresis' absolute part.
  HeldModes(const DaeSystem& system, double atol);
  int count() const { return static_cast<int>(modes_.size()); }
  /// The mode array, to bind to the run's workspaces (DaeSystem::holdRelations).
  const double* modes() const { return modes_.data(); }

  /// Every relation takes its value at (t, y, y'); returns whether one changed.
  bool takeValues(DaeWorkspace& ws, double t, const double* y, const double* yp);
  /// At a state event: the relations whose root function crossed (crossed[k] +1 rising, -1
  /// falling, 0 not) take the value on the side the crossing went; returns whether one did.
  bool switchCrossed(const int* crossed);
  /// At (t, y, y') after an event: a relation whose value there differs from its mode and
  /// whose g is past its zero by more than the hysteresis takes that value; returns whether
  /// one did.
  bool switchPastHysteresis(DaeWorkspace& ws, double t, const double* y, const double* yp);
  /// At the start (t, y, y'): a relation whose g is at its zero there, within the hysteresis,
  /// takes its value at (tPast, yPast, y'), just past the start; returns whether one changed.
  bool switchAtStart(DaeWorkspace& ws, double t, const double* y, const double* yp, double tPast,
                     const double* yPast);
  /// At a restart (t, y, y'): the root functions' offsets, so that each has its held side's
  /// sign there.
  void settle(DaeWorkspace& ws, double t, const double* y, const double* yp);
  /// The root functions at (t, y, y') into r[0..count()).
  void roots(DaeWorkspace& ws, double t, const double* y, const double* yp, double* r);

 private:
  // The hysteresis of relation k for an operand size `scale`.
  double hysteresis(double scale) const;

  const DaeSystem& system_;
  double atol_ = 0.0;
  std::vector<double> modes_;
  std::vector<double> offsets_;  ///< added to g in the root functions
  std::vector<double> values_, g_, scales_;
};

}  // namespace ergon::solver
