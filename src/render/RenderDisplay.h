// The X display that VTK renders on. Debian's VTK is built for X11 only and aborts the whole
// process when it cannot connect, so every front end connects through this first.
#pragma once

namespace sharksim::render {

// Connects to $DISPLAY (retrying for a second) and keeps that connection for the life of the
// process, so the X server never resets between one window and the next. Throws
// std::runtime_error, naming the display, when there is none or it cannot be reached.
void requireRenderDisplay();

}  // namespace sharksim::render
