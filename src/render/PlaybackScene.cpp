#include "render/PlaybackScene.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include <vtkActor.h>
#include <vtkBoundingBox.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkLightKit.h>
#include <vtkMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProp.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>

#include "core/util/Angles.h"
#include "core/util/BackgroundRelease.h"
#include "render/CloseUp.h"
#include "render/FixGlyphs.h"
#include "render/Graticule.h"
#include "render/Hud.h"
#include "render/MapLayerActors.h"
#include "render/Overlay2D.h"
#include "render/PathLod.h"
#include "render/PositionMark.h"
#include "render/SharkActor.h"
#include "render/StillLayer.h"
#include "render/TrackGeometry.h"
#include "render/TrackScene.h"
#include "render/ViewDefaults.h"
#include "render/ViewDepth.h"
#include "render/ViewGrid.h"

namespace sharksim::render {
namespace {

// How far the follow and orbit views draw, in body lengths.
constexpr double kFollowViewDepth_bl = 400.0;

}  // namespace

QcTable liftedForDisplay(const QcTable& table, const Simulation& sim) {
  QcTable lifted = table;
  if (!sim.liftsDisplay()) return lifted;
  double lift = 0.0;
  std::size_t knot = 0;
  for (std::size_t i = 0; i < lifted.size(); ++i) {
    if (lifted.used[i]) lift = sim.displayLiftAt_m(static_cast<double>(knot++));
    lifted.fixes[i].z_m += lift;
  }
  return lifted;
}

namespace {

// The union of the bounds of the renderer's 3D props, visible or not, except `skip`.
void stillPropBounds(vtkRenderer* renderer, vtkProp* skip, double out[6]) {
  vtkBoundingBox all;
  vtkPropCollection* props = renderer->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* prop = props->GetNextProp(it)) {
    const double* b = prop == skip ? nullptr : prop->GetBounds();
    if (b != nullptr && b[0] <= b[1]) all.AddBounds(b);  // not 2D, not empty
  }
  all.GetBounds(out);
}

}  // namespace

struct PlaybackScene::Parts {
  Simulation* sim = nullptr;
  const QcTable* table = nullptr;
  vtkRenderer* renderer = nullptr;
  PlaybackOptions options;
  BackgroundRelease release;           // frees an old prep, data only, on a worker
  std::shared_ptr<PlaybackPrep> prep;  // the heavy half: geometry, lifted table, path levels
  TrackScene track;
  PathLod* path = nullptr;  // in prep
  vtkSmartPointer<vtkScalarBarActor> speed_bar;
  Hud hud;
  CameraRig rig;
  TrackBounds bounds{};
  // Of every 3D prop but the shark, taken once at build: VTK's own clipping range asks each of
  // a million-fix track's hundreds of actors for its bounds at every frame (2 ms of 12).
  double still_bounds[6] = {1, -1, 1, -1, 1, -1};
  std::optional<CameraPose> overview;
  int overview_size[2] = {0, 0};
  // The current position, marked wherever the animal is drawn small (map, whole-track views).
  PositionMark mark;
  CameraTarget target;
  ViewGrid grid;
  Graticule graticule;  // lon/lat tracks, map and whole-track views
  MapLayerActors map;
  double map_z_m = 0.0;
  std::size_t excluded_outside = 0;                // of the whole-track view's frame
  std::optional<std::array<double, 2>> animal_px;  // where placeAnimal put the root
  double overlay_scale = 1.0;                      // of text and overlays, from the view's size
  bool compact = false;
  std::unique_ptr<SharkActor> shark;
  CloseUp close_up;
  vtkSmartPointer<vtkLightKit> lights;
  SimFrame frame;
  // Every render first brings the view-dependent parts up to date (clipping planes, glyph
  // sizes, levels of detail, scale bar), whoever moved the camera: the clock, the camera rig,
  // or VTK's own interactor in the free view.
  vtkSmartPointer<vtkCallbackCommand> before_render;
  unsigned long before_render_tag = 0;
  vtkMTimeType viewed_camera_mtime = 0;
  int viewed_size[2] = {0, 0};
  double playback_rate = 1.0;
  // The still part of the frame, kept while the camera keeps still (the whole-track view).
  StillLayer still;
};

