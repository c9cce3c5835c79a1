#include "render/OffscreenView.h"

#include <cstring>
#include <stdexcept>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include "core/util/AtomicFile.h"
#include "core/util/PixelSize.h"
#include "render/RenderDisplay.h"
#include "render/RenderWindowSetup.h"

namespace sharksim::render {

namespace {

void checkImageSize(int width, int height) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("image size must be positive, got " + std::to_string(width) + "x" +
                                std::to_string(height));
  }
  if (width > kMaxImageSide_px || height > kMaxImageSide_px) {
    throw std::invalid_argument("image size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is over the " +
                                std::to_string(kMaxImageSide_px) + " px limit");
  }
}

}  // namespace

OffscreenView::OffscreenView(int width, int height) : width_(width), height_(height) {
  checkImageSize(width, height);
  requireRenderDisplay();
  window_ = vtkSmartPointer<vtkRenderWindow>::New();
  window_->SetOffScreenRendering(1);
  window_->SetSize(width, height);
  renderer_ = setUpRenderWindow(window_);
}

OffscreenView::~OffscreenView() = default;

void OffscreenView::resize(int width, int height) {
  checkImageSize(width, height);
  width_ = width;
  height_ = height;
  window_->SetSize(width, height);
}

vtkRenderer* OffscreenView::renderer() const {
  return renderer_;
}
vtkRenderWindow* OffscreenView::window() const {
  return window_;
}

void OffscreenView::render() {
  window_->Render();
  if (auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window_)) gl->WaitForCompletion();
}

void OffscreenView::readRgb(std::vector<std::uint8_t>& rgb) const {
  rgb.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 3);
  vtkNew<vtkUnsignedCharArray> pixels;
  // Back buffer: what the last Render drew, whether or not it was swapped.
  window_->GetPixelData(0, 0, width_ - 1, height_ - 1, 0, pixels, 0);
  if (pixels->GetNumberOfValues() != static_cast<vtkIdType>(rgb.size())) {
    throw std::runtime_error(
        "the render window gave " + std::to_string(pixels->GetNumberOfValues() / 3) +
        " pixels instead of " + std::to_string(width_) + "x" + std::to_string(height_));
  }
  std::memcpy(rgb.data(), pixels->GetPointer(0), rgb.size());
}

void OffscreenView::writePng(const std::string& png_path) const {
  std::vector<std::uint8_t> rgb;
  readRgb(rgb);
  writeRgbPng(rgb, width_, height_, png_path);
}

void encodePng(const std::vector<std::uint8_t>& rgb, int width, int height, std::ostream& out,
               const std::string& what) {
  vtkNew<vtkImageData> image;
  image->SetDimensions(width, height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  std::memcpy(image->GetScalarPointer(), rgb.data(), rgb.size());
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->WriteToMemoryOn();
  writer->Write();
  vtkUnsignedCharArray* bytes = writer->GetResult();
  if (writer->GetErrorCode() != 0 || bytes == nullptr || bytes->GetNumberOfTuples() == 0) {
    throw std::runtime_error(what + ": PNG encoding failed");
  }
  out.write(reinterpret_cast<const char*>(bytes->GetPointer(0)),
            static_cast<std::streamsize>(bytes->GetNumberOfTuples()));
}

void writeRgbPng(const std::vector<std::uint8_t>& rgb, int width, int height,
                 const std::string& png_path) {
  AtomicFile output(png_path);
  encodePng(rgb, width, height, output.stream(), png_path);
  output.commit();
}

}  // namespace sharksim::render
