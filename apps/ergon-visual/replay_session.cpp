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
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "ergon/base/error.h"
#include "ergon/scene/pose.h"
#include "key_style.h"
#include "pose_text.h"
#include "robot_view.h"
#include "window_start.h"

namespace ergon::visual {
namespace {

using Clock = std::chrono::steady_clock;

// [ms] the frame period of the window.
constexpr int kFrameMs = 16;

// The time span of the runs together [s]: from the earliest start to the latest end.
struct Span {
  double start = 0.0, end = 0.0;
};
Span spanOf(const std::vector<Results>& runs) {
  Span span{runs.front().start(), runs.front().end()};
  for (const Results& r : runs) {
    span.start = std::min(span.start, r.start());
    span.end = std::max(span.end, r.end());
  }
  return span;
}

// "replay t = 1.234 s (file: 0 .. 20 s)".
std::string timeText(const Span& span, double t) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "replay t = %.3f s (file: %g .. %g s)", t, span.start,
                span.end);
  return buffer;
}

// The tip trail of one run of a replay: the path through the tips of the rows up to the one
// shown, extended as the replay moves on and redrawn only when it goes back.
struct RowTrail {
  std::size_t robot = 0;              ///< the view's robot (0 the script's, then the ghosts)
  std::vector<Eigen::Vector3d> tips;  ///< [m] the tip at every row, scene coordinates
  std::size_t first = 0;              ///< first row on the view's trail (moved by 'c')
  std::size_t drawn = 0;              ///< rows first..drawn-1 are on the view's trail

  RowTrail(const scene::Scene& scene, const Results& results, std::size_t robotNumber)
      : robot(robotNumber) {
    tips.reserve(results.rows());
    for (const std::vector<double>& joints : results.joints)
      tips.push_back(scene::poseAt(scene, joints).tipInScene);
  }
  // Makes the view's trail run through rows first..row (from `row` when it is before first).
  void showUpTo(RobotView& view, std::size_t row) {
    if (row < first) first = row;
    if (row + 1 < drawn || drawn < first) {
      drawn = row + 1;
      view.setTrail(std::vector<Eigen::Vector3d>(tips.begin() + static_cast<std::ptrdiff_t>(first),
                                                 tips.begin() + static_cast<std::ptrdiff_t>(drawn)),
                    robot);
      return;
    }
    for (; drawn <= row; ++drawn)
      view.addTrailPoint(tips[drawn], robot);
  }
  // Clears the trail: it starts again at `row`.
  void clearAt(RobotView& view, std::size_t row) {
    first = row;
    drawn = row;
    view.setTrail({}, robot);
    showUpTo(view, row);
  }
};

// The runs of a replay in one view: the first as the script's robot, each other as a ghost in
// a colour of its own (kGhostColours), every one with its tip trail; with power, the first
// run's links coloured by the power of the joints that drive them (joint j drives link j).
struct Runs {
  const scene::Scene& scene;
  const std::vector<Results>& results;
  Span span;
  std::vector<RowTrail> trails;  // (dim runs)
  std::string legend;            // "ghosts: b.csv blue, c.csv orange" (empty for one run)

  double powerScale = 1.0;  // [W] the power view's colour bar runs from -it to +it

  Runs(RobotView& view, const scene::Scene& s, const std::vector<Results>& r, double powerRange)
      : scene(s), results(r), span(spanOf(r)) {
    // Power view: the first run's links by their drives' power, on a scale of --power-range or
    // of its largest (1 W when it delivers none).
    if (!results.front().power.empty()) {
      const double largest = results.front().largestPower();
      powerScale = powerRange > 0.0 ? powerRange : (largest > 0.0 ? largest : 1.0);
      view.setPowerScale(powerScale);
    }
    trails.emplace_back(scene, results.front(), 0);
    for (std::size_t k = 1; k < results.size(); ++k) {
      const GhostColour& c = kGhostColours[(k - 1) % std::size(kGhostColours)];
      const std::size_t robot =
          view.addGhost(Eigen::Vector3d(c.rgb[0], c.rgb[1], c.rgb[2]), kGhostOpacity);
      trails.emplace_back(scene, results[k], robot);
      legend += std::string(legend.empty() ? "\nghosts: " : ", ") +
                std::filesystem::path(results[k].file).filename().string() + " " + c.name;
    }
  }
};