PlaybackScene::PlaybackScene() : parts_(std::make_unique<Parts>()) {}
PlaybackScene::~PlaybackScene() {
  clear();
}

bool PlaybackScene::empty() const {
  return parts_->sim == nullptr;
}

void PlaybackScene::clear() {
  Parts& p = *parts_;
  p.still.attach(nullptr);
  p.track.clear();
  if (p.path) {
    p.path->attach(nullptr);
    p.path->dropActors();
  }
  p.path = nullptr;
  if (p.renderer && p.speed_bar) p.renderer->RemoveViewProp(p.speed_bar);
  p.speed_bar = nullptr;
  p.hud.clear();
  if (p.renderer && p.shark) p.renderer->RemoveActor(p.shark->actor());
  p.mark.clear();
  p.grid.clear();
  p.graticule.clear();
  p.map.clear();
  if (p.renderer && p.lights) p.renderer->RemoveAllLights();
  if (p.renderer && p.before_render_tag) p.renderer->RemoveObserver(p.before_render_tag);
  p.before_render_tag = 0;
  p.shark.reset();
  p.lights = nullptr;
  p.sim = nullptr;
  p.table = nullptr;
  p.overview.reset();
  p.close_up.reset();
  // What is left of the preparation is data, gigabytes of it for ten million fixes.
  p.release.release(std::move(p.prep));
}

namespace {

std::vector<LegendEntry> pathLegend(PathColouring colouring) {
  switch (colouring) {
    case PathColouring::Knots:
      return {{LegendGlyph::ThinLine, kPassedColour, "path swum", {}, false},
              {LegendGlyph::ThinLine, kNearColour, "next fixes (white, yellow, green)", {}, false},
              {LegendGlyph::ThinLine, kFarColour, "further ahead", {}, false},
              {LegendGlyph::Disc, {90, 90, 90}, "used fix", {}, false}};
    case PathColouring::Time:
      return {{LegendGlyph::TimeLine, {0, 0, 0}, "path swum, by time", {}, false},
              {LegendGlyph::TimeDisc, {0, 0, 0}, "used fix", {}, false}};
    case PathColouring::Speed:
      return {{LegendGlyph::ThinLine, {240, 130, 40}, "path, by speed (bar)", {}, false},
              {LegendGlyph::Disc, {90, 90, 90}, "used fix", {}, false}};
    case PathColouring::Qc:
      return {{LegendGlyph::ThinLine, kQcPathColour, "path swum", {}, false},
              {LegendGlyph::Disc, {90, 90, 90}, "used fix", {}, false}};
  }
  return {};
}

SceneOptions sceneOptions(const PlaybackOptions& options) {
  SceneOptions scene;
  scene.show_title = !options.title.empty();
  scene.show_legend = options.show_legend;
  scene.show_time_bar = options.colouring == PathColouring::Time;
  scene.show_path = false;  // PathLod draws the swum spline, across gaps too
  scene.show_gaps = false;
  scene.show_grid = false;  // ViewGrid plans one for each view
  scene.max_plain_glyphs = options.max_plain_glyphs;
  scene.path_legend = pathLegend(options.colouring);
  return scene;
}

}  // namespace

