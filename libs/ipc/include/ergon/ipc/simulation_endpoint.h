#pragma once
// The simulation side of a session: creates the pipes, sends STEPs, waits for REPLYs.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ergon/ipc/error_code.h"
#include "ergon/ipc/message.h"
#include "ergon/ipc/pipe_directory.h"
#include "ergon/ipc/status.h"

namespace ergon::ipc {

namespace detail {
class LineChannel;
}  // namespace detail

/// The simulation side of the protocol (docs/protocol.md). Typical use:
///
///     SimulationEndpoint sim;                     // creates the private directory
///     launchVisualizer(sim.directory());          // e.g. ergon-visual --ipc <dir>
///     Status s = sim.open(10s);                   // waits for the visualizer
///     s = sim.handshake({"theta1", "theta2"}, {"px", "py", "pz"}, 5s);
///     s = sim.exchange(t, q, tip, 500ms);         // once per output step, lockstep
///     sim.goodbye(1s);
///
/// No call blocks past its timeout. A failed call returns a Status whose message says what
/// happened and at which time ("visualizer stopped answering at t = 0.25 s ..."); after the
/// visualizer is gone every later exchange returns NotConnected at once, so the simulation can
/// go on without it. The endpoint ignores SIGPIPE (unless the program handles it). Not
/// thread-safe; one thread uses one endpoint.
class SimulationEndpoint {
 public:
  /// Creates the session directory (PipeDirectory::create(baseDirectory, session)) and opens
  /// the reading end of vis-to-sim. Throws InputError when the directory cannot be made safely.
  explicit SimulationEndpoint(const std::string& baseDirectory = "",
                              const std::string& session = "");
  /// Closes the pipes (without BYE; call goodbye() for an orderly end) and removes the directory.
  ~SimulationEndpoint();
  SimulationEndpoint(const SimulationEndpoint&) = delete;
  SimulationEndpoint& operator=(const SimulationEndpoint&) = delete;

  /// The session directory, to be passed to the visualizer.
  const std::string& directory() const { return directory_.path(); }

  /// Waits up to `timeout` for a visualizer to open its end of sim-to-vis. Timeout when none
  /// came. `peerGone`, when given, is asked between attempts (about every millisecond) whether
  /// the visualizer can still come; a non-empty answer (e.g. "ergon-visual exited with status
  /// 1") ends the wait at once with PeerGone and that text, so that a visualizer that died
  /// while starting costs no timeout.
  Status open(std::chrono::milliseconds timeout,
              const std::function<std::string()>& peerGone = nullptr);

  /// Sends HELLO with the joint names (dim n) and returned-value names (dim m) and waits up to
  /// `timeout` for READY. PeerError when the visualizer refuses (its code and text are in the
  /// message). Throws InputError when a name is invalid (isValidName) or repeated.
  Status handshake(const std::vector<std::string>& jointNames,
                   const std::vector<std::string>& returnNames, std::chrono::milliseconds timeout);

  /// One lockstep exchange: sends STEP with the time `t` [s] and the joint `values` (dim n) and
  /// waits up to `timeout` for the REPLY, whose returned values (dim m) are written into
  /// `reply` (resized). On any failure `reply` is left untouched. Stale replies to earlier
  /// steps are answered with ERROR and skipped. Throws InternalError when `values` has the
  /// wrong size or holds a non-finite number.
  Status exchange(double t, const std::vector<double>& values, std::vector<double>& reply,
                  std::chrono::milliseconds timeout);

  /// The two halves of exchange(), for a simulation that works on between them (still one
  /// STEP at a time: every send() is followed by its receive() before the next send()).
  /// send() writes the STEP (waiting at most `timeout` for room in the pipe); receive() waits
  /// up to `timeout` for its REPLY, with exchange()'s checks and messages.
  Status send(double t, const std::vector<double>& values, std::chrono::milliseconds timeout);
  Status receive(std::vector<double>& reply, std::chrono::milliseconds timeout);
  /// Sends BYE, waits up to `timeout` for the visualizer's BYE (or its closing), then closes
  /// the pipes and removes the directory.
  Status goodbye(std::chrono::milliseconds timeout);

  /// True between a successful handshake and the end of the session.
  bool ready() const { return state_ == State::Ready; }
  /// The number of STEPs sent so far (the seq of the last one).
  std::uint64_t lastSeq() const { return seq_; }

 private:
  enum class State { Created, Open, Ready, Ended };

  Status fail(StatusCode code, std::string message);
  void sendError(std::uint64_t seq, ErrorCode code, const std::string& text);
  void end();

  PipeDirectory directory_;
  std::unique_ptr<detail::LineChannel> channel_;
  State state_ = State::Created;
  std::string endReason_;  // why the session ended, for NotConnected statuses
  std::size_t jointCount_ = 0, returnCount_ = 0;
  std::uint64_t seq_ = 0;
  bool pending_ = false;      // a STEP sent whose REPLY receive() has not read yet
  double pendingTime_ = 0.0;  // its time [s]
  std::string out_, line_;    // reused line buffers
  Message received_;          // reused parse target
};

}  // namespace ergon::ipc
