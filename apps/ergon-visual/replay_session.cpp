#include "replay_session.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkSliderRepresentation2D.h>
#include <vtkSliderWidget.h>
#include <vtkSmartPointer.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <string>

#include "ergon/base/error.h"
#include "ergon/scene/pose.h"
#include "key_style.h"
#include "pose_text.h"
#include "robot_view.h"

namespace ergon::visual {
namespace {

using Clock = std::chrono::steady_clock;

// [ms] the frame period of the window.
constexpr int kFrameMs = 16;

// "t = 1.234 s of 20 s".
std::string timeText(const Results& results, double t) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "replay t = %.3f s (file: %g .. %g s)", t, results.start(),
                results.end());
  return buffer;
}

// The tip trail of a replay: the path through the tips of the rows up to the one shown,
// extended as the replay moves on and redrawn only when it goes back.
struct RowTrail {
  std::vector<Eigen::Vector3d> tips;  ///< [m] the tip at every row, scene coordinates
  std::size_t first = 0;              ///< first row on the view's trail (moved by 'c')
  std::size_t drawn = 0;              ///< rows first..drawn-1 are on the view's trail

  RowTrail(const scene::Scene& scene, const Results& results) {
    tips.reserve(results.rows());
    for (const std::vector<double>& joints : results.joints)
      tips.push_back(scene::poseAt(scene, joints).tipInScene);
  }
  // Makes the view's trail run through rows first..row (from `row` when it is before first).
  void showUpTo(RobotView& view, std::size_t row) {
    if (row < first) first = row;
    if (row + 1 < drawn || drawn < first) {
      drawn = row + 1;
      view.setTrail(
          std::vector<Eigen::Vector3d>(tips.begin() + static_cast<std::ptrdiff_t>(first),
                                       tips.begin() + static_cast<std::ptrdiff_t>(drawn)));
      return;
    }
    for (; drawn <= row; ++drawn)
      view.addTrailPoint(tips[drawn]);
  }
  // Clears the trail: it starts again at `row`.
  void clearAt(RobotView& view, std::size_t row) {
    first = row;
    drawn = row;
    view.setTrail({});
    showUpTo(view, row);
  }
};

// Poses `view` at time `t` of `results`, with `headline` (after the time) above the joints;
// the tip trail runs through the rows up to t. Returns the pose shown.
scene::Pose show(RobotView& view, const scene::Scene& scene, const Results& results,
                 RowTrail& trail, double t, const std::string& headline) {
  const std::vector<double> joints = results.jointsAt(t);
  scene::Pose pose = scene::poseAt(scene, joints);
  view.setPose(pose);
  trail.showUpTo(view, results.rowAt(t));
  view.setText(poseText(scene, joints, pose, timeText(results, t) + headline));
  return pose;
}

// Warns on stderr about every joint that has just gone outside its limits (`outside`: the
// joints outside at the last call, updated).
void reportLimits(const scene::Pose& pose, double t, std::vector<bool>& outside) {
  std::vector<bool> now(outside.size(), false);
  for (const scene::LimitViolation& v : pose.outsideLimits) {
    const auto j = static_cast<std::size_t>(v.joint - 1);
    if (j >= now.size()) continue;
    now[j] = true;
    if (!outside[j])
      std::cerr << "ergon-visual: t = " << t << " s: joint " << v.joint << " '" << v.name
                << "' = " << v.value << " is outside its limits [" << v.lower << ", " << v.upper
                << "]" << std::endl;
  }
  outside = now;
}

// Everything the timer, the keys and the slider work on.
struct Player {
  const scene::Scene* scene = nullptr;
  const Results* results = nullptr;
  std::unique_ptr<RowTrail> trail;
  RobotView* view = nullptr;
  vtkSliderRepresentation2D* slider = nullptr;
  double t = 0.0;             // [s] the time shown
  bool playing = true;        // t advances with wall time
  Clock::time_point last;     // wall time of the last frame
  bool dirty = true;          // the view needs a render
  std::vector<bool> outside;  // (dim n) joints outside their limits at the last pose

  void showTime() {
    const std::size_t row = results->rowAt(t);
    const std::string headline = std::string(playing ? ", playing" : ", paused") + ", row " +
                                 std::to_string(row + 1) + " of " + std::to_string(results->rows());
    reportLimits(show(*view, *scene, *results, *trail, t, headline), t, outside);
    slider->SetValue(t);
    dirty = true;
  }

  bool key(const std::string& k) {
    if (k == "r" || k == "R") {
      view->resetCamera();
      dirty = true;
      return true;
    }
    if (k == "t" || k == "T") {
      view->setTrailVisible(!view->trailVisible());
      std::cerr << "ergon-visual: tip trail " << (view->trailVisible() ? "shown" : "hidden")
                << std::endl;
      dirty = true;
      return true;
    }
    // 'c': the trail starts again at the row shown.
    if (k == "c" || k == "C") {
      trail->clearAt(*view, results->rowAt(t));
      std::cerr << "ergon-visual: tip trail cleared" << std::endl;
      dirty = true;
      return true;
    }
    if (k == "space") {
      playing = !playing;
      if (playing && t >= results->end()) t = results->start();  // at the end: play again
      last = Clock::now();
      showTime();
      return true;
    }
    if ((k == "Left" || k == "Right") && !playing) {
      const std::vector<double>& times = results->times;
      if (k == "Right") {
        const auto next = std::upper_bound(times.begin(), times.end(), t);
        if (next != times.end()) t = *next;
      } else {
        const auto before = std::lower_bound(times.begin(), times.end(), t);
        if (before != times.begin()) t = *(before - 1);
      }
      showTime();
      return true;
    }
    if (k == "Left" || k == "Right" || k == "Up" || k == "Down") return true;  // no VTK effect
    return k.size() == 1 && k[0] >= '0' && k[0] <= '9';
  }

