// Lines of latitude and longitude under a lon/lat track, in the track's own projection, and
// their labels ("60°N", "150°W") at the view's left and bottom edges: the map and whole-track
// views read as maps. The step is a round angle (10°, 5°, 1°, 30', 1', 10") about 110 px apart,
// re-planned when the camera moves, like the metric grid (ViewGrid) it replaces there.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <vtkSmartPointer.h>

#include "core/track/GeoReference.h"

class vtkActor;
class vtkActor2D;
class vtkPolyData;
class vtkRenderer;

namespace sharksim::render {

struct GraticulePlan {
  double step_deg = 0.0;      // 0: none
  double lon_step_deg = 0.0;  // meridians, wider apart near the poles
  long lat0 = 0, lat1 = 0;    // parallels at lat = k * step_deg, k in lat0..lat1
  long lon0 = 0, lon1 = 0;    // meridians at lon = k * lon_step_deg (unwrapped: may pass 180)
  double z_m = 0.0;
  bool operator==(const GraticulePlan& o) const {
    return step_deg == o.step_deg && lon_step_deg == o.lon_step_deg && lat0 == o.lat0 &&
           lat1 == o.lat1 && lon0 == o.lon0 && lon1 == o.lon1 && z_m == o.z_m;
  }
};

// The round step nearest to `spacing_px` pixels apart on the ground at `metres_per_px`, from
// 30° down to half a second of arc.
double chooseGraticuleStep_deg(double metres_per_px, double spacing_px = 110.0);

// The lines over the square of half-width `reach_m` around the plane point (x, y).
GraticulePlan planGraticule(const GeoFrame& frame, double focal_x_m, double focal_y_m,
                            double metres_per_px, double reach_m, double z_m);

// "60°N", "0°", "150°W", "12°30'S", "45°10'20\"E": a line's label at the plan's step.
std::string formatLatitude(double lat_deg, double step_deg);
std::string formatLongitude(double lon_deg, double step_deg);
// The step itself, as the HUD prints it: "10°", "30'", "20\"".
std::string formatGraticuleStep(double step_deg);

class Graticule {
 public:
  Graticule() = default;
  ~Graticule();
  Graticule(const Graticule&) = delete;
  Graticule& operator=(const Graticule&) = delete;

  void build(vtkRenderer* renderer, const GeoFrame& frame, double font_scale);
  void clear();
  // Rebuilds the lines when the plan changes, and places the labels for the camera as it is.
  void show(const GraticulePlan& plan);
  void hide();
  // Pixels at the bottom-right that the HUD's note uses: no meridian label goes there.
  void setBottomRightReserved(double width_px) { bottom_right_reserved_px_ = width_px; }
  const GraticulePlan& plan() const { return plan_; }
  bool visible() const;
  vtkActor* actor() const;
  // The labels drawn in the last show, for tests.
  std::vector<std::string> labels() const;

 private:
  void placeLabels();

  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkActor> actor_;
  // The labels of parallels (left edge) and meridians (bottom edge): one labelled point set
  // each, in display coordinates. Moving a text actor re-rasterises its text every frame;
  // these keep each label's texture and only move it.
  struct Labels {
    vtkSmartPointer<vtkPolyData> points;
    vtkSmartPointer<vtkActor2D> actor;
  };
  Labels parallel_labels_, meridian_labels_;
  GeoFrame frame_;
  double font_scale_ = 1.0;
  double bottom_right_reserved_px_ = 0.0;
  GraticulePlan plan_;
  // Each line as built, plane coordinates: where its label goes is where it leaves the view.
  struct Line {
    std::vector<std::array<double, 2>> points;
    std::string label;
    bool meridian = false;
  };
  std::vector<Line> lines_;
};

}  // namespace sharksim::render
