// The reference grid under the playback view, re-planned for what the camera shows: square
// cells of a round size (1, 2, 5 x 10^k m) about a hundred pixels wide at the focal point, so
// the grid, and the "grid 2 km" the HUD prints, read at every zoom from an AUV's metres to an
// ocean basin. Lines sit on multiples of the spacing, so they stay put while the camera moves,
// and the vertices are relative to an anchor at the grid's corner, exact anywhere.
#pragma once

#include <array>

#include <vtkSmartPointer.h>

class vtkActor;
class vtkRenderer;

namespace sharksim::render {

struct ViewGridPlan {
  double spacing_m = 0.0;
  long i0 = 0, i1 = 0, j0 = 0, j1 = 0;  // lines x = i * spacing (i0..i1), y = j * spacing
  double z_m = 0.0;
  bool operator==(const ViewGridPlan& o) const {
    return spacing_m == o.spacing_m && i0 == o.i0 && i1 == o.i1 && j0 == o.j0 && j1 == o.j1 &&
           z_m == o.z_m;
  }
};

// The grid for a view: cells of the first round size at least `cell_px` pixels wide at
// `metres_per_px`, over the square of half-width `reach_m` around (x, y), limited to the track's
// box `track` (xmin, xmax, ymin, ymax, zmin, zmax) plus a cell, and to `max_lines` lines a side.
ViewGridPlan planViewGrid(double focal_x_m, double focal_y_m, double metres_per_px, double reach_m,
                          const std::array<double, 6>& track, double cell_px = 110.0,
                          int max_lines = 40);

class ViewGrid {
 public:
  ViewGrid() = default;
  ~ViewGrid();
  ViewGrid(const ViewGrid&) = delete;
  ViewGrid& operator=(const ViewGrid&) = delete;

  void build(vtkRenderer* renderer);
  void clear();
  // Rebuilds the lines when the plan changes.
  void show(const ViewGridPlan& plan);
  const ViewGridPlan& plan() const { return plan_; }
  vtkActor* actor() const { return actor_; }

 private:
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkActor> actor_;
  ViewGridPlan plan_;
};

}  // namespace sharksim::render