// Poses every run of `runs` in `view` at time `t`, with `headline` (after the time) above the
// first run's joints; the tip trails run through the rows up to t. Returns the first run's
// pose.
scene::Pose show(RobotView& view, Runs& runs, double t, const std::string& headline) {
  for (std::size_t k = 1; k < runs.results.size(); ++k) {
    view.setPose(scene::poseAt(runs.scene, runs.results[k].jointsAt(t)), k);
    runs.trails[k].showUpTo(view, runs.results[k].rowAt(t));
  }
  const Results& first = runs.results.front();
  const std::vector<double> joints = first.jointsAt(t);
  scene::Pose pose = scene::poseAt(runs.scene, joints);
  if (!first.power.empty()) view.showPower(runs.powerScale, first.powerAt(t));
  view.setPose(pose);
  runs.trails.front().showUpTo(view, first.rowAt(t));
  view.setText(poseText(runs.scene, joints, pose, timeText(runs.span, t) + headline + runs.legend));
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
  const Results* results = nullptr;  // the first run's (its rows for the arrows)
  std::unique_ptr<Runs> runs;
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
    reportLimits(show(*view, *runs, t, headline), t, outside);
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
      for (std::size_t r = 0; r < runs->trails.size(); ++r)
        runs->trails[r].clearAt(*view, runs->results[r].rowAt(t));
      std::cerr << "ergon-visual: tip trail cleared" << std::endl;
      dirty = true;
      return true;
    }
    // 'm': the parts that look like millimetres again at 0.001 times their scale.
    if (k == "m" || k == "M") {
      view->rescaleMillimetreParts();
      dirty = true;
      return true;
    }
    if (k == "space") {
      playing = !playing;
      if (playing && t >= runs->span.end) t = runs->span.start;  // at the end: play again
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

  // The slider was moved: show its time, and say on stderr what is shown (the time, the
  // first run's row and joint values, every digit), as the headline does in the window.
  void slid() {
    t = std::clamp(slider->GetValue(), runs->span.start, runs->span.end);
    last = Clock::now();
    showTime();
    const std::vector<double> joints = results->jointsAt(t);
    std::cerr << "ergon-visual: slider at t = " << std::setprecision(17) << t << " s, row "
              << results->rowAt(t) + 1 << ":";
    for (std::size_t j = 0; j < joints.size(); ++j)
      std::cerr << " " << results->jointColumns[j] << " = " << joints[j];
    std::cerr << std::endl;
  }

  // One frame: advance with wall time while playing, render when something changed (the
  // first frame after the window's coarse one draws the full meshes).
  void frame() {
    if (view->showFullDetail()) dirty = true;
    const Clock::time_point now = Clock::now();
    if (playing) {
      t += std::chrono::duration<double>(now - last).count();
      if (t >= runs->span.end) {
        t = runs->span.end;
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

int runReplayOffscreen(const Options& options, const scene::Scene& scene,
                       const std::vector<Results>& results) {
  RobotView view(scene, options.width, options.height, true);
  Runs runs(view, scene, results, options.powerRange);
  view.setTrailVisible(options.trail || results.size() > 1);
  std::vector<bool> outside(static_cast<std::size_t>(scene.jointCount()), false);
  std::vector<double> times = options.snapshotTimes;
  if (times.empty()) times.push_back(runs.span.end);
  int status = 0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double t = std::clamp(times[i], runs.span.start, runs.span.end);
    const std::string note =
        t != times[i] ? " (clamped from " + std::to_string(times[i]) + ")" : std::string();
    reportLimits(show(view, runs, t, note), t, outside);
    const std::string file = options.snapshotTimes.empty()
                                 ? options.snapshot
                                 : snapshotFileName(options.snapshot, i, times.size(), times[i]);
    if (!snapshot(view, file, t)) status = 1;
  }
  return status;
}

int runReplayInteractive(const Options& options, const scene::Scene& scene,
                         const std::vector<Results>& results, PartMeshReader& meshes) {
  // The window opens while the meshes are read; the first frame comes at once from coarse
  // meshes of the large parts, the full ones next.
  OpenedWindow opened = openWindow(scene, options.width, options.height, meshes);
  RobotView& view = *opened.view;
  vtkRenderWindowInteractor* interactor = opened.interactor;
  auto runs = std::make_unique<Runs>(view, scene, results, options.powerRange);

  // The time slider along the bottom, right of the text.
  auto slider = vtkSmartPointer<vtkSliderRepresentation2D>::New();
  slider->SetMinimumValue(runs->span.start);
  slider->SetMaximumValue(runs->span.end);
  slider->SetValue(runs->span.start);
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
  player.results = &results.front();
  player.view = &view;
  player.t = runs->span.start;
  player.runs = std::move(runs);
  view.setTrailVisible(options.trail || results.size() > 1);
  player.slider = slider;
  player.outside.assign(static_cast<std::size_t>(scene.jointCount()), false);
  player.showTime();

  auto style = vtkSmartPointer<KeyStyle>::New();
  style->onKey = [&player](const std::string& k) { return player.key(k); };
  // Space, digits, 'r', 't', 'c' and 'm' are the replay's even when they do nothing now.
  style->ownsCharacter = [](char c) {
    return (c >= '0' && c <= '9') || std::string(" rRtTcCmM").find(c) != std::string::npos;
  };
  interactor->SetInteractorStyle(style);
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
