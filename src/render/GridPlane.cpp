#include "render/GridPlane.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>

#include "render/Overlay2D.h"

namespace sharksim::render {

double chooseGridSpacing_m(double extent_m, int max_cells) {
  return niceStep(extent_m, max_cells);
}

std::string formatDistance(double metres) {
  char text[64];
  if (metres >= 1000.0) {
    std::snprintf(text, sizeof text, "%g km", metres / 1000.0);
  } else if (metres >= 0.01) {
    std::snprintf(text, sizeof text, "%g m", metres);
  } else {
    std::snprintf(text, sizeof text, "%g mm", metres * 1000.0);
  }
  return text;
}

GridPlan planGrid(const double bounds[6]) {
  GridPlan plan;
  const double dx = bounds[1] - bounds[0];
  const double dy = bounds[3] - bounds[2];
  plan.spacing_m = chooseGridSpacing_m(std::max(dx, dy));
  const double s = plan.spacing_m;
  plan.x_min_m = (std::floor(bounds[0] / s) - 1.0) * s;
  plan.x_max_m = (std::ceil(bounds[1] / s) + 1.0) * s;
  plan.y_min_m = (std::floor(bounds[2] / s) - 1.0) * s;
  plan.y_max_m = (std::ceil(bounds[3] / s) + 1.0) * s;
  // Below the lowest fix by a small fraction of a cell: flat tracks (z = 0) stay above the lines.
  plan.z_m = bounds[4] - 0.02 * s;
  return plan;
}

vtkSmartPointer<vtkActor> makeGridActor(const GridPlan& plan) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  auto addLine = [&](double x0, double y0, double x1, double y1) {
    const vtkIdType a = points->InsertNextPoint(x0, y0, plan.z_m);
    const vtkIdType b = points->InsertNextPoint(x1, y1, plan.z_m);
    const vtkIdType ids[2] = {a, b};
    lines->InsertNextCell(2, ids);
  };
  const double s = plan.spacing_m;
  const long nx = std::lround((plan.x_max_m - plan.x_min_m) / s);
  const long ny = std::lround((plan.y_max_m - plan.y_min_m) / s);
  for (long i = 0; i <= nx; ++i) {
    const double x = plan.x_min_m + i * s;
    addLine(x, plan.y_min_m, x, plan.y_max_m);
  }
  for (long j = 0; j <= ny; ++j) {
    const double y = plan.y_min_m + j * s;
    addLine(plan.x_min_m, y, plan.x_max_m, y);
  }
  auto grid = vtkSmartPointer<vtkPolyData>::New();
  grid->SetPoints(points);
  grid->SetLines(lines);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(grid);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.76, 0.79, 0.83);
  actor->GetProperty()->SetLineWidth(1.0);
  actor->GetProperty()->LightingOff();
  actor->PickableOff();
  return actor;
}

}  // namespace sharksim::render
