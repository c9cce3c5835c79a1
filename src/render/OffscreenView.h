// An offscreen render window of an exact pixel size, independent of any screen or window: what
// screenshots, videos and the frame benchmark draw into. Multisampling is off so that the same
// scene gives the same pixels on every run (image baselines rely on it).
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include <vtkSmartPointer.h>

class vtkRenderWindow;
class vtkRenderer;

namespace sharksim::render {

class OffscreenView {
 public:
  // Throws std::invalid_argument for a non-positive size, std::runtime_error without an X
  // display (requireRenderDisplay).
  OffscreenView(int width, int height);
  ~OffscreenView();
  OffscreenView(const OffscreenView&) = delete;
  OffscreenView& operator=(const OffscreenView&) = delete;

  vtkRenderer* renderer() const;
  vtkRenderWindow* window() const;
  int width() const { return width_; }
  // A new pixel size for the next render (std::invalid_argument when not positive).
  void resize(int width, int height);
  int height() const { return height_; }

  // Renders and waits until the GPU (llvmpipe) has finished, so a timer around it measures
  // the whole frame.
  void render();
  // The last render's pixels, RGB, bottom row first.
  void readRgb(std::vector<std::uint8_t>& rgb) const;
  // PNG of the last render, written atomically (AtomicFile).
  void writePng(const std::string& png_path) const;

 private:
  int width_, height_;
  vtkSmartPointer<vtkRenderWindow> window_;
  vtkSmartPointer<vtkRenderer> renderer_;
};

// Encodes RGB pixels (bottom row first) as PNG into `out`; throws std::runtime_error naming
// `what` when encoding fails.
void encodePng(const std::vector<std::uint8_t>& rgb, int width, int height, std::ostream& out,
               const std::string& what);
// Encodes RGB pixels (bottom row first) as PNG and writes them atomically.
void writeRgbPng(const std::vector<std::uint8_t>& rgb, int width, int height,
                 const std::string& png_path);

}  // namespace sharksim::render
