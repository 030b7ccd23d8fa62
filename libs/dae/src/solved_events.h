#pragma once
// The switching points of a built model's integrated equations and its own events, over the
// solved unknowns: found by the build, while the equations and the flat model are there.

#include "ergon/dae/model_build.h"

namespace ergon::dae::detail {

/// Fills `model.switching` from the solved equations and `model.events` from the flat
/// model's events. Throws InputError for an event whose condition is not one comparison or
/// that reinitialises a variable the solver does not integrate as a state.
void solveEvents(BuiltModel& model);

}  // namespace ergon::dae::detail
