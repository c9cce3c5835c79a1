#include "render/PlaybackScene.h"

#include <algorithm>
#include <cmath>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkLightKit.h>
#include <vtkNew.h>
#include <vtkPointGaussianMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include "render/FixMarkers.h"
#include "render/Hud.h"
#include "render/SharkActor.h"
#include "render/TrackScene.h"

namespace sharksim::render {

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

struct PlaybackScene::Parts {
  Simulation* sim = nullptr;
  const QcTable* table = nullptr;
  vtkRenderer* renderer = nullptr;
  PlaybackOptions options;
  QcTable display_table;  // lifted copy when the data have no depth
  TrackScene track;
  Hud hud;
  CameraRig rig;
  TrackBounds bounds{};
  // A ring around the shark when it is drawn too small to see (overview, map views).
  vtkSmartPointer<vtkPoints> locator_points;
  vtkSmartPointer<vtkActor> locator;
  std::unique_ptr<SharkActor> shark;
  vtkSmartPointer<vtkLightKit> lights;
  SimFrame frame;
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
  p.hud.clear();
  if (p.renderer && p.shark) p.renderer->RemoveActor(p.shark->actor());
  if (p.renderer && p.locator) p.renderer->RemoveActor(p.locator);
  p.locator = nullptr;
  if (p.renderer && p.lights) p.renderer->RemoveAllLights();
  p.shark.reset();
  p.lights = nullptr;
  p.sim = nullptr;
  p.table = nullptr;
  p.display_table = QcTable{};
}

void PlaybackScene::build(Simulation& sim, const QcTable& table, vtkRenderer* renderer,
                          const PlaybackOptions& options) {
  clear();
  Parts& p = *parts_;
  p.sim = &sim;
  p.table = &table;
  p.renderer = renderer;
  p.options = options;
  const QcTable* shown = &table;
  if (sim.liftsDisplay()) {
    p.display_table = liftedForDisplay(table, sim);
    shown = &p.display_table;
  }
  SceneOptions scene;
  scene.show_title = !options.title.empty();
  scene.show_legend = options.show_legend;
  scene.show_time_bar = false;
  scene.max_plain_markers = options.max_plain_markers;
  p.track.build(*shown, renderer, options.title, scene);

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
    const int legend_h = options.show_legend ? p.track.legendHeightPx() : 0;
    hud.north_y_px = legend_h > 0 ? -(legend_h + 16.0 + 40.0) : -44.0;
    p.hud.build(renderer, hud);
  }
  p.rig = CameraRig();
  p.rig.setMode(options.camera, renderer->GetActiveCamera());
  p.rig.finishTransition();  // the first view is the mode's own, not a blend from the fit
  setTime(sim.startTime_s());
}

void PlaybackScene::setTime(double t_s, double wall_dt_s) {
  Parts& p = *parts_;
  if (!p.sim) return;
  p.frame = p.sim->frameAt(t_s);
  p.shark->update(p.frame);
  const CameraTarget target{p.frame.state.root + glm::dvec3(0.0, 0.0, p.frame.display_lift_m),
                            p.frame.state.heading_deg, p.sim->options().body_length_m};
  if (!(wall_dt_s > 0.0)) {
    // A seek (or a still image): the camera takes its place at once instead of swinging there.
    p.rig.resetSmoothing();
    p.rig.finishTransition();
  }
  p.rig.update(p.renderer, target, p.bounds, wall_dt_s);
  vtkCamera* camera = p.renderer->GetActiveCamera();
  p.renderer->ResetCameraClippingRange();
  // Markers about 4 px across at the shark, never larger than the overview's.
  const int* size = p.renderer->GetSize();
  const double m_per_px = 2.0 * camera->GetDistance() *
                          std::tan(0.5 * camera->GetViewAngle() * 3.14159265358979 / 180.0) /
                          std::max(1, size[1]);
  const double base = p.track.metrics().marker_radius_m;
  p.track.setMarkerScale(std::min(1.0, 2.5 * m_per_px / std::max(base, 1e-9)));
  // The locator: 14 px across, shown while the shark is shorter than 40 px on screen.
  const double body_px = p.sim->options().body_length_m / std::max(m_per_px, 1e-12);
  p.locator->SetVisibility(body_px < 40.0);
  p.locator_points->SetPoint(0, target.root.x, target.root.y, target.root.z);
  p.locator_points->Modified();
  auto* locator_mapper = vtkPointGaussianMapper::SafeDownCast(p.locator->GetMapper());
  locator_mapper->SetScaleFactor(7.0 * m_per_px);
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
