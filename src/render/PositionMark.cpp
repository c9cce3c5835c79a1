#include "render/PositionMark.h"

#include <algorithm>
#include <cmath>

#include <vtkActor2D.h>
#include <vtkCoordinate.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkRenderer.h>

#include "core/util/Angles.h"
#include "render/Overlay2D.h"

namespace sharksim::render {
namespace {

const Rgba8 kInk{25, 28, 35, 255};
const Rgba8 kHalo{255, 255, 255, 255};

}  // namespace

PositionMark::~PositionMark() {
  clear();
}

void PositionMark::build(vtkRenderer* renderer, double scale) {
  clear();
  renderer_ = renderer;
  scale_ = scale > 0.0 ? scale : 1.0;
  actor_ = OverlayShapes().makeActor(Corner::BottomLeft);
  actor_->SetVisibility(false);
  renderer->AddViewProp(actor_);
  drawn_ = false;
}

void PositionMark::clear() {
  if (renderer_ && actor_) renderer_->RemoveViewProp(actor_);
  actor_ = nullptr;
  renderer_ = nullptr;
}

void PositionMark::show(double x_px, double y_px, double heading_deg, double animal_px) {
  if (!actor_) return;
  actor_->SetVisibility(true);
  actor_->GetPositionCoordinate()->SetValue(x_px, y_px);
  const double radius_px = std::max(11.0 * scale_, std::round(0.55 * animal_px));
  if (radius_px != radius_px_) drawn_ = false;
  radius_px_ = radius_px;
  // Whole degrees (a fifth of a pixel at the pointer's tip): the shapes are rebuilt only when
  // that changes, and a seek draws what playing to the same time draws.
  heading_deg = std::round(heading_deg);
  if (drawn_ && heading_deg == drawn_heading_deg_) return;
  drawn_ = true;
  drawn_heading_deg_ = heading_deg;
  const double s = scale_, r = radiusPx();
  const double a = heading_deg * kPi / 180.0;
  const double nx = -std::sin(a), ny = std::cos(a);  // screen direction of the heading
  const auto at = [&](double along, double left) -> std::array<double, 2> {
    return {along * nx - left * ny, along * ny + left * nx};
  };
  OverlayShapes shapes;
  // The pointer first, so the ring's halo trims its base.
  shapes.polygon({at(r + 9.0 * s, 0.0), at(r - 1.0 * s, 5.5 * s), at(r - 1.0 * s, -5.5 * s)},
                 kHalo);
  shapes.polygon({at(r + 7.0 * s, 0.0), at(r, 4.0 * s), at(r, -4.0 * s)}, kInk);
  shapes.ring(0.0, 0.0, r + 2.0 * s, r - 3.5 * s, kHalo);
  shapes.ring(0.0, 0.0, r, r - 2.0 * s, kInk);
  vtkPolyDataMapper2D::SafeDownCast(actor_->GetMapper())->SetInputData(shapes.makePolyData());
}

void PositionMark::hide() {
  if (actor_) actor_->SetVisibility(false);
}

bool PositionMark::visible() const {
  return actor_ && actor_->GetVisibility();
}

}  // namespace sharksim::render
