#pragma once
// Coupling: the visualizer's side of a session with a simulation (docs/protocol.md). Answers
// the handshake and every STEP with the tip in the base frame from scene::poseAt, at once
// (never waiting for rendering), and reports joints outside their limits: on stderr as they
// go out and at the end, and as the returned value "limits" when the simulation asks for it.
// Named tips are returned as NAME_x, NAME_y, NAME_z (docs/visual-script.md). With a power
// meter (--power) the drive efforts (and rates) the simulation sends among the joint values
// are taken by name for the power view.

#include <chrono>
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "ergon/ipc/status.h"
#include "ergon/ipc/visual_endpoint.h"
#include "ergon/scene/pose.h"
#include "ergon/scene/scene.h"
#include "power_meter.h"

namespace ergon::visual {

/// One session with a simulation, for one scene.
class Coupling {
 public:
  /// What one poll() did.
  enum class Event {
    Nothing,  ///< no message within the timeout, or one that needed no action of the view
    Ready,    ///< a handshake was accepted
    Step,     ///< a STEP was answered; pose(), time() and joints() are its values
    Ended,    ///< the session is over (goodbye or disconnection); "disconnected" was printed
  };

  /// A coupling for `scene` (kept by reference), writing its messages to `out` (the
  /// "disconnected" line) and `err` (limit warnings, refusals).
  Coupling(const scene::Scene& scene, std::ostream& out, std::ostream& err);

  /// Power view: the HELLO names of the joints' drive efforts (dim n, joint order) and of
  /// their rates (empty: difference quotients), PowerMeter. Call before connect(); a handshake
  /// that lacks one of the names is refused, naming it.
  void measurePower(const std::vector<std::string>& efforts, const std::vector<std::string>& rates);
  /// Connects to the session directory `directory`, waiting up to `timeout`.
  ipc::Status connect(const std::string& directory, std::chrono::milliseconds timeout);
  /// Waits up to `timeout` for one message and acts on it: accepts (or refuses) the
  /// handshake, answers a STEP.
  Event poll(std::chrono::milliseconds timeout);
  /// Ends the session from this side (BYE), e.g. when the window is closed.
  void goodbye();

  /// True while the session lasts.
  bool connected() const { return endpoint_.connected(); }
  /// The pose of the last answered STEP.
  const scene::Pose& pose() const { return pose_; }
  /// [s] the time of the last answered STEP.
  double time() const { return t_; }
  /// The joint values of the last answered STEP, in the script's joint order (dim
  /// scene::valueCount: a value the simulation does not send is its home value).
  const std::vector<double>& joints() const { return joints_; }
  /// The power meter after the last answered STEP; null without power view.
  const PowerMeter* power() const { return power_ ? &*power_ : nullptr; }
  /// The number of STEPs answered.
  std::uint64_t steps() const { return steps_; }

 private:
  // The handshake: joints matched by name to the script's, returned names ones we can
  // serve. True: accepted.
  bool handshake(const ipc::VisualEvent& e);
  // One STEP: pose, reply, limit warnings.
  void step(const ipc::VisualEvent& e);
  // Prints a warning for every joint that has just gone outside its limits.
  void reportLimits(double t);
  // At the end of a session: how many steps had a joint outside its limits (when any did).
  void summarizeLimits();

  // The names of the script's named tips: the tip's (when it has one), then the further ones.
  std::vector<std::string> tipNames() const;
  // The returnAxes_ entry of a returned name, kUnknownSlot for one we cannot compute.
  int returnSlot(const std::string& name) const;

  // The returnAxes_ entries of the returned value "limits" and of an unknown name.
  static constexpr int kLimitsSlot = -1;
  static constexpr int kUnknownSlot = -2;
  // The jointSlots_ entry of a sent value that is a drive's effort or rate (power view).
  static constexpr int kPowerSlot = -1;

  const scene::Scene& scene_;
  std::ostream& out_;
  std::ostream& err_;
  ipc::VisualEndpoint endpoint_;
  std::optional<PowerMeter> power_;  // power view (--power); empty: off
  std::vector<int> jointSlots_;      // (dim n) the script value (0-based) of each sent value, or
                                     // kPowerSlot for an effort or rate of the power view
  std::vector<int> returnAxes_;      // (dim m) 0, 1, 2 for px, py, pz (or the tip's NAME_x ...);
                                     // 3 (k + 1) + axis for further tip k; kLimitsSlot for limits
  std::vector<double> reply_;        // (dim m) reused
  std::vector<double> joints_;
  std::vector<bool> outside_;  // (dim n) joint i outside its limits at the last step
  scene::Pose pose_;
  double t_ = 0.0;
  std::uint64_t steps_ = 0;
  std::uint64_t stepsOutside_ = 0;  // steps with a joint outside its limits
};

}  // namespace ergon::visual
