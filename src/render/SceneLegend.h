// The legend in the top-right corner of the 3D view: what each line style and glyph colour
// means, with the number of fixes per flag family. Fixed pixel sizes, so it stays legible at
// any window size.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <vtkSmartPointer.h>

#include "render/FlagStyle.h"

class vtkActor2D;
class vtkProp;
class vtkTextActor;

namespace sharksim::render {

enum class LegendGlyph { TimeLine, DashedLine, ThinLine, TimeDisc, Disc, Ring, None };

struct LegendEntry {
  LegendGlyph glyph = LegendGlyph::None;
  Rgb8 colour{0, 0, 0};
  std::string text;
  std::optional<FlagFamily> family;  // the flag family a row explains, for tool tips
  bool note = false;                 // smaller grey text: an explanation, not a key
};

class SceneLegend {
 public:
  SceneLegend() = default;
  // Every size times `scale` (overlayScale()).
  explicit SceneLegend(std::vector<LegendEntry> entries, int font_px = 13, double scale = 1.0);

  // Everything to add to a renderer, in drawing order (box, glyphs, text).
  const std::vector<vtkSmartPointer<vtkProp>>& props() const { return props_; }

  // The row under a point in viewport pixels (origin bottom-left) of a viewport this size.
  const LegendEntry* entryAt(int x_px, int y_px, int viewport_width_px,
                             int viewport_height_px) const;

  int widthPx() const { return width_px_; }
  int heightPx() const { return height_px_; }

 private:
  std::vector<LegendEntry> entries_;
  std::vector<vtkSmartPointer<vtkProp>> props_;
  int row_height_px_ = 0;
  int margin_px_ = 10, padding_px_ = 8;
  int width_px_ = 0;
  int height_px_ = 0;
};

}  // namespace sharksim::render