  // The slider was moved: show its time.
  void slid() {
    t = std::clamp(slider->GetValue(), results->start(), results->end());
    last = Clock::now();
    showTime();
  }

  // One frame: advance with wall time while playing, render when something changed.
  void frame() {
    const Clock::time_point now = Clock::now();
    if (playing) {
      t += std::chrono::duration<double>(now - last).count();
      if (t >= results->end()) {
        t = results->end();
        playing = false;
      }
      showTime();
    }
    last = now;
    if (dirty) {
      view->render();
      dirty = false;
    }
  }
};

void onTimer(vtkObject*, unsigned long, void* clientData, void*) {
  static_cast<Player*>(clientData)->frame();
}

void onSlider(vtkObject*, unsigned long, void* clientData, void*) {
  static_cast<Player*>(clientData)->slid();
}

// Writes one snapshot and says so on stdout; false (message on stderr) when it failed.
bool snapshot(RobotView& view, const std::string& file, double t) {
  try {
    const double ms = view.writeSnapshot(file);
    std::cout << "snapshot " << file << " at t = " << t << " s (" << ms << " ms)" << std::endl;
    return true;
  } catch (const Error& e) {
    std::cerr << e.what() << std::endl;
    return false;
  }
}

}  // namespace

int runReplayOffscreen(const Options& options, const scene::Scene& scene, const Results& results) {
  RobotView view(scene, options.width, options.height, true);
  view.setTrailVisible(options.trail);
  RowTrail trail(scene, results);
  std::vector<bool> outside(static_cast<std::size_t>(scene.jointCount()), false);
  std::vector<double> times = options.snapshotTimes;
  if (times.empty()) times.push_back(results.end());
  int status = 0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double t = std::clamp(times[i], results.start(), results.end());
    const std::string note =
        t != times[i] ? " (clamped from " + std::to_string(times[i]) + ")" : std::string();
    reportLimits(show(view, scene, results, trail, t, note), t, outside);
    const std::string file = options.snapshotTimes.empty()
                                 ? options.snapshot
                                 : snapshotFileName(options.snapshot, i, times.size(), times[i]);
    if (!snapshot(view, file, t)) status = 1;
  }
  return status;
}

int runReplayInteractive(const Options& options, const scene::Scene& scene,
                         const Results& results) {
  RobotView view(scene, options.width, options.height, false);
  auto interactor = vtkSmartPointer<vtkRenderWindowInteractor>::New();
  interactor->SetRenderWindow(view.window());

  // The time slider along the bottom, right of the text.
  auto slider = vtkSmartPointer<vtkSliderRepresentation2D>::New();
  slider->SetMinimumValue(results.start());
  slider->SetMaximumValue(results.end());
  slider->SetValue(results.start());
  slider->SetTitleText("t [s]");
  slider->GetPoint1Coordinate()->SetCoordinateSystemToNormalizedDisplay();
  slider->GetPoint1Coordinate()->SetValue(0.45, 0.06);
  slider->GetPoint2Coordinate()->SetCoordinateSystemToNormalizedDisplay();
  slider->GetPoint2Coordinate()->SetValue(0.95, 0.06);
  slider->SetSliderLength(0.02);
  slider->SetSliderWidth(0.03);
  slider->SetTubeWidth(0.008);
  slider->SetEndCapLength(0.01);
  slider->SetTitleHeight(0.025);
  slider->SetLabelHeight(0.025);
  slider->SetLabelFormat("%.2f");
  slider->GetSliderProperty()->SetColor(0.95, 0.75, 0.2);
  slider->GetTitleProperty()->SetColor(0.95, 0.95, 0.95);
  slider->GetLabelProperty()->SetColor(0.95, 0.95, 0.95);
  auto widget = vtkSmartPointer<vtkSliderWidget>::New();
  widget->SetInteractor(interactor);
  widget->SetRepresentation(slider);
  widget->SetAnimationModeToJump();

  Player player;
  player.scene = &scene;
  player.results = &results;
  player.view = &view;
  player.trail = std::make_unique<RowTrail>(scene, results);
  view.setTrailVisible(options.trail);
  player.slider = slider;
  player.t = results.start();
  player.outside.assign(static_cast<std::size_t>(scene.jointCount()), false);
  player.showTime();

  auto style = vtkSmartPointer<KeyStyle>::New();
  style->onKey = [&player](const std::string& k) { return player.key(k); };
  // Space, digits, 'r', 't' and 'c' are the replay's even when they do nothing now.
  style->ownsCharacter = [](char c) {
    return (c >= '0' && c <= '9') || std::string(" rRtTcC").find(c) != std::string::npos;
  };
  interactor->SetInteractorStyle(style);
  interactor->Initialize();
  widget->EnabledOn();

  auto moved = vtkSmartPointer<vtkCallbackCommand>::New();
  moved->SetCallback(onSlider);
  moved->SetClientData(&player);
  widget->AddObserver(vtkCommand::InteractionEvent, moved);

  auto timer = vtkSmartPointer<vtkCallbackCommand>::New();
  timer->SetCallback(onTimer);
  timer->SetClientData(&player);
  interactor->AddObserver(vtkCommand::TimerEvent, timer);
  view.render();
  player.last = Clock::now();
  interactor->CreateRepeatingTimer(kFrameMs);
  interactor->Start();
  return 0;
}

}  // namespace ergon::visual
