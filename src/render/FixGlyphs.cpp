#include "render/FixGlyphs.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkMath.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLHelper.h>
#include <vtkOpenGLPolyDataMapper.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarsToColors.h>
#include <vtkShader.h>
#include <vtkShaderProgram.h>

#include <cmath>
#include <string>

namespace sharksim::render {
namespace {

// Fragment code run for every sprite pixel: spriteOffset is the offset from the centre in units
// of the radius (gl_PointCoord runs from 0 to 1 across the point).
#define SPRITE_OFFSET                                \
  "//VTK::Color::Impl\n"                             \
  "vec2 spriteOffset = gl_PointCoord * 2.0 - 1.0;\n" \
  "float dist2 = dot(spriteOffset, spriteOffset);\n"

constexpr const char* kDisc = SPRITE_OFFSET
    "if (dist2 > 1.0) { discard; }\n"
    "if (dist2 > 0.55) { ambientColor = vec3(0.12, 0.12, 0.12); diffuseColor = vec3(0.0); }\n";

// Time-coloured fixes along the path: outlined in a darker shade of their own colour, so a
// dense track reads as beads on a string rather than as black noise.
constexpr const char* kBead = SPRITE_OFFSET
    "if (dist2 > 1.0) { discard; }\n"
    // fwidth: radii per pixel. Below about 4 pixels an outline would be all there is to see.
    "if (dist2 > 0.45 && fwidth(spriteOffset.x) < 0.25) {\n"
    "  ambientColor *= 0.55; diffuseColor *= 0.55;\n"
    "}\n";

constexpr const char* kRing = SPRITE_OFFSET "if (dist2 > 1.0 || dist2 < 0.45) { discard; }\n";

constexpr const char* kHalo = SPRITE_OFFSET
    "if (dist2 > 1.0 || dist2 < 0.7) { discard; }\n"
    "ambientColor = vec3(0.0); diffuseColor = vec3(0.0);\n";

#undef SPRITE_OFFSET

// How far each glyph is drawn in front of its centre's depth, in the depth buffer's 0-1 range.
// The path's lines pass through the glyphs' centres and would otherwise cover half of each
// glyph; rings go slightly behind instead, so that where outliers cluster the path stays on
// top; the halo comes in front of the disc it surrounds. Each shape has its own depth, so
// where fixes share a place (duplicates) the flagged disc is in front of the plain bead
// whatever order the two are drawn in (the still layer changes that order). (Set in the
// vertex shader, not as gl_FragDepth, which would turn off the early depth test for every
// glyph pixel.)
double depthNudge(GlyphShape shape) {
  switch (shape) {
    case GlyphShape::Ring:
      return 0.0005;
    case GlyphShape::Bead:
      return -0.0015;
    case GlyphShape::Halo:
      return -0.003;
    case GlyphShape::Disc:
      return -0.002;
  }
  return -0.002;
}

constexpr unsigned kGlProgramPointSize = 0x8642;  // GL_PROGRAM_POINT_SIZE

// Each glyph is one GL_POINTS vertex whose size the vertex shader sets from its depth, so that
// it keeps its radius in metres. A vtkPointGaussianMapper sprite is a triangle, three vertices:
// llvmpipe shades, clips and bins vertices on the drawing thread, so the point is a third of
// that work (docs/performance.md, "Per-view frame ratio").
class SpriteMapper : public vtkOpenGLPolyDataMapper {
 public:
  static SpriteMapper* New();
  vtkTypeMacro(SpriteMapper, vtkOpenGLPolyDataMapper);

  // A uniform: the mapper is not marked modified, which would rebuild its buffers (VTK
  // rebuilds them when the mapper's time passes theirs). Says whether it changed.
  bool setRadius(double radius_m) {
    if (radius_m == radius_m_) return false;
    radius_m_ = radius_m;
    return true;
  }
  void setFragmentCode(const char* code) { fragment_code_ = code; }
  void setDepthNudge(double nudge) { depth_nudge_ = nudge; }