void PlaybackScene::buildOverlays() {
  Parts& p = *parts_;
  const int* size = p.renderer->GetSize();
  const bool sized = size[0] > 0 && size[1] > 0;
  p.overlay_scale = sized ? overlayScale(size[0], size[1]) : 1.0;
  p.compact = sized && compactOverlay(size[0], size[1]);
  const double s = p.overlay_scale;
  HudOptions hud;
  hud.scale = s;
  hud.text_top_px = p.options.title.empty() ? -10.0 : p.compact ? -34.0 : -58.0;
  if (p.options.colouring == PathColouring::Time) hud.scale_bar_y_px = 70.0;  // over the time bar
  SceneOptions scene = sceneOptions(p.options);
  scene.overlay_scale = s;
  if (p.options.map && p.table && p.table->coordinates == CoordinateKind::Geographic) {
    // Which colour is which of the user's layers (the land needs no key).
    const auto& layers = p.options.map->layers;
    for (std::size_t n = 0; n < layers.size(); ++n) {
      const auto c = userLayerColour(n);
      bool points_only = !layers[n].features.empty();
      for (const PlaneFeature& f : layers[n].features)
        points_only = points_only && f.kind == MapFeatureKind::Point;
      scene.map_legend.push_back({points_only ? LegendGlyph::Disc : LegendGlyph::ThinLine,
                                  {static_cast<unsigned char>(std::lround(c[0] * 255)),
                                   static_cast<unsigned char>(std::lround(c[1] * 255)),
                                   static_cast<unsigned char>(std::lround(c[2] * 255))},
                                  layers[n].name,
                                  {},
                                  false});
    }
  }
  scene.compact = p.compact;
  if (p.options.show_hud) {
    scene.reserved_top_px = hudTextBlockBottomPx(hud);
    scene.reserved_bottom_px = (hud.scale_bar_y_px + 50.0) * s;  // the bar, its label, notes
  }
  // The track's fit moves the camera; the view keeps its own.
  vtkNew<vtkCamera> camera;
  camera->DeepCopy(p.renderer->GetActiveCamera());
  p.track.build(p.sim->liftsDisplay() ? p.prep->display_table : *p.table, p.renderer,
                p.options.title, scene, p.prep->track);
  p.renderer->GetActiveCamera()->DeepCopy(camera);
  p.path->hideNear();  // the close-up's fixes went with the old glyphs: it starts again
  p.close_up.reset();
  p.overview.reset();
  if (p.options.show_hud) {
    const int legend_h = p.options.show_legend ? p.track.legendHeightPx() : 0;
    hud.north_y_px = legend_h > 0 ? -(legend_h / s + 16.0 + 40.0) : -44.0;
    p.hud.build(p.renderer, hud);
  }
  p.mark.build(p.renderer, s);
  p.path->setLineScale(s);
  applyColouring();
}

void PlaybackScene::applyColouring() {
  Parts& p = *parts_;
  p.path->setColouring(p.options.colouring);
  if (p.speed_bar) p.renderer->RemoveViewProp(p.speed_bar);
  p.speed_bar = nullptr;
  if (p.options.colouring == PathColouring::Speed) {
    p.speed_bar = p.path->makeSpeedBar();
    p.renderer->AddViewProp(p.speed_bar);
  }
  // Plain glyphs: by time in the time colouring (as the path), else a neutral grey so the
  // path's colours read on their own.
  p.track.setPlainGlyphStyle(p.options.colouring == PathColouring::Time, {0.35, 0.35, 0.38});
}

void PlaybackScene::setColouring(PathColouring colouring) {
  Parts& p = *parts_;
  if (!p.sim || colouring == p.options.colouring) return;
  p.options.colouring = colouring;
  buildOverlays();  // the legend explains the new colours
  setTime(p.frame.t_s, 0.0);
}

PathColouring PlaybackScene::colouring() const {
  return parts_->options.colouring;
}

const PathLod& PlaybackScene::pathLod() const {
  return *parts_->path;
}

const CloseUp& PlaybackScene::closeUp() const {
  return parts_->close_up;
}

std::shared_ptr<PlaybackPrep> preparePlaybackScene(const Simulation& sim, const QcTable& table,
                                                   const PlaybackOptions& options) {
  auto prep = std::make_shared<PlaybackPrep>();
  if (sim.liftsDisplay()) prep->display_table = liftedForDisplay(table, sim);
  prep->track =
      prepareTrackScene(sim.liftsDisplay() ? prep->display_table : table, sceneOptions(options));
  prep->path = std::make_unique<PathLod>();
  prep->path->build(sim, table, nullptr);
  prep->close_up = makeCloseUpIndex(sim, sim.liftsDisplay() ? prep->display_table : table);
  return prep;
}

