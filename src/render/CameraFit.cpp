#include "render/CameraFit.h"
#include "core/util/Angles.h"

#include <algorithm>
#include <cmath>

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderer.h>

namespace sharksim::render {

ProjectedBox projectBox(vtkMatrix4x4* clip, const double b[6]) {
  ProjectedBox box;
  for (int corner = 0; corner < 8; ++corner) {
    const double world[4] = {b[corner & 1], b[2 + ((corner >> 1) & 1)], b[4 + ((corner >> 2) & 1)],
                             1.0};
    double q[4];
    clip->MultiplyPoint(world, q);
    box.behind += q[3] <= 1e-9;
    for (int a = 0; a < 2; ++a) {
      box.outside[2 * a] += q[a] < -q[3];
      box.outside[2 * a + 1] += q[a] > q[3];
      if (q[3] > 1e-9) {
        box.lo[a] = std::min(box.lo[a], q[a] / q[3]);
        box.hi[a] = std::max(box.hi[a], q[a] / q[3]);
      }
    }
  }
  return box;
}

// Perspective makes one pan-and-dolly step inexact; a few converge.
void fitCameraToBox(vtkRenderer* renderer, const double b[6], const ViewBox& free) {
  const int* size = renderer->GetSize();
  if (size[0] <= 0 || size[1] <= 0) return;  // no window yet: the sphere fit must do
  const double aspect = static_cast<double>(size[0]) / size[1];
  const double x_lo = free.x_lo, x_hi = free.x_hi, y_lo = free.y_lo, y_hi = free.y_hi;
  vtkCamera* camera = renderer->GetActiveCamera();
  for (int iteration = 0; iteration < 6; ++iteration) {
    vtkMatrix4x4* m = camera->GetCompositeProjectionTransformMatrix(aspect, -1.0, 1.0);
    const ProjectedBox projected = projectBox(m, b);
    if (projected.behind > 0) return;  // behind the camera: leave the sphere fit alone
    const double *lo = projected.lo, *hi = projected.hi;
    const double scale = std::max((hi[0] - lo[0]) / (x_hi - x_lo), (hi[1] - lo[1]) / (y_hi - y_lo));
    const double shift_x = 0.5 * (lo[0] + hi[0]) - 0.5 * (x_lo + x_hi);
    const double shift_y = 0.5 * (lo[1] + hi[1]) - 0.5 * (y_lo + y_hi);
    // NDC offsets to world at the focal distance: half the view height is d * tan(angle / 2).
    const double half_height =
        camera->GetDistance() * std::tan(0.5 * camera->GetViewAngle() * kPi / 180.0);
    double right[3], up[3], focal[3], position[3];
    camera->GetViewUp(up);
    const double* forward = camera->GetDirectionOfProjection();
    right[0] = forward[1] * up[2] - forward[2] * up[1];
    right[1] = forward[2] * up[0] - forward[0] * up[2];
    right[2] = forward[0] * up[1] - forward[1] * up[0];
    camera->GetFocalPoint(focal);
    camera->GetPosition(position);
    for (int c = 0; c < 3; ++c) {
      const double delta =
          right[c] * shift_x * half_height * aspect + up[c] * shift_y * half_height;
      focal[c] += delta;
      position[c] += delta;
    }
    camera->SetFocalPoint(focal);
    camera->SetPosition(position);
    if (scale > 0.0) camera->Dolly(1.0 / scale);
    if (std::abs(scale - 1.0) < 0.01 && std::abs(shift_x) < 0.01 && std::abs(shift_y) < 0.01) break;
  }
}

}  // namespace sharksim::render
