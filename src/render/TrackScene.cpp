#include "render/TrackScene.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "core/track/QcFlags.h"
#include "core/util/Angles.h"
#include "core/util/TimeText.h"
#include "render/CameraFit.h"
#include "render/FixGlyphs.h"
#include "render/GridPlane.h"
#include "render/Overlay2D.h"
#include "render/SceneLegend.h"
#include "render/TimeBar.h"
#include "render/TrackGeometry.h"

namespace sharksim::render {
namespace {

constexpr double kViewElevationDeg = 60.0;  // above the horizon, looking north
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

vtkSmartPointer<vtkActor> makeLineActor(vtkPolyData* lines, double width_px,
                                        const std::array<double, 3>& rgb,
                                        vtkColorTransferFunction* colours = nullptr) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(lines);
  if (colours) {
    mapper->SetLookupTable(colours);
    mapper->UseLookupTableScalarRangeOn();
    // Colours along a segment come from the colour function itself, not blended end colours.
    mapper->InterpolateScalarsBeforeMappingOn();
  } else {
    mapper->ScalarVisibilityOff();
  }
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetLineWidth(static_cast<float>(width_px));
  actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
  actor->GetProperty()->LightingOff();
  return actor;
}

std::vector<LegendEntry> legendEntries(const QcTable& table, const TrackGeometry& geometry,
                                       const std::vector<std::size_t>& family_counts,
                                       const SceneOptions& options) {
  const std::vector<LegendEntry>& path_legend = options.path_legend;
  std::vector<LegendEntry> entries;
  if (path_legend.empty()) {
    entries.push_back({LegendGlyph::TimeLine, {0, 0, 0}, "path through used fixes", {}, false});
    entries.push_back({LegendGlyph::TimeDisc, {0, 0, 0}, "used fix", {}, false});
  } else {
    entries = path_legend;
  }
  if (geometry.gaps->GetNumberOfCells() > 0) {
    entries.push_back({options.show_gaps ? LegendGlyph::DashedLine : LegendGlyph::ThinLine,
                       {115, 117, 128},
                       "gap over " + formatSpan(table.summary.gap_threshold_s),
                       {},
                       false});
  }
  entries.insert(entries.end(), options.map_legend.begin(), options.map_legend.end());
  const bool any_excluded = geometry.excluded->GetNumberOfPoints() > 0;
  if (any_excluded && path_legend.empty()) {  // the thin line is the static view's only
    entries.push_back(
        {LegendGlyph::ThinLine, {150, 150, 150}, "all fixes in time order", {}, false});
  }
  const auto& styles = flagFamilyStyles();
  for (std::size_t k = 0; k < styles.size(); ++k) {
    if (family_counts[k] == 0) continue;
    const auto& style = styles[k];
    const LegendGlyph glyph = !style.drawn                     ? LegendGlyph::None
                              : (style.bits & kExcludingFlags) ? LegendGlyph::Ring
                                                               : LegendGlyph::Disc;
    entries.push_back({glyph, style.colour,
                       std::string(style.label) + ": " + std::to_string(family_counts[k]),
                       style.family, false});
  }
  if (any_excluded) {
    entries.push_back(
        {LegendGlyph::None, {0, 0, 0}, "rings: fixes the path does not use", {}, true});
  }
  if (options.compact) {
    // A small picture keeps what it cannot show otherwise: which glyph is which flag.
    entries.erase(std::remove_if(entries.begin(), entries.end(),
                                 [](const LegendEntry& e) { return !e.family; }),
                  entries.end());
  }
  return entries;
}

}  // namespace

double chooseGlyphRadius_m(double median_step_m, double diagonal_m) {
  if (!(diagonal_m > 0.0)) diagonal_m = 1.0;
  const double from_step = median_step_m > 0.0 ? 0.4 * median_step_m : diagonal_m / 200.0;
  return std::clamp(from_step, diagonal_m / 500.0, diagonal_m / 110.0);
}

double chooseFlaggedGlyphRadius_m(double glyph_radius_m, double diagonal_m) {
  return std::max(1.7 * glyph_radius_m, diagonal_m / 170.0);
}

