// Names of the status codes.

#include "ergon/ipc/status.h"

namespace ergon::ipc {

const char* toString(StatusCode code) {
  // One name per code.
  switch (code) {
    case StatusCode::Ok:
      return "ok";
    case StatusCode::Timeout:
      return "timeout";
    case StatusCode::PeerGone:
      return "peer-gone";
    case StatusCode::PeerClosed:
      return "peer-closed";
    case StatusCode::PeerError:
      return "peer-error";
    case StatusCode::ProtocolError:
      return "protocol-error";
    case StatusCode::Unsafe:
      return "unsafe";
    case StatusCode::NotConnected:
      return "not-connected";
    case StatusCode::SystemError:
      return "system-error";
  }
  return "unknown";
}

}  // namespace ergon::ipc
