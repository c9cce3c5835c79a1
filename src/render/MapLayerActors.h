// Map layers drawn under a lon/lat track in its plane: the land (filled, with its coast), the
// user's own files as lines, filled areas and labelled points. Built once per track: the layers
// were clipped to the track's surroundings and projected before (core/map), so a frame costs a
// few static actors whatever the view.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <vtkSmartPointer.h>

#include "core/map/MapLayer.h"

class vtkProp;
class vtkTransform;
class vtkRenderer;

namespace sharksim::render {

class MapLayerActors {
 public:
  MapLayerActors() = default;
  ~MapLayerActors();
  MapLayerActors(const MapLayerActors&) = delete;
  MapLayerActors& operator=(const MapLayerActors&) = delete;

  // `land` may be empty (no features); user layers get colours in turn. `z_m` is the height of
  // the map plane (under the track), `font_scale` the overlays' scale for the point labels.
  void build(vtkRenderer* renderer, const PlaneLayer& land, const std::vector<PlaneLayer>& layers,
             double z_m, double font_scale);
  void clear();
  void setVisible(bool visible);
  // Moves the map plane: the scene keeps it just under the track by a fraction of what the view
  // shows, so it never hides the track and does not drift from it in perspective. Lines and
  // points lie at z_m, the user's areas `step_m` below and the land twice that, so lines drawn
  // over a fill (coasts, the graticule) never flicker into it.
  void setZ(double z_m, double step_m = 0.0);
  // Triangles of land drawn, and features of user layers drawn (for tests and the HUD).
  std::size_t landTriangles() const { return land_triangles_; }
  std::size_t userFeatures() const { return user_features_; }
  const std::vector<vtkSmartPointer<vtkProp>>& props() const { return props_; }

 private:
  vtkSmartPointer<vtkRenderer> renderer_;
  std::vector<vtkSmartPointer<vtkProp>> props_;
  std::vector<vtkSmartPointer<vtkTransform>> label_transforms_;
  std::vector<int> levels_;  // per prop: 0 lines and points, 1 user areas, 2 land
  double z_m_ = 0.0, step_m_ = 0.0;
  std::size_t land_triangles_ = 0;
  std::size_t user_features_ = 0;
};

// The colour of the n-th user layer (RGB 0..1): distinct from the track's and the land's.
std::array<double, 3> userLayerColour(std::size_t n);

}  // namespace sharksim::render
