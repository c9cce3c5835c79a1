#include "render/Graticule.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkLabeledDataMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTextProperty.h>

#include "core/util/Angles.h"
#include "render/Overlay2D.h"

namespace sharksim::render {
namespace {

constexpr double kMetresPerDegree = 111195.0;  // of latitude, near enough to pick a step
// Round steps, coarsest first: degrees, then minutes, then seconds of arc.
constexpr std::array<double, 19> kSteps_deg{
    30.0,         20.0,         10.0,         5.0,          2.0,         1.0,         0.5,
    20.0 / 60.0,  10.0 / 60.0,  5.0 / 60.0,   2.0 / 60.0,   1.0 / 60.0,  30.0 / 3600, 20.0 / 3600,
    10.0 / 3600., 5.0 / 3600.0, 2.0 / 3600.0, 1.0 / 3600.0, 0.5 / 3600.0};
constexpr long kMaxLines = 60;  // a side: beyond, the lines are a texture, not a scale

// The finest ladder step at least `step_deg` (the coarsest when none is).
double ladderAtLeast(double step_deg) {
  for (std::size_t k = kSteps_deg.size(); k-- > 0;) {
    if (kSteps_deg[k] >= step_deg * (1.0 - 1e-9)) return kSteps_deg[k];
  }
  return kSteps_deg.front();
}

std::string formatAngle(double value_deg, double step_deg, const char* positive,
                        const char* negative) {
  const double a = std::fabs(value_deg);
  // Whole seconds of arc, rounded: the label is the line's own value, not a float's.
  const long total_s = std::lround(a * 3600.0 * 2.0);  // half-seconds
  const long deg = total_s / 7200, min = (total_s / 120) % 60;
  const double sec = (total_s % 120) / 2.0;
  char buffer[64];
  if (step_deg >= 1.0 - 1e-9) {
    std::snprintf(buffer, sizeof buffer, "%ld°", deg);
  } else if (step_deg >= 1.0 / 60.0 - 1e-9) {
    std::snprintf(buffer, sizeof buffer, "%ld°%02ld'", deg, min);
  } else if (step_deg >= 1.0 / 3600.0 - 1e-9) {
    std::snprintf(buffer, sizeof buffer, "%ld°%02ld'%02.0f\"", deg, min, sec);
  } else {
    std::snprintf(buffer, sizeof buffer, "%ld°%02ld'%04.1f\"", deg, min, sec);
  }
  std::string text = buffer;
  if (total_s != 0) text += value_deg > 0.0 ? positive : negative;
  return text;
}

}  // namespace

double chooseGraticuleStep_deg(double metres_per_px, double spacing_px) {
  if (!(metres_per_px > 0.0) || !std::isfinite(metres_per_px)) return 0.0;
  // The round step nearest (by ratio) to spacing_px pixels, as the metric grid chooses.
  const double wanted = metres_per_px * spacing_px / kMetresPerDegree;
  const double above = ladderAtLeast(wanted);
  double below = above;
  for (std::size_t k = 0; k + 1 < kSteps_deg.size(); ++k) {
    if (kSteps_deg[k] == above) below = kSteps_deg[k + 1];
  }
  return wanted / below < above / wanted ? below : above;
}

std::string formatLatitude(double lat_deg, double step_deg) {
  return formatAngle(lat_deg, step_deg, "N", "S");
}

std::string formatLongitude(double lon_deg, double step_deg) {
  const double lon = std::remainder(lon_deg, 360.0);  // -180..180; 180 itself reads 180°
  if (std::fabs(std::fabs(lon) - 180.0) < 1e-9) return formatAngle(180.0, step_deg, "", "");
  return formatAngle(lon, step_deg, "E", "W");
}

std::string formatGraticuleStep(double step_deg) {
  char buffer[32];
  if (step_deg >= 1.0 - 1e-9) {
    std::snprintf(buffer, sizeof buffer, "%.0f°", step_deg);
  } else if (step_deg >= 1.0 / 60.0 - 1e-9) {
    std::snprintf(buffer, sizeof buffer, "%.0f'", step_deg * 60.0);
  } else {
    std::snprintf(buffer, sizeof buffer, "%g\"", std::round(step_deg * 36000.0) / 10.0);
  }
  return buffer;
}

GraticulePlan planGraticule(const GeoFrame& frame, double focal_x_m, double focal_y_m,
                            double metres_per_px, double reach_m, double z_m) {
  GraticulePlan plan;
  const double step = chooseGraticuleStep_deg(metres_per_px);
  if (!(step > 0.0) || !(reach_m > 0.0)) return plan;
  // The lon/lat the view's square covers, from an 11 x 11 lattice over it. The azimuthal
  // equidistant plane wraps round the globe beyond 20,000 km: the square stops short of that.
  const double reach = std::min(reach_m, 1.5e7);
  const LonLat focal = lonLatOf(frame, focal_x_m, focal_y_m);
  double lat_min = 90.0, lat_max = -90.0, lon_min = 1e9, lon_max = -1e9;
  for (int i = 0; i <= 10; ++i) {
    for (int j = 0; j <= 10; ++j) {
      const LonLat p =
          lonLatOf(frame, focal_x_m + reach * (i / 5.0 - 1.0), focal_y_m + reach * (j / 5.0 - 1.0));
      if (!std::isfinite(p.lat_deg) || !std::isfinite(p.lon_deg)) continue;
      // Longitudes unwrapped about the focal point's, so a view across 180 is one range.
      const double lon = focal.lon_deg + std::remainder(p.lon_deg - focal.lon_deg, 360.0);
      lat_min = std::min(lat_min, p.lat_deg);
      lat_max = std::max(lat_max, p.lat_deg);
      lon_min = std::min(lon_min, lon);
      lon_max = std::max(lon_max, lon);
    }
  }
  if (!(lat_min <= lat_max)) return plan;
  // A pole in view: every meridian meets there.
  for (const double pole : {90.0, -90.0}) {
    const PlanePoint q = planeOf(frame, focal.lon_deg, pole);
    if (std::fabs(q.x_m - focal_x_m) <= reach && std::fabs(q.y_m - focal_y_m) <= reach) {
      (pole > 0 ? lat_max : lat_min) = pole;
      lon_min = focal.lon_deg - 180.0;
      lon_max = focal.lon_deg + 180.0;
    }
  }
  plan.step_deg = step;
  // Meridians converge towards the poles.
  const double mid_lat = std::clamp(focal.lat_deg, -85.0, 85.0);
  // Spaced by the ground distance at the focal point's latitude (within a factor of 1.5, so
  // the tropics keep the parallels' step).
  plan.lon_step_deg =
      std::min(30.0, std::max(step, ladderAtLeast(step / std::cos(mid_lat * kPi / 180.0) / 1.5)));
  auto range = [](double lo, double hi, double s, long& a, long& b) {
    a = static_cast<long>(std::floor(lo / s));
    b = static_cast<long>(std::ceil(hi / s));
  };
  range(lat_min, lat_max, plan.step_deg, plan.lat0, plan.lat1);
  range(lon_min, lon_max, plan.lon_step_deg, plan.lon0, plan.lon1);
  while (plan.lat1 - plan.lat0 > kMaxLines && plan.step_deg < kSteps_deg.front()) {
    plan.step_deg = ladderAtLeast(plan.step_deg * 2.0);
    range(lat_min, lat_max, plan.step_deg, plan.lat0, plan.lat1);
  }
  while (plan.lon1 - plan.lon0 > kMaxLines && plan.lon_step_deg < kSteps_deg.front()) {
    plan.lon_step_deg = ladderAtLeast(plan.lon_step_deg * 2.0);
    range(lon_min, lon_max, plan.lon_step_deg, plan.lon0, plan.lon1);
  }
  // Parallels stop at the poles; a full circle of meridians draws 180 once.
  const long pole_k = static_cast<long>(std::floor(90.0 / plan.step_deg + 1e-9));
  plan.lat0 = std::max(plan.lat0, -pole_k);
  plan.lat1 = std::min(plan.lat1, pole_k);
  if ((plan.lon1 - plan.lon0) * plan.lon_step_deg >= 360.0) {
    plan.lon1 = plan.lon0 + static_cast<long>(std::lround(360.0 / plan.lon_step_deg)) - 1;
  }
  plan.z_m = z_m;
  return plan;
}

Graticule::~Graticule() {
  clear();
}

void Graticule::build(vtkRenderer* renderer, const GeoFrame& frame, double font_scale) {
  clear();
  renderer_ = renderer;
  frame_ = frame;
  font_scale_ = font_scale;
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(vtkSmartPointer<vtkPolyData>::New());
  actor_ = vtkSmartPointer<vtkActor>::New();
  actor_->SetMapper(mapper);
  actor_->GetProperty()->SetColor(0.58, 0.66, 0.76);
  actor_->GetProperty()->SetLineWidth(1.0);
  actor_->GetProperty()->LightingOff();
  actor_->PickableOff();
  actor_->SetVisibility(false);
  renderer->AddActor(actor_);
  OverlayFont font;
  font.size_px = scaledFontPx(11, font_scale_);
  for (Labels* labels : {&parallel_labels_, &meridian_labels_}) {
    labels->points = vtkSmartPointer<vtkPolyData>::New();
    auto mapper = vtkSmartPointer<vtkLabeledDataMapper>::New();
    mapper->SetInputData(labels->points);
    mapper->SetLabelModeToLabelFieldData();
    mapper->SetFieldDataName("label");
    mapper->CoordinateSystemDisplay();
    vtkTextProperty* text = mapper->GetLabelTextProperty();
    text->SetFontSize(font.size_px);
    text->SetColor(0.25, 0.33, 0.45);
    text->SetBold(false);
    text->SetItalic(false);
    text->SetShadow(false);
    text->SetBackgroundColor(245 / 255.0, 246 / 255.0, 248 / 255.0);  // as addTextPlate
    text->SetBackgroundOpacity(0.9);
    if (labels == &parallel_labels_) {
      text->SetJustificationToLeft();
      text->SetVerticalJustificationToCentered();
    } else {
      text->SetJustificationToCentered();
      text->SetVerticalJustificationToBottom();
    }
    labels->actor = vtkSmartPointer<vtkActor2D>::New();
    labels->actor->SetMapper(mapper);
    labels->actor->SetVisibility(false);
    renderer->AddViewProp(labels->actor);
  }
  plan_ = GraticulePlan{};
}

void Graticule::clear() {
  if (renderer_) {
    if (actor_) renderer_->RemoveActor(actor_);
    for (Labels* labels : {&parallel_labels_, &meridian_labels_}) {
      if (labels->actor) renderer_->RemoveViewProp(labels->actor);
    }
  }
  parallel_labels_ = meridian_labels_ = Labels{};
  lines_.clear();
  actor_ = nullptr;
  renderer_ = nullptr;
  plan_ = GraticulePlan{};
}

vtkActor* Graticule::actor() const {
  return actor_;
}

bool Graticule::visible() const {
  return actor_ && actor_->GetVisibility();
}

void Graticule::hide() {
  if (!actor_) return;
  actor_->SetVisibility(false);
  for (Labels* labels : {&parallel_labels_, &meridian_labels_}) labels->actor->SetVisibility(false);
}

std::vector<std::string> Graticule::labels() const {
  std::vector<std::string> shown;
  for (const Labels* labels : {&parallel_labels_, &meridian_labels_}) {
    if (!labels->actor || !labels->actor->GetVisibility()) continue;
    auto* names =
        vtkStringArray::SafeDownCast(labels->points->GetPointData()->GetAbstractArray("label"));
    for (vtkIdType k = 0; names && k < names->GetNumberOfValues(); ++k)
      shown.push_back(names->GetValue(k));
  }
  return shown;
}

void Graticule::show(const GraticulePlan& plan) {
  if (!actor_) return;
  if (!(plan == plan_)) {
    plan_ = plan;
    lines_.clear();
    if (plan.step_deg > 0.0) {
      const double lat_lo = plan.lat0 * plan.step_deg, lat_hi = plan.lat1 * plan.step_deg;
      const double lon_lo = plan.lon0 * plan.lon_step_deg, lon_hi = plan.lon1 * plan.lon_step_deg;
      // Vertices every quarter step: the projection curves the lines.
      auto trace = [&](bool meridian, double fixed_deg, double from, double to, double step) {
        Line line;
        line.meridian = meridian;
        line.label = meridian ? formatLongitude(fixed_deg, plan.lon_step_deg)
                              : formatLatitude(fixed_deg, plan.step_deg);
        const long n = std::clamp<long>(std::lround((to - from) / (step / 4.0)), 2, 400);
        for (long k = 0; k <= n; ++k) {
          const double v = from + (to - from) * k / n;
          const PlanePoint q =
              meridian ? planeOf(frame_, fixed_deg, v) : planeOf(frame_, v, fixed_deg);
          if (std::isfinite(q.x_m) && std::isfinite(q.y_m)) line.points.push_back({q.x_m, q.y_m});
        }
        if (line.points.size() >= 2) lines_.push_back(std::move(line));
      };
      for (long k = plan.lat0; k <= plan.lat1; ++k) {
        const double lat = k * plan.step_deg;
        if (std::fabs(std::fabs(lat) - 90.0) < 1e-9) continue;  // a pole is a point
        trace(false, lat, lon_lo, lon_hi, plan.lon_step_deg);
      }
      for (long k = plan.lon0; k <= plan.lon1; ++k) {
        trace(true, k * plan.lon_step_deg, lat_lo, lat_hi, plan.step_deg);
      }
    }
    // Vertices relative to the first one, where the actor stands: exact far from the origin.
    auto points = vtkSmartPointer<vtkPoints>::New();
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    const std::array<double, 2> anchor =
        lines_.empty() ? std::array<double, 2>{0.0, 0.0} : lines_.front().points.front();
    for (const Line& line : lines_) {
      cells->InsertNextCell(static_cast<vtkIdType>(line.points.size()));
      for (const auto& q : line.points) {
        cells->InsertCellPoint(points->InsertNextPoint(q[0] - anchor[0], q[1] - anchor[1], 0.0));
      }
    }
    auto data = vtkSmartPointer<vtkPolyData>::New();
    data->SetPoints(points);
    data->SetLines(cells);
    vtkPolyDataMapper::SafeDownCast(actor_->GetMapper())->SetInputData(data);
    actor_->SetPosition(anchor[0], anchor[1], plan.z_m);
  }
  actor_->SetVisibility(plan.step_deg > 0.0);
  placeLabels();
}

void Graticule::placeLabels() {
  const int* size = renderer_->GetSize();
  const double w = size[0], h = size[1];
  auto points = [] {
    auto p = vtkSmartPointer<vtkPolyData>::New();
    p->SetPoints(vtkSmartPointer<vtkPoints>::New());
    auto names = vtkSmartPointer<vtkStringArray>::New();
    names->SetName("label");
    p->GetPointData()->AddArray(names);
    return p;
  };
  vtkSmartPointer<vtkPolyData> parallels = points(), meridians = points();
  auto add = [](vtkPolyData* set, double x, double y, const std::string& label) {
    set->GetPoints()->InsertNextPoint(x, y, 0.0);
    vtkStringArray::SafeDownCast(set->GetPointData()->GetAbstractArray("label"))
        ->InsertNextValue(label);
  };
  if (actor_->GetVisibility() && w > 0.0 && h > 0.0) {
    vtkCamera* camera = renderer_->GetActiveCamera();
    double m[16];
    vtkMatrix4x4::DeepCopy(m, camera->GetCompositeProjectionTransformMatrix(w / h, -1.0, 1.0));
    auto toScreen = [&](const std::array<double, 2>& q, double& sx, double& sy) {
      const double v[4] = {q[0], q[1], plan_.z_m, 1.0};
      double c[4];
      for (int r = 0; r < 4; ++r)
        c[r] = m[4 * r] * v[0] + m[4 * r + 1] * v[1] + m[4 * r + 2] * v[2] + m[4 * r + 3];
      if (!(c[3] > 0.0)) return false;  // behind the camera
      sx = (c[0] / c[3] + 1.0) * 0.5 * w;
      sy = (c[1] / c[3] + 1.0) * 0.5 * h;
      return true;
    };
    // Parallels are labelled at the left edge, meridians at the bottom, each only where the
    // title, HUD, legend, scale bar and time bar leave the edge free.
    const double s = font_scale_;
    const double left_x = 6.0 * s, bottom_y = 6.0 * s;
    const double y_lo = 110.0 * s, y_hi = h - 110.0 * s;
    const double x_lo = 260.0 * s, x_hi = w - std::max(60.0 * s, bottom_right_reserved_px_);
    double last_x = -1e9, last_y = -1e9;
    for (const Line& line : lines_) {
      double ax = 0, ay = 0;
      bool have_previous = false;
      for (const auto& q : line.points) {
        double bx, by;
        if (!toScreen(q, bx, by)) {
          have_previous = false;
          continue;
        }
        if (have_previous) {
          // Where the line crosses the edge it is labelled at.
          const double a = line.meridian ? ay - bottom_y : ax - left_x;
          const double b = line.meridian ? by - bottom_y : bx - left_x;
          if ((a <= 0.0) != (b <= 0.0)) {
            const double f = a / (a - b);
            const double x = ax + f * (bx - ax), y = ay + f * (by - ay);
            if (line.meridian && x >= x_lo && x <= x_hi && std::fabs(x - last_x) > 60.0 * s) {
              add(meridians, x, bottom_y, line.label);
              last_x = x;
              break;
            }
            if (!line.meridian && y >= y_lo && y <= y_hi && std::fabs(y - last_y) > 18.0 * s) {
              add(parallels, left_x, y, line.label);
              last_y = y;
              break;
            }
          }
        }
        ax = bx;
        ay = by;
        have_previous = true;
      }
    }
  }
  // The same label sets (same texts, moved) keep their textures: only the points change.
  auto show = [](Labels& labels, vtkPolyData* placed) {
    labels.points->ShallowCopy(placed);
    labels.actor->SetVisibility(placed->GetNumberOfPoints() > 0);
  };
  show(parallel_labels_, parallels);
  show(meridian_labels_, meridians);
}

}  // namespace sharksim::render
