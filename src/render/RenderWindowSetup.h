// How every SharkSim render window is set up, the window's 3D view and the offscreen views of
// the CLI and exports alike, so they draw the same pixels.
#pragma once

class vtkRenderWindow;
class vtkRenderer;

namespace sharksim::render {

// Once per process, before the first window: no multisampled default framebuffer.
void setUpRenderingDefaults();

// Gives `window` its one renderer, with no multisampling and no FXAA: under Mesa llvmpipe
// (headless machines, VMs) either costs more than the whole scene (FXAA alone took the sample's
// window from 17 to 12 frames/s). Returns the renderer, which the window owns.
vtkRenderer* setUpRenderWindow(vtkRenderWindow* window);

// Before each render of a window whose context VTK's Qt adapter made: that adapter caps lines at
// 1 px for the forward-compatible contexts Qt asks for by default; ours allows wide lines
// (app/GlSetup.h), and without this VTK draws each path line 2w - 1 times. A no-op once done.
void allowWideLines(vtkRenderWindow* window);

}  // namespace sharksim::render
