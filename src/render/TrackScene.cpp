#include "render/TrackScene.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkNew.h>
#include <vtkPointGaussianMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "core/track/QcFlags.h"
#include "core/util/TimeText.h"
#include "render/CameraFit.h"
#include "render/FixMarkers.h"
#include "render/GridPlane.h"
#include "render/Overlay2D.h"
#include "render/SceneLegend.h"
#include "render/TimeBar.h"
#include "render/TrackGeometry.h"

namespace sharksim::render {
namespace {

constexpr double kViewElevationDeg = 60.0;  // above the horizon, looking north
constexpr double kPi = 3.14159265358979323846;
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
                                       const std::vector<LegendEntry>& path_legend) {
  std::vector<LegendEntry> entries;
  if (path_legend.empty()) {
    entries.push_back({LegendGlyph::TimeLine, {0, 0, 0}, "path through used fixes", {}, false});
    entries.push_back({LegendGlyph::TimeDisc, {0, 0, 0}, "used fix", {}, false});
  } else {
    entries = path_legend;
  }
  if (geometry.gaps->GetNumberOfCells() > 0) {
    entries.push_back({LegendGlyph::DashedLine,
                       {90, 90, 90},
                       "gap over " + formatSpan(table.summary.gap_threshold_s),
                       {},
                       false});
  }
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
  return entries;
}

}  // namespace

double chooseMarkerRadius_m(double median_step_m, double diagonal_m) {
  if (!(diagonal_m > 0.0)) diagonal_m = 1.0;
  const double from_step = median_step_m > 0.0 ? 0.4 * median_step_m : diagonal_m / 200.0;
  return std::clamp(from_step, diagonal_m / 500.0, diagonal_m / 110.0);
}

double chooseFlaggedMarkerRadius_m(double marker_radius_m, double diagonal_m) {
  return std::max(1.7 * marker_radius_m, diagonal_m / 170.0);
}

