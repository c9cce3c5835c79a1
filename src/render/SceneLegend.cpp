#include "render/SceneLegend.h"

#include <algorithm>
#include <cmath>

#include <vtkActor2D.h>
#include <vtkTextActor.h>

#include "render/Overlay2D.h"
#include "render/TimeColours.h"

namespace sharksim::render {
namespace {

constexpr int kMarginPx = 10;  // from the viewport's top-right corner
constexpr int kPaddingPx = 8;  // inside the box
constexpr int kGlyphWidthPx = 28;
constexpr int kGlyphGapPx = 8;

Rgba8 opaque(const Rgb8& c) {
  return {c[0], c[1], c[2], 255};
}

void drawGlyph(OverlayShapes& shapes, const LegendEntry& entry, double x0, double cy,
               double glyph_r, double s) {
  const double x1 = x0 + kGlyphWidthPx * s, cx = 0.5 * (x0 + x1);
  const Rgba8 outline{30, 30, 30, 255};
  switch (entry.glyph) {
    case LegendGlyph::TimeLine:
      for (int k = 0; k < 7; ++k) {
        const double a = x0 + k * (x1 - x0) / 7.0, b = x0 + (k + 1) * (x1 - x0) / 7.0;
        shapes.rect(a, cy - 1.5 * s, b, cy + 1.5 * s, opaque(timeColour((k + 0.5) / 7.0)));
      }
      break;
    case LegendGlyph::DashedLine:
      for (int k = 0; k < 4; ++k) {
        const double a = x0 + k * 7.5 * s;
        shapes.rect(a, cy - s, a + 4.0 * s, cy + s, opaque(entry.colour));
      }
      break;
    case LegendGlyph::ThinLine:
      shapes.rect(x0, cy - 0.6 * s, x1, cy + 0.6 * s, opaque(entry.colour));
      break;
    case LegendGlyph::TimeDisc: {
      const Rgb8 c = timeColour(0.5);
      shapes.disc(cx, cy, glyph_r * 0.6,
                  {Rgba8::value_type(c[0] * 0.55), Rgba8::value_type(c[1] * 0.55),
                   Rgba8::value_type(c[2] * 0.55), 255});
      shapes.disc(cx, cy, glyph_r * 0.6 * 0.67, opaque(c));
      break;
    }
    case LegendGlyph::Disc:
      shapes.disc(cx, cy, glyph_r, outline);
      shapes.disc(cx, cy, glyph_r * 0.74, opaque(entry.colour));
      break;
    case LegendGlyph::Ring:
      shapes.ring(cx, cy, glyph_r, glyph_r * 0.63, opaque(entry.colour));
      break;
    case LegendGlyph::None:
      break;
  }
}

OverlayFont fontFor(const LegendEntry& entry, int font_px) {
  OverlayFont font;
  font.size_px = entry.note ? font_px - 2 : font_px;
  font.italic = entry.note;
  if (entry.note) font.rgb = {0.35, 0.35, 0.38};
  return font;
}

}  // namespace

SceneLegend::SceneLegend(std::vector<LegendEntry> entries, int font_px, double scale)
    : entries_(std::move(entries)) {
  const double s = scale > 0.0 ? scale : 1.0;
  font_px = scaledFontPx(font_px, s);
  margin_px_ = static_cast<int>(std::lround(kMarginPx * s));
  padding_px_ = static_cast<int>(std::lround(kPaddingPx * s));
  const int glyph_width_px = static_cast<int>(std::lround(kGlyphWidthPx * s));
  const int glyph_gap_px = static_cast<int>(std::lround(kGlyphGapPx * s));
  row_height_px_ = font_px + static_cast<int>(std::lround(8 * s));
  int text_width = 0;
  for (const auto& entry : entries_) {
    text_width = std::max(text_width, textWidthPx(entry.text, fontFor(entry, font_px)));
  }
  const bool any_glyph = std::any_of(entries_.begin(), entries_.end(),
                                     [](const auto& e) { return e.glyph != LegendGlyph::None; });
  const int text_x = padding_px_ + (any_glyph ? glyph_width_px + glyph_gap_px : 0);
  width_px_ = text_x + text_width + padding_px_;
  height_px_ = 2 * padding_px_ + static_cast<int>(entries_.size()) * row_height_px_;

  // The box's top-left corner, relative to the viewport's top-right corner.
  const double left = -margin_px_ - width_px_, top = -margin_px_;
  OverlayShapes shapes;
  shapes.rect(left - 1, top - height_px_ - 1, left + width_px_ + 1, top + 1, {150, 155, 165, 255});
  shapes.rect(left, top - height_px_, left + width_px_, top, {255, 255, 255, 255});
  const double glyph_r = 0.42 * font_px;
  std::vector<vtkSmartPointer<vtkProp>> texts;
  for (std::size_t k = 0; k < entries_.size(); ++k) {
    const double cy = top - padding_px_ - (k + 0.5) * row_height_px_;
    drawGlyph(shapes, entries_[k], left + padding_px_, cy, glyph_r, s);
    texts.emplace_back(makeOverlayText(entries_[k].text, fontFor(entries_[k], font_px),
                                       Corner::TopRight, left + text_x, cy));
  }
  props_.emplace_back(shapes.makeActor(Corner::TopRight));
  props_.insert(props_.end(), texts.begin(), texts.end());
}

const LegendEntry* SceneLegend::entryAt(int x_px, int y_px, int viewport_width_px,
                                        int viewport_height_px) const {
  const int right = viewport_width_px - margin_px_, left = right - width_px_;
  const int top = viewport_height_px - margin_px_ - padding_px_;
  if (x_px < left || x_px > right || row_height_px_ <= 0 || y_px > top) return nullptr;
  const int row = (top - y_px) / row_height_px_;
  if (row >= static_cast<int>(entries_.size())) return nullptr;
  return &entries_[row];
}

}  // namespace sharksim::render
