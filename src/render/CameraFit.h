// Fitting the camera to a box tightly: the bounding sphere vtkRenderer::ResetCamera fits leaves
// a flat track small in the middle of the view.
#pragma once

class vtkRenderer;

namespace sharksim::render {

// A part of the view in normalized device coordinates (-1..1 on both axes).
struct ViewBox {
  double x_lo, x_hi, y_lo, y_hi;
};

// Pans and dollies the active camera, keeping its direction, until the projection of the box
// `b` (xmin, xmax, ymin, ymax, zmin, zmax) fills `free`. Does nothing before the renderer has a
// size (no window yet).
void fitCameraToBox(vtkRenderer* renderer, const double b[6], const ViewBox& free);

}  // namespace sharksim::render
