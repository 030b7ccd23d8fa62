#pragma once
// MuJoCo as the independent oracle of the mechanics3d joint tests: a model written as MJCF
// text (loaded through a scratch file), integrated with MuJoCo's RK4 at a fixed step and
// sampled at a run's output times.

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ergon/base/file_io.h"
#include "temp_dir.h"

namespace ergon::mechanics3d_test {

using MjModelPtr = std::unique_ptr<mjModel, void (*)(mjModel*)>;
using MjDataPtr = std::unique_ptr<mjData, void (*)(mjData*)>;

/// MuJoCo's model of the MJCF text `xml`, with its integrator set to RK4 at `timestep` [s].
inline MjModelPtr loadMjcf(const std::string& xml, double timestep) {
  test::TempDir dir;
  const std::string path = dir.file("model.xml");
  writeFileAtomically(path, xml);
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  EXPECT_NE(m, nullptr) << error;
  if (m != nullptr) {
    m->opt.integrator = mjINT_RK4;
    m->opt.timestep = timestep;
  }
  return MjModelPtr(m, mj_deleteModel);
}

/// Steps MuJoCo from its current state through the sample times `t` (increasing, from
/// d->time on) and calls `sample(k, d)` at each t[k] (after mj_forward, so positions such as
/// xipos and xmat are those of the state at t[k]).
inline void sampleMujoco(const mjModel* m, mjData* d, const std::vector<double>& t,
                         const std::function<void(size_t, const mjData*)>& sample) {
  for (size_t k = 0; k < t.size(); ++k) {
    while (d->time < t[k] - 0.5 * m->opt.timestep)
      mj_step(m, d);
    mj_forward(m, d);
    sample(k, d);
  }
}

}  // namespace ergon::mechanics3d_test
