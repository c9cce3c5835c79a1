#include "render/SharkActor.h"

#include <cmath>

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkShaderProperty.h>
#include <vtkUniforms.h>
#include <vtkUnsignedCharArray.h>

namespace sharksim::render {
namespace {

void fillInterleaved(vtkFloatArray* array, const BigVector<float>& x, const BigVector<float>& y,
                     const BigVector<float>& z) {
  const auto n = static_cast<vtkIdType>(x.size());
  array->SetNumberOfTuples(n);
  float* out = array->GetPointer(0);
  for (vtkIdType i = 0; i < n; ++i) {
    out[3 * i] = x[i];
    out[3 * i + 1] = y[i];
    out[3 * i + 2] = z[i];
  }
  array->Modified();
}

}  // namespace

SharkActor::SharkActor(const SharkMesh& mesh) : mesh_(mesh) {
  vtkNew<vtkFloatArray> positions;
  positions->SetNumberOfComponents(3);
  fillInterleaved(positions, mesh.x_m, mesh.y_m, mesh.z_m);
  vtkNew<vtkPoints> points;
  points->SetData(positions);

  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  fillInterleaved(normals, mesh.normal_x, mesh.normal_y, mesh.normal_z);

  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetName("colour");
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(static_cast<vtkIdType>(mesh.vertexCount()));
  std::copy(mesh.rgb.begin(), mesh.rgb.end(), colours->GetPointer(0));

  vtkNew<vtkCellArray> triangles;
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfTuples(static_cast<vtkIdType>(mesh.triangles.size()));
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    connectivity->SetValue(static_cast<vtkIdType>(i), mesh.triangles[i]);
  triangles->SetData(3, connectivity);

  data_ = vtkSmartPointer<vtkPolyData>::New();
  data_->SetPoints(points);
  data_->SetPolys(triangles);
  data_->GetPointData()->SetNormals(normals);
  data_->GetPointData()->SetScalars(colours);

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data_);
  mapper->SetColorModeToDirectScalars();
  mapper->ScalarVisibilityOn();
  actor_ = vtkSmartPointer<vtkActor>::New();
  actor_->SetMapper(mapper);
  // A skin with a soft sheen: diffuse light carries the form, a little specular shows the
  // curvature of the flanks without turning the shark into plastic.
  vtkProperty* property = actor_->GetProperty();
  property->SetInterpolationToPhong();
  property->SetAmbient(0.18);
  property->SetDiffuse(0.85);
  property->SetSpecular(0.25);
  property->SetSpecularPower(18.0);
  // A closed, consistently wound mesh (the generated shark; tested) never shows a back face:
  // culling them halves the triangles llvmpipe sets up on the CPU, about 3 ms of a 16 ms frame.
  if (mesh.closed) property->BackfaceCullingOn();
  model_to_world_ = vtkSmartPointer<vtkMatrix4x4>::New();
  actor_->SetUserMatrix(model_to_world_);
  // An enlarged animal is a map symbol, drawn over the track's lines and fix glyphs (which come
  // 0.002-0.003 of the depth range forward of their own depth: FixGlyphs), not hidden among
  // the seal's fixes in the overview. At true size it takes its place in depth like the rest.
  actor_->GetShaderProperty()->AddVertexShaderReplacement(
      "//VTK::PositionVC::Impl", true,
      "//VTK::PositionVC::Impl\ngl_Position.z += 2.0 * symbolDepthNudge * gl_Position.w;\n", false);
  actor_->GetShaderProperty()->GetVertexCustomUniforms()->SetUniformf("symbolDepthNudge", 0.0f);
}

SharkActor::~SharkActor() = default;

vtkActor* SharkActor::actor() const {
  return actor_;
}

vtkPolyData* SharkActor::polyData() const {
  return data_;
}

void SharkActor::update(const SimFrame& frame) {
  if (frame.skinned && frame.skinned->x_m.size() == mesh_.vertexCount()) {
    const SkinnedVertices& s = *frame.skinned;
    auto* positions = vtkFloatArray::SafeDownCast(data_->GetPoints()->GetData());
    fillInterleaved(positions, s.x_m, s.y_m, s.z_m);
    data_->GetPoints()->Modified();
    auto* normals = vtkFloatArray::SafeDownCast(data_->GetPointData()->GetNormals());
    fillInterleaved(normals, s.normal_x, s.normal_y, s.normal_z);
    data_->Modified();
  }
  placed_ = frame.model_to_world;
  root_ = frame.state.root + glm::dvec3(0.0, 0.0, frame.display_lift_m);
  place();
}

void SharkActor::setDisplayScale(double factor) {
  if (!(factor > 0.0) || !std::isfinite(factor) || factor == display_scale_) return;
  display_scale_ = factor;
  actor_->GetShaderProperty()->GetVertexCustomUniforms()->SetUniformf(
      "symbolDepthNudge", display_scale_ > 1.0 ? -0.004f : 0.0f);
  place();
}

void SharkActor::place() {
  glm::dmat4 m = placed_;
  if (display_scale_ != 1.0) {
    // Scale about the root: translate it to the origin, scale, and back.
    glm::dmat4 about_root(display_scale_);
    about_root[3] = glm::dvec4((1.0 - display_scale_) * root_, 1.0);
    m = about_root * placed_;
  }
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) model_to_world_->SetElement(r, c, m[c][r]);  // glm: column major
  actor_->Modified();
}

double glyphFactor(double body_px, double min_px) {
  if (!(body_px > 0.0) || !std::isfinite(body_px)) return 1.0;
  if (body_px >= min_px) return 1.0;
  const double need = min_px / body_px;
  double decade = std::pow(10.0, std::floor(std::log10(need)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * decade >= need * (1.0 - 1e-12)) return std::max(2.0, m * decade);
  }
  return 10.0 * decade;
}

void SharkActor::worldBounds(double bounds[6]) const {
  actor_->GetBounds(bounds);
}

}  // namespace sharksim::render
