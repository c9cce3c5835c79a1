// The OpenGL set-up every SharkSim window needs, made once before QApplication exists (main,
// the GUI tests and the window benchmark share it, so they draw alike).
#pragma once

namespace sharksim::app {

// No multisampling: under Mesa llvmpipe (headless machines, VMs) 8x MSAA multiplies the cost
// of every frame. And a core context that still allows wide lines: by default Qt asks for a
// forward-compatible one, where Mesa allows no line wider than 1 px and VTK then draws every
// path line 2w - 1 times over; a 19,900-fix track played at 35 instead of 52 frames/s.
void setUpOpenGl();

}  // namespace sharksim::app
