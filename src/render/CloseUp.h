// Close views of tracks whose fixes are far apart: the path and the fixes near the view drawn
// exactly, instead of the whole track's levels of detail.
//
// The whole track is drawn as chords a few per segment, with vertices in float relative to a
// chunk's centre. Where a view magnifies either (chords metres off a spline kilometres long,
// float rounding a few centimetres at a thousand kilometres) by more than a third of a pixel,
// the close-up takes over: the spline within a radius of the view resampled to a third of a
// pixel (NearbyCurve), and the fixes within it, all relative to an anchor at the view. It is
// resampled when the view moves a quarter of the way to its edge or zooms by a factor of two,
// and it covers what the camera can see: the far plane stops at its edge.
#pragma once

#include <memory>

#include <glm/vec3.hpp>

#include "core/path/RunBoxIndex.h"

class vtkCamera;

namespace sharksim {
class QcTable;
class Simulation;
}  // namespace sharksim

namespace sharksim::render {

class PathLod;
class TrackScene;

// The indices a close-up queries: made with the scene's heavy half, on the loading thread.
struct CloseUpIndex {
  RunBoxIndex segments;  // the path's segment hulls
  RunBoxIndex fixes;     // every fix with a position, as drawn (lifted)
};
std::shared_ptr<const CloseUpIndex> makeCloseUpIndex(const Simulation& sim,
                                                     const QcTable& display_table);

struct CloseUpOptions {
  double tolerance_px = 0.33;  // chords and rounding allowed on screen
  // A close-up with more segments or fixes near the view than this is not made: such a track
  // is dense (metres between fixes) and its levels of detail are exact enough already.
  std::size_t max_items = 60000;
};

class CloseUp {
 public:
  // What the view can see, for one frame.
  struct View {
    glm::dvec3 eye{0.0}, focal{0.0};
    double metres_per_px = 0.0;    // at the focal point
    double tolerance_per_m = 0.0;  // of distance from the eye: a pixel's size there, perspective
    double radius_m = 0.0;         // around the focal point, everything that can be in view
  };
  // The view of `camera` in a viewport of that height and aspect; `max_depth_m` is how far the
  // mode draws beyond the focal point (infinite for no limit).
  static View viewOf(vtkCamera* camera, int height_px, double aspect, double max_depth_m);

  // Shows or hides the close-up for `view` (sim, table and index as the scene's build); true
  // while it is shown, and the far plane must then stop at `radius_m` from the focal point.
  bool update(const View& view, const Simulation& sim, const QcTable& table,
              const CloseUpIndex& index, double far_error_m, PathLod& path, TrackScene& fixes,
              const CloseUpOptions& options = {});
  void reset() {
    shown_ = false;
    refused_radius_m_ = 0.0;
  }
  bool shown() const { return shown_; }
  // What the shown close-up was made for.
  const glm::dvec3& centre() const { return centre_; }
  double radius_m() const { return radius_m_; }
  std::size_t rebuilds() const { return rebuilds_; }
  // The longest a rebuild took (sampling, geometry), milliseconds: it runs on the render thread.
  double longestRebuild_ms() const { return longest_rebuild_ms_; }

 private:
  bool shown_ = false;
  glm::dvec3 centre_{0.0};
  double radius_m_ = 0.0;
  double metres_per_px_ = 0.0;
  std::size_t rebuilds_ = 0;
  double longest_rebuild_ms_ = 0.0;
  glm::dvec3 refused_centre_{0.0};  // where a close-up was last refused as too dense
  double refused_radius_m_ = 0.0;
};

}  // namespace sharksim::render