struct TrackScene::Parts {
  vtkSmartPointer<vtkRenderer> renderer;
  const QcTable* table = nullptr;
  std::vector<vtkSmartPointer<vtkProp>> props;
  std::shared_ptr<const TrackScenePrep> prepared;
  SceneMetrics metrics;
  SceneLegend legend;
  SceneOptions options;
  vtkSmartPointer<vtkActor> plain_glyphs;
  std::vector<std::pair<vtkActor*, double>> glyphs;    // every glyph actor, its built radius
  std::vector<vtkSmartPointer<vtkActor>> far_glyphs;   // plain, flagged, excluded: all fixes
  std::vector<vtkSmartPointer<vtkActor>> near_glyphs;  // the same kinds, near the view
  double plain_factor = 1.0;                           // setPlainGlyphScale's
  bool plain_by_time = true;
  std::array<double, 3> plain_rgb{0.35, 0.35, 0.38};
  vtkSmartPointer<vtkPoints> halo_points;
  vtkSmartPointer<vtkPolyData> halo_data;
  vtkSmartPointer<vtkActor> halo;
  // The title and summary as built, and the width they were last fitted to.
  std::vector<std::tuple<vtkSmartPointer<vtkTextActor>, std::string, OverlayFont>> titles;
  int fitted_width_px = -1;

  void add(vtkProp* prop) {
    props.emplace_back(prop);
    renderer->AddViewProp(prop);
  }
};

TrackScene::TrackScene() : parts_(std::make_unique<Parts>()) {}
TrackScene::~TrackScene() {
  clear();
}

bool TrackScene::empty() const {
  return parts_->props.empty();
}
const SceneMetrics& TrackScene::metrics() const {
  return parts_->metrics;
}
namespace {

void stylePlainGlyphs(vtkActor* actor, bool by_time, const std::array<double, 3>& rgb) {
  actor->GetMapper()->SetScalarVisibility(by_time);
  actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
}

}  // namespace

void TrackScene::setPlainGlyphStyle(bool by_time, const std::array<double, 3>& rgb) {
  Parts& p = *parts_;
  p.plain_by_time = by_time;
  p.plain_rgb = rgb;
  if (p.plain_glyphs) stylePlainGlyphs(p.plain_glyphs, by_time, rgb);
  if (!p.near_glyphs.empty()) stylePlainGlyphs(p.near_glyphs[0], by_time, rgb);
}

void TrackScene::setPlainGlyphScale(double factor) {
  Parts& p = *parts_;
  if (!p.plain_glyphs) return;
  p.plain_factor = factor;
  const bool near = !p.near_glyphs.empty();
  const double radius_m = p.metrics.glyph_radius_m * factor;
  for (vtkActor* actor : {p.plain_glyphs.Get(), near ? p.near_glyphs[0].Get() : nullptr}) {
    if (!actor) continue;
    actor->SetVisibility(factor > 0.0 && (actor == p.plain_glyphs) != near);
    if (factor > 0.0) setGlyphRadius(actor, radius_m);
  }
}

void TrackScene::showNearFixes(const std::vector<std::size_t>& fixes, const glm::dvec3& anchor) {
  Parts& p = *parts_;
  if (!p.renderer || !p.table) return;
  hideNearFixes();
  const FixGlyphSets sets =
      buildFixGlyphSets(*p.table, p.metrics.time_axis.seconds_per_unit, anchor, 1, &fixes);
  const double r = p.metrics.glyph_radius_m;
  const double flagged_r = chooseFlaggedGlyphRadius_m(r, p.metrics.diagonal_m);
  const double t_end = p.table->summary.duration_s / p.metrics.time_axis.seconds_per_unit;
  p.near_glyphs = {
      makeGlyphActor(sets.plain, GlyphShape::Bead, r, makeTimeColourFunction(0.0, t_end)),
      makeGlyphActor(sets.flagged_used, GlyphShape::Disc, flagged_r),
      makeGlyphActor(sets.excluded, GlyphShape::Ring, flagged_r)};
  stylePlainGlyphs(p.near_glyphs[0], p.plain_by_time, p.plain_rgb);
  for (std::size_t k = 0; k < p.near_glyphs.size(); ++k) {
    vtkActor* actor = p.near_glyphs[k];
    actor->SetPosition(anchor.x, anchor.y, anchor.z);
    p.renderer->AddViewProp(actor);
    p.glyphs.emplace_back(actor, k == 0 ? r : flagged_r);
  }
  for (auto& actor : p.far_glyphs) actor->SetVisibility(false);
  setPlainGlyphScale(p.plain_factor);
}

