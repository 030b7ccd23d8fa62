#include "interactive_session.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkSmartPointer.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <string>

#include "coupling.h"
#include "ergon/scene/joint_values.h"
#include "ergon/scene/pose.h"
#include "key_style.h"
#include "pose_text.h"
#include "power_meter.h"
#include "results_file.h"
#include "robot_view.h"
#include "window_start.h"

namespace ergon::visual {
namespace {

using Clock = std::chrono::steady_clock;

// [ms] the frame period: render at most this often, answer steps in between.
constexpr int kFrameMs = 16;
// [ms] the part of a frame spent answering steps.
constexpr int kAnswerMs = 12;
// The most steps of a session kept for its replay.
constexpr std::size_t kRecordedSteps = 1000000;
// Manual steps: [rad] for revolute joints, [m] for prismatic ones.
constexpr double kRevoluteStep = 2.0 * 3.14159265358979323846 / 180.0;
constexpr double kPrismaticStep = 0.005;

// Everything the timer and the keys work on.
struct Session {
  const scene::Scene* scene = nullptr;
  RobotView* view = nullptr;
  Coupling* coupling = nullptr;  // null: not coupled
  std::vector<double> joints;    // manual pose (dim scene::valueCount)
  int selected = 0;              // 0-based selected joint
  bool dirty = true;             // the view needs a render
  bool coupledOnce = false;      // a session was ready at some time
  bool limitFlagged = false;     // manual pose outside limits, reported
  std::string state;             // headline
  Results recording;             // the steps of the session, for its replay
  bool replaying = false;        // the recording plays (after the session)
  double replayT = 0.0;          // [s] the recording's time shown
  Clock::time_point lastFrame;   // wall time of the last replayed frame
  double powerRange = 0.0;       // [W] --power-range (0: the largest |power| so far)

  // Keeps a coupled step for the replay (times increase; at most kRecordedSteps).
  void record(double t, const std::vector<double>& q) {
    if (recording.rows() >= kRecordedSteps || (!recording.times.empty() && !(t > recording.end())))
      return;
    recording.times.push_back(t);
    recording.joints.push_back(q);
  }

  // One frame of the replay of the recorded session, at wall-clock speed.
  void replayFrame() {
    const Clock::time_point now = Clock::now();
    replayT += std::chrono::duration<double>(now - lastFrame).count();
    lastFrame = now;
    if (replayT >= recording.end()) {
      replayT = recording.end();
      replaying = false;
    }
    joints = recording.jointsAt(replayT);
    const scene::Pose pose = scene::poseAt(*scene, joints);
    view->setPose(pose);
    view->addTrailPoint(pose.tipInScene);
    view->setText(poseText(*scene, joints, pose,
                           "replay of the session, t = " + std::to_string(replayT) + " s of " +
                               std::to_string(recording.end()) + " s" +
                               (replaying ? "" : " (end)")));
    dirty = true;
  }

  // Shows the manual pose.
  void showManual() {
    const scene::Pose pose = scene::poseAt(*scene, joints);
    const bool outside = !pose.outsideLimits.empty();
    if (outside && !limitFlagged)
      for (const scene::LimitViolation& v : pose.outsideLimits)
        std::cerr << "ergon-visual: joint " << v.joint << " '" << v.name << "' = " << v.value
                  << " is outside its limits [" << v.lower << ", " << v.upper << "]" << std::endl;
    limitFlagged = outside;
    view->setPose(pose);
    view->addTrailPoint(pose.tipInScene);
    std::string headline = state + "  [joint " + std::to_string(selected + 1) + " selected]";
    view->setText(poseText(*scene, joints, pose, headline));
    dirty = true;
  }

  // A key; true when handled.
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
    if (k == "c" || k == "C") {
      view->setTrail({});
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
    const bool manual = coupling == nullptr || !coupling->connected();
    if ((k == "p" || k == "P") && manual && !recording.times.empty()) {
      replaying = true;
      replayT = recording.start();
      lastFrame = Clock::now();
      view->setTrail({});
      replayFrame();
      return true;
    }
    if (manual) replaying = false;  // a key that poses the robot ends the replay
    if (k.size() == 1 && k[0] >= '1' && k[0] <= '9') {
      const int j = k[0] - '1';
      if (j < scene->jointCount()) selected = j;
      if (manual) showManual();
      return true;
    }
    if (k == "0" && manual) {
      joints = scene::homeValues(*scene);
      showManual();
      return true;
    }
    if ((k == "Up" || k == "Right" || k == "Down" || k == "Left") && manual &&
        scene->jointCount() > 0) {
      const double sign = (k == "Up" || k == "Right") ? 1.0 : -1.0;
      const scene::JointType type = scene->joints[static_cast<std::size_t>(selected)].type;
      double* q = joints.data() + scene::firstValue(*scene, selected);
      if (type == scene::JointType::kRevolute || type == scene::JointType::kPrismatic) {
        q[0] += sign * (type == scene::JointType::kRevolute ? kRevoluteStep : kPrismaticStep);
      } else {
        // A ball or free joint turns about its child frame's z axis: q <- q (x) (c, 0, 0, s).
        if (type == scene::JointType::kFree) q += 3;
        const double c = std::cos(0.5 * sign * kRevoluteStep);
        const double s = std::sin(0.5 * sign * kRevoluteStep);
        const Eigen::Quaterniond turned =
            Eigen::Quaterniond(q[0], q[1], q[2], q[3]) * Eigen::Quaterniond(c, 0.0, 0.0, s);
        q[0] = turned.w();
        q[1] = turned.x();
        q[2] = turned.y();
        q[3] = turned.z();
      }
      showManual();
      return true;
    }
    return false;
  }

