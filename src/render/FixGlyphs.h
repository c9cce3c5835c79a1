// Fixes drawn as flat, camera-facing glyphs (GL_POINTS sprites shaped in their fragment shader):
// a disc for a fix the path uses, a ring for one it does not, a halo around the selected fix.
// Their radius is in metres, so glyphs scale with the track when the user zooms.
#pragma once

#include <vtkSmartPointer.h>

class vtkActor;
class vtkPolyData;
class vtkScalarsToColors;

namespace sharksim::render {

enum class GlyphShape {
  Bead,  // filled, outlined in a darker shade of its colour: a used fix along the path
  Disc,  // filled, dark outline: a used fix with a flag
  Ring,  // hollow: a fix the path does not use; whatever lies under it stays visible
  Halo,  // thin black circle: the selected fix
};

// Glyphs at every point of `points`. Colours come from the point scalars: through `colours`
// when given (time), else the scalars are RGB bytes. Glyphs draw slightly in front of the
// lines through them, so the path never cuts a glyph in half; rings go slightly behind them.
vtkSmartPointer<vtkActor> makeGlyphActor(vtkPolyData* points, GlyphShape shape, double radius_m,
                                         vtkScalarsToColors* colours = nullptr);

// Changes the radius of an actor makeGlyphActor made (nothing for any other actor). It is a
// shader uniform: nothing is rebuilt, and the next render draws the new size.
void setGlyphRadius(vtkActor* glyphs, double radius_m);

}  // namespace sharksim::render
