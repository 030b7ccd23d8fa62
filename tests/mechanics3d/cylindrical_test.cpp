// models/mechanics3d-examples/cylindrical-drop.bgm: a body on a vertical cylindrical joint
// (library:mechanics3d/cylindrical.bgm, axis z), its centre of mass off the axis by r,
// spinning at w0 and falling freely along the axis (both drives free). Nothing turns it
// about the axis and gravity acts along it, so the analytic motion is q = w0 t,
// d = -g t^2 / 2 and C = (r cos q, r sin q, d).

#include <algorithm>
#include <cmath>

#include "mechanics3d_helpers.h"

namespace ergon::mechanics3d_test {
namespace {

// Parameters of the model file [SI units].
constexpr double kR = 0.15;  // centre of mass off the axis [m]
constexpr double kG = 9.81;  // gravity, along -z [m/s^2]
constexpr double kW0 = 3.0;  // spin about the axis [rad/s]

TEST(CylindricalDrop, SpinsAndFallsAsTheAnalyticMotion) {
  const ModelRun run = runModel("cylindrical-drop.bgm");
  expectCleanRun(run);
  const auto t = run.column("t");
  const auto q = run.column("q"), d = run.column("d");
  const auto x = run.column("x"), y = run.column("y"), z = run.column("z");
  double angleError = 0.0, dropError = 0.0, positionError = 0.0;
  for (size_t k = 0; k < t.size(); ++k) {
    const double qa = kW0 * t[k], da = -kG * t[k] * t[k] / 2;
    angleError = std::max(angleError, std::abs(q[k] - qa));
    dropError = std::max(dropError, std::abs(d[k] - da));
    positionError = std::max(
        positionError, std::hypot(x[k] - kR * std::cos(qa), y[k] - kR * std::sin(qa), z[k] - da));
  }
  const double span = kG * t.back() * t.back() / 2;  // the drop [m]
  // Bounds: 100*rtol of the turn and of the drop.
  expectErrorBelow("cylindrical drop angle vs w0 t, max [rad]", angleError,
                   100.0 * run.rtol() * kW0 * t.back());
  expectErrorBelow("cylindrical drop displacement vs -g t^2/2, max [m]", dropError,
                   100.0 * run.rtol() * span);
  expectErrorBelow("cylindrical drop centre of mass, max [m]", positionError,
                   100.0 * run.rtol() * span);
}

}  // namespace
}  // namespace ergon::mechanics3d_test
