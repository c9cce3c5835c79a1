// Camera modes of the playback view: chase the shark, orbit it, map it from above, show the
// whole track, or leave the camera to the user. Mode changes blend from the old view instead of
// cutting. The poses are pure math on glm (testable without VTK); `apply` writes one to a
// vtkCamera.
#pragma once

#include <array>
#include <optional>
#include <string>

#include <glm/vec3.hpp>

class vtkCamera;
class vtkRenderer;

namespace sharksim::render {

enum class CameraMode { Follow, Orbit, Top, Overview, Free };
// "follow", "orbit", "top", "overview", "free": the names of --view and of the settings file.
const char* cameraModeName(CameraMode mode);
// The mode of a name; Follow for anything else (callers validate names they take in).
CameraMode cameraModeFromName(const std::string& name);

struct CameraPose {
  glm::dvec3 position{0.0, -1.0, 0.0};
  glm::dvec3 focal{0.0};
  glm::dvec3 view_up{0.0, 0.0, 1.0};
  double view_angle_deg = 30.0;
  bool parallel = false;
  double parallel_scale = 1.0;  // half the view height in metres, for parallel projection
};

// What the camera follows, in world metres (x east, y north, z up), display lift included.
struct CameraTarget {
  glm::dvec3 root{0.0};
  double heading_deg = 0.0;  // compass: 0 north (+y), 90 east (+x)
  double body_length_m = 1.0;
};

// xmin, xmax, ymin, ymax, zmin, zmax, as VTK's bounds.
using TrackBounds = std::array<double, 6>;

// What the user steers; distances in body lengths so that one setting suits every shark.
struct CameraView {
  double orbit_azimuth_deg = 0.0;     // compass bearing the camera looks along
  double orbit_elevation_deg = 30.0;  // looking down from above the horizon
  double orbit_distance_bl = 8.0;
  double top_span_bl = 30.0;  // what the view's shorter side spans in the top view
  double follow_scale = 1.0;  // multiplies the chase distances
};

struct CameraRigSettings {
  double follow_back_bl = 4.0;   // behind the root, along the heading
  double follow_up_bl = 1.5;     // above the root
  double follow_ahead_bl = 1.0;  // the focal point, ahead of the root
  double heading_time_constant_s = 0.5;
  double transition_s = 0.6;
  double view_angle_deg = 30.0;
  bool top_parallel = false;             // a perspective top view keeps mode blends continuous
  double overview_elevation_deg = 60.0;  // looking north and down, as TrackScene::resetCamera
  double overview_fill = 0.9;            // of the view's half extents, for the pure fit
};

// Unit horizontal vector of a compass heading.
glm::dvec3 headingDirection(double heading_deg);

// Exponential smoothing of an angle the short way round: after one time constant 63.2% of a
// step is done, it never overshoots, and n steps of dt equal one step of n dt (frame-rate
// independent). Result in [0, 360).
double smoothHeading_deg(double current_deg, double target_deg, double dt_s, double tau_s);

// Smoothstep: 0 -> 0, 1 -> 1, zero slope at both ends, monotone.
double easeInOut(double s);

// Where `mode` puts the camera now; nullopt for Free, which has no target. `aspect` is the
// viewport's width / height. Overview is a centred fit of the 8 corners of `bounds` (the rig's
// `update` tightens it with fitCameraToBox).
std::optional<CameraPose> targetPose(CameraMode mode, const CameraTarget& shark,
                                     const CameraView& view, const TrackBounds& bounds,
                                     double aspect, const CameraRigSettings& settings = {});

// From `from` (s = 0) to `to` (s = 1): the focal point on a straight line, the eye's direction
// from it on a great circle and its distance geometrically, so the camera swings round the
// target instead of cutting through it. Perspective until the end unless both are parallel.
CameraPose blendPoses(const CameraPose& from, const CameraPose& to, double s);

CameraPose poseOf(vtkCamera* camera);
void apply(const CameraPose& pose, vtkCamera* camera);

// The camera moved `factor` times closer (> 1) to the point of the plane z = `plane_z_m` under
// viewport pixel (x, y) (origin bottom-left), which stays under the pointer: zooming on the
// pointer, as map tools do. Where the ray misses the plane (looking above the horizon) the
// point is at the focal distance instead.
CameraPose zoomTowards(const CameraPose& pose, double aspect, double x_ndc, double y_ndc,
                       double factor, double plane_z_m);

class CameraRig {
 public:
  explicit CameraRig(const CameraRigSettings& settings = {}) : settings_(settings) {}

  CameraMode mode() const { return mode_; }
  // `current` is what the camera shows now: the blend to the new mode starts there.
  void setMode(CameraMode mode, const CameraPose& current);
  void setMode(CameraMode mode, vtkCamera* current) { setMode(mode, poseOf(current)); }

  // Orbit only: turn round the shark (positive azimuth clockwise seen from above) and tilt.
  void orbitBy(double dazimuth_deg, double delevation_deg);
  // Follow, Orbit and Top: factor > 1 comes closer.
  void zoomBy(double factor);
  const CameraView& view() const { return view_; }
  void setView(const CameraView& view) { view_ = view; }

  // After a seek: take the new heading as it is instead of turning to it.
  void resetSmoothing() { has_heading_ = false; }
  double smoothedHeading_deg() const { return heading_deg_; }
  bool transitioning() const { return transitioning_; }
  // Ends a mode blend at once: the next pose is the mode's own (a screenshot, a seek).
  void finishTransition() { transitioning_ = false; }

  // Advances heading smoothing and the mode blend by `wall_dt_s` (wall-clock seconds, not
  // playback time: a paused or fast-forwarded clock must not change how the camera moves) and
  // returns the pose to show; nullopt in Free. `overview` replaces the pure overview fit.
  std::optional<CameraPose> advance(const CameraTarget& shark, const TrackBounds& bounds,
                                    double aspect, double wall_dt_s,
                                    const std::optional<CameraPose>& overview = std::nullopt);

  // The front ends' call per frame: advance with the renderer's aspect, the overview fitted by
  // fitCameraToBox, and apply to the active camera. Leaves the camera alone in Free.
  void update(vtkRenderer* renderer, const CameraTarget& shark, const TrackBounds& bounds,
              double wall_dt_s);

 private:
  CameraPose fittedOverview(vtkRenderer* renderer, const CameraTarget& shark,
                            const TrackBounds& bounds, double aspect);

  CameraRigSettings settings_;
  CameraView view_;
  CameraMode mode_ = CameraMode::Free;
  bool has_heading_ = false;
  double heading_deg_ = 0.0;
  bool transitioning_ = false;
  double transition_elapsed_s_ = 0.0;
  CameraPose from_;
  // The last overview fit and what it was fitted for.
  std::optional<CameraPose> overview_;
  TrackBounds overview_bounds_{};
  int overview_size_[2] = {0, 0};
};

}  // namespace sharksim::render