void TrackScene::hideNearFixes() {
  Parts& p = *parts_;
  if (p.near_glyphs.empty()) return;
  for (auto& actor : p.near_glyphs) {
    p.renderer->RemoveViewProp(actor);
    p.glyphs.erase(std::remove_if(p.glyphs.begin(), p.glyphs.end(),
                                  [&](const auto& m) { return m.first == actor.Get(); }),
                   p.glyphs.end());
  }
  p.near_glyphs.clear();
  for (std::size_t k = 1; k < p.far_glyphs.size(); ++k) p.far_glyphs[k]->SetVisibility(true);
  setPlainGlyphScale(p.plain_factor);
}

bool TrackScene::nearFixesShown() const {
  return !parts_->near_glyphs.empty();
}

double TrackScene::floatError_m() const {
  return 1.2e-7 * 0.5 * parts_->metrics.diagonal_m;
}

namespace {

// `text` cut in the middle, on character (UTF-8 code point) boundaries, to fit `room_px`.
std::string middleElided(const std::string& text, const OverlayFont& font, int room_px) {
  if (textWidthPx(text, font) <= room_px) return text;
  std::vector<std::size_t> starts;  // of each code point
  for (std::size_t i = 0; i < text.size(); ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) starts.push_back(i);
  }
  starts.push_back(text.size());
  const std::size_t chars = starts.size() - 1;
  for (std::size_t keep = chars; keep-- > 2;) {
    const std::size_t tail = keep / 2, head = keep - tail;
    std::string cut =
        text.substr(0, starts[head]) + "\xE2\x80\xA6" + text.substr(starts[chars - tail]);
    if (textWidthPx(cut, font) <= room_px) return cut;
  }
  return "\xE2\x80\xA6";
}

}  // namespace

void TrackScene::fitTitle(int viewport_width_px) {
  Parts& p = *parts_;
  if (p.titles.empty() || viewport_width_px == p.fitted_width_px) return;
  p.fitted_width_px = viewport_width_px;
  // From x = 12 to 8 px short of the legend (10 px from the right edge), or of the edge, at
  // the overlay scale.
  const double s = p.options.overlay_scale;
  const int legend_px = static_cast<int>(
      std::lround(p.legend.widthPx() > 0 ? p.legend.widthPx() + 18.0 * s : 12.0 * s));
  const int room_px = viewport_width_px - static_cast<int>(std::lround(12.0 * s)) - legend_px;
  for (auto& [actor, text, font] : p.titles) {
    const std::string shown = middleElided(text, font, room_px);
    if (shown != actor->GetInput()) actor->SetInput(shown.c_str());
  }
}

std::string TrackScene::shownTitle() const {
  const auto& titles = parts_->titles;
  return titles.empty() ? std::string() : std::get<0>(titles.front())->GetInput();
}

int TrackScene::legendHeightPx() const {
  return parts_->legend.heightPx();
}

int TrackScene::legendWidthPx() const {
  return parts_->legend.widthPx();
}

void TrackScene::setGlyphScale(double factor) {
  if (!(factor > 0.0)) return;
  for (const auto& [actor, radius_m] : parts_->glyphs) setGlyphRadius(actor, radius_m * factor);
}

void TrackScene::clear() {
  // The close-up's fixes are the renderer's but not in props: left there, every rebuild in a
  // close view kept drawing the old track's fixes near the animal.
  if (parts_->renderer) {
    hideNearFixes();
    for (auto& prop : parts_->props) parts_->renderer->RemoveViewProp(prop);
  }
  Parts fresh;
  fresh.renderer = parts_->renderer;
  *parts_ = std::move(fresh);
}

namespace {

void setBackground(vtkRenderer* renderer) {
  renderer->GradientBackgroundOn();
  // Never pure white: white is the colour of gap glyphs and the legend box.
  renderer->SetBackground2(0.985, 0.988, 0.992);  // top
  renderer->SetBackground(0.86, 0.89, 0.93);
}

}  // namespace

void TrackScene::showMessage(vtkRenderer* renderer, const std::string& message) {
  clear();
  parts_->renderer = renderer;
  setBackground(renderer);
  auto text = vtkSmartPointer<vtkTextActor>::New();
  text->SetInput(message.c_str());
  text->GetTextProperty()->SetFontFamilyToArial();
  text->GetTextProperty()->SetFontSize(16);
  text->GetTextProperty()->SetColor(0.3, 0.32, 0.38);
  text->GetTextProperty()->SetJustificationToCentered();
  text->GetTextProperty()->SetVerticalJustificationToCentered();
  text->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  text->GetPositionCoordinate()->SetValue(0.5, 0.5);
  parts_->add(text);
}

