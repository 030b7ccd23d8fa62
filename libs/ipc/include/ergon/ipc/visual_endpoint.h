#pragma once
// The visualizer side of a session: connects to the pipes, answers STEPs.

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ergon/ipc/error_code.h"
#include "ergon/ipc/message.h"
#include "ergon/ipc/status.h"
#include "ergon/ipc/visual_event.h"

namespace ergon::ipc {

namespace detail {
class LineChannel;
}  // namespace detail

/// The visualizer side of the protocol (docs/protocol.md). Typical use:
///
///     VisualEndpoint vis;
///     Status s = vis.connect(dirFromCommandLine, 5s);
///     for (;;) {
///       VisualEvent e = vis.receive(16ms);        // e.g. once per rendered frame
///       if (e.kind == VisualEventKind::Handshake) vis.accept();
///       else if (e.kind == VisualEventKind::Step) vis.reply(e.seq, e.t, tipOf(e.values));
///       else if (e.kind == VisualEventKind::Disconnected ||
///                e.kind == VisualEventKind::Goodbye) break;   // keep showing the last state
///     }
///
/// Malformed and out-of-order messages are answered with ERROR by the endpoint itself and
/// never reach the program as steps. No call blocks past its timeout. The endpoint ignores
/// SIGPIPE (unless the program handles it). Not thread-safe.
class VisualEndpoint {
 public:
  /// An unconnected endpoint; ignores SIGPIPE unless the program handles it.
  VisualEndpoint();
  /// Closes the pipes (without BYE).
  ~VisualEndpoint();
  VisualEndpoint(const VisualEndpoint&) = delete;
  VisualEndpoint& operator=(const VisualEndpoint&) = delete;

  /// Connects to the session directory `directory` made by the simulation, waiting up to
  /// `timeout` for the simulation to listen. Unsafe when the directory or a FIFO is a symbolic
  /// link, not ours, or accessible to group/others; Timeout when no simulation listens;
  /// PeerGone as soon as the simulation is known to have ended (sessionOwnerGone). Once
  /// connected, the simulation's end shows as Disconnected from receive() even before it
  /// opened its writing end (the reading end it held is watched too).
  Status connect(const std::string& directory, std::chrono::milliseconds timeout);

  /// Waits up to `timeout` for the next message and returns what happened.
  VisualEvent receive(std::chrono::milliseconds timeout);

  /// Accepts the handshake: sends READY. Throws InternalError when no HELLO is pending.
  Status accept();
  /// Answers STEP `seq` (the pending one) with its time `t` [s] and the returned `values`
  /// (dim m, in the order of the handshake's returnNames). Throws InternalError when `seq` is
  /// not the pending step or `values` has the wrong size or a non-finite number.
  Status reply(std::uint64_t seq, double t, const std::vector<double>& values);
  /// Answers the pending HELLO (seq 0) or STEP `seq` with an ERROR: the handshake is refused
  /// (e.g. Unsupported: a returned value it cannot compute) or the step failed (Internal).
  Status replyError(std::uint64_t seq, ErrorCode code, const std::string& text);
  /// Ends the session from this side: sends BYE, waits up to `timeout` for the simulation's
  /// BYE (or its closing), closes the pipes.
  Status goodbye(std::chrono::milliseconds timeout);

  /// True while connected (until Goodbye or Disconnected).
  bool connected() const;
  /// The joint names of the accepted handshake.
  const std::vector<std::string>& jointNames() const { return jointNames_; }
  /// The returned-value names of the accepted handshake.
  const std::vector<std::string>& returnNames() const { return returnNames_; }
  /// Deadline for writing a reply into a full pipe (default 1000 ms).
  void setWriteTimeout(std::chrono::milliseconds timeout) { writeTimeout_ = timeout; }

 private:
  enum class State { Disconnected, AwaitHello, HelloPending, Ready };

  VisualEvent protocolError(std::uint64_t seq, ErrorCode code, const std::string& text,
                            bool answer = true);
  Status write(const std::string& line);
  void close();

  std::unique_ptr<detail::LineChannel> channel_;
  State state_ = State::Disconnected;
  std::vector<std::string> jointNames_, returnNames_;
  std::uint64_t lastSeq_ = 0;     // highest STEP seq received
  std::uint64_t pendingSeq_ = 0;  // the STEP awaiting reply(), 0 when none
  std::chrono::milliseconds writeTimeout_{1000};
  std::string line_, out_;
  Message received_;
};

}  // namespace ergon::ipc
