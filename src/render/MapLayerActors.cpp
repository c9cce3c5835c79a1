#include "render/MapLayerActors.h"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkContourTriangulator.h>
#include <vtkLabeledDataMapper.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTextProperty.h>
#include <vtkTransform.h>

#include "render/Overlay2D.h"

namespace sharksim::render {
namespace {

using Rgb = std::array<double, 3>;

constexpr Rgb kLandFill{0.905, 0.885, 0.835};
constexpr Rgb kCoast{0.60, 0.57, 0.50};

// Plane vertices relative to an anchor, where the actor stands: a layer thousands of km from
// the origin keeps sub-metre vertices in the floats VTK draws.
struct AnchoredPolyData {
  double anchor[2] = {0.0, 0.0};
  bool anchored = false;
  vtkSmartPointer<vtkPoints> points = vtkSmartPointer<vtkPoints>::New();
  vtkIdType add(const PlanePoint& p) {
    if (!anchored) {
      anchor[0] = p.x_m;
      anchor[1] = p.y_m;
      anchored = true;
    }
    return points->InsertNextPoint(p.x_m - anchor[0], p.y_m - anchor[1], 0.0);
  }
};

vtkSmartPointer<vtkActor> makeActor(vtkPolyData* data, const double anchor[2], double z_m,
                                    const Rgb& colour) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  actor->GetProperty()->LightingOff();
  actor->PickableOff();
  actor->SetPosition(anchor[0], anchor[1], z_m);
  return actor;
}

// Each area's triangles (projectLayer's, from GEOS) and its rings as outlines. An area GEOS
// could not triangulate is filled from its rings by vtkContourTriangulator, which nests holes
// itself but can fan across a ring that touches itself.
std::size_t fillAreas(const std::vector<PlaneFeature>& features, AnchoredPolyData& geometry,
                      vtkCellArray* triangles, vtkCellArray* outlines) {
  std::size_t filled = 0;
  const double normal[3] = {0.0, 0.0, 1.0};
  for (const PlaneFeature& f : features) {
    if (f.kind != MapFeatureKind::Area) continue;
    auto contours = vtkSmartPointer<vtkPolyData>::New();
    auto edges = vtkSmartPointer<vtkCellArray>::New();
    contours->SetPoints(geometry.points);
    for (const auto& ring : f.parts) {
      if (ring.size() < 3) continue;
      const vtkIdType first = geometry.points->GetNumberOfPoints();
      for (const PlanePoint& p : ring) geometry.add(p);
      const auto n = static_cast<vtkIdType>(ring.size());
      if (outlines) {
        outlines->InsertNextCell(n + 1);
        for (vtkIdType k = 0; k < n; ++k) outlines->InsertCellPoint(first + k);
        outlines->InsertCellPoint(first);
      }
      for (vtkIdType k = 0; k < n; ++k) {
        const vtkIdType e[2] = {first + k, first + (k + 1) % n};
        edges->InsertNextCell(2, e);
      }
    }
    if (edges->GetNumberOfCells() == 0) continue;
    if (f.triangles.size() >= 3) {
      for (std::size_t k = 0; k + 2 < f.triangles.size(); k += 3) {
        const vtkIdType t[3] = {geometry.add(f.triangles[k]), geometry.add(f.triangles[k + 1]),
                                geometry.add(f.triangles[k + 2])};
        triangles->InsertNextCell(3, t);
      }
      filled += f.triangles.size() / 3;
      continue;
    }
    contours->SetLines(edges);
    const vtkIdType before = triangles->GetNumberOfCells();
    vtkContourTriangulator::TriangulateContours(contours, 0, edges->GetNumberOfCells(), triangles,
                                                normal);
    filled += static_cast<std::size_t>(triangles->GetNumberOfCells() - before);
  }
  return filled;
}

// Line features as polylines into `lines`; their vertices get blank labels when `names` is set.
void addLines(const std::vector<PlaneFeature>& features, AnchoredPolyData& geometry,
              vtkCellArray* lines) {
  for (const PlaneFeature& f : features) {
    if (f.kind != MapFeatureKind::Line || f.parts.empty() || f.parts[0].size() < 2) continue;
    lines->InsertNextCell(static_cast<vtkIdType>(f.parts[0].size()));
    for (const PlanePoint& p : f.parts[0]) lines->InsertCellPoint(geometry.add(p));
  }
}

}  // namespace

std::array<double, 3> userLayerColour(std::size_t n) {
  // Purple, teal, dark orange, olive, blue: none is the path's red, white-green or black, nor a
  // flag colour, and each reads on the pale land and the pale sea.
  static const Rgb palette[] = {{0.45, 0.20, 0.62},
                                {0.0, 0.50, 0.50},
                                {0.80, 0.40, 0.0},
                                {0.40, 0.45, 0.05},
                                {0.15, 0.30, 0.75}};
  return palette[n % (sizeof palette / sizeof palette[0])];
}

MapLayerActors::~MapLayerActors() {
  clear();
}

void MapLayerActors::clear() {
  if (renderer_) {
    for (auto& prop : props_) renderer_->RemoveViewProp(prop);
  }
  props_.clear();
  levels_.clear();
  label_transforms_.clear();
  renderer_ = nullptr;
  land_triangles_ = 0;
  user_features_ = 0;
}

void MapLayerActors::setZ(double z_m, double step_m) {
  if (z_m == z_m_ && step_m == step_m_) return;
  z_m_ = z_m;
  step_m_ = step_m;
  for (std::size_t k = 0; k < props_.size(); ++k) {
    if (auto* actor = vtkActor::SafeDownCast(props_[k])) {
      const double* at = actor->GetPosition();
      actor->SetPosition(at[0], at[1], z_m - levels_[k] * step_m);
    }
  }
  for (auto& transform : label_transforms_) {
    const double* at = transform->GetPosition();
    const double x = at[0], y = at[1];
    transform->Identity();
    transform->Translate(x, y, z_m);
  }
}

