#include "render/CloseUp.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <glm/geometric.hpp>

#include <vtkCamera.h>

#include "core/path/NearbyCurve.h"
#include "core/sim/Simulation.h"
#include "core/track/QcFlags.h"
#include "core/util/Angles.h"
#include "render/CameraRig.h"
#include "render/Hud.h"
#include "render/PathLod.h"
#include "render/TrackGeometry.h"
#include "render/TrackScene.h"

namespace sharksim::render {
namespace {}

std::shared_ptr<const CloseUpIndex> makeCloseUpIndex(const Simulation& sim,
                                                     const QcTable& display_table) {
  auto index = std::make_shared<CloseUpIndex>();
  index->segments = indexSegments(sim.path().spaceCurve());
  index->fixes = RunBoxIndex(display_table.size(), [&](std::size_t i) {
    Box3 box;
    const Fix& fix = display_table.fixes[i];
    if (hasPosition(fix)) box.add({fix.x_m, fix.y_m, fix.z_m});
    return box;
  });
  return index;
}

CloseUp::View CloseUp::viewOf(vtkCamera* camera, int height_px, double aspect, double max_depth_m) {
  View view;
  const CameraPose pose = poseOf(camera);
  view.eye = pose.position;
  view.focal = pose.focal;
  const double distance_m = glm::length(pose.focal - pose.position);
  const double h = std::max(height_px, 1);
  view.metres_per_px = metresPerPixel(camera, static_cast<int>(h));
  double half_height_m = pose.parallel_scale;
  if (!pose.parallel) {
    const double tan_half = std::tan(0.5 * pose.view_angle_deg * kPi / 180.0);
    view.tolerance_per_m = 2.0 * tan_half / h;
    half_height_m = distance_m * tan_half;
  }
  const double half_diagonal_m = half_height_m * std::sqrt(1.0 + aspect * aspect);
  // A mode with a depth limit sees at most that far past the focal point; the others see the
  // view's own footprint around it, with room for a tilted camera.
  view.radius_m = std::isfinite(max_depth_m) && max_depth_m < 1e299
                      ? distance_m + max_depth_m
                      : 1.5 * half_diagonal_m + distance_m;
  return view;
}

bool CloseUp::update(const View& view, const Simulation& sim, const QcTable& table,
                     const CloseUpIndex& index, double far_error_m, PathLod& path,
                     TrackScene& fixes, const CloseUpOptions& options) {
  const auto hide = [&] {
    if (shown_) {
      path.hideNear();
      fixes.hideNearFixes();
    }
    shown_ = false;
    return false;
  };
  if (!(view.metres_per_px > 0.0) || far_error_m <= options.tolerance_px * view.metres_per_px)
    return hide();
  const bool still_good =
      shown_ && glm::length(view.focal - centre_) + view.radius_m <= radius_m_ &&
      view.radius_m >= radius_m_ / 6.0 && view.metres_per_px >= 0.5 * metres_per_px_ &&
      view.metres_per_px <= 3.0 * metres_per_px_;
  if (still_good) return true;
  // Room to move: half as far again as the view reaches.
  const double radius_m = 1.5 * view.radius_m;
  // A dense track near here was refused: counting again every frame would cost a pass over
  // the index (0.3 ms for a million fixes) to learn the same.
  if (refused_radius_m_ > 0.0 && glm::length(view.focal - refused_centre_) < 0.25 * radius_m &&
      radius_m > 0.5 * refused_radius_m_ && radius_m < 2.0 * refused_radius_m_) {
    return hide();
  }
  if (index.segments.countCandidates(view.focal, radius_m) +
          index.fixes.countCandidates(view.focal, radius_m) >
      options.max_items) {
    refused_centre_ = view.focal;
    refused_radius_m_ = radius_m;
    return hide();
  }
  refused_radius_m_ = 0.0;
  const auto started = std::chrono::steady_clock::now();
  NearbyCurveRequest request;
  request.centre = view.focal;
  request.radius_m = radius_m;
  request.eye = view.eye;
  request.tolerance_per_m = options.tolerance_px * view.tolerance_per_m;
  // The nearest thing in a perspective view is about a twentieth of the focal distance away.
  request.min_tolerance_m =
      options.tolerance_px * view.metres_per_px * (view.tolerance_per_m > 0.0 ? 0.05 : 1.0);
  const auto& rows = sim.path().knotRows();
  const auto gap_into = [&](std::size_t k) {
    return (table.fixes[rows[k + 1]].flags & kGapBefore) != 0;
  };
  NearbyCurve swum, gaps;
  const SpaceCurve& curve = sim.path().spaceCurve();
  if (!sampleNearbyCurve(curve, index.segments, request, swum,
                         [&](std::size_t k) { return !gap_into(k); }) ||
      !sampleNearbyCurve(curve, index.segments, request, gaps, gap_into)) {
    return hide();
  }
  path.showNear(sim, table, swum, gaps, view.focal, radius_m);
  std::vector<std::size_t> near_fixes, candidates;
  index.fixes.candidates(view.focal, radius_m, candidates);
  for (std::size_t i : candidates) {
    const Fix& fix = table.fixes[i];
    if (hasPosition(fix) &&
        glm::length(glm::dvec3(fix.x_m, fix.y_m, fix.z_m) - view.focal) <= radius_m) {
      near_fixes.push_back(i);
    }
  }
  fixes.showNearFixes(near_fixes, view.focal);
  centre_ = view.focal;
  radius_m_ = radius_m;
  metres_per_px_ = view.metres_per_px;
  shown_ = true;
  ++rebuilds_;
  longest_rebuild_ms_ =
      std::max(longest_rebuild_ms_,
               std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started)
                   .count());
  return true;
}

}  // namespace sharksim::render