void PlaybackScene::build(Simulation& sim, const QcTable& table, vtkRenderer* renderer,
                          const PlaybackOptions& options, std::shared_ptr<PlaybackPrep> prepared) {
  clear();
  Parts& p = *parts_;
  p.sim = &sim;
  p.table = &table;
  p.renderer = renderer;
  p.options = options;
  p.prep = prepared ? std::move(prepared) : preparePlaybackScene(sim, table, options);
  p.path = p.prep->path.get();
  p.path->attach(renderer);
  p.still.attach(renderer);
  buildOverlays();
  p.shark = std::make_unique<SharkActor>(sim.mesh());
  renderer->AddActor(p.shark->actor());
  // Key, fill and back lights: the shark's flanks, belly and fins read as round, not flat.
  p.lights = vtkSmartPointer<vtkLightKit>::New();
  p.lights->SetKeyLightIntensity(0.9);
  p.lights->AddLightsToRenderer(renderer);

  std::copy(std::begin(p.track.metrics().bounds), std::end(p.track.metrics().bounds),
            p.bounds.begin());
  stillPropBounds(renderer, p.shark->actor(), p.still_bounds);
  p.grid.build(renderer);
  if (table.coordinates == CoordinateKind::Geographic) {
    // Under the track (updateView keeps the plane just below it); the clipping range must
    // reach the map's whole extent, not only the track's.
    p.map_z_m = p.track.metrics().bounds[4];
    if (options.show_graticule) p.graticule.build(renderer, table.geo_frame, p.overlay_scale);
  }
  setMap(options.map);
  p.rig = CameraRig();
  p.rig.setView(chooseViewDefaults(table, sim.options().body_length_m).view);
  p.rig.setMode(options.camera, renderer->GetActiveCamera());
  p.rig.finishTransition();  // the first view is the mode's own, not a blend from the fit
  p.before_render = vtkSmartPointer<vtkCallbackCommand>::New();
  p.before_render->SetClientData(this);
  p.before_render->SetCallback([](vtkObject*, unsigned long, void* scene, void*) {
    static_cast<PlaybackScene*>(scene)->updateViewIfMoved();
  });
  p.before_render_tag = renderer->AddObserver(vtkCommand::StartEvent, p.before_render);
  setTime(sim.startTime_s());
}

void PlaybackScene::setTime(double t_s, double wall_dt_s) {
  Parts& p = *parts_;
  if (!p.sim) return;
  p.frame = p.sim->frameAt(t_s, FrameDisplay{p.playback_rate});
  p.shark->update(p.frame);
  const CameraTarget target{p.frame.state.root + glm::dvec3(0.0, 0.0, p.frame.display_lift_m),
                            p.frame.state.grid_heading_deg, p.sim->options().body_length_m};
  if (!(wall_dt_s > 0.0)) {
    // A seek (or a still image): the camera takes its place at once instead of swinging there.
    p.rig.resetSmoothing();
    p.rig.finishTransition();
  }
  vtkCamera* camera = p.renderer->GetActiveCamera();
  const int* size = p.renderer->GetSize();
  const double aspect = size[0] > 0 && size[1] > 0 ? double(size[0]) / size[1] : 1.0;
  p.track.fitTitle(size[0]);  // clear of the legend in a narrow view
  std::optional<CameraPose> overview;
  if (p.rig.mode() == CameraMode::Overview) {
    // The static scene's fit, which keeps the track clear of the legend; refitted only when
    // the view changes size.
    if (!p.overview || p.overview_size[0] != size[0] || p.overview_size[1] != size[1]) {
      const CameraPose now = poseOf(camera);
      p.track.resetCamera();
      p.overview = poseOf(camera);
      // What the frame leaves out, said on screen instead of framed.
      double m[16];
      vtkMatrix4x4::DeepCopy(m, camera->GetCompositeProjectionTransformMatrix(aspect, -1.0, 1.0));
      p.excluded_outside = p.track.excludedOutside(m);
      apply(now, camera);
      p.overview_size[0] = size[0];
      p.overview_size[1] = size[1];
    }
    overview = p.overview;
  }
  if (const auto pose = p.rig.advance(target, p.bounds, aspect, wall_dt_s, overview))
    apply(*pose, camera);
  p.target = target;
  // The drawn path's markers count fractions of segment length, the time curve's fractions of
  // time: at the animal the two differ (by kilometres on Argos tracks), and the colours must
  // split where the animal is.
  p.path->setCurrentMarker(p.frame.state.path_marker);
  updateView();
  if (p.options.show_hud) p.hud.update(p.renderer, hudReadout());
}

