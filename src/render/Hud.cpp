#include "render/Hud.h"

#include <cmath>
#include <cstdio>

#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCoordinate.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "core/sim/Simulation.h"
#include "core/track/QcTable.h"
#include "core/util/Angles.h"
#include "core/util/TimeText.h"
#include "render/GridPlane.h"

namespace sharksim::render {
namespace {

constexpr double kTextLeftPx = 12.0;
constexpr double kBarHeightPx = 6.0;
// Below sin(10 deg) north is within 10 degrees of the view direction: the arrow would spin with
// every small camera move, so it is greyed out instead.
constexpr double kNorthReliable = 0.17;

const Rgba8 kInk{35, 38, 45, 255};
const Rgba8 kHalo{245, 246, 248, 255};
const Rgba8 kArrowShade{125, 130, 140, 255};
const Rgba8 kGreyedInk{185, 188, 195, 255};
const Rgba8 kRing{150, 155, 165, 255};
const Rgba8 kWarningRed{200, 30, 30, 255};

// The actor keeps its place in the renderer's drawing order and its mapper (with its shader
// and buffers); only the geometry changes.
void setShapes(vtkActor2D* actor, const OverlayShapes& shapes) {
  vtkPolyDataMapper2D::SafeDownCast(actor->GetMapper())->SetInputData(shapes.makePolyData());
}

void addPlate(vtkTextActor* text) {
  addTextPlate(text);
}

double length(const double v[3]) {
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

}  // namespace

double metresPerPixel(vtkCamera* camera, int viewport_height_px) {
  if (viewport_height_px <= 0) return 0.0;
  if (camera->GetParallelProjection()) {
    return 2.0 * camera->GetParallelScale() / viewport_height_px;
  }
  const double half_angle_rad = 0.5 * camera->GetViewAngle() * kPi / 180.0;
  return 2.0 * camera->GetDistance() * std::tan(half_angle_rad) / viewport_height_px;
}

double chooseScaleBar_m(double metres_per_px, double max_px) {
  if (!std::isfinite(metres_per_px) || metres_per_px <= 0.0 || !(max_px > 0.0)) return 0.0;
  const double fit_m = metres_per_px * max_px;
  const double above = niceStep(fit_m, 1);  // the shortest nice length >= fit_m
  if (above <= fit_m * (1.0 + 1e-9)) return above;
  const double decade = std::pow(10.0, std::floor(std::log10(above) + 1e-9));
  const double mantissa = std::round(above / decade);
  return mantissa == 5.0 ? 2.0 * decade : 0.5 * above;  // 5 -> 2, 2 -> 1, 1 -> 0.5
}

NorthOnScreen northOnScreen(vtkCamera* camera) {
  // The focal point lies on the view axis, so the projection's derivative there along a world
  // direction n is (n.right, n.up) / distance for perspective and parallel cameras alike.
  double forward[3], up[3];
  camera->GetDirectionOfProjection(forward);
  camera->GetViewUp(up);
  const double up_along = up[0] * forward[0] + up[1] * forward[1] + up[2] * forward[2];
  for (int c = 0; c < 3; ++c) up[c] -= up_along * forward[c];
  const double up_len = length(up);
  NorthOnScreen north;
  if (up_len < 1e-12) {
    north.visible = 0.0;
    return north;
  }
  for (double& c : up) c /= up_len;
  const double right[3] = {forward[1] * up[2] - forward[2] * up[1],
                           forward[2] * up[0] - forward[0] * up[2],
                           forward[0] * up[1] - forward[1] * up[0]};
  const double dx = right[1], dy = up[1];  // north = (0, 1, 0)
  north.visible = std::hypot(dx, dy);
  north.angle_deg = std::atan2(-dx, dy) * 180.0 / kPi;
  return north;
}

std::string formatSpeedReadout(double speed_m_s, double body_length_m, double tail_beat_hz,
                               bool tail_beat_slowed) {
  char text[128];
  if (body_length_m > 0.0) {
    std::snprintf(text, sizeof text, "%.2f m/s  (%.2f L/s)  tail beat %.1f Hz", speed_m_s,
                  speed_m_s / body_length_m, tail_beat_hz);
  } else {
    std::snprintf(text, sizeof text, "%.2f m/s  tail beat %.1f Hz", speed_m_s, tail_beat_hz);
  }
  return tail_beat_slowed ? std::string(text) + " (shown slowed)" : std::string(text);
}

std::string formatGlyphNote(double glyph_factor) {
  if (!(glyph_factor > 1.0)) return "";
  char text[64];
  std::snprintf(text, sizeof text, "shark drawn \u00d7%.0f", glyph_factor);
  return text;
}

std::string formatScaleNotes(double grid_spacing_m, double glyph_factor) {
  std::string text = grid_spacing_m > 0.0 ? "grid " + formatDistance(grid_spacing_m) : "";
  const std::string glyph = formatGlyphNote(glyph_factor);
  if (!glyph.empty()) text += (text.empty() ? "" : "    ") + glyph;
  return text;
}

HudReadout makeHudReadout(const SimFrame& frame, const QcTable& table, double body_length_m) {
  HudReadout r;
  r.time_kind = table.time_kind;
  r.start_time_s = table.summary.start_time_s;
  r.t_s = frame.t_s;
  r.speed_m_s = frame.state.speed_m_s;
  r.body_length_m = body_length_m;
  r.tail_beat_hz = frame.tail_beat_hz;
  r.tail_beat_slowed = frame.shown_phase_scale < 1.0;
  r.illegal = frame.state.illegal;
  return r;
}

Hud::~Hud() {
  clear();
}

bool Hud::northReliable() const {
  return north_.visible >= kNorthReliable;
}

void Hud::add(vtkActor2D* prop) {
  props_.emplace_back(prop);
  renderer_->AddViewProp(prop);
}

void Hud::clear() {
  if (renderer_) {
    for (auto& prop : props_) renderer_->RemoveViewProp(prop);
  }
  props_.clear();
  renderer_ = nullptr;
  bar_ = arrow_ = warning_box_ = nullptr;
  bar_label_ = arrow_label_ = time_text_ = speed_text_ = warning_text_ = glyph_text_ = nullptr;
  note_text_ = nullptr;
  bar_m_ = bar_px_ = 0.0;
  north_ = NorthOnScreen{};
  arrow_drawn_deg_ = 1e300;
  arrow_drawn_reliable_ = true;
}

double hudTextBlockBottomPx(const HudOptions& options) {
  const double s = options.scale;
  double y = -options.text_top_px * s;
  if (!options.title.empty()) y += 28.0 * s;
  if (options.show_readout) y += 44.0 * s + 22.0 * s;  // time, speed, the warning tag
  return y;
}

void Hud::build(vtkRenderer* renderer, const HudOptions& options) {
  clear();
  renderer_ = renderer;
  options_ = options;
  const double s = options.scale > 0.0 ? options.scale : 1.0;
  options_.scale = s;
  options_.scale_bar_x_px *= s;
  options_.scale_bar_y_px *= s;
  options_.scale_bar_max_px *= s;
  options_.north_x_px *= s;
  options_.north_y_px *= s;
  options_.text_top_px *= s;
  const double text_left_px = kTextLeftPx * s;
  const OverlayShapes none;

  if (options.show_scale_bar) {
    bar_ = none.makeActor(Corner::BottomLeft);
    add(bar_);
    OverlayFont font;
    font.size_px = scaledFontPx(13, s);
    bar_label_ = makeOverlayText("", font, Corner::BottomLeft, 0, 0, TextAnchor::CentreBottom);
    addPlate(bar_label_);
    add(bar_label_);
    // The grid's spacing and how much the animal is enlarged go with the scale: above the bar.
    glyph_text_ = makeOverlayText("", font, Corner::BottomLeft, options_.scale_bar_x_px,
                                  options_.scale_bar_y_px + (kBarHeightPx + 32.0) * s,
                                  TextAnchor::LeftCentre);
    addPlate(glyph_text_);
    add(glyph_text_);
  }
  if (options.show_north_arrow) {
    arrow_ = none.makeActor(options.north_corner);
    add(arrow_);
    OverlayFont font;
    font.size_px = scaledFontPx(13, s);
    font.bold = true;
    arrow_label_ = makeOverlayText("N", font, options.north_corner, options_.north_x_px,
                                   options_.north_y_px, TextAnchor::CentreBottom);
    arrow_label_->GetTextProperty()->SetVerticalJustificationToCentered();
    add(arrow_label_);
    updateNorthArrow();
  }

  double y = options_.text_top_px;
  if (!options.title.empty()) {
    OverlayFont font;
    font.size_px = scaledFontPx(18, s);
    font.bold = true;
    auto title =
        makeOverlayText(options.title, font, Corner::TopLeft, text_left_px, y, TextAnchor::LeftTop);
    addPlate(title);
    add(title);
    y -= 28.0 * s;
  }
  if (options.show_readout) {
    OverlayFont time_font;
    time_font.size_px = scaledFontPx(15, s);
    time_font.bold = true;
    time_text_ =
        makeOverlayText("", time_font, Corner::TopLeft, text_left_px, y, TextAnchor::LeftTop);
    addPlate(time_text_);
    add(time_text_);
    y -= 22.0 * s;
    OverlayFont speed_font;
    speed_font.size_px = scaledFontPx(13, s);
    speed_text_ =
        makeOverlayText("", speed_font, Corner::TopLeft, text_left_px, y, TextAnchor::LeftTop);
    addPlate(speed_text_);
    add(speed_text_);
    y -= 22.0 * s;
    // A red tag with white text: visible over the dark path as over the pale background.
    const std::string warning = "implausible speed";
    OverlayFont warning_font;
    warning_font.size_px = scaledFontPx(13, s);
    warning_font.bold = true;
    warning_font.rgb = {1.0, 1.0, 1.0};
    const double w = textWidthPx(warning, warning_font) + 14.0 * s;
    OverlayShapes tag;
    tag.rect(text_left_px, y - 20.0 * s, text_left_px + w, y, kWarningRed);
    warning_box_ = tag.makeActor(Corner::TopLeft);
    warning_box_->SetVisibility(false);
    add(warning_box_);
    warning_text_ = makeOverlayText(warning, warning_font, Corner::TopLeft, text_left_px + 7.0 * s,
                                    y - 10.0 * s);
    warning_text_->SetVisibility(false);
    add(warning_text_);
    OverlayFont note_font;
    note_font.size_px = scaledFontPx(13, s);
    note_font.italic = true;
    note_font.rgb = {0.3, 0.3, 0.34};
    note_text_ = makeOverlayText("", note_font, Corner::BottomRight, -12.0 * s, 16.0 * s,
                                 TextAnchor::RightBottom);
    addPlate(note_text_);
    note_text_->SetVisibility(false);
    add(note_text_);
  }
}

void Hud::update(vtkRenderer* renderer, const HudReadout& readout) {
  if (!renderer_ || !renderer) return;
  vtkCamera* camera = renderer->GetActiveCamera();
  const int height_px = renderer->GetSize()[1];
  if (bar_ && height_px > 0) updateScaleBar(metresPerPixel(camera, height_px));
  north_ = northOnScreen(camera);
  if (arrow_) updateNorthArrow();
  if (time_text_) {
    const std::string time =
        formatClockTime(readout.time_kind, readout.start_time_s + readout.t_s, DateDetail::Second);
    const std::string speed = formatSpeedReadout(readout.speed_m_s, readout.body_length_m,
                                                 readout.tail_beat_hz, readout.tail_beat_slowed);
    // Setting the same text again would re-rasterise it every frame.
    const auto set_if_changed = [](vtkTextActor* actor, const std::string& text) {
      const char* shown = actor->GetInput();
      if (shown == nullptr || text != shown) actor->SetInput(text.c_str());
    };
    set_if_changed(time_text_, time);
    set_if_changed(speed_text_, speed);
    if (glyph_text_) {
      std::string notes = formatScaleNotes(readout.grid_spacing_m, readout.glyph_factor);
      if (!readout.graticule.empty())
        notes = readout.graticule + (notes.empty() ? "" : "    ") + notes;
      glyph_text_->SetVisibility(!notes.empty());
      if (!notes.empty()) set_if_changed(glyph_text_, notes);
    }
    note_text_->SetVisibility(!readout.note.empty());
    if (!readout.note.empty()) set_if_changed(note_text_, readout.note);
    warning_box_->SetVisibility(readout.illegal);
    warning_text_->SetVisibility(readout.illegal);
  }
}

void Hud::updateScaleBar(double metres_per_px) {
  const double bar_m = chooseScaleBar_m(metres_per_px, options_.scale_bar_max_px);
  if (!(bar_m > 0.0)) return;
  const double bar_px = bar_m / metres_per_px;
  if (bar_m == bar_m_ && std::abs(bar_px - bar_px_) < 0.25) return;
  bar_m_ = bar_m;
  bar_px_ = bar_px;
  const double s = options_.scale;
  const double x0 = options_.scale_bar_x_px, y0 = options_.scale_bar_y_px;
  const double x1 = x0 + bar_px, tick = 5.0 * s, h = kBarHeightPx * s, o = 2.0 * s, t = s;
  OverlayShapes shapes;
  // A pale outline keeps the bar readable where it crosses the dark path.
  shapes.rect(x0 - o, y0 - o, x1 + o, y0 + h + o, kHalo);
  shapes.rect(x0 - o, y0 + h, x0 + o, y0 + h + tick + o, kHalo);
  shapes.rect(x1 - o, y0 + h, x1 + o, y0 + h + tick + o, kHalo);
  shapes.rect(x0, y0, x1, y0 + h, kInk);
  shapes.rect(x0, y0, x0 + t, y0 + h + tick, kInk);
  shapes.rect(x1 - t, y0, x1, y0 + h + tick, kInk);
  setShapes(bar_, shapes);
  bar_label_->SetInput(formatDistance(bar_m).c_str());
  bar_label_->GetPositionCoordinate()->SetValue(0.5 * (x0 + x1), y0 + h + 4.0 * s);
}

void Hud::updateNorthArrow() {
  const bool reliable = northReliable();
  // Half a degree moves the 15 px arrow's tip 0.13 px; the smoothed follow camera turns a
  // little every frame, and each rebuild re-uploads the arrow.
  if (std::abs(north_.angle_deg - arrow_drawn_deg_) < 0.5 && reliable == arrow_drawn_reliable_) {
    return;
  }
  arrow_drawn_deg_ = north_.angle_deg;
  arrow_drawn_reliable_ = reliable;
  const double cx = options_.north_x_px, cy = options_.north_y_px, s = options_.scale;
  const double a = north_.angle_deg * kPi / 180.0;
  // Screen direction of north, and of its left-hand perpendicular.
  const double nx = -std::sin(a), ny = std::cos(a);
  const auto at = [&](double along_px, double left_px) -> std::array<double, 2> {
    return {cx + along_px * nx - left_px * ny, cy + along_px * ny + left_px * nx};
  };
  OverlayShapes shapes;
  shapes.disc(cx, cy, 20.0 * s, kHalo);
  shapes.ring(cx, cy, 20.0 * s, 19.0 * s, kRing);
  // Two triangles rather than one notched polygon: the 2D mapper only fills convex cells.
  const auto tip = at(15.0 * s, 0.0), notch = at(-5.0 * s, 0.0);
  const auto left = at(-12.0 * s, 8.0 * s), right = at(-12.0 * s, -8.0 * s);
  shapes.polygon({tip, left, notch}, reliable ? kInk : kGreyedInk);
  shapes.polygon({tip, notch, right}, reliable ? kArrowShade : kGreyedInk);
  setShapes(arrow_, shapes);
  const auto label = at(28.0 * s, 0.0);
  arrow_label_->GetPositionCoordinate()->SetValue(label[0], label[1]);
  const Rgba8& ink = reliable ? kInk : kGreyedInk;
  arrow_label_->GetTextProperty()->SetColor(ink[0] / 255.0, ink[1] / 255.0, ink[2] / 255.0);
}

}  // namespace sharksim::render
