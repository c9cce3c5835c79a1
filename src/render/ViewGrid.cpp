#include "render/ViewGrid.h"

#include <algorithm>
#include <cmath>

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include "render/Overlay2D.h"

namespace sharksim::render {

ViewGridPlan planViewGrid(double focal_x_m, double focal_y_m, double metres_per_px, double reach_m,
                          const std::array<double, 6>& track, double cell_px, int max_lines) {
  ViewGridPlan plan;
  if (!(metres_per_px > 0.0) || !std::isfinite(metres_per_px) || !(reach_m > 0.0)) return plan;
  // The round size nearest (by ratio) to cell_px pixels: niceStep(r, 1) is the smallest at
  // least r, and the one below it is 0.4 or 0.5 of that.
  const double wanted_m = metres_per_px * cell_px;
  double s = niceStep(wanted_m, 1);
  const double below = niceStep(0.3 * s, 1) < 0.45 * s ? 0.4 * s : 0.5 * s;
  if (wanted_m / below < s / wanted_m) s = below;
  const double track_span = std::max(track[1] - track[0], track[3] - track[2]);
  // Never coarser than the track needs: a few cells across it at least.
  if (track_span > 0.0) s = std::min(s, niceStep(track_span / 3.0, 1));
  auto clampedSide = [&](double focal, double lo, double hi, long& a, long& b) {
    const double from = std::max(focal - reach_m, lo - s), to = std::min(focal + reach_m, hi + s);
    a = static_cast<long>(std::floor(std::min(from, to) / s));
    b = static_cast<long>(std::ceil(std::max(from, to) / s));
  };
  clampedSide(focal_x_m, track[0], track[1], plan.i0, plan.i1);
  clampedSide(focal_y_m, track[2], track[3], plan.j0, plan.j1);
  const long most = std::max(plan.i1 - plan.i0, plan.j1 - plan.j0);
  if (most > max_lines) {
    // Too many lines for the reach (a view to the horizon): coarser cells.
    s = niceStep(static_cast<double>(most) * s / max_lines, 1);
    clampedSide(focal_x_m, track[0], track[1], plan.i0, plan.i1);
    clampedSide(focal_y_m, track[2], track[3], plan.j0, plan.j1);
  }
  plan.spacing_m = s;
  // A little below the lowest fix, so the grid never hides the track.
  plan.z_m = track[4] - 0.02 * std::min(s, std::max(track_span, s));
  return plan;
}

ViewGrid::~ViewGrid() {
  clear();
}

void ViewGrid::build(vtkRenderer* renderer) {
  clear();
  renderer_ = renderer;
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(vtkSmartPointer<vtkPolyData>::New());
  actor_ = vtkSmartPointer<vtkActor>::New();
  actor_->SetMapper(mapper);
  actor_->GetProperty()->SetColor(0.76, 0.79, 0.83);
  actor_->GetProperty()->SetLineWidth(1.0);
  actor_->GetProperty()->LightingOff();
  actor_->PickableOff();
  renderer->AddActor(actor_);
  plan_ = ViewGridPlan{};
}

void ViewGrid::clear() {
  if (renderer_ && actor_) renderer_->RemoveActor(actor_);
  actor_ = nullptr;
  renderer_ = nullptr;
}

void ViewGrid::show(const ViewGridPlan& plan) {
  if (!actor_ || plan == plan_) return;
  plan_ = plan;
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  const double s = plan.spacing_m;
  if (s > 0.0) {
    // Vertices relative to the grid's first corner, where the actor stands.
    const double x0 = plan.i0 * s, y0 = plan.j0 * s;
    const double w = (plan.i1 - plan.i0) * s, h = (plan.j1 - plan.j0) * s;
    auto line = [&](double ax, double ay, double bx, double by) {
      const vtkIdType ids[2] = {points->InsertNextPoint(ax, ay, 0.0),
                                points->InsertNextPoint(bx, by, 0.0)};
      lines->InsertNextCell(2, ids);
    };
    for (long i = 0; i <= plan.i1 - plan.i0; ++i) line(i * s, 0.0, i * s, h);
    for (long j = 0; j <= plan.j1 - plan.j0; ++j) line(0.0, j * s, w, j * s);
    actor_->SetPosition(x0, y0, plan.z_m);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetLines(lines);
  vtkPolyDataMapper::SafeDownCast(actor_->GetMapper())->SetInputData(data);
  actor_->SetVisibility(s > 0.0);
}

}  // namespace sharksim::render