void PlaybackScene::updateViewIfMoved() {
  Parts& p = *parts_;
  if (!p.sim) return;
  const int* size = p.renderer->GetSize();
  if (p.renderer->GetActiveCamera()->GetMTime() == p.viewed_camera_mtime &&
      size[0] == p.viewed_size[0] && size[1] == p.viewed_size[1]) {
    return;
  }
  updateView();
  if (p.options.show_hud) p.hud.update(p.renderer, hudReadout());
}

void PlaybackScene::updateView() {
  Parts& p = *parts_;
  vtkCamera* camera = p.renderer->GetActiveCamera();
  {
    // Text and overlays scale with the output: rebuilt when a resize changes their scale.
    const int* size = p.renderer->GetSize();
    if (size[0] > 0 && size[1] > 0 &&
        (overlayScale(size[0], size[1]) != p.overlay_scale ||
         compactOverlay(size[0], size[1]) != p.compact)) {
      buildOverlays();
    }
  }
  placeAnimal();
  double shark_bounds[6];
  p.shark->worldBounds(shark_bounds);
  TrackBounds still, animal;
  std::copy(std::begin(p.still_bounds), std::end(p.still_bounds), still.begin());
  std::copy(std::begin(shark_bounds), std::end(shark_bounds), animal.begin());
  DepthRangeOptions depth;
  if (p.rig.mode() == CameraMode::Follow || p.rig.mode() == CameraMode::Orbit) {
    // Close to the shark, the track beyond a few hundred body lengths is a few pixels of
    // line at the horizon; not drawing it keeps a dense million-fix track as cheap as a
    // small one (its chunks are culled) without changing what one sees near the animal.
    depth.max_far_m = kFollowViewDepth_bl * p.sim->options().body_length_m;
  }
  const int* size = p.renderer->GetSize();
  const double aspect = size[0] > 0 && size[1] > 0 ? double(size[0]) / size[1] : 1.0;
  const CloseUp::View view = CloseUp::viewOf(camera, size[1], aspect, depth.max_far_m);
  const double far_error_m =
      std::max(p.path->chordError_m() + p.path->floatError_m(), p.track.floatError_m());
  const QcTable& drawn = p.sim->liftsDisplay() ? p.prep->display_table : *p.table;
  if (p.close_up.update(view, *p.sim, drawn, *p.prep->close_up, far_error_m, *p.path, p.track)) {
    // Nothing is drawn beyond the close-up's edge: the far plane stops there.
    const double inside_m = p.close_up.radius_m() - glm::length(view.eye - p.close_up.centre());
    depth.max_far_m = std::min(depth.max_far_m, std::max(inside_m, 0.0));
  }
  const DepthRange range = chooseDepthRange(poseOf(camera), still, animal, depth);
  camera->SetClippingRange(range.near_m, range.far_m);
  // Glyphs about 4 px across at the shark, never larger than the overview's.
  const double m_per_px = metresPerPixel(camera, p.renderer->GetSize()[1]);
  const double base = p.track.metrics().glyph_radius_m;
  const double ui = p.overlay_scale;
  p.track.setGlyphScale(std::min(1.0, 2.5 * ui * m_per_px / std::max(base, 1e-9)));
  // Plain fixes are beads of at most 2.5 px, a third of their spacing on screen; where they
  // would crowd into a solid line (under 1 px) they are hidden and the path shows instead.
  const double spacing_px = p.table->summary.median_step_m / std::max(m_per_px, 1e-12);
  const double bead_px = std::min(2.5 * ui, spacing_px / 3.0);
  p.track.setPlainGlyphScale(bead_px >= 1.0 ? bead_px * m_per_px / std::max(base, 1e-9) : 0.0);
  p.path->update(p.renderer);
  const auto& b = p.track.metrics().bounds;
  const double reach_m = std::min(view.radius_m, range.far_m + glm::length(view.focal - view.eye));
  // Lon/lat tracks read as maps in the map, whole-track and free views (the free view is where
  // zooming the whole-track view goes): the graticule replaces the metric grid there; the
  // scale bar stays.
  const bool map_view = p.rig.mode() == CameraMode::Top || p.rig.mode() == CameraMode::Overview ||
                        p.rig.mode() == CameraMode::Free;
  {
    // The map plane a little under the lowest fix, by a fraction of a grid cell of this view:
    // never over the track, and too close to it to drift from it in perspective.
    const double span = std::max({b[1] - b[0], b[3] - b[2], 1e-3});
    const double cell_m = std::min(110.0 * m_per_px, span);
    p.map_z_m = b[4] - 0.01 * cell_m;
    p.map.setZ(p.map_z_m, 0.002 * cell_m);
  }
  if (p.graticule.actor() && map_view) {
    p.grid.show(ViewGridPlan{});
    // Meridian labels stay clear of the HUD's note at the bottom right ("27 excluded fixes
    // outside the frame"), measured in the note's own font.
    const std::string note = hudReadout().note;
    OverlayFont note_font;
    note_font.size_px = scaledFontPx(13, p.overlay_scale);
    note_font.italic = true;
    p.graticule.setBottomRightReserved(
        note.empty() ? 0.0 : textWidthPx(note, note_font) + 50.0 * p.overlay_scale);
    p.graticule.show(planGraticule(p.table->geo_frame, view.focal.x, view.focal.y, m_per_px,
                                   reach_m, p.map_z_m));
  } else {
    p.graticule.hide();
    p.grid.show(planViewGrid(view.focal.x, view.focal.y, m_per_px, reach_m,
                             {b[0], b[1], b[2], b[3], b[4], b[5]}));
  }
  p.viewed_camera_mtime = camera->GetMTime();
  p.viewed_size[0] = size[0];
  p.viewed_size[1] = size[1];
}

