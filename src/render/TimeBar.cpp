#include "render/TimeBar.h"

#include <cmath>
#include <cstdio>

#include <vtkActor2D.h>
#include <vtkTextActor.h>

#include "render/Overlay2D.h"

namespace sharksim::render {
namespace {

// At an overlay scale of 1: the bar's lower-left corner and its size.
constexpr double kLeftPx = 14, kBottomPx = 26;
constexpr double kWidthPx = 260, kHeightPx = 12;
constexpr int kSlices = 64;

std::string tickLabel(double value, double step) {
  char text[32];
  // As many decimals as the step needs: 0.5 -> 1 decimal, 20 -> none.
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

}  // namespace

std::vector<vtkSmartPointer<vtkProp>> makeTimeBar(const TimeAxis& axis, double end, double scale) {
  if (!(end > 0.0)) end = 1.0;
  const double left = kLeftPx * scale, bottom = kBottomPx * scale;
  const double width = kWidthPx * scale, height = kHeightPx * scale;
  OverlayShapes shapes;
  const Rgba8 frame{60, 60, 70, 255};
  shapes.rect(left - 1, bottom - 1, left + width + 1, bottom + height + 1, frame);
  for (int k = 0; k < kSlices; ++k) {
    const Rgb8 c = timeColour((k + 0.5) / kSlices);
    const double x0 = left + width * k / kSlices, x1 = left + width * (k + 1) / kSlices;
    shapes.rect(x0, bottom, x1, bottom + height, {c[0], c[1], c[2], 255});
  }
  std::vector<vtkSmartPointer<vtkProp>> props;
  OverlayFont label_font;
  label_font.size_px = scaledFontPx(12, scale);
  const double step = niceStep(end, 5);
  for (int k = 0; k * step <= end * (1.0 + 1e-9); ++k) {
    const double x = left + width * (k * step) / end;
    shapes.rect(x - 0.5 * scale, bottom - 5 * scale, x + 0.5 * scale, bottom - scale, frame);
    props.emplace_back(makeOverlayText(tickLabel(k * step, step), label_font, Corner::BottomLeft, x,
                                       bottom - 6 * scale, TextAnchor::CentreTop));
  }
  OverlayFont title_font;
  title_font.size_px = scaledFontPx(13, scale);
  props.insert(props.begin(), shapes.makeActor(Corner::BottomLeft));
  props.emplace_back(makeOverlayText("time since first fix (" + axis.unit + ")", title_font,
                                     Corner::BottomLeft, left, bottom + height + 11 * scale));
  return props;
}

}  // namespace sharksim::render
