#include "render/PlaybackScene.h"

#include <algorithm>
#include <cmath>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkLightKit.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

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
  if (p.renderer && p.shark) p.renderer->RemoveActor(p.shark->actor());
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
  // Key, fill and back lights: the shark's flanks, belly and fins read as round, not flat.
  p.lights = vtkSmartPointer<vtkLightKit>::New();
  p.lights->SetKeyLightIntensity(0.9);
  p.lights->AddLightsToRenderer(renderer);
  setTime(sim.startTime_s());
}

void PlaybackScene::setTime(double t_s, double /*wall_dt_s*/) {
  Parts& p = *parts_;
  if (!p.sim) return;
  p.frame = p.sim->frameAt(t_s);
  p.shark->update(p.frame);
  // Provisional chase camera until the camera rig lands.
  const double L = p.sim->options().body_length_m;
  const double h = p.frame.state.heading_deg * 3.14159265358979 / 180.0;
  const glm::dvec3 root = p.frame.state.root + glm::dvec3(0, 0, p.frame.display_lift_m);
  const glm::dvec3 dir(std::sin(h), std::cos(h), 0.0);
  const glm::dvec3 eye = root - 3.0 * L * dir + glm::dvec3(0, 0, 1.4 * L);
  const glm::dvec3 look = root + 0.8 * L * dir;
  vtkCamera* camera = p.renderer->GetActiveCamera();
  camera->SetPosition(eye.x, eye.y, eye.z);
  camera->SetFocalPoint(look.x, look.y, look.z);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(40);
  p.renderer->ResetCameraClippingRange();
  // Markers about 4 px across at the shark, never larger than the overview's.
  const int* size = p.renderer->GetSize();
  const double m_per_px = 2.0 * camera->GetDistance() *
                          std::tan(0.5 * camera->GetViewAngle() * 3.14159265358979 / 180.0) /
                          std::max(1, size[1]);
  const double base = p.track.metrics().marker_radius_m;
  p.track.setMarkerScale(std::min(1.0, 2.5 * m_per_px / std::max(base, 1e-9)));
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