HudReadout PlaybackScene::hudReadout() const {
  const Parts& p = *parts_;
  HudReadout r = makeHudReadout(p.frame, *p.table, p.sim->options().body_length_m);
  r.glyph_factor = p.shark->displayScale();
  r.grid_spacing_m = p.grid.plan().spacing_m;
  if (p.graticule.visible()) {
    r.graticule = "graticule " + formatGraticuleStep(p.graticule.plan().step_deg);
  }
  if (p.rig.mode() == CameraMode::Overview && p.excluded_outside > 0) {
    r.note = std::to_string(p.excluded_outside) + " excluded fix" +
             (p.excluded_outside == 1 ? "" : "es") + " outside the frame";
  }
  return r;
}

void PlaybackScene::placeAnimal() {
  Parts& p = *parts_;
  vtkCamera* camera = p.renderer->GetActiveCamera();
  const int height_px = std::max(p.renderer->GetSize()[1], 1);
  const glm::dvec3 root = p.target.root;
  // The size of a pixel where the animal is: at its depth in perspective.
  const CameraPose pose = poseOf(camera);
  const glm::dvec3 forward = glm::normalize(pose.focal - pose.position);
  const double depth_m = glm::dot(root - pose.position, forward);
  const double px_m = pose.parallel
                          ? 2.0 * pose.parallel_scale / height_px
                          : 2.0 * std::max(depth_m, 1e-9) *
                                std::tan(radiansFromDegrees(0.5 * pose.view_angle_deg)) / height_px;
  const double body_px = p.target.body_length_m / px_m;
  const double factor = p.options.true_size ? 1.0 : glyphFactor(body_px, 32.0 * p.overlay_scale);
  p.shark->setDisplayScale(factor);
  // The mark, while the animal as drawn is shorter than this: larger, it marks itself.
  const auto toDisplay = [&](const glm::dvec3& w) {
    p.renderer->SetWorldPoint(w.x, w.y, w.z, 1.0);
    p.renderer->WorldToDisplay();
    double d[3];
    p.renderer->GetDisplayPoint(d);
    return glm::dvec2(d[0], d[1]);
  };
  p.animal_px.reset();
  if (depth_m > 0.0) {
    const glm::dvec2 on_screen = toDisplay(root);
    p.animal_px = std::array<double, 2>{on_screen.x, on_screen.y};
  }
  const double mark_below_px = 80.0 * p.overlay_scale;
  if (!(depth_m > 0.0) || body_px * factor >= mark_below_px) {
    p.mark.hide();
    return;
  }
  const glm::dvec2 at = toDisplay(root);
  const glm::dvec2 ahead =
      toDisplay(root + headingDirection(p.target.heading_deg) * p.target.body_length_m) - at;
  const double heading_deg = degreesFromRadians(std::atan2(-ahead.x, ahead.y));
  p.mark.show(at.x, at.y, heading_deg, body_px * factor);
}

