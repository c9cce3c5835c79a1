#include "render/PlaybackScene.h"

#include <algorithm>
#include <cmath>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkLightKit.h>
#include <vtkMapper.h>
#include <vtkNew.h>
#include <vtkPointGaussianMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProp.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>

#include "render/FixMarkers.h"
#include "render/Hud.h"
#include "render/PathLod.h"
#include "render/SharkActor.h"
#include "render/TrackGeometry.h"
#include "render/TrackScene.h"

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
  double all[6] = {VTK_DOUBLE_MAX, VTK_DOUBLE_MIN, VTK_DOUBLE_MAX,
                   VTK_DOUBLE_MIN, VTK_DOUBLE_MAX, VTK_DOUBLE_MIN};
  vtkPropCollection* props = renderer->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* prop = props->GetNextProp(it)) {
    const double* b = prop == skip ? nullptr : prop->GetBounds();
    if (b == nullptr || !(b[0] <= b[1])) continue;  // 2D, or empty
    for (int k = 0; k < 6; k += 2) {
      all[k] = std::min(all[k], b[k]);
      all[k + 1] = std::max(all[k + 1], b[k + 1]);
    }
  }
  std::copy(std::begin(all), std::end(all), out);
}

}  // namespace

struct PlaybackScene::Parts {
  Simulation* sim = nullptr;
  const QcTable* table = nullptr;
  vtkRenderer* renderer = nullptr;
  PlaybackOptions options;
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
  // A ring around the shark when it is drawn too small to see (overview, map views).
  vtkSmartPointer<vtkPoints> locator_points;
  vtkSmartPointer<vtkActor> locator;
  std::unique_ptr<SharkActor> shark;
  vtkSmartPointer<vtkLightKit> lights;
  SimFrame frame;
  double playback_rate = 1.0;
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
  p.track.clear();
  if (p.path) p.path->attach(nullptr);
  p.path = nullptr;
  if (p.renderer && p.speed_bar) p.renderer->RemoveViewProp(p.speed_bar);
  p.speed_bar = nullptr;
  p.hud.clear();
  if (p.renderer && p.shark) p.renderer->RemoveActor(p.shark->actor());
  if (p.renderer && p.locator) p.renderer->RemoveActor(p.locator);
  p.locator = nullptr;
  if (p.renderer && p.lights) p.renderer->RemoveAllLights();
  p.shark.reset();
  p.lights = nullptr;
  p.sim = nullptr;
  p.table = nullptr;
  p.overview.reset();
  p.prep.reset();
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
  scene.show_path = false;  // PathLod draws the swum spline
  scene.max_plain_markers = options.max_plain_markers;
  scene.path_legend = pathLegend(options.colouring);
  return scene;
}

}  // namespace

void PlaybackScene::buildTrack() {
  Parts& p = *parts_;
  const SceneOptions scene = sceneOptions(p.options);
  p.track.build(p.sim->liftsDisplay() ? p.prep->display_table : *p.table, p.renderer,
                p.options.title, scene, p.prep->track);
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
  // Plain markers: by time in the time colouring (as the path), else a neutral grey so the
  // path's colours read on their own.
  if (vtkActor* markers = p.track.plainMarkers()) {
    markers->GetMapper()->SetScalarVisibility(p.options.colouring == PathColouring::Time);
    markers->GetProperty()->SetColor(0.35, 0.35, 0.38);
  }
}

void PlaybackScene::setColouring(PathColouring colouring) {
  Parts& p = *parts_;
  if (!p.sim || colouring == p.options.colouring) return;
  p.options.colouring = colouring;
  vtkNew<vtkCamera> camera;
  camera->DeepCopy(p.renderer->GetActiveCamera());
  buildTrack();  // the legend explains the new colours
  p.overview.reset();
  p.renderer->GetActiveCamera()->DeepCopy(camera);
  applyColouring();
  setTime(p.frame.t_s, 0.0);
}

PathColouring PlaybackScene::colouring() const {
  return parts_->options.colouring;
}

const PathLod& PlaybackScene::pathLod() const {
  return *parts_->path;
}

