#include "render/CameraRig.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include "core/util/Angles.h"
#include "render/CameraFit.h"

namespace sharksim::render {

const char* cameraModeName(CameraMode mode) {
  switch (mode) {
    case CameraMode::Orbit:
      return "orbit";
    case CameraMode::Top:
      return "top";
    case CameraMode::Overview:
      return "overview";
    case CameraMode::Free:
      return "free";
    case CameraMode::Follow:
      break;
  }
  return "follow";
}

CameraMode cameraModeFromName(const std::string& name) {
  for (CameraMode m : {CameraMode::Orbit, CameraMode::Top, CameraMode::Overview, CameraMode::Free})
    if (name == cameraModeName(m)) return m;
  return CameraMode::Follow;
}
namespace {

constexpr double kDegToRad = kPi / 180.0;
const glm::dvec3 kUp{0.0, 0.0, 1.0};
const glm::dvec3 kNorth{0.0, 1.0, 0.0};
// Room for the HUD's text at the top and its scale bar at the bottom.
constexpr ViewBox kOverviewBox{-0.9, 0.9, -0.8, 0.8};

double halfAngleTan(double view_angle_deg) {
  return std::tan(0.5 * view_angle_deg * kDegToRad);
}

// Great-circle interpolation of unit vectors; opposite vectors turn about any perpendicular.
glm::dvec3 slerpUnit(const glm::dvec3& a, const glm::dvec3& b, double s) {
  const double c = std::clamp(glm::dot(a, b), -1.0, 1.0);
  const double theta = std::acos(c);
  if (theta < 1e-9) return glm::normalize(a + s * (b - a));
  if (kPi - theta < 1e-6) {
    glm::dvec3 axis = glm::cross(a, std::abs(a.z) < 0.9 ? kUp : kNorth);
    axis = glm::normalize(axis);
    return std::cos(s * kPi) * a + std::sin(s * kPi) * glm::cross(axis, a);
  }
  return (std::sin((1.0 - s) * theta) * a + std::sin(s * theta) * b) / std::sin(theta);
}

// A parallel camera's distance to its focal point is arbitrary; this one shows the focal plane
// at the same scale in perspective, so a blend out of a parallel view starts without a jump.
CameraPose asPerspective(CameraPose pose) {
  if (!pose.parallel) return pose;
  const glm::dvec3 offset = pose.position - pose.focal;
  const double length = glm::length(offset);
  const glm::dvec3 back = length > 0.0 ? offset / length : -kUp;
  pose.position = pose.focal + back * (pose.parallel_scale / halfAngleTan(pose.view_angle_deg));
  pose.parallel = false;
  return pose;
}

CameraPose lookAt(const glm::dvec3& position, const glm::dvec3& focal, const glm::dvec3& up,
                  double view_angle_deg) {
  CameraPose pose;
  pose.position = position;
  pose.focal = focal;
  pose.view_up = up;
  pose.view_angle_deg = view_angle_deg;
  pose.parallel_scale = glm::length(position - focal) * halfAngleTan(view_angle_deg);
  return pose;
}

CameraPose overviewPose(const CameraTarget& shark, const TrackBounds& b, double aspect,
                        const CameraRigSettings& settings) {
  const double e = settings.overview_elevation_deg * kDegToRad;
  const glm::dvec3 forward{0.0, std::cos(e), -std::sin(e)};
  const glm::dvec3 up{0.0, std::sin(e), std::cos(e)};
  const glm::dvec3 right = glm::cross(forward, up);
  const glm::dvec3 centre{0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])};
  const double tan_y = settings.overview_fill * halfAngleTan(settings.view_angle_deg);
  const double tan_x = tan_y * aspect;
  // A corner at offset p from the centre, with the eye at centre - D forward, has depth
  // D + p.forward; it is inside when |p.right| <= depth tan_x and |p.up| <= depth tan_y.
  double distance = 10.0 * shark.body_length_m;  // a point-sized track still gets a view
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 p =
        glm::dvec3{b[corner & 1], b[2 + ((corner >> 1) & 1)], b[4 + ((corner >> 2) & 1)]} - centre;
    const double depth_offset = glm::dot(p, forward);
    distance = std::max(distance, std::abs(glm::dot(p, right)) / tan_x - depth_offset);
    distance = std::max(distance, std::abs(glm::dot(p, up)) / tan_y - depth_offset);
  }
  return lookAt(centre - forward * distance, centre, up, settings.view_angle_deg);
}

}  // namespace

