#include "render/Screenshot.h"

#include <cstdlib>
#include <stdexcept>

#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include "core/util/AtomicFile.h"
#include "render/TrackScene.h"

namespace sharksim::render {

void requireRenderDisplay() {
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0') {
    throw std::runtime_error(
        "no X display to render with (DISPLAY is not set); run under an X session or "
        "xvfb-run -a -s \"-screen 0 1920x1080x24\"");
  }
}

void renderTableToPng(const QcTable& table, const std::string& title, int width, int height,
                      const std::string& png_path, const SceneOptions& options) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("screenshot size must be positive, got " + std::to_string(width) +
                                "x" + std::to_string(height));
  }
  // Open the output before rendering: a bad path fails fast, and AtomicFile removes its
  // temporary file on every early exit.
  AtomicFile output(png_path);
  requireRenderDisplay();

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);  // identical pixels on every run; MSAA also costs 2.5x on llvmpipe
  window->SetSize(width, height);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  TrackScene scene;
  scene.build(table, renderer, title, options);
  window->Render();

  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->SetInputBufferTypeToRGB();
  capture->ReadFrontBufferOff();
  capture->Update();
  int* dims = capture->GetOutput()->GetDimensions();
  if (dims[0] != width || dims[1] != height) {
    throw std::runtime_error(png_path + ": the render window gave " + std::to_string(dims[0]) +
                             "x" + std::to_string(dims[1]) + " pixels instead of " +
                             std::to_string(width) + "x" + std::to_string(height));
  }

  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(capture->GetOutputPort());
  writer->WriteToMemoryOn();
  writer->Write();
  vtkUnsignedCharArray* bytes = writer->GetResult();
  if (writer->GetErrorCode() != 0 || bytes == nullptr || bytes->GetNumberOfTuples() == 0) {
    throw std::runtime_error(png_path + ": PNG encoding failed");
  }
  output.stream().write(reinterpret_cast<const char*>(bytes->GetPointer(0)),
                        static_cast<std::streamsize>(bytes->GetNumberOfTuples()));
  output.commit();
}

}  // namespace sharksim::render
