// The playback view's path (SPEC 10): the spline the shark swims, sampled between knots, cut at
// gaps, colour-mapped, and cheap enough to redraw every frame for a million fixes under llvmpipe.
//
// The path is split into chunks of contiguous knots, one actor each, so VTK's frustum culler
// skips what is off screen; each chunk has prebuilt levels of detail (every 1st, 4th, 16th,
// 64th, 256th sample, always keeping run ends and flagged knots) and `update` gives each chunk
// the coarsest level that still has `points_per_px` points per pixel of its projected extent.
// Under llvmpipe every actor costs about 0.05 ms a frame, so a group of chunks wholly in view is
// drawn instead by one actor of its own, at the level that covers its chunks' wishes together.
// Colours change every frame only in the Knots mode, and then only for the pieces within the
// horizon: the rest are drawn in a flat colour without any scalar mapping.
#pragma once

#include <glm/vec3.hpp>

#include <cstddef>
#include <memory>

#include <vtkSmartPointer.h>

#include "core/track/QcTable.h"
#include "render/TrackColouring.h"

class vtkRenderer;
class vtkScalarBarActor;

namespace sharksim {
class Simulation;
struct NearbyCurve;
}  // namespace sharksim

namespace sharksim::render {

struct PathLodOptions {
  std::size_t chunk_knots = 8192;
  std::size_t group_chunks = 16;  // chunks drawn as one actor when all are in view
  // Samples per segment: clamp(sample_budget / knots, 1, max_samples_per_segment), so a small
  // track shows its curves and a big one is drawn as chords.
  std::size_t sample_budget = 250000;
  std::size_t max_samples_per_segment = 8;
  double points_per_px = 2.0;
  double line_width_px = 2.0;
  double gap_line_width_px = 1.5;
  KnotsHorizon horizon;
};

class PathLod {
 public:
  PathLod();
  ~PathLod();
  PathLod(const PathLod&) = delete;
  PathLod& operator=(const PathLod&) = delete;

  // Replaces what an earlier build added with the path of `sim` (built from `table`).
  void build(const Simulation& sim, const QcTable& table, vtkRenderer* renderer,
             const PathLodOptions& options = {});
  // `renderer` may be null: the pieces are then built (on any thread: data objects only) and
  // shown later by attach() on the rendering thread.
  void attach(vtkRenderer* renderer);
  void clear();  // removes the actors from the renderer
  // Destroys the actors and mappers, keeping the samples: call on the rendering thread after
  // attach(nullptr) (which released their OpenGL resources), when only destruction is left;
  // the rest is data, which any thread may free.
  void dropActors();

  void setColouring(PathColouring colouring);
  // Line widths times `scale` (the overlay scale: a 4K screenshot's path is not a hairline).
  void setLineScale(double scale);
  // Knots mode: where the shark is (knot index + progress, Path::marker).
  void setCurrentMarker(double marker);
  // Levels of detail for the renderer's camera and size; call before each Render.
  void update(vtkRenderer* renderer);

  // Close views: draw these samples of the spline (the path, and its stretches across gaps)
  // instead of the levels of detail, until hideNear. `sim` and `table` are the build's; the
  // samples were taken within `radius_m` of `centre`.
  void showNear(const Simulation& sim, const QcTable& table, const NearbyCurve& path,
                const NearbyCurve& gaps, const glm::dvec3& centre, double radius_m);
  void hideNear();
  bool nearShown() const;
  // How far the levels' chords stand off the spline (95th percentile over segments), and the
  // float rounding of the farthest vertex from its piece's anchor: what a close view would
  // magnify. Metres.
  double chordError_m() const { return counts_.chord_error_m; }
  double floatError_m() const { return counts_.float_error_m; }

  std::size_t chunkCount() const { return counts_.chunks; }
  std::size_t samplesPerSegment() const { return counts_.samples_per_segment; }
  std::size_t fullPointCount() const { return counts_.full_points; }  // all chunks, full detail
  std::size_t gapPointCount() const;                                  // the spline across gaps
  // After update: points and actors (chunks and groups) drawn in the view.
  std::size_t drawnPointCount() const { return counts_.drawn_points; }
  std::size_t drawnActorCount() const { return counts_.drawn_actors; }
  // Pieces (chunks and groups) whose colours go through a lookup table: in Knots mode only
  // those within the horizon, which re-map every frame.
  std::size_t colourMappedPieceCount() const;
  // Levels kept per chunk, finest first, and the level `update` chose for a chunk.
  static constexpr int kLevelCount = 5;
  int chunkLevel(std::size_t chunk) const;
  std::size_t chunkPointCount(std::size_t chunk, int level) const;
  // Whether knot `knot` is a point of chunk `chunk` at `level` (for tests of what survives).
  bool chunkLevelHasKnot(std::size_t chunk, int level, std::size_t knot) const;
  void bounds(double out[6]) const;

  double speedMax_m_s() const { return counts_.speed_max_m_s; }  // top of the Speed ramp
  vtkSmartPointer<vtkScalarBarActor> makeSpeedBar() const;

 private:
  struct Counts {
    std::size_t chunks = 0, samples_per_segment = 1, full_points = 0;
    std::size_t drawn_points = 0, drawn_actors = 0;
    double speed_max_m_s = 1.0;
    double chord_error_m = 0.0, float_error_m = 0.0;
  };
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Counts counts_;
};

}  // namespace sharksim::render
