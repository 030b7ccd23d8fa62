#pragma once
// Whether there is an X display to show windows on (and, with Debian's VTK, to render on at
// all, also off screen).

namespace ergon {

/// True when an X display is named: $DISPLAY set and not empty.
bool displayAvailable();

}  // namespace ergon
