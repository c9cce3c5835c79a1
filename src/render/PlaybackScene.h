// The playback view (SPEC 4, 10): the QC scene's glyphs, gaps, grid and legend, the swum path
// coloured per frame, the skinned shark, and its read-outs, all stepped by one clock time. The
// desktop window, screenshots, videos and the frame benchmark draw this same scene.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "core/map/MapContext.h"
#include "core/sim/Simulation.h"
#include "core/track/QcTable.h"
#include "render/CameraRig.h"
#include "render/Hud.h"
#include "render/TrackColouring.h"

class vtkRenderer;

namespace sharksim::render {

class TrackScene;
class SharkActor;
class PathLod;
class CloseUp;
class MapLayerActors;
class StillLayer;
struct TrackScenePrep;
struct CloseUpIndex;

struct PlaybackOptions {
  std::string title;  // top-left; empty for none
  bool show_legend = true;
  bool show_hud = true;  // time stamp, speed, scale bar, north arrow
  // Plain fix glyphs are thinned to about this many (flagged fixes never are).
  std::size_t max_plain_glyphs = 20000;
  CameraMode camera = CameraMode::Follow;
  PathColouring colouring = PathColouring::Knots;
  // The animal at its true size in every view; else drawn enlarged where it would be shorter
  // than 32 px (the HUD says by how much), as a map draws a symbol.
  bool true_size = false;
  // Lon/lat tracks: the land and the user's layers under the track (core/map), built off the
  // render thread; none draws no map. The graticule needs nothing: it is drawn in the map and
  // whole-track views of every lon/lat track.
  std::shared_ptr<const MapContext> map;
  bool show_graticule = true;
};

// The heavy half of build (the track's geometry, the lifted table, the path's levels of
// detail): data objects only, no renderer and no text, so a loading thread can make it and the
// window only creates actors. Keep `sim` and `table` as they were when it was made.
struct PlaybackPrep {
  QcTable display_table;  // lifted copy when the data have no depth; else empty
  std::shared_ptr<const TrackScenePrep> track;
  std::unique_ptr<PathLod> path;
  std::shared_ptr<const CloseUpIndex> close_up;
};
std::shared_ptr<PlaybackPrep> preparePlaybackScene(const Simulation& sim, const QcTable& table,
                                                   const PlaybackOptions& options);

class PlaybackScene {
 public:
  PlaybackScene();
  ~PlaybackScene();
  PlaybackScene(const PlaybackScene&) = delete;
  PlaybackScene& operator=(const PlaybackScene&) = delete;

  // Fills `renderer`. `sim` and `table` must outlive the scene (or the next build/clear).
  // `prepared` (preparePlaybackScene with the same options) skips the heavy half.
  void build(Simulation& sim, const QcTable& table, vtkRenderer* renderer,
             const PlaybackOptions& options = {}, std::shared_ptr<PlaybackPrep> prepared = {});
  void clear();
  bool empty() const;

  // Poses the shark and updates everything that depends on the clock. `wall_dt_s` is the
  // real time since the last call, for camera smoothing; 0 is a seek: the camera jumps to its
  // target without smoothing or blending.
  void setTime(double t_s, double wall_dt_s = 0.0);
  // Clock seconds per wall second, for the tail beat drawn at the next setTime (capped on
  // screen when fast: core/sim/BeatDisplay.h). 1, real time, until set.
  void setPlaybackRate(double rate);
  const SimFrame& frame() const;

  // What the window's table and input reach, so front ends never need the parts below:
  // a halo around one fix (the QC table's selection), or none;
  void highlightFix(std::optional<std::size_t> fix_index);
  // the legend row under viewport pixel (x, y), origin bottom-left, for tool tips;
  std::optional<FlagFamily> legendFamilyAt(int x_px, int y_px) const;
  // orbit only: turn round the shark (positive azimuth clockwise from above) and tilt;
  void orbitBy(double dazimuth_deg, double delevation_deg);
  // follow, orbit and top: come `factor` times closer (> 1) or go away.
  void zoomBy(double factor);

  // The parts, for render's own tests.
  TrackScene& track();
  const SharkActor* shark() const;
  // The still part of the frame, kept and reused while the camera keeps still.
  StillLayer& stillLayer();
  // The camera modes (follow, orbit, top, overview, free) and their smooth transitions.
  CameraRig& cameraRig();
  void setCameraMode(CameraMode mode);
  CameraMode cameraMode() const;  // the one set last (zoomAt sets Free)
  // The free camera moved `factor` times closer to what is under viewport pixel (x, y) (origin
  // bottom-left) on the track's plane, which stays under the pointer. Switches to Free.
  void zoomAt(double x_px, double y_px, double factor);
  void setTrueSize(bool true_size);
  // Replaces the map under a lon/lat track (a layer added or removed) without rebuilding the
  // track; ignored for local-metre tracks.
  void setMap(std::shared_ptr<const MapContext> map);
  bool trueSize() const;
  // Where the animal's root was drawn in the last frame, viewport pixels from the bottom-left
  // (nullopt behind the camera), and how many times its size it was drawn.
  std::optional<std::array<double, 2>> animalOnScreen() const;
  double animalDisplayScale() const;
  // What the last frame's HUD showed, and the grid's spacing (0 without a grid).
  const Hud& hud() const;
  double gridSpacing_m() const;
  // The graticule's step in degrees as drawn in the last frame (0 when hidden), and the map's
  // actors (land and layers).
  double graticuleStep_deg() const;
  std::vector<std::string> graticuleLabels() const;
  const MapLayerActors& mapLayers() const;
  // Path (and plain glyph) colours; rebuilds the legend.
  void setColouring(PathColouring colouring);
  PathColouring colouring() const;
  const PathLod& pathLod() const;
  // The exact path and fixes near the view, shown when the view magnifies the levels of detail.
  const CloseUp& closeUp() const;

 private:
  // The track's glyphs, legend and title, the HUD and the position mark, at the overlay
  // scale of the renderer's size.
  void buildOverlays();
  void applyColouring();
  // What depends on the camera and the view's size, not on the clock.
  void updateView();
  void updateViewIfMoved();
  // The animal's display scale and the position mark, for the camera as it is.
  void placeAnimal();
  HudReadout hudReadout() const;

  struct Parts;
  std::unique_ptr<Parts> parts_;
};

// A copy of `table` with each fix raised by the simulation's display lift (data without depth,
// SPEC 10): used fixes by their knot's lift, excluded ones by the lift of the knot before them.
QcTable liftedForDisplay(const QcTable& table, const Simulation& sim);

}  // namespace sharksim::render
