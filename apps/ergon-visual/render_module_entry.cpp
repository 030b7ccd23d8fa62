// The module's entry: the functions of RenderModule over RobotView and the VTK sessions.

#include "interactive_session.h"
#include "render_module.h"
#include "replay_session.h"
#include "robot_view.h"

namespace ergon::visual {
namespace {

// SnapshotView over an off-screen RobotView.
class OffscreenSnapshotView : public SnapshotView {
 public:
  OffscreenSnapshotView(const scene::Scene& scene, int width, int height)
      : view_(scene, width, height, true) {}
  void show(const scene::Pose& pose, const std::string& text) override {
    view_.setPose(pose);
    view_.setText(text);
  }
  void showPower(double scale, const std::vector<double>& watts) override {
    view_.showPower(scale, watts);
  }
  void setTrailVisible(bool visible) override { view_.setTrailVisible(visible); }
  void addTrailPoint(const Eigen::Vector3d& tipInScene) override {
    view_.addTrailPoint(tipInScene);
  }
  double write(const std::string& file) override { return view_.writeSnapshot(file); }

 private:
  RobotView view_;
};

std::unique_ptr<SnapshotView> makeSnapshotView(const scene::Scene& scene, int width, int height) {
  return std::make_unique<OffscreenSnapshotView>(scene, width, height);
}

const RenderModule kModule{&makeSnapshotView, &runInteractive, &runReplayOffscreen,
                           &runReplayInteractive};

}  // namespace
}  // namespace ergon::visual

extern "C" __attribute__((visibility("default"))) const ergon::visual::RenderModule*
ergonVisualRenderModule() {
  return &ergon::visual::kModule;
}
