#include "render/ViewDefaults.h"

#include <algorithm>
#include <cmath>

namespace sharksim::render {

ViewDefaults chooseViewDefaults(const QcTable& table, double body_length_m) {
  ViewDefaults d;
  const double L = body_length_m > 0.0 ? body_length_m : 1.0;
  const double spacing_bl = table.summary.median_step_m / L;
  if (!(spacing_bl > kMapViewSpacing_bl)) return d;  // NaN (one fix) stays in follow
  d.mode = CameraMode::Top;
  // About ten median steps across the view's shorter side.
  d.view.top_span_bl = std::max(d.view.top_span_bl, 10.0 * spacing_bl);
  return d;
}

}  // namespace sharksim::render
