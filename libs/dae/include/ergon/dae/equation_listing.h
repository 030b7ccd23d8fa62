#pragma once
// The generated equations of a built model as readable text: parameters, unknowns, the
// equations F(t, y, y') = 0 the solver integrates, index reduction, eliminated unknowns and
// outputs. `ergon equations` prints it; the editor's "Equations" window shows it.

#include <string>

#include "ergon/dae/model_build.h"

namespace ergon::dae {

/// The listing; `title` names the model in its first line.
std::string equationListing(const BuiltModel& model, const std::string& title);

}  // namespace ergon::dae