void MapLayerActors::setVisible(bool visible) {
  for (auto& prop : props_) prop->SetVisibility(visible);
}

void MapLayerActors::build(vtkRenderer* renderer, const PlaneLayer& land,
                           const std::vector<PlaneLayer>& layers, double z_m, double font_scale) {
  clear();
  renderer_ = renderer;
  z_m_ = z_m;
  auto add = [&](const vtkSmartPointer<vtkProp>& prop, int level = 0) {
    renderer->AddViewProp(prop);
    props_.push_back(prop);
    levels_.push_back(level);
  };

  if (!land.features.empty()) {
    AnchoredPolyData geometry;
    auto triangles = vtkSmartPointer<vtkCellArray>::New();
    auto coast = vtkSmartPointer<vtkCellArray>::New();
    land_triangles_ = fillAreas(land.features, geometry, triangles, nullptr);
    addLines(land.features, geometry, coast);
    auto fill = vtkSmartPointer<vtkPolyData>::New();
    fill->SetPoints(geometry.points);
    fill->SetPolys(triangles);
    auto fill_actor = makeActor(fill, geometry.anchor, z_m, kLandFill);
    // The fill lies a little below the lines drawn over it (coast, graticule): setZ.
    add(fill_actor, 2);
    auto lines = vtkSmartPointer<vtkPolyData>::New();
    lines->SetPoints(geometry.points);
    lines->SetLines(coast);
    auto coast_actor = makeActor(lines, geometry.anchor, z_m, kCoast);
    coast_actor->GetProperty()->SetLineWidth(static_cast<float>(std::max(1.0, font_scale)));
    add(coast_actor);
  }

  for (std::size_t n = 0; n < layers.size(); ++n) {
    const PlaneLayer& layer = layers[n];
    const Rgb colour = userLayerColour(n);
    AnchoredPolyData geometry;
    auto triangles = vtkSmartPointer<vtkCellArray>::New();
    auto lines = vtkSmartPointer<vtkCellArray>::New();
    auto vertices = vtkSmartPointer<vtkCellArray>::New();
    auto names = vtkSmartPointer<vtkStringArray>::New();
    names->SetName("label");
    fillAreas(layer.features, geometry, triangles, lines);
    addLines(layer.features, geometry, lines);
    // Only points carry labels: every other vertex gets a blank one.
    for (vtkIdType k = 0; k < geometry.points->GetNumberOfPoints(); ++k) names->InsertNextValue("");
    for (const PlaneFeature& f : layer.features) {
      ++user_features_;
      if (f.kind == MapFeatureKind::Point && !f.parts.empty() && !f.parts[0].empty()) {
        const vtkIdType id = geometry.add(f.parts[0][0]);
        vertices->InsertNextCell(1, &id);
        names->InsertNextValue("  " + f.label);  // beside the dot, not on it
      }
    }
    if (geometry.points->GetNumberOfPoints() == 0) continue;
    if (triangles->GetNumberOfCells() > 0) {
      auto fill = vtkSmartPointer<vtkPolyData>::New();
      fill->SetPoints(geometry.points);
      fill->SetPolys(triangles);
      auto actor = makeActor(fill, geometry.anchor, z_m, colour);
      actor->GetProperty()->SetOpacity(0.22);
      add(actor, 1);
    }
    if (lines->GetNumberOfCells() > 0) {
      auto data = vtkSmartPointer<vtkPolyData>::New();
      data->SetPoints(geometry.points);
      data->SetLines(lines);
      auto actor = makeActor(data, geometry.anchor, z_m, colour);
      actor->GetProperty()->SetLineWidth(static_cast<float>(1.5 * std::max(1.0, font_scale)));
      add(actor);
    }
    if (vertices->GetNumberOfCells() > 0) {
      auto data = vtkSmartPointer<vtkPolyData>::New();
      data->SetPoints(geometry.points);
      data->SetVerts(vertices);
      data->GetPointData()->AddArray(names);
      auto actor = makeActor(data, geometry.anchor, z_m, colour);
      actor->GetProperty()->SetPointSize(static_cast<float>(7.0 * font_scale));
      actor->GetProperty()->SetRenderPointsAsSpheres(true);
      add(actor);
      // Labels beside each point, drawn at its projected place every frame.
      auto label_mapper = vtkSmartPointer<vtkLabeledDataMapper>::New();
      label_mapper->SetInputData(data);
      label_mapper->SetLabelModeToLabelFieldData();
      label_mapper->SetFieldDataName("label");
      // The data are anchored: the labels' transform puts them where the actor stands.
      auto placed = vtkSmartPointer<vtkTransform>::New();
      placed->Translate(geometry.anchor[0], geometry.anchor[1], z_m);
      label_mapper->SetTransform(placed);
      label_transforms_.push_back(placed);
      vtkTextProperty* text = label_mapper->GetLabelTextProperty();
      text->SetFontSize(scaledFontPx(11, font_scale));
      text->SetColor(colour[0] * 0.7, colour[1] * 0.7, colour[2] * 0.7);
      text->SetBold(false);
      text->SetShadow(false);
      text->SetJustificationToLeft();
      text->SetVerticalJustificationToCentered();
      auto labels = vtkSmartPointer<vtkActor2D>::New();
      labels->SetMapper(label_mapper);
      add(labels);
    }
  }
}

}  // namespace sharksim::render