void PlaybackScene::zoomAt(double x_px, double y_px, double factor) {
  Parts& p = *parts_;
  if (!p.sim) return;
  vtkCamera* camera = p.renderer->GetActiveCamera();
  p.rig.setMode(CameraMode::Free, camera);
  const int* size = p.renderer->GetSize();
  if (size[0] <= 0 || size[1] <= 0) return;
  const double x_ndc = 2.0 * x_px / size[0] - 1.0, y_ndc = 2.0 * y_px / size[1] - 1.0;
  const auto& b = p.track.metrics().bounds;
  apply(zoomTowards(poseOf(camera), double(size[0]) / size[1], x_ndc, y_ndc, factor,
                    0.5 * (b[4] + b[5])),
        camera);
}

void PlaybackScene::setTrueSize(bool true_size) {
  Parts& p = *parts_;
  p.options.true_size = true_size;
  if (p.sim) setTime(p.frame.t_s, 0.0);
}

bool PlaybackScene::trueSize() const {
  return parts_->options.true_size;
}

std::optional<std::array<double, 2>> PlaybackScene::animalOnScreen() const {
  return parts_->animal_px;
}

const Hud& PlaybackScene::hud() const {
  return parts_->hud;
}

void PlaybackScene::setMap(std::shared_ptr<const MapContext> map) {
  Parts& p = *parts_;
  if (!p.sim || p.table->coordinates != CoordinateKind::Geographic) return;
  p.options.map = std::move(map);
  p.map.clear();
  if (p.options.map) {
    p.map.build(p.renderer, p.options.map->land, p.options.map->layers, p.map_z_m, p.overlay_scale);
  }
  // The clipping range reaches the whole map, not only the track.
  stillPropBounds(p.renderer, p.shark->actor(), p.still_bounds);
  buildOverlays();            // the legend names the layers
  p.viewed_camera_mtime = 0;  // the next render re-plans the view
}

double PlaybackScene::graticuleStep_deg() const {
  return parts_->graticule.visible() ? parts_->graticule.plan().step_deg : 0.0;
}

std::vector<std::string> PlaybackScene::graticuleLabels() const {
  return parts_->graticule.labels();
}

const MapLayerActors& PlaybackScene::mapLayers() const {
  return parts_->map;
}

double PlaybackScene::gridSpacing_m() const {
  return parts_->grid.plan().spacing_m;
}

double PlaybackScene::animalDisplayScale() const {
  return parts_->shark ? parts_->shark->displayScale() : 1.0;
}

CameraRig& PlaybackScene::cameraRig() {
  return parts_->rig;
}

void PlaybackScene::setCameraMode(CameraMode mode) {
  Parts& p = *parts_;
  if (p.renderer)
    p.rig.setMode(mode, p.renderer->GetActiveCamera());
  else
    p.rig.setMode(mode, CameraPose{});
}

CameraMode PlaybackScene::cameraMode() const {
  return parts_->rig.mode();
}

void PlaybackScene::setPlaybackRate(double rate) {
  parts_->playback_rate = rate;
}

const SimFrame& PlaybackScene::frame() const {
  return parts_->frame;
}

void PlaybackScene::highlightFix(std::optional<std::size_t> fix_index) {
  if (!empty()) parts_->track.highlightFix(fix_index);
}

std::optional<FlagFamily> PlaybackScene::legendFamilyAt(int x_px, int y_px) const {
  return parts_->track.legendFamilyAt(x_px, y_px);
}

void PlaybackScene::orbitBy(double dazimuth_deg, double delevation_deg) {
  parts_->rig.orbitBy(dazimuth_deg, delevation_deg);
}

void PlaybackScene::zoomBy(double factor) {
  parts_->rig.zoomBy(factor);
}

StillLayer& PlaybackScene::stillLayer() {
  return parts_->still;
}

TrackScene& PlaybackScene::track() {
  return parts_->track;
}

const SharkActor* PlaybackScene::shark() const {
  return parts_->shark.get();
}

}  // namespace sharksim::render