struct TrackScene::Parts {
  vtkSmartPointer<vtkRenderer> renderer;
  std::vector<vtkSmartPointer<vtkProp>> props;
  std::shared_ptr<const TrackScenePrep> prepared;
  SceneMetrics metrics;
  SceneLegend legend;
  vtkSmartPointer<vtkActor> plain_markers;
  std::vector<std::pair<vtkActor*, double>> markers;  // every marker actor, its built radius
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
vtkActor* TrackScene::plainMarkers() const {
  return parts_->plain_markers;
}

void TrackScene::setPlainMarkerScale(double factor) {
  Parts& p = *parts_;
  if (!p.plain_markers) return;
  p.plain_markers->SetVisibility(factor > 0.0);
  auto* mapper = vtkPointGaussianMapper::SafeDownCast(p.plain_markers->GetMapper());
  const double radius_m = p.metrics.marker_radius_m * factor;
  if (factor > 0.0 && mapper->GetScaleFactor() != radius_m) mapper->SetScaleFactor(radius_m);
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
    const std::string cut =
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
  // From x = 12 to 8 px short of the legend (10 px from the right edge), or of the edge.
  const int legend_px = p.legend.widthPx() > 0 ? p.legend.widthPx() + 10 + 8 : 12;
  const int room_px = viewport_width_px - 12 - legend_px;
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

void TrackScene::setMarkerScale(double factor) {
  if (!(factor > 0.0)) return;
  for (const auto& [actor, radius_m] : parts_->markers) {
    auto* mapper = vtkPointGaussianMapper::SafeDownCast(actor->GetMapper());
    if (mapper && mapper->GetScaleFactor() != radius_m * factor)
      mapper->SetScaleFactor(radius_m * factor);
  }
}

void TrackScene::clear() {
  if (parts_->renderer) {
    for (auto& prop : parts_->props) parts_->renderer->RemoveViewProp(prop);
  }
  Parts fresh;
  fresh.renderer = parts_->renderer;
  *parts_ = std::move(fresh);
}

namespace {

void setBackground(vtkRenderer* renderer) {
  renderer->GradientBackgroundOn();
  // Never pure white: white is the colour of gap markers and the legend box.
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
  // The extent first: gap dashes and marker sizes are fractions of its diagonal.
  double extent[6] = {0, 0, 0, 0, 0, 0};
  {
    bool first = true;
    for (const Fix& fix : table.fixes) {
      if (!hasPosition(fix)) continue;
      const double xyz[3] = {fix.x_m, fix.y_m, fix.z_m};
      for (int c = 0; c < 3; ++c) {
        extent[2 * c] = first ? xyz[c] : std::min(extent[2 * c], xyz[c]);
        extent[2 * c + 1] = first ? xyz[c] : std::max(extent[2 * c + 1], xyz[c]);
      }
      first = false;
    }
  }
  m.diagonal_m = std::hypot(extent[1] - extent[0], extent[3] - extent[2], extent[5] - extent[4]);
  if (!(m.diagonal_m > 0.0)) m.diagonal_m = 1.0;
  const std::size_t plain_stride =
      options.max_plain_markers > 0 && table.summary.used > options.max_plain_markers
          ? (table.summary.used + options.max_plain_markers - 1) / options.max_plain_markers
          : 1;
  prep->geometry =
      buildTrackGeometry(table, m.time_axis.seconds_per_unit, m.diagonal_m / 160.0, plain_stride);
  std::copy(std::begin(extent), std::end(extent), std::begin(m.bounds));
  m.marker_radius_m = chooseMarkerRadius_m(table.summary.median_step_m, m.diagonal_m);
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
  p.prepared = prepared;
  setBackground(renderer);
  SceneMetrics& m = p.metrics;
  m = prepared->metrics;
  const TrackGeometry& geometry = prepared->geometry;

  const double t_end = table.summary.duration_s / m.time_axis.seconds_per_unit;
  auto colours = makeTimeColourFunction(0.0, t_end);

  if (geometry.has_bounds) p.add(makeGridActor(planGrid(m.bounds)));
  if (options.show_path) p.add(makeLineActor(geometry.raw, 1.0, {0.6, 0.6, 0.62}));
  p.add(makeLineActor(geometry.gaps, 2.0, {0.35, 0.35, 0.35}));
  if (options.show_path) p.add(makeLineActor(geometry.path, 2.5, {0, 0, 0}, colours));
  const double r = m.marker_radius_m;
  const double flagged_r = chooseFlaggedMarkerRadius_m(r, m.diagonal_m);
  p.plain_markers = makeMarkerActor(geometry.plain_fixes, MarkerShape::Bead, r, colours);
  p.add(p.plain_markers);
  p.add(makeMarkerActor(geometry.flagged_used, MarkerShape::Disc, flagged_r));
  p.add(makeMarkerActor(geometry.excluded, MarkerShape::Ring, flagged_r));
  p.markers = {{p.plain_markers, r}};
  p.markers.push_back({vtkActor::SafeDownCast(p.props[p.props.size() - 2]), flagged_r});
  p.markers.push_back({vtkActor::SafeDownCast(p.props.back()), flagged_r});

  p.halo_points = vtkSmartPointer<vtkPoints>::New();
  p.halo_data = vtkSmartPointer<vtkPolyData>::New();
  p.halo_data->SetPoints(p.halo_points);
  p.halo = makeMarkerActor(p.halo_data, MarkerShape::Halo, flagged_r * 1.8);
  p.halo->VisibilityOff();
  p.add(p.halo);
  p.markers.push_back({p.halo, flagged_r * 1.8});

  const std::vector<std::size_t>& family_counts = prepared->family_counts;
  if (options.show_legend) {
    p.legend = SceneLegend(legendEntries(table, geometry, family_counts, options.path_legend));
    for (const auto& prop : p.legend.props()) p.add(prop);
  }
  if (options.show_time_bar) {
    for (const auto& prop : makeTimeBar(m.time_axis, t_end)) p.add(prop);
  }

  const std::size_t flagged = prepared->flagged;
  const std::string subtitle =
      std::to_string(table.size()) + " fixes, " + std::to_string(table.summary.used) + " used, " +
      std::to_string(flagged) + " flagged   |   " + formatSpan(table.summary.duration_s) +
      "   |   grid " + formatDistance(m.grid_spacing_m);
  if (options.show_title) {
    OverlayFont title_font;
    title_font.size_px = 18;
    title_font.bold = true;
    OverlayFont subtitle_font;
    subtitle_font.rgb = {0.25, 0.25, 0.3};
    auto title_actor =
        makeOverlayText(title, title_font, Corner::TopLeft, 12, -10, TextAnchor::LeftTop);
    auto subtitle_actor =
        makeOverlayText(subtitle, subtitle_font, Corner::TopLeft, 12, -36, TextAnchor::LeftTop);
    p.add(title_actor);
    p.add(subtitle_actor);
    p.titles = {{title_actor, title, title_font}, {subtitle_actor, subtitle, subtitle_font}};
  }
  resetCamera();
}

void TrackScene::resetCamera() {
  Parts& p = *parts_;
  if (!p.renderer) return;
  double b[6];
  std::copy(std::begin(p.metrics.bounds), std::end(p.metrics.bounds), b);
  // A single fix, or a track along one axis, still needs a box to fit.
  const double pad = 0.05 * p.metrics.diagonal_m;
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
  // Markers reach beyond the fixes' centres.
  const double r = chooseFlaggedMarkerRadius_m(p.metrics.marker_radius_m, p.metrics.diagonal_m);
  for (int c = 0; c < 6; ++c) b[c] += (c % 2 ? r : -r);
  // The title sits above, the time bar below. The legend takes the top-right corner: the track
  // goes either left of it or below it, whichever lets it be drawn larger.
  const int* size = p.renderer->GetSize();
  const double legend_w = p.legend.widthPx() > 0 ? p.legend.widthPx() + 16.0 : 0.0;
  const double legend_h = p.legend.heightPx() > 0 ? p.legend.heightPx() + 16.0 : 0.0;
  const double w = std::max(size[0], 1), h = std::max(size[1], 1);
  const ViewBox left_of_legend{-0.95, std::max(-0.5, 0.95 - 2.0 * legend_w / w), -0.72, 0.8};
  const ViewBox below_legend{-0.95, 0.95, -0.72,
                             std::max(-0.3, std::min(0.8, 1.0 - 2.0 * legend_h / h))};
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
    p.halo_points->InsertNextPoint(p.prepared->positions[*fix_index].data());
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
