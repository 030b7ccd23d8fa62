#pragma once
// Key presses (and mouse clicks) sent to a window of ergon-visual as the X server delivers a
// user's: KeyPress and KeyRelease (ButtonPress and ButtonRelease) events (XSendEvent) to the
// top-level window whose name starts with a prefix, for the tests that check the viewer's keys by
// use.

#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <chrono>
#include <cstring>
#include <string>
#include <thread>
#include <utility>

namespace ergon::visual::test {

class XKeys {
 public:
  /// Opens the display of $DISPLAY (valid() is false when there is none). A window that
  /// goes away between the listing of the windows and a question about it (one of an earlier
  /// test closing) is an X error that is no failure: the error handler ignores it (the
  /// question then fails and that window is skipped) instead of Xlib's, which exits.
  XKeys() : display_(XOpenDisplay(nullptr)) { XSetErrorHandler(&ignoreError); }
  ~XKeys() {
    if (display_ != nullptr) XCloseDisplay(display_);
  }
  XKeys(const XKeys&) = delete;
  XKeys& operator=(const XKeys&) = delete;

  bool valid() const { return display_ != nullptr; }

  /// Waits up to `timeoutMs` for a mapped top-level window named `prefix`... that listens to
  /// keys (a client selected KeyPress on it: events sent earlier would be lost); the last one
  /// in stacking order (the newest), or 0.
  Window find(const std::string& prefix, int timeoutMs) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
    while (std::chrono::steady_clock::now() < end) {
      Window root = 0, parent = 0, *children = nullptr, found = 0;
      unsigned int count = 0;
      if (XQueryTree(display_, DefaultRootWindow(display_), &root, &parent, &children, &count)) {
        for (unsigned int i = 0; i < count; ++i) {
          char* name = nullptr;
          XWindowAttributes attributes{};
          if (XFetchName(display_, children[i], &name) && name != nullptr) {
            if (std::strncmp(name, prefix.c_str(), prefix.size()) == 0 &&
                XGetWindowAttributes(display_, children[i], &attributes) &&
                attributes.map_state == IsViewable &&
                (attributes.all_event_masks & KeyPressMask) != 0)
              found = children[i];
            XFree(name);
          }
        }
        if (children != nullptr) XFree(children);
      }
      if (found != 0) return found;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return 0;
  }

  /// Presses and releases the key of `keysym` ("t", "space", "Left") on `window`.
  void press(Window window, const char* keysym) {
    XKeyEvent event{};
    event.display = display_;
    event.window = window;
    event.root = DefaultRootWindow(display_);
    event.subwindow = 0;
    event.time = CurrentTime;
    event.x = event.y = event.x_root = event.y_root = 10;
    event.same_screen = True;
    event.keycode = XKeysymToKeycode(display_, XStringToKeysym(keysym));
    event.state = 0;
    event.type = KeyPress;
    XSendEvent(display_, window, True, KeyPressMask, reinterpret_cast<XEvent*>(&event));
    event.type = KeyRelease;
    XSendEvent(display_, window, True, KeyReleaseMask, reinterpret_cast<XEvent*>(&event));
    XFlush(display_);
  }

  /// The size of `window` [pixel] (0 x 0 when it is gone).
  std::pair<int, int> size(Window window) {
    XWindowAttributes attributes{};
    if (!XGetWindowAttributes(display_, window, &attributes)) return {0, 0};
    return {attributes.width, attributes.height};
  }

  /// Presses and releases the left mouse button at (x, y) of `window` [pixel, y down from
  /// its top], as a user's click arrives.
  void click(Window window, int x, int y) {
    XButtonEvent event{};
    event.display = display_;
    event.window = window;
    event.root = DefaultRootWindow(display_);
    event.subwindow = 0;
    // Clicks a second apart (the time a viewer reads to tell a double click).
    clicks_ += 1;
    event.time = static_cast<Time>(clicks_) * 1000;
    event.x = x;
    event.y = y;
    event.x_root = x;
    event.y_root = y;
    event.same_screen = True;
    event.button = Button1;
    event.state = 0;
    event.type = ButtonPress;
    XSendEvent(display_, window, True, ButtonPressMask, reinterpret_cast<XEvent*>(&event));
    XFlush(display_);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    event.type = ButtonRelease;
    event.time += 50;
    event.state = Button1Mask;
    XSendEvent(display_, window, True, ButtonReleaseMask, reinterpret_cast<XEvent*>(&event));
    XFlush(display_);
  }

 private:
  static int ignoreError(Display*, XErrorEvent*) { return 0; }

  Display* display_;
  unsigned long clicks_ = 0;
};

}  // namespace ergon::visual::test
