#include "render/FixGlyphs.h"

#include <vtkActor.h>
#include <vtkPointGaussianMapper.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkScalarsToColors.h>

namespace sharksim::render {
namespace {

// Fragment code run for every sprite pixel. offsetVCVSOutput is the offset from the centre in
// units of the radius. The depth nudge puts glyphs in front of the path's lines, which pass
// through their centres and would otherwise cover half of each glyph.
constexpr const char* kDisc =
    "//VTK::Color::Impl\n"
    "float dist2 = dot(offsetVCVSOutput.xy, offsetVCVSOutput.xy);\n"
    "if (dist2 > 1.0) { discard; }\n"
    "if (dist2 > 0.55) { ambientColor = vec3(0.12, 0.12, 0.12); diffuseColor = vec3(0.0); }\n"
    "gl_FragDepth = gl_FragCoord.z - 0.002;\n";

// Time-coloured fixes along the path: outlined in a darker shade of their own colour, so a
// dense track reads as beads on a string rather than as black noise.
constexpr const char* kBead =
    "//VTK::Color::Impl\n"
    "float dist2 = dot(offsetVCVSOutput.xy, offsetVCVSOutput.xy);\n"
    "if (dist2 > 1.0) { discard; }\n"
    // fwidth: radii per pixel. Below about 4 pixels an outline would be all there is to see.
    "if (dist2 > 0.45 && fwidth(offsetVCVSOutput.x) < 0.25) {\n"
    "  ambientColor *= 0.55; diffuseColor *= 0.55;\n"
    "}\n"
    "gl_FragDepth = gl_FragCoord.z - 0.002;\n";

// Rings sit slightly behind the lines instead: where outliers cluster the path stays on top.
constexpr const char* kRing =
    "//VTK::Color::Impl\n"
    "float dist2 = dot(offsetVCVSOutput.xy, offsetVCVSOutput.xy);\n"
    "if (dist2 > 1.0 || dist2 < 0.45) { discard; }\n"
    "gl_FragDepth = gl_FragCoord.z + 0.0005;\n";

constexpr const char* kHalo =
    "//VTK::Color::Impl\n"
    "float dist2 = dot(offsetVCVSOutput.xy, offsetVCVSOutput.xy);\n"
    "if (dist2 > 1.0 || dist2 < 0.7) { discard; }\n"
    "ambientColor = vec3(0.0); diffuseColor = vec3(0.0);\n"
    "gl_FragDepth = gl_FragCoord.z - 0.003;\n";

}  // namespace

vtkSmartPointer<vtkActor> makeGlyphActor(vtkPolyData* points, GlyphShape shape, double radius_m,
                                         vtkScalarsToColors* colours) {
  auto mapper = vtkSmartPointer<vtkPointGaussianMapper>::New();
  mapper->SetInputData(points);
  mapper->SetScaleFactor(radius_m);
  mapper->EmissiveOff();
  mapper->SetTriangleScale(1.0f);  // the sprites draw nothing beyond one radius
  switch (shape) {
    case GlyphShape::Disc:
      mapper->SetSplatShaderCode(kDisc);
      break;
    case GlyphShape::Bead:
      mapper->SetSplatShaderCode(kBead);
      break;
    case GlyphShape::Ring:
      mapper->SetSplatShaderCode(kRing);
      break;
    case GlyphShape::Halo:
      mapper->SetSplatShaderCode(kHalo);
      break;
  }
  if (colours) {
    mapper->SetLookupTable(colours);
    mapper->UseLookupTableScalarRangeOn();
    mapper->ScalarVisibilityOn();
  } else if (shape == GlyphShape::Halo) {
    mapper->ScalarVisibilityOff();
  } else {
    mapper->SetColorModeToDirectScalars();
    mapper->ScalarVisibilityOn();
  }
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  // Flat colours: a glyph reads the same from any side, and its colour is the legend's.
  actor->GetProperty()->SetAmbient(1.0);
  actor->GetProperty()->SetDiffuse(0.0);
  actor->GetProperty()->SetSpecular(0.0);
  return actor;
}

}  // namespace sharksim::render
