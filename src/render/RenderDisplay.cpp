// requireRenderDisplay (Screenshot.h) on its own: Xlib's macros (None, Status, Bool) stay out
// of every other file.
#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>

#include "render/Screenshot.h"

// Last: Xlib defines None, Status and Bool as macros.
#include <X11/Xlib.h>

namespace sharksim::render {

void requireRenderDisplay() {
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0') {
    throw std::runtime_error(
        "no X display to render with (DISPLAY is not set); run under an X session or "
        "xvfb-run -a -s \"-screen 0 1920x1080x24\"");
  }
  // VTK aborts the process when its own XOpenDisplay fails: connect first, retrying for a
  // second, so a display that is gone or refusing is a message, not an abort. It cannot stop
  // a refusal of VTK's own connection just after this one (CI has seen that: scripts/test.sh).
  for (int attempt = 0; attempt < 20; ++attempt) {
    if (Display* connection = XOpenDisplay(display)) {
      XCloseDisplay(connection);
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  throw std::runtime_error(std::string("cannot connect to the X display ") + display +
                           " to render with; is its X server (or xvfb-run) still running?");
}

}  // namespace sharksim::render
