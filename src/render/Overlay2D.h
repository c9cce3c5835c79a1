// Drawing in pixels over the 3D view, anchored to a corner of the viewport so that legends and
// bars keep their size and place when the window is resized.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <vtkSmartPointer.h>

class vtkActor2D;
class vtkCellArray;
class vtkCoordinate;
class vtkPoints;
class vtkPolyData;
class vtkTextActor;
class vtkUnsignedCharArray;

namespace sharksim::render {

enum class Corner { TopLeft, TopRight, BottomLeft, BottomRight };

using Rgba8 = std::array<unsigned char, 4>;

// A coordinate at the corner, in normalized viewport units: the reference of every overlay.
vtkSmartPointer<vtkCoordinate> cornerCoordinate(Corner corner);

// Filled shapes in pixels relative to a corner (x to the right, y upwards). Later shapes cover
// earlier ones.
class OverlayShapes {
 public:
  OverlayShapes();
  void polygon(const std::vector<std::array<double, 2>>& corners, const Rgba8& colour);
  void rect(double x0, double y0, double x1, double y1, const Rgba8& colour);
  void disc(double cx, double cy, double r, const Rgba8& colour);
  void ring(double cx, double cy, double r_out, double r_in, const Rgba8& colour);
  vtkSmartPointer<vtkActor2D> makeActor(Corner corner) const;
  vtkSmartPointer<vtkPolyData> makePolyData() const;  // what makeActor's mapper draws

 private:
  vtkSmartPointer<vtkPoints> points_;
  vtkSmartPointer<vtkCellArray> polys_;
  vtkSmartPointer<vtkUnsignedCharArray> colours_;
};

struct OverlayFont {
  int size_px = 13;
  bool bold = false;
  bool italic = false;
  std::array<double, 3> rgb{0.08, 0.08, 0.1};
};

enum class TextAnchor { LeftCentre, LeftTop, CentreTop, CentreBottom, RightBottom };

// A text whose anchor point is at (x, y) pixels from the corner.
vtkSmartPointer<vtkTextActor> makeOverlayText(const std::string& text, const OverlayFont& font,
                                              Corner corner, double x_px, double y_px,
                                              TextAnchor anchor = TextAnchor::LeftCentre);

// A pale, nearly opaque plate behind a text: legible wherever it crosses the track, and no
// path line shows through it.
void addTextPlate(vtkTextActor* text);

// Width of a text in pixels as the text actor will draw it (72 dpi, VTK's default).
int textWidthPx(const std::string& text, const OverlayFont& font);

// How much to enlarge text and overlays for an output of this many pixels: 1 from 480 to 720
// pixels on the shorter side (the window, a 1280x720 video), growing beyond with the size (a
// 3840x2160 screenshot gets 3), and shrinking below to 0.7 (a 640x360 video gets 0.75).
double overlayScale(int width_px, int height_px);
// A small output, where only the essentials of the legend and the HUD are drawn.
bool compactOverlay(int width_px, int height_px);
// A font size at a scale, in whole pixels, never under 8.
int scaledFontPx(int size_px, double scale);

// The smallest of 1, 2, 5 x 10^k that divides `range` into at most `max_steps` steps; 1 for an
// empty or non-finite range.
double niceStep(double range, int max_steps);

}  // namespace sharksim::render