struct TrackScenePrep {
  SceneMetrics metrics;
  TrackGeometry geometry;
  std::vector<std::array<double, 3>> positions;  // per fix; NaN without a position
  std::vector<std::size_t> family_counts;
  std::size_t flagged = 0;
};

std::shared_ptr<const TrackScenePrep> prepareTrackScene(const QcTable& table,
                                                        const SceneOptions& options) {
  auto prep = std::make_shared<TrackScenePrep>();
  SceneMetrics& m = prep->metrics;
  m.time_axis = chooseTimeAxis(table.summary.duration_s);
  // The extent first: gap dashes and glyph sizes are fractions of its diagonal.
  double extent[6];
  positionBox(table).toBounds(extent);  // zeros without a position
  m.diagonal_m = std::hypot(extent[1] - extent[0], extent[3] - extent[2], extent[5] - extent[4]);
  if (!(m.diagonal_m > 0.0)) m.diagonal_m = 1.0;
  const std::size_t plain_stride =
      options.max_plain_glyphs > 0 && table.summary.used > options.max_plain_glyphs
          ? (table.summary.used + options.max_plain_glyphs - 1) / options.max_plain_glyphs
          : 1;
  // Everything relative to the centre of the track's box: float rounding then grows with the
  // distance from there, not from the first fix.
  const glm::dvec3 centre{0.5 * (extent[0] + extent[1]), 0.5 * (extent[2] + extent[3]),
                          0.5 * (extent[4] + extent[5])};
  prep->geometry = buildTrackGeometry(table, m.time_axis.seconds_per_unit, m.diagonal_m / 160.0,
                                      plain_stride, centre);
  std::copy(std::begin(extent), std::end(extent), std::begin(m.bounds));
  const Box3 used = positionBox(table, true);
  if (used.empty()) {
    std::copy(std::begin(extent), std::end(extent), std::begin(m.used_bounds));
  } else {
    used.toBounds(m.used_bounds);
  }
  m.glyph_radius_m = chooseGlyphRadius_m(table.summary.median_step_m, m.diagonal_m);
  if (prep->geometry.has_bounds) m.grid_spacing_m = planGrid(m.bounds).spacing_m;
  prep->positions.resize(table.size());
  for (std::size_t i = 0; i < table.size(); ++i) {
    const Fix& fix = table.fixes[i];
    prep->positions[i] = hasPosition(fix) ? std::array<double, 3>{fix.x_m, fix.y_m, fix.z_m}
                                          : std::array<double, 3>{kNaN, kNaN, kNaN};
    prep->flagged += fix.flags != 0;
  }
  prep->family_counts = countFlagFamilies(table);
  return prep;
}

void TrackScene::build(const QcTable& table, vtkRenderer* renderer, const std::string& title,
                       const SceneOptions& options) {
  build(table, renderer, title, options, prepareTrackScene(table, options));
}

