#pragma once
// A small visualizer loop and kinematics shared by the session, fault and benchmark programs.

#include <cmath>
#include <vector>

#include "ergon/ipc/visual_endpoint.h"

namespace ergon::ipc::test {

/// Tip of a planar two-link arm (links 0.5 m and 0.4 m) in its base frame, z = 0.1 m: the
/// returned values px, py, pz [m] for the joint angles q1, q2 [rad].
inline std::vector<double> armTip(const std::vector<double>& q) {
  double px = 0.5 * std::cos(q[0]) + 0.4 * std::cos(q[0] + q[1]);
  double py = 0.5 * std::sin(q[0]) + 0.4 * std::sin(q[0] + q[1]);
  return {px, py, 0.1};
}

/// Exit codes of runVisualizer.
enum VisualExit {
  kVisualOk = 0,
  kVisualConnectFailed = 10,
  kVisualDisconnected = 11,
  kVisualTimeout = 12,
  kVisualOther = 13
};

/// A visualizer: connects to `directory`, accepts the handshake, answers every STEP with
/// armTip() and goes on after ERRORs either way; returns kVisualOk after BYE, another VisualExit
/// otherwise.
inline int runVisualizer(const std::string& directory, std::chrono::milliseconds wait) {
  VisualEndpoint vis;
  if (!vis.connect(directory, wait).ok()) return kVisualConnectFailed;
  for (;;) {
    VisualEvent e = vis.receive(wait);
    switch (e.kind) {
      case VisualEventKind::Handshake:
        vis.accept();
        break;
      case VisualEventKind::Step:
        vis.reply(e.seq, e.t, armTip(e.values));
        break;
      case VisualEventKind::PeerError:      // the simulation complains about a late reply
      case VisualEventKind::ProtocolError:  // a bad line, already answered with ERROR
        break;
      case VisualEventKind::Goodbye:
        return kVisualOk;
      case VisualEventKind::Disconnected:
        return kVisualDisconnected;
      case VisualEventKind::Timeout:
        return kVisualTimeout;
      default:
        return kVisualOther;
    }
  }
}

}  // namespace ergon::ipc::test
