// requireRenderDisplay on its own: Xlib's macros (None, Status, Bool) stay out
// of every other file.
#include <chrono>
#include <cstdlib>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include "render/RenderDisplay.h"

// Last: Xlib defines None, Status and Bool as macros.
#include <X11/Xlib.h>

namespace sharksim::render {
namespace {

std::mutex held_mutex;
// One connection per display name, opened by the first view and never closed. An X server
// resets when its last client leaves, and refuses connections while it does: a connection
// that was closed here just before VTK opened its own made this process the last client at the
// worst moment. Xvfb -terminate, which exits at a reset, showed it on the first view
// (tests/render/test_x_server_reset.cpp); CI saw the refusal as VTK's abort.
std::map<std::string, Display*>& heldConnections() {
  static auto* held = new std::map<std::string, Display*>;  // outlives every static view
  return *held;
}

}  // namespace

void requireRenderDisplay() {
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0') {
    throw std::runtime_error(
        "no X display to render with (DISPLAY is not set); run under an X session or "
        "xvfb-run -a -s \"-screen 0 1920x1080x24 -noreset\"");
  }
  std::lock_guard<std::mutex> lock(held_mutex);
  Display*& held = heldConnections()[display];
  if (held != nullptr) return;
  // VTK aborts the process when its own XOpenDisplay fails: connect first, retrying for a
  // second (a server mid-reset refuses), so a display that is gone is a message, not an abort.
  for (int attempt = 0; attempt < 20; ++attempt) {
    held = XOpenDisplay(display);
    if (held != nullptr) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  throw std::runtime_error(std::string("cannot connect to the X display ") + display +
                           " to render with; is its X server (or xvfb-run) still running?");
}

}  // namespace sharksim::render