void TrackScene::build(const QcTable& table, vtkRenderer* renderer, const std::string& title,
                       const SceneOptions& options,
                       const std::shared_ptr<const TrackScenePrep>& prepared) {
  clear();
  Parts& p = *parts_;
  p.renderer = renderer;
  p.table = &table;
  p.options = options;
  p.prepared = prepared;
  setBackground(renderer);
  SceneMetrics& m = p.metrics;
  m = prepared->metrics;
  const TrackGeometry& geometry = prepared->geometry;

  const double t_end = table.summary.duration_s / m.time_axis.seconds_per_unit;
  auto colours = makeTimeColourFunction(0.0, t_end);

  if (geometry.has_bounds && options.show_grid) p.add(makeGridActor(planGrid(m.bounds)));
  const glm::dvec3 origin = geometry.origin;
  auto placed = [&](vtkSmartPointer<vtkActor> actor) {
    actor->SetPosition(origin.x, origin.y, origin.z);
    return actor;
  };
  if (options.show_path) p.add(placed(makeLineActor(geometry.raw, 1.0, {0.6, 0.6, 0.62})));
  if (options.show_gaps) p.add(placed(makeLineActor(geometry.gaps, 2.0, {0.35, 0.35, 0.35})));
  if (options.show_path) p.add(placed(makeLineActor(geometry.path, 2.5, {0, 0, 0}, colours)));
  const double r = m.glyph_radius_m;
  const double flagged_r = chooseFlaggedGlyphRadius_m(r, m.diagonal_m);
  p.plain_glyphs = placed(makeGlyphActor(geometry.plain_fixes, GlyphShape::Bead, r, colours));
  p.far_glyphs = {p.plain_glyphs,
                  placed(makeGlyphActor(geometry.flagged_used, GlyphShape::Disc, flagged_r)),
                  placed(makeGlyphActor(geometry.excluded, GlyphShape::Ring, flagged_r))};
  for (auto& actor : p.far_glyphs) p.add(actor);
  p.glyphs = {{p.far_glyphs[0], r}, {p.far_glyphs[1], flagged_r}, {p.far_glyphs[2], flagged_r}};

  p.halo_points = vtkSmartPointer<vtkPoints>::New();
  p.halo_data = vtkSmartPointer<vtkPolyData>::New();
  p.halo_data->SetPoints(p.halo_points);
  p.halo = makeGlyphActor(p.halo_data, GlyphShape::Halo, flagged_r * 1.8);
  p.halo->VisibilityOff();
  p.add(p.halo);
  p.glyphs.emplace_back(p.halo, flagged_r * 1.8);

  const std::vector<std::size_t>& family_counts = prepared->family_counts;
  if (options.show_legend) {
    // A compact legend of a clean track has no row left: no empty box either.
    std::vector<LegendEntry> entries = legendEntries(table, geometry, family_counts, options);
    if (!entries.empty()) {
      p.legend = SceneLegend(std::move(entries), 13, options.overlay_scale);
      for (const auto& prop : p.legend.props()) p.add(prop);
    }
  }
  if (options.show_time_bar) {
    for (const auto& prop : makeTimeBar(m.time_axis, t_end, options.overlay_scale)) p.add(prop);
  }

  const std::size_t flagged = prepared->flagged;
  const std::string subtitle =
      std::to_string(table.size()) + " fixes, " + std::to_string(table.summary.used) + " used, " +
      std::to_string(flagged) + " flagged   |   " + formatSpan(table.summary.duration_s) +
      (options.show_grid ? "   |   grid " + formatDistance(m.grid_spacing_m) : std::string());
  if (options.show_title) {
    const double s = options.overlay_scale;
    OverlayFont title_font;
    title_font.size_px = scaledFontPx(18, s);
    title_font.bold = true;
    auto title_text =
        makeOverlayText(title, title_font, Corner::TopLeft, 12 * s, -10 * s, TextAnchor::LeftTop);
    addTextPlate(title_text);
    p.add(title_text);
    p.titles = {{title_text, title, title_font}};
    if (!options.compact) {
      OverlayFont subtitle_font;
      subtitle_font.size_px = scaledFontPx(13, s);
      subtitle_font.rgb = {0.25, 0.25, 0.3};
      auto subtitle_text = makeOverlayText(subtitle, subtitle_font, Corner::TopLeft, 12 * s,
                                           -36 * s, TextAnchor::LeftTop);
      addTextPlate(subtitle_text);
      p.add(subtitle_text);
      p.titles.emplace_back(subtitle_text, subtitle, subtitle_font);
    }
  }
  resetCamera();
}

void TrackScene::resetCamera() {
  Parts& p = *parts_;
  if (!p.renderer) return;
  double b[6];
  std::copy(std::begin(p.metrics.used_bounds), std::end(p.metrics.used_bounds), b);
  // A single fix, or a track along one axis, still needs a box to fit.
  const double used_diagonal = std::hypot(b[1] - b[0], b[3] - b[2], b[5] - b[4]);
  const double pad = 0.05 * (used_diagonal > 0.0 ? used_diagonal : p.metrics.diagonal_m);
  for (int c = 0; c < 2; ++c) {
    if (b[2 * c + 1] - b[2 * c] < pad) {
      b[2 * c] -= pad;
      b[2 * c + 1] += pad;
    }
  }
  const double centre[3] = {0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])};
  const double e = kViewElevationDeg * kPi / 180.0;
  vtkCamera* camera = p.renderer->GetActiveCamera();
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0], centre[1] - std::cos(e), centre[2] + std::sin(e));
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->OrthogonalizeViewUp();
  p.renderer->ResetCamera(b);
  // Glyphs reach beyond the fixes' centres.
  const double r = chooseFlaggedGlyphRadius_m(p.metrics.glyph_radius_m, p.metrics.diagonal_m);
  for (int c = 0; c < 6; ++c) b[c] += (c % 2 ? r : -r);
  // The title and the HUD's read-outs sit at the top left, the scale bar (and time bar) at the
  // bottom. The legend takes the top-right corner, the north arrow under it: the track goes
  // either left of them or below them, whichever lets it be drawn larger.
  const int* size = p.renderer->GetSize();
  const double s = p.options.overlay_scale;
  const double legend_w = p.legend.widthPx() > 0 ? p.legend.widthPx() + 16.0 * s : 0.0;
  const double legend_h = p.legend.heightPx() > 0 ? p.legend.heightPx() + 80.0 * s : 0.0;
  const double w = std::max(size[0], 1), h = std::max(size[1], 1);
  const double title_px = p.options.show_title ? (p.options.compact ? 34.0 : 56.0) * s : 0.0;
  const double top_px = std::max(title_px, p.options.reserved_top_px) + 8.0 * s;
  const double bottom_px =
      std::max(p.options.reserved_bottom_px, p.options.show_time_bar ? 70.0 * s : 0.0) + 8.0 * s;
  const double y_lo = std::min(-1.0 + 2.0 * bottom_px / h, -0.2);
  const double y_top = std::max(1.0 - 2.0 * top_px / h, y_lo + 0.4);
  const ViewBox left_of_legend{-0.95, std::max(-0.5, 0.95 - 2.0 * legend_w / w), y_lo, y_top};
  const ViewBox below_legend{-0.95, 0.95, y_lo,
                             std::max(y_lo + 0.3, std::min(y_top, 1.0 - 2.0 * legend_h / h))};
  vtkNew<vtkCamera> start;
  start->DeepCopy(camera);
  fitCameraToBox(p.renderer, b, left_of_legend);
  vtkNew<vtkCamera> left;
  left->DeepCopy(camera);
  camera->DeepCopy(start);
  fitCameraToBox(p.renderer, b, below_legend);
  if (left->GetDistance() < camera->GetDistance()) camera->DeepCopy(left);
  p.renderer->ResetCameraClippingRange();
}

