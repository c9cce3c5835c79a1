#include "render/RenderWindowSetup.h"

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkRenderer.h>

namespace sharksim::render {

void setUpRenderingDefaults() {
  vtkOpenGLRenderWindow::SetGlobalMaximumNumberOfMultiSamples(0);
}

vtkRenderer* setUpRenderWindow(vtkRenderWindow* window) {
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  renderer->SetUseFXAA(false);
  window->AddRenderer(renderer);
  return renderer;  // held by the window
}

void allowWideLines(vtkRenderWindow* window) {
  if (auto* gl = vtkGenericOpenGLRenderWindow::SafeDownCast(window))
    gl->SetForceMaximumHardwareLineWidth(0);
}

}  // namespace sharksim::render