 protected:
  void ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren,
                           vtkActor* act) override {
    std::string vs = shaders[vtkShader::Vertex]->GetSource();
    vtkShaderProgram::Substitute(vs, "//VTK::PositionVC::Dec",
                                 "//VTK::PositionVC::Dec\n"
                                 "uniform float spriteDiameterPxW;\n"
                                 "uniform float spriteDepthNudge;");
    // After VTK's own position code, which sets gl_Position. Window depth is (z / w + 1) / 2,
    // so a nudge of d in it is 2 d w in clip-space z; x, y and w stay, and with them the
    // point's place and size.
    vtkShaderProgram::Substitute(vs, "//VTK::PositionVC::Impl",
                                 "//VTK::PositionVC::Impl\n"
                                 "gl_PointSize = spriteDiameterPxW / gl_Position.w;\n"
                                 "gl_Position.z += 2.0 * spriteDepthNudge * gl_Position.w;");
    shaders[vtkShader::Vertex]->SetSource(vs);
    std::string fs = shaders[vtkShader::Fragment]->GetSource();
    vtkShaderProgram::Substitute(fs, "//VTK::Color::Impl", fragment_code_);
    shaders[vtkShader::Fragment]->SetSource(fs);
    Superclass::ReplaceShaderValues(shaders, ren, act);
  }

  void SetMapperShaderParameters(vtkOpenGLHelper& cells, vtkRenderer* ren, vtkActor* act) override {
    Superclass::SetMapperShaderParameters(cells, ren, act);
    // A sphere of radius r at clip-space w spans r * P[1][1] / w of normalised device
    // coordinates, which are 2 across the viewport's height.
    int width = 0, height = 0;
    ren->GetTiledSize(&width, &height);
    vtkCamera* camera = ren->GetActiveCamera();
    const double p11 =
        camera->GetParallelProjection()
            ? 1.0 / camera->GetParallelScale()
            : 1.0 / std::tan(vtkMath::RadiansFromDegrees(camera->GetViewAngle()) / 2.0);
    cells.Program->SetUniformf("spriteDiameterPxW", static_cast<float>(radius_m_ * p11 * height));
    cells.Program->SetUniformf("spriteDepthNudge", static_cast<float>(depth_nudge_));
  }

  void RenderPieceDraw(vtkRenderer* ren, vtkActor* act) override {
    // Without it the shader's gl_PointSize is ignored; other points must not inherit it.
    vtkOpenGLState* state = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow())->GetState();
    state->vtkglEnable(kGlProgramPointSize);
    Superclass::RenderPieceDraw(ren, act);
    state->vtkglDisable(kGlProgramPointSize);
  }

 private:
  double radius_m_ = 1.0;
  double depth_nudge_ = 0.0;
  std::string fragment_code_;
};
vtkStandardNewMacro(SpriteMapper);

}  // namespace

vtkSmartPointer<vtkActor> makeGlyphActor(vtkPolyData* points, GlyphShape shape, double radius_m,
                                         vtkScalarsToColors* colours) {
  auto mapper = vtkSmartPointer<SpriteMapper>::New();
  mapper->SetInputData(points);
  mapper->setRadius(radius_m);
  mapper->setDepthNudge(depthNudge(shape));
  switch (shape) {
    case GlyphShape::Disc:
      mapper->setFragmentCode(kDisc);
      break;
    case GlyphShape::Bead:
      mapper->setFragmentCode(kBead);
      break;
    case GlyphShape::Ring:
      mapper->setFragmentCode(kRing);
      break;
    case GlyphShape::Halo:
      mapper->setFragmentCode(kHalo);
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

void setGlyphRadius(vtkActor* glyphs, double radius_m) {
  auto* mapper = SpriteMapper::SafeDownCast(glyphs ? glyphs->GetMapper() : nullptr);
  // The actor is marked instead, which moves no buffer: the still layer sees the change.
  if (mapper && mapper->setRadius(radius_m)) glyphs->Modified();
}

}  // namespace sharksim::render