glm::dvec3 headingDirection(double heading_deg) {
  const double h = heading_deg * kDegToRad;
  return {std::sin(h), std::cos(h), 0.0};
}

double smoothHeading_deg(double current_deg, double target_deg, double dt_s, double tau_s) {
  const double step = std::remainder(target_deg - current_deg, 360.0);  // -180..180
  const double done = tau_s > 0.0 ? 1.0 - std::exp(-std::max(dt_s, 0.0) / tau_s) : 1.0;
  const double h = std::fmod(current_deg + done * step, 360.0);
  return h < 0.0 ? h + 360.0 : h;
}

double easeInOut(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

std::optional<CameraPose> targetPose(CameraMode mode, const CameraTarget& shark,
                                     const CameraView& view, const TrackBounds& bounds,
                                     double aspect, const CameraRigSettings& settings) {
  const double L = shark.body_length_m;
  const double angle = settings.view_angle_deg;
  if (!(aspect > 0.0)) aspect = 1.0;
  switch (mode) {
    case CameraMode::Follow: {
      const glm::dvec3 ahead = headingDirection(shark.heading_deg);
      const double k = view.follow_scale * L;
      return lookAt(
          shark.root - ahead * (settings.follow_back_bl * k) + kUp * (settings.follow_up_bl * k),
          shark.root + ahead * (settings.follow_ahead_bl * L), kUp, angle);
    }
    case CameraMode::Orbit: {
      const double el = view.orbit_elevation_deg * kDegToRad;
      const glm::dvec3 look =
          headingDirection(view.orbit_azimuth_deg) * std::cos(el) - kUp * std::sin(el);
      return lookAt(shark.root - look * (view.orbit_distance_bl * L), shark.root, kUp, angle);
    }
    case CameraMode::Top: {
      // The shorter side spans top_span_bl: the height in a landscape view, else the width.
      const double half_height_m = 0.5 * view.top_span_bl * L * std::max(1.0, 1.0 / aspect);
      CameraPose pose = lookAt(shark.root + kUp * (half_height_m / halfAngleTan(angle)), shark.root,
                               kNorth, angle);
      pose.parallel = settings.top_parallel;
      return pose;
    }
    case CameraMode::Overview:
      return overviewPose(shark, bounds, aspect, settings);
    case CameraMode::Free:
      break;
  }
  return std::nullopt;
}

CameraPose blendPoses(const CameraPose& from_pose, const CameraPose& to_pose, double s) {
  s = std::clamp(s, 0.0, 1.0);
  if (s >= 1.0) return to_pose;
  const bool parallel = from_pose.parallel && to_pose.parallel;
  const CameraPose a = parallel ? from_pose : asPerspective(from_pose);
  const CameraPose b = parallel ? to_pose : asPerspective(to_pose);
  CameraPose out;
  out.focal = a.focal + s * (b.focal - a.focal);
  const glm::dvec3 offset_a = a.position - a.focal, offset_b = b.position - b.focal;
  const double da = glm::length(offset_a), db = glm::length(offset_b);
  const double d = da > 0.0 && db > 0.0 ? da * std::pow(db / da, s) : da + s * (db - da);
  const glm::dvec3 dir_a = da > 0.0 ? offset_a / da : -kUp, dir_b = db > 0.0 ? offset_b / db : -kUp;
  out.position = out.focal + slerpUnit(dir_a, dir_b, s) * d;
  out.view_up = slerpUnit(glm::normalize(a.view_up), glm::normalize(b.view_up), s);
  out.view_angle_deg = a.view_angle_deg + s * (b.view_angle_deg - a.view_angle_deg);
  out.parallel = parallel;
  out.parallel_scale = parallel
                           ? a.parallel_scale * std::pow(b.parallel_scale / a.parallel_scale, s)
                           : d * halfAngleTan(out.view_angle_deg);
  return out;
}

CameraPose poseOf(vtkCamera* camera) {
  CameraPose pose;
  double v[3];
  camera->GetPosition(v);
  pose.position = {v[0], v[1], v[2]};
  camera->GetFocalPoint(v);
  pose.focal = {v[0], v[1], v[2]};
  camera->GetViewUp(v);
  pose.view_up = {v[0], v[1], v[2]};
  pose.view_angle_deg = camera->GetViewAngle();
  pose.parallel = camera->GetParallelProjection() != 0;
  pose.parallel_scale = camera->GetParallelScale();
  return pose;
}

void apply(const CameraPose& pose, vtkCamera* camera) {
  camera->SetFocalPoint(pose.focal.x, pose.focal.y, pose.focal.z);
  camera->SetPosition(pose.position.x, pose.position.y, pose.position.z);
  camera->SetViewUp(pose.view_up.x, pose.view_up.y, pose.view_up.z);
  camera->OrthogonalizeViewUp();
  camera->SetViewAngle(pose.view_angle_deg);
  camera->SetParallelProjection(pose.parallel);
  camera->SetParallelScale(pose.parallel_scale);
}

CameraPose zoomTowards(const CameraPose& pose, double aspect, double x_ndc, double y_ndc,
                       double factor, double plane_z_m) {
  if (!(factor > 0.0) || !std::isfinite(factor)) return pose;
  const glm::dvec3 offset = pose.focal - pose.position;
  const double distance = glm::length(offset);
  if (!(distance > 0.0)) return pose;
  const glm::dvec3 forward = offset / distance;
  const glm::dvec3 right = glm::normalize(glm::cross(forward, pose.view_up));
  const glm::dvec3 up = glm::cross(right, forward);
  CameraPose out = pose;
  if (pose.parallel) {
    // The point under the pointer on the focal plane stays; the view's height shrinks.
    const glm::dvec3 at = pose.focal + right * (x_ndc * pose.parallel_scale * aspect) +
                          up * (y_ndc * pose.parallel_scale);
    const glm::dvec3 shift = (at - pose.focal) * (1.0 - 1.0 / factor);
    out.focal += shift;
    out.position += shift;
    out.parallel_scale = pose.parallel_scale / factor;
    return out;
  }
  const double t = halfAngleTan(pose.view_angle_deg);
  const glm::dvec3 ray = glm::normalize(forward + right * (x_ndc * t * aspect) + up * (y_ndc * t));
  glm::dvec3 at = pose.position + ray * (distance / std::max(glm::dot(ray, forward), 1e-6));
  if (std::abs(ray.z) > 1e-9) {
    const double along = (plane_z_m - pose.position.z) / ray.z;
    if (along > 0.0) at = pose.position + ray * along;
  }
  // Every point moves towards `at` by the same factor: `at` stays where it is on screen.
  out.position = at + (pose.position - at) / factor;
  out.focal = at + (pose.focal - at) / factor;
  out.parallel_scale = pose.parallel_scale / factor;
  return out;
}

void CameraRig::setMode(CameraMode mode, const CameraPose& current) {
  if (mode == mode_) return;
  mode_ = mode;
  transitioning_ = mode != CameraMode::Free && settings_.transition_s > 0.0;
  transition_elapsed_s_ = 0.0;
  from_ = current;
}

void CameraRig::orbitBy(double dazimuth_deg, double delevation_deg) {
  view_.orbit_azimuth_deg = std::fmod(view_.orbit_azimuth_deg + dazimuth_deg, 360.0);
  // Short of the poles, where the view-up (world z) would lie along the view direction.
  view_.orbit_elevation_deg = std::clamp(view_.orbit_elevation_deg + delevation_deg, -85.0, 85.0);
}

void CameraRig::zoomBy(double factor) {
  if (!(factor > 0.0) || !std::isfinite(factor)) return;
  switch (mode_) {
    case CameraMode::Follow:
      view_.follow_scale /= factor;
      break;
    case CameraMode::Orbit:
      view_.orbit_distance_bl /= factor;
      break;
    case CameraMode::Top:
      view_.top_span_bl /= factor;
      break;
    case CameraMode::Overview:
    case CameraMode::Free:
      break;
  }
}

std::optional<CameraPose> CameraRig::advance(const CameraTarget& shark, const TrackBounds& bounds,
                                             double aspect, double wall_dt_s,
                                             const std::optional<CameraPose>& overview) {
  const double dt_s = std::isfinite(wall_dt_s) ? std::max(wall_dt_s, 0.0) : 0.0;
  if (!has_heading_) {
    heading_deg_ = smoothHeading_deg(shark.heading_deg, shark.heading_deg, 0.0, 1.0);
    has_heading_ = true;
  } else {
    heading_deg_ =
        smoothHeading_deg(heading_deg_, shark.heading_deg, dt_s, settings_.heading_time_constant_s);
  }
  CameraTarget smoothed = shark;
  smoothed.heading_deg = heading_deg_;
  std::optional<CameraPose> target =
      mode_ == CameraMode::Overview && overview
          ? overview
          : targetPose(mode_, smoothed, view_, bounds, aspect, settings_);
  if (!target) return std::nullopt;
  if (!transitioning_) return target;
  transition_elapsed_s_ += dt_s;
  const double s = transition_elapsed_s_ / settings_.transition_s;
  if (s >= 1.0) transitioning_ = false;
  return blendPoses(from_, *target, easeInOut(s));
}

CameraPose CameraRig::fittedOverview(vtkRenderer* renderer, const CameraTarget& shark,
                                     const TrackBounds& bounds, double aspect) {
  const int* size = renderer->GetSize();
  if (overview_ && bounds == overview_bounds_ && size[0] == overview_size_[0] &&
      size[1] == overview_size_[1]) {
    return *overview_;
  }
  // fitCameraToBox works on the renderer's camera: fit there and put the camera back.
  vtkCamera* camera = renderer->GetActiveCamera();
  vtkNew<vtkCamera> saved;
  saved->DeepCopy(camera);
  apply(*targetPose(CameraMode::Overview, shark, view_, bounds, aspect, settings_), camera);
  fitCameraToBox(renderer, bounds.data(), kOverviewBox);
  overview_ = poseOf(camera);
  camera->DeepCopy(saved);
  overview_bounds_ = bounds;
  overview_size_[0] = size[0];
  overview_size_[1] = size[1];
  return *overview_;
}

void CameraRig::update(vtkRenderer* renderer, const CameraTarget& shark, const TrackBounds& bounds,
                       double wall_dt_s) {
  const int* size = renderer->GetSize();
  const double aspect = size[0] > 0 && size[1] > 0 ? double(size[0]) / size[1] : 1.0;
  std::optional<CameraPose> overview;
  if (mode_ == CameraMode::Overview) overview = fittedOverview(renderer, shark, bounds, aspect);
  const std::optional<CameraPose> pose = advance(shark, bounds, aspect, wall_dt_s, overview);
  if (!pose) return;
  apply(*pose, renderer->GetActiveCamera());
  renderer->ResetCameraClippingRange();
}

}  // namespace sharksim::render
