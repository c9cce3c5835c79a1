#include "render/TimeBar.h"

#include <cmath>
#include <cstdio>

#include <vtkActor2D.h>
#include <vtkTextActor.h>

#include "render/Overlay2D.h"

namespace sharksim::render {
namespace {

constexpr double kLeftPx = 14, kBottomPx = 26;  // the bar's lower-left corner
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

std::vector<vtkSmartPointer<vtkProp>> makeTimeBar(const TimeAxis& axis, double end) {
  if (!(end > 0.0)) end = 1.0;
  OverlayShapes shapes;
  const Rgba8 frame{60, 60, 70, 255};
  shapes.rect(kLeftPx - 1, kBottomPx - 1, kLeftPx + kWidthPx + 1, kBottomPx + kHeightPx + 1, frame);
  for (int k = 0; k < kSlices; ++k) {
    const Rgb8 c = timeColour((k + 0.5) / kSlices);
    const double x0 = kLeftPx + kWidthPx * k / kSlices, x1 = kLeftPx + kWidthPx * (k + 1) / kSlices;
    shapes.rect(x0, kBottomPx, x1, kBottomPx + kHeightPx, {c[0], c[1], c[2], 255});
  }
  std::vector<vtkSmartPointer<vtkProp>> props;
  OverlayFont label_font;
  label_font.size_px = 12;
  const double step = niceStep(end, 5);
  for (int k = 0; k * step <= end * (1.0 + 1e-9); ++k) {
    const double x = kLeftPx + kWidthPx * (k * step) / end;
    shapes.rect(x - 0.5, kBottomPx - 5, x + 0.5, kBottomPx - 1, frame);
    props.push_back(makeOverlayText(tickLabel(k * step, step), label_font, Corner::BottomLeft, x,
                                    kBottomPx - 6, TextAnchor::CentreTop));
  }
  OverlayFont title_font;
  title_font.size_px = 13;
  props.insert(props.begin(), shapes.makeActor(Corner::BottomLeft));
  props.push_back(makeOverlayText("time since first fix (" + axis.unit + ")", title_font,
                                  Corner::BottomLeft, kLeftPx, kBottomPx + kHeightPx + 11));
  return props;
}

}  // namespace sharksim::render