  // One frame: answer steps for up to kAnswerMs, then render when something changed (the
  // first frame after the window's coarse one draws the full meshes).
  void frame() {
    if (view->showFullDetail()) dirty = true;
    if (coupling != nullptr && coupling->connected()) {
      const Clock::time_point end = Clock::now() + std::chrono::milliseconds(kAnswerMs);
      bool stepped = false;
      for (Clock::time_point now = Clock::now(); now < end; now = Clock::now()) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - now);
        const Coupling::Event e = coupling->poll(left);
        if (e == Coupling::Event::Step) {
          stepped = true;
          view->addTrailPoint(coupling->pose().tipInScene);
          record(coupling->time(), coupling->joints());
        }
        if (e == Coupling::Event::Ready) {
          coupledOnce = true;
          state = "coupled";
          view->setText(state);
          dirty = true;
        }
        if (e == Coupling::Event::Ended) {
          state = recording.times.empty()
                      ? "disconnected (keys pose the robot)"
                      : "disconnected (keys pose the robot, p replays the session)";
          joints = coupling->joints();
          showManual();
          break;
        }
        if (e == Coupling::Event::Nothing) break;  // timeout: nothing more this frame
      }
      if (stepped && coupling->connected()) {
        // Power view: the links by their drives' power, the power under the headline.
        const PowerMeter* meter = coupling->power();
        if (meter != nullptr) view->showPower(meter->scale(powerRange), meter->watts());
        view->setPose(coupling->pose());
        view->setText(poseText(*scene, coupling->joints(), coupling->pose(),
                               "coupled, t = " + std::to_string(coupling->time()) + " s, " +
                                   std::to_string(coupling->steps()) + " steps" +
                                   (meter ? "\npower: " + powerText(*meter, 3) : "")));
        dirty = true;
      }
    }
    if (replaying) replayFrame();
    if (dirty) {
      view->render();
      dirty = false;
    }
  }
};

// The timer's callback: one frame.
void onTimer(vtkObject*, unsigned long, void* clientData, void*) {
  static_cast<Session*>(clientData)->frame();
}

}  // namespace

int runInteractive(const Options& options, const scene::Scene& scene, std::vector<double> joints,
                   PartMeshReader& meshes) {
  // The window opens while the meshes are read; the first frame comes at once from coarse
  // meshes of the large parts, the full ones next.
  OpenedWindow opened = openWindow(scene, options.width, options.height, meshes);
  RobotView& view = *opened.view;
  vtkRenderWindowInteractor* interactor = opened.interactor;
  Session session;
  session.scene = &scene;
  session.view = &view;
  view.setTrailVisible(options.trail);
  session.joints = std::move(joints);
  session.state = options.pipe.empty() ? "not coupled (keys pose the robot)" : "connecting";
  session.showManual();

  // The trackball camera with our keys, the frame timer.
  auto style = vtkSmartPointer<KeyStyle>::New();
  style->onKey = [&session](const std::string& k) { return session.key(k); };
  // Digits, 'r', 't', 'c', 'p' and 'm' are the viewer's even when they do nothing now.
  style->ownsCharacter = [](char c) {
    return (c >= '0' && c <= '9') || std::string("rRtTcCpPmM").find(c) != std::string::npos;
  };
  interactor->SetInteractorStyle(style);
  view.render();

  // Connect (the window shows the home pose meanwhile).
  std::unique_ptr<Coupling> coupling;
  if (!options.pipe.empty()) {
    coupling = std::make_unique<Coupling>(scene, std::cout, std::cerr);
    if (!options.power.empty()) coupling->measurePower(options.power, options.powerRates);
    session.powerRange = options.powerRange;
    const ipc::Status s = coupling->connect(
        options.pipe, std::chrono::milliseconds(static_cast<long>(options.connectTimeout * 1000)));
    if (!s.ok()) {
      std::cerr << "ergon-visual: cannot connect to '" << options.pipe << "': " << s.message()
                << std::endl;
      session.state = "not connected (keys pose the robot)";
    } else {
      session.state = "connected, waiting for the handshake";
    }
    session.coupling = coupling.get();
    session.showManual();
  }

  auto timer = vtkSmartPointer<vtkCallbackCommand>::New();
  timer->SetCallback(onTimer);
  timer->SetClientData(&session);
  interactor->AddObserver(vtkCommand::TimerEvent, timer);
  interactor->CreateRepeatingTimer(kFrameMs);
  interactor->Start();

  // The window was closed: say goodbye to a simulation still connected.
  if (coupling) coupling->goodbye();
  return 0;
}

}  // namespace ergon::visual
