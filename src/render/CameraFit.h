// Fitting the camera to a box tightly: the bounding sphere vtkRenderer::ResetCamera fits leaves
// a flat track small in the middle of the view.
#pragma once

class vtkMatrix4x4;
class vtkRenderer;

namespace sharksim::render {

// A part of the view in normalized device coordinates (-1..1 on both axes).
struct ViewBox {
  double x_lo, x_hi, y_lo, y_hi;
};

// A box's 8 corners through a composite projection matrix: where they land in normalized device
// x, y (over the corners in front of the eye), and how many lie beyond each clip plane.
struct ProjectedBox {
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  int outside[4] = {0, 0, 0, 0};  // beyond the left, right, bottom, top planes
  int behind = 0;                 // at or behind the eye (w <= 1e-9): their x, y are not in lo, hi
};
ProjectedBox projectBox(vtkMatrix4x4* clip, const double b[6]);

// Pans and dollies the active camera, keeping its direction, until the projection of the box
// `b` (xmin, xmax, ymin, ymax, zmin, zmax) fills `free`. Does nothing before the renderer has a
// size (no window yet).
void fitCameraToBox(vtkRenderer* renderer, const double b[6], const ViewBox& free);

}  // namespace sharksim::render