std::size_t TrackScene::excludedOutside(const double m[16]) const {
  const Parts& p = *parts_;
  if (!p.table || !p.prepared) return 0;
  std::size_t outside = 0;
  for (std::size_t i = 0; i < p.table->size(); ++i) {
    if (p.table->used[i]) continue;
    const auto& w = p.prepared->positions[i];
    if (!std::isfinite(w[0])) continue;
    // Row-major 4x4 times (x, y, z, 1): clip coordinates; inside when |x|, |y| <= w > 0.
    double clip[4];
    for (int r = 0; r < 4; ++r)
      clip[r] = m[4 * r] * w[0] + m[4 * r + 1] * w[1] + m[4 * r + 2] * w[2] + m[4 * r + 3];
    outside += !(clip[3] > 0.0 && std::abs(clip[0]) <= clip[3] && std::abs(clip[1]) <= clip[3]);
  }
  return outside;
}

bool TrackScene::focusOnFix(std::size_t fix_index) {
  Parts& p = *parts_;
  if (!p.renderer || !p.prepared || fix_index >= p.prepared->positions.size()) return false;
  const auto& target = p.prepared->positions[fix_index];
  if (!std::isfinite(target[0])) return false;
  vtkCamera* camera = p.renderer->GetActiveCamera();
  double focal[3], position[3];
  camera->GetFocalPoint(focal);
  camera->GetPosition(position);
  camera->SetFocalPoint(target.data());
  camera->SetPosition(target[0] + position[0] - focal[0], target[1] + position[1] - focal[1],
                      target[2] + position[2] - focal[2]);
  p.renderer->ResetCameraClippingRange();
  return true;
}

void TrackScene::highlightFix(std::optional<std::size_t> fix_index) {
  Parts& p = *parts_;
  if (!p.halo) return;
  p.halo_points->Reset();
  if (fix_index && p.prepared && *fix_index < p.prepared->positions.size() &&
      std::isfinite(p.prepared->positions[*fix_index][0])) {
    // The halo stands at its fix and its one point at the actor's origin: exact anywhere.
    const auto& at = p.prepared->positions[*fix_index];
    p.halo->SetPosition(at[0], at[1], at[2]);
    p.halo_points->InsertNextPoint(0.0, 0.0, 0.0);
  }
  p.halo_points->Modified();
  p.halo_data->Modified();
  p.halo->SetVisibility(p.halo_points->GetNumberOfPoints() > 0);
}

std::optional<FlagFamily> TrackScene::legendFamilyAt(int x_px, int y_px) const {
  const Parts& p = *parts_;
  if (!p.renderer) return std::nullopt;
  const int* size = p.renderer->GetSize();
  const LegendEntry* entry = p.legend.entryAt(x_px, y_px, size[0], size[1]);
  return entry ? entry->family : std::nullopt;
}

}  // namespace sharksim::render
