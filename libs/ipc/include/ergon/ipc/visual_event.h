#pragma once
// What VisualEndpoint::receive() got: a handshake, a step, a goodbye, a fault or nothing.

#include <cstdint>
#include <string>
#include <vector>

#include "ergon/ipc/error_code.h"

namespace ergon::ipc {

/// The kinds of event of the visualizer side.
enum class VisualEventKind {
  Handshake,      ///< HELLO received: call accept() or replyError(0, ...)
  Step,           ///< STEP received: call reply(seq, t, values) or replyError(seq, ...)
  Goodbye,        ///< BYE received (and answered); the session is over
  Disconnected,   ///< the simulation closed its pipe or died; the session is over
  Timeout,        ///< nothing arrived within the timeout; the session goes on
  ProtocolError,  ///< a malformed or out-of-order message arrived, was answered with ERROR
                  ///< and ignored; the session goes on
  PeerError,      ///< the simulation sent ERROR about one of our messages
};

/// One event of the visualizer side. Only the fields of its kind are meaningful.
struct VisualEvent {
  VisualEventKind kind = VisualEventKind::Timeout;  ///< what happened
  std::vector<std::string> jointNames;   ///< Handshake: names of the joint values (dim n)
  std::vector<std::string> returnNames;  ///< Handshake: names of the values to return (dim m)
  std::uint64_t seq = 0;                 ///< Step, PeerError, ProtocolError: sequence number
  double t = 0.0;                        ///< Step: simulation time [s]
  std::vector<double> values;            ///< Step: joint values (dim n)
  ErrorCode code = ErrorCode::Internal;  ///< ProtocolError (sent), PeerError (received)
  std::string message;                   ///< text for the user (faults, errors)
};

/// The name of `kind` ("handshake", "step", ...), for logs and tests.
const char* toString(VisualEventKind kind);

}  // namespace ergon::ipc