std::shared_ptr<PlaybackPrep> preparePlaybackScene(const Simulation& sim, const QcTable& table,
                                                   const PlaybackOptions& options) {
  auto prep = std::make_shared<PlaybackPrep>();
  if (sim.liftsDisplay()) prep->display_table = liftedForDisplay(table, sim);
  prep->track =
      prepareTrackScene(sim.liftsDisplay() ? prep->display_table : table, sceneOptions(options));
  prep->path = std::make_unique<PathLod>();
  prep->path->build(sim, table, nullptr);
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
  buildTrack();
  p.path = p.prep->path.get();
  p.path->attach(renderer);
  applyColouring();
  p.shark = std::make_unique<SharkActor>(sim.mesh());
  renderer->AddActor(p.shark->actor());
  p.locator_points = vtkSmartPointer<vtkPoints>::New();
  p.locator_points->InsertNextPoint(0.0, 0.0, 0.0);
  vtkNew<vtkPolyData> locator_data;
  locator_data->SetPoints(p.locator_points);
  vtkNew<vtkCellArray> locator_cell;
  const vtkIdType id = 0;
  locator_cell->InsertNextCell(1, &id);
  locator_data->SetVerts(locator_cell);
  p.locator = makeMarkerActor(locator_data, MarkerShape::Halo, 1.0);
  renderer->AddActor(p.locator);
  // Key, fill and back lights: the shark's flanks, belly and fins read as round, not flat.
  p.lights = vtkSmartPointer<vtkLightKit>::New();
  p.lights->SetKeyLightIntensity(0.9);
  p.lights->AddLightsToRenderer(renderer);

  std::copy(std::begin(p.track.metrics().bounds), std::end(p.track.metrics().bounds),
            p.bounds.begin());
  if (options.show_hud) {
    HudOptions hud;
    hud.text_top_px = options.title.empty() ? -10.0 : -58.0;
    if (options.colouring == PathColouring::Time) hud.scale_bar_y_px = 70.0;  // over the time bar
    const int legend_h = options.show_legend ? p.track.legendHeightPx() : 0;
    hud.north_y_px = legend_h > 0 ? -(legend_h + 16.0 + 40.0) : -44.0;
    p.hud.build(renderer, hud);
  }
  stillPropBounds(renderer, p.shark->actor(), p.still_bounds);
  p.rig = CameraRig();
  p.rig.setMode(options.camera, renderer->GetActiveCamera());
  p.rig.finishTransition();  // the first view is the mode's own, not a blend from the fit
  setTime(sim.startTime_s());
}

void PlaybackScene::setTime(double t_s, double wall_dt_s) {
  Parts& p = *parts_;
  if (!p.sim) return;
  p.frame = p.sim->frameAt(t_s, FrameDisplay{p.playback_rate});
  p.shark->update(p.frame);
  const CameraTarget target{p.frame.state.root + glm::dvec3(0.0, 0.0, p.frame.display_lift_m),
                            p.frame.state.heading_deg, p.sim->options().body_length_m};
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
      apply(now, camera);
      p.overview_size[0] = size[0];
      p.overview_size[1] = size[1];
    }
    overview = p.overview;
  }
  if (const auto pose = p.rig.advance(target, p.bounds, aspect, wall_dt_s, overview))
    apply(*pose, camera);
  double bounds[6];
  p.shark->worldBounds(bounds);
  for (int k = 0; k < 6; k += 2) {
    bounds[k] = std::min(bounds[k], p.still_bounds[k]);
    bounds[k + 1] = std::max(bounds[k + 1], p.still_bounds[k + 1]);
  }
  p.renderer->ResetCameraClippingRange(bounds);
  if (p.rig.mode() == CameraMode::Follow || p.rig.mode() == CameraMode::Orbit) {
    // Close to the shark, the track beyond a few hundred body lengths is a few pixels of
    // line at the horizon; not drawing it keeps a dense million-fix track as cheap as a
    // small one (its chunks are culled) without changing what one sees near the animal.
    double range[2];
    camera->GetClippingRange(range);
    const double far_m = kFollowViewDepth_bl * p.sim->options().body_length_m;
    if (range[1] > far_m) camera->SetClippingRange(std::min(range[0], 0.5 * far_m), far_m);
  }
  // Markers about 4 px across at the shark, never larger than the overview's.
  const double m_per_px = metresPerPixel(camera, p.renderer->GetSize()[1]);
  const double base = p.track.metrics().marker_radius_m;
  p.track.setMarkerScale(std::min(1.0, 2.5 * m_per_px / std::max(base, 1e-9)));
  // Plain fixes are beads of at most 2.5 px, a third of their spacing on screen; where they
  // would crowd into a solid line (under 1 px) they are hidden and the path shows instead.
  const double spacing_px = p.table->summary.median_step_m / std::max(m_per_px, 1e-12);
  const double bead_px = std::min(2.5, spacing_px / 3.0);
  p.track.setPlainMarkerScale(bead_px >= 1.0 ? bead_px * m_per_px / std::max(base, 1e-9) : 0.0);
  // The locator: 14 px across, shown while the shark is shorter than 40 px on screen.
  const double body_px = p.sim->options().body_length_m / std::max(m_per_px, 1e-12);
  p.locator->SetVisibility(body_px < 40.0);
  p.locator_points->SetPoint(0, target.root.x, target.root.y, target.root.z);
  p.locator_points->Modified();
  auto* locator_mapper = vtkPointGaussianMapper::SafeDownCast(p.locator->GetMapper());
  locator_mapper->SetScaleFactor(7.0 * m_per_px);
  p.path->setCurrentMarker(p.frame.state.marker);
  p.path->update(p.renderer);
  if (p.options.show_hud)
    p.hud.update(p.renderer, makeHudReadout(p.frame, *p.table, p.sim->options().body_length_m));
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

void PlaybackScene::setPlaybackRate(double rate) {
  parts_->playback_rate = rate;
}

const SimFrame& PlaybackScene::frame() const {
  return parts_->frame;
}

TrackScene& PlaybackScene::track() {
  return parts_->track;
}

const SharkActor* PlaybackScene::shark() const {
  return parts_->shark.get();
}

}  // namespace sharksim::render
