#include "offscreen_session.h"

#include <iostream>

#include "coupling.h"
#include "ergon/base/error.h"
#include "ergon/scene/part_mesh.h"
#include "ergon/scene/pose.h"
#include "pose_text.h"
#include "power_meter.h"
#include "render_module.h"

namespace ergon::visual {
namespace {

// Writes one snapshot and says so on stdout; false (message on stderr) when it failed.
bool snapshot(SnapshotView& view, const std::string& file, double t, bool timed) {
  try {
    const double ms = view.write(file);
    std::cout << "snapshot " << file;
    if (timed) std::cout << " at t = " << t << " s";
    std::cout << " (" << ms << " ms)" << std::endl;
    return true;
  } catch (const Error& e) {
    std::cerr << e.what() << std::endl;
    return false;
  }
}

// Power view: colours the links of `view` by the power of the last step, and says on stdout
// what they show (every digit, for a reader that checks them).
void showPower(SnapshotView& view, const Coupling& coupling, double range) {
  const PowerMeter* meter = coupling.power();
  if (meter == nullptr) return;
  view.showPower(meter->scale(range), meter->watts());
  std::cout << "power at t = " << coupling.time() << " s: " << powerText(*meter, 17)
            << " (colour bar -" << meter->scale(range) << " .. " << meter->scale(range) << " W)"
            << std::endl;
}

}  // namespace

int runSnapshot(const Options& options, const scene::Scene& scene,
                const std::vector<double>& joints) {
  const std::unique_ptr<SnapshotView> view =
      renderModule().makeSnapshotView(scene, options.width, options.height);
  const scene::Pose pose = scene::poseAt(scene, joints);
  for (const scene::LimitViolation& v : pose.outsideLimits)
    std::cerr << "ergon-visual: joint " << v.joint << " '" << v.name << "' = " << v.value
              << " is outside its limits [" << v.lower << ", " << v.upper << "]" << std::endl;
  view->show(pose, poseText(scene, joints, pose, scene.robotName));
  return snapshot(*view, options.snapshot, 0.0, false) ? 0 : 1;
}

int runCoupledOffscreen(const Options& options, const scene::Scene& scene) {
  // The meshes are read now, so that a bad mesh stops us before connecting: by the view
  // when snapshots are asked for, else only to check them (the answers need no renderer).
  std::unique_ptr<SnapshotView> view;
  if (!options.snapshot.empty()) {
    view = renderModule().makeSnapshotView(scene, options.width, options.height);
    view->setTrailVisible(options.trail);
  } else {
    std::vector<std::string> warnings;
    for (const scene::Part& part : scene.parts)
      scene::partMeshWithWarnings(part, warnings);
    for (const std::string& w : warnings)
      std::cerr << "ergon-visual: warning: " << w << std::endl;
  }

  // Connect (with the power view: its efforts and rates among the values).
  Coupling coupling(scene, std::cout, std::cerr);
  if (!options.power.empty()) coupling.measurePower(options.power, options.powerRates);
  const ipc::Status s = coupling.connect(
      options.pipe, std::chrono::milliseconds(static_cast<long>(options.connectTimeout * 1000)));
  if (!s.ok()) {
    std::cerr << "ergon-visual: cannot connect to '" << options.pipe << "': " << s.message()
              << std::endl;
    return 1;
  }

  // Answer steps until the session ends; snapshots after the reply, never before it.
  const std::vector<double>& times = options.snapshotTimes;
  std::size_t next = 0;
  int status = 0;
  for (;;) {
    const Coupling::Event e = coupling.poll(std::chrono::milliseconds(250));
    if (e == Coupling::Event::Ended) break;
    if (e == Coupling::Event::Step && view && options.trail)
      view->addTrailPoint(coupling.pose().tipInScene);
    if (e != Coupling::Event::Step || next >= times.size() || coupling.time() < times[next])
      continue;
    showPower(*view, coupling, options.powerRange);
    view->show(coupling.pose(), poseText(scene, coupling.joints(), coupling.pose(),
                                         "t = " + std::to_string(coupling.time()) + " s"));
    for (; next < times.size() && coupling.time() >= times[next]; ++next)
      if (!snapshot(*view, snapshotFileName(options.snapshot, next, times.size(), coupling.time()),
                    coupling.time(), true))
        status = 1;
  }

  // The last state, when a snapshot was asked for without times; times never reached.
  if (view && times.empty()) {
    showPower(*view, coupling, options.powerRange);
    view->show(coupling.pose(),
               poseText(scene, coupling.joints(), coupling.pose(),
                        "t = " + std::to_string(coupling.time()) + " s (last step)"));
    if (!snapshot(*view, options.snapshot, coupling.time(), true)) status = 1;
  }
  for (; next < times.size(); ++next)
    std::cerr << "ergon-visual: no step reached t = " << times[next]
              << " s; that snapshot was not written" << std::endl;
  return status;
}

}  // namespace ergon::visual
