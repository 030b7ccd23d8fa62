// Names of the visualizer-side event kinds.

#include "ergon/ipc/visual_event.h"

namespace ergon::ipc {

const char* toString(VisualEventKind kind) {
  // One name per kind.
  switch (kind) {
    case VisualEventKind::Handshake:
      return "handshake";
    case VisualEventKind::Step:
      return "step";
    case VisualEventKind::Goodbye:
      return "goodbye";
    case VisualEventKind::Disconnected:
      return "disconnected";
    case VisualEventKind::Timeout:
      return "timeout";
    case VisualEventKind::ProtocolError:
      return "protocol-error";
    case VisualEventKind::PeerError:
      return "peer-error";
  }
  return "unknown";
}

}  // namespace ergon::ipc
