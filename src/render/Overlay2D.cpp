#include "render/Overlay2D.h"

#include "core/util/Angles.h"
#include "core/util/NiceStep.h"

#include <algorithm>
#include <cmath>

#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCoordinate.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>
#include <vtkUnsignedCharArray.h>

namespace sharksim::render {
namespace {

constexpr int kCircleSides = 40;

void applyFont(vtkTextProperty* p, const OverlayFont& font) {
  p->SetFontFamilyToArial();
  p->SetFontSize(font.size_px);
  p->SetBold(font.bold);
  p->SetItalic(font.italic);
  p->SetColor(font.rgb[0], font.rgb[1], font.rgb[2]);
  p->ShadowOff();
}

}  // namespace

vtkSmartPointer<vtkCoordinate> cornerCoordinate(Corner corner) {
  auto c = vtkSmartPointer<vtkCoordinate>::New();
  c->SetCoordinateSystemToNormalizedViewport();
  const bool right = corner == Corner::TopRight || corner == Corner::BottomRight;
  const bool top = corner == Corner::TopLeft || corner == Corner::TopRight;
  c->SetValue(right ? 1.0 : 0.0, top ? 1.0 : 0.0);
  return c;
}

OverlayShapes::OverlayShapes()
    : points_(vtkSmartPointer<vtkPoints>::New()),
      polys_(vtkSmartPointer<vtkCellArray>::New()),
      colours_(vtkSmartPointer<vtkUnsignedCharArray>::New()) {
  colours_->SetNumberOfComponents(4);
  colours_->SetName("rgba");
}

void OverlayShapes::polygon(const std::vector<std::array<double, 2>>& corners,
                            const Rgba8& colour) {
  std::vector<vtkIdType> ids;
  ids.reserve(corners.size());
  for (const auto& p : corners) ids.push_back(points_->InsertNextPoint(p[0], p[1], 0.0));
  polys_->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  colours_->InsertNextTypedTuple(colour.data());
}

void OverlayShapes::rect(double x0, double y0, double x1, double y1, const Rgba8& colour) {
  polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, colour);
}

void OverlayShapes::disc(double cx, double cy, double r, const Rgba8& colour) {
  std::vector<std::array<double, 2>> corners;
  for (int k = 0; k < kCircleSides; ++k) {
    const double a = 2.0 * kPi * k / kCircleSides;
    corners.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  polygon(corners, colour);
}

void OverlayShapes::ring(double cx, double cy, double r_out, double r_in, const Rgba8& colour) {
  for (int k = 0; k < kCircleSides; ++k) {
    const double a0 = 2.0 * kPi * k / kCircleSides, a1 = 2.0 * kPi * (k + 1) / kCircleSides;
    polygon({{cx + r_out * std::cos(a0), cy + r_out * std::sin(a0)},
             {cx + r_out * std::cos(a1), cy + r_out * std::sin(a1)},
             {cx + r_in * std::cos(a1), cy + r_in * std::sin(a1)},
             {cx + r_in * std::cos(a0), cy + r_in * std::sin(a0)}},
            colour);
  }
}

vtkSmartPointer<vtkPolyData> OverlayShapes::makePolyData() const {
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points_);
  data->SetPolys(polys_);
  data->GetCellData()->SetScalars(colours_);
  return data;
}

vtkSmartPointer<vtkActor2D> OverlayShapes::makeActor(Corner corner) const {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper2D>::New();
  mapper->SetInputData(makePolyData());
  mapper->SetColorModeToDirectScalars();
  mapper->SetScalarModeToUseCellData();
  auto actor = vtkSmartPointer<vtkActor2D>::New();
  actor->SetMapper(mapper);
  // The mapper draws the points in pixels, offset by the actor's position: the corner.
  actor->GetPositionCoordinate()->SetCoordinateSystemToViewport();
  actor->GetPositionCoordinate()->SetReferenceCoordinate(cornerCoordinate(corner));
  actor->GetPositionCoordinate()->SetValue(0.0, 0.0);
  actor->PickableOff();
  return actor;
}

vtkSmartPointer<vtkTextActor> makeOverlayText(const std::string& text, const OverlayFont& font,
                                              Corner corner, double x_px, double y_px,
                                              TextAnchor anchor) {
  auto actor = vtkSmartPointer<vtkTextActor>::New();
  actor->SetInput(text.c_str());
  vtkTextProperty* p = actor->GetTextProperty();
  applyFont(p, font);
  switch (anchor) {
    case TextAnchor::LeftCentre:
      p->SetJustificationToLeft();
      p->SetVerticalJustificationToCentered();
      break;
    case TextAnchor::LeftTop:
      p->SetJustificationToLeft();
      p->SetVerticalJustificationToTop();
      break;
    case TextAnchor::CentreTop:
      p->SetJustificationToCentered();
      p->SetVerticalJustificationToTop();
      break;
    case TextAnchor::CentreBottom:
      p->SetJustificationToCentered();
      p->SetVerticalJustificationToBottom();
      break;
    case TextAnchor::RightBottom:
      p->SetJustificationToRight();
      p->SetVerticalJustificationToBottom();
      break;
  }
  actor->GetPositionCoordinate()->SetCoordinateSystemToViewport();
  actor->GetPositionCoordinate()->SetReferenceCoordinate(cornerCoordinate(corner));
  actor->GetPositionCoordinate()->SetValue(x_px, y_px);
  actor->PickableOff();
  return actor;
}

void addTextPlate(vtkTextActor* text) {
  vtkTextProperty* p = text->GetTextProperty();
  p->SetBackgroundColor(245 / 255.0, 246 / 255.0, 248 / 255.0);
  p->SetBackgroundOpacity(0.9);
}

int textWidthPx(const std::string& text, const OverlayFont& font) {
  auto property = vtkSmartPointer<vtkTextProperty>::New();
  applyFont(property, font);
  int box[4] = {0, 0, 0, 0};
  vtkTextRenderer::GetInstance()->GetBoundingBox(property, text, box, 72);
  return box[1] - box[0];
}

double overlayScale(int width_px, int height_px) {
  const double shorter = std::min(width_px, height_px);
  if (!(shorter > 0.0)) return 1.0;
  if (shorter < 480.0) return std::max(0.7, shorter / 480.0);
  return std::max(1.0, shorter / 720.0);
}

bool compactOverlay(int width_px, int height_px) {
  return std::min(width_px, height_px) < 480 || width_px < 800;
}

int scaledFontPx(int size_px, double scale) {
  return std::max(8, static_cast<int>(std::lround(size_px * scale)));
}

double niceStep(double range, int max_steps) {
  if (max_steps < 1) return 1.0;
  return sharksim::niceStep(range, static_cast<double>(max_steps));
}

}  // namespace sharksim::render
