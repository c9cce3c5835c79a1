#include "render/TrackColouring.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <vtkColorTransferFunction.h>
#include <vtkLookupTable.h>
#include <vtkMapper.h>
#include <vtkProperty.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>

#include "render/TimeColours.h"

namespace sharksim::render {

const char* pathColouringName(PathColouring colouring) {
  switch (colouring) {
    case PathColouring::Time:
      return "time";
    case PathColouring::Speed:
      return "speed";
    case PathColouring::Qc:
      return "qc";
    case PathColouring::Knots:
      break;
  }
  return "knots";
}

PathColouring pathColouringFromName(const std::string& name) {
  for (PathColouring c : {PathColouring::Time, PathColouring::Speed, PathColouring::Qc})
    if (name == pathColouringName(c)) return c;
  return PathColouring::Knots;
}
namespace {

constexpr int kKnotsTableSize = 256;

std::array<double, 4> unitRgba(const Rgb8& c) {
  return {c[0] / 255.0, c[1] / 255.0, c[2] / 255.0, 1.0};
}

Rgb8 mix(const Rgb8& a, const Rgb8& b, double w) {
  Rgb8 out{};
  for (int c = 0; c < 3; ++c)
    out[c] = static_cast<std::uint8_t>(std::lround((1.0 - w) * a[c] + w * b[c]));
  return out;
}

// matplotlib's plasma at 9 stops: perceptually uniform like the time ramp, but purple to
// orange rather than purple to green, so a speed picture is not mistaken for a time picture.
constexpr std::array<std::array<double, 3>, 9> kPlasma{{
    {0.050383, 0.029803, 0.527975},
    {0.287076, 0.010855, 0.627295},
    {0.494877, 0.011990, 0.657865},
    {0.665129, 0.138566, 0.605942},
    {0.798216, 0.280197, 0.469538},
    {0.902323, 0.425751, 0.354906},
    {0.973416, 0.585761, 0.251540},
    {0.994141, 0.767433, 0.130661},
    {0.940015, 0.975158, 0.131326},
}};

}  // namespace

Rgb8 knotsColour(double knots_ahead, const KnotsHorizon& h) {
  if (knots_ahead < 0.0) return kPassedColour;
  if (knots_ahead > h.black_knots) return kFarColour;
  if (knots_ahead <= h.yellow_knots)
    return mix(kSharkColour, kNearColour, knots_ahead / h.yellow_knots);
  if (knots_ahead <= h.green_knots)
    return mix(kNearColour, kMidColour,
               (knots_ahead - h.yellow_knots) / (h.green_knots - h.yellow_knots));
  return mix(kMidColour, kFarColour,
             (knots_ahead - h.green_knots) / (h.black_knots - h.green_knots));
}

vtkSmartPointer<vtkLookupTable> makeKnotsLookupTable(const KnotsHorizon& horizon) {
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->SetNumberOfTableValues(kKnotsTableSize);
  const auto below = unitRgba(kPassedColour), above = unitRgba(kFarColour);
  table->SetBelowRangeColor(below.data());
  table->SetAboveRangeColor(above.data());
  table->UseBelowRangeColorOn();
  table->UseAboveRangeColorOn();
  setKnotsWindow(table, 0.0, horizon);
  return table;
}

void setKnotsWindow(vtkLookupTable* table, double marker_now, const KnotsHorizon& horizon) {
  table->SetTableRange(marker_now, marker_now + horizon.black_knots);
  // vtkLookupTable::Build() regenerates a HSV ramp over values whose range changed after they
  // were inserted; writing the values after the range keeps ours (256 writes, no allocation).
  for (int i = 0; i < kKnotsTableSize; ++i) {
    const double ahead = (i + 0.5) / kKnotsTableSize * horizon.black_knots;
    const auto rgba = unitRgba(knotsColour(ahead, horizon));
    table->SetTableValue(i, rgba.data());
  }
}

double speedColourMax_m_s(const QcTable& table) {
  std::vector<double> speeds;
  speeds.reserve(table.size());
  for (std::size_t i = 0; i < table.size(); ++i) {
    const double v = table.speed_m_s.size() > i ? table.speed_m_s[i] : NAN;
    if (table.used[i] && std::isfinite(v) && v > 0.0) speeds.push_back(v);
  }
  if (speeds.empty()) return 1.0;
  const auto k = static_cast<std::size_t>(0.99 * (speeds.size() - 1));
  std::nth_element(speeds.begin(), speeds.begin() + k, speeds.end());
  double top = speeds[k];
  if (std::isfinite(table.options.vmax_m_s) && table.options.vmax_m_s > 0.0)
    top = std::min(top, table.options.vmax_m_s);
  return top > 0.0 ? top : 1.0;
}

vtkSmartPointer<vtkColorTransferFunction> makeSpeedColourFunction(double max_m_s) {
  auto function = vtkSmartPointer<vtkColorTransferFunction>::New();
  if (!(max_m_s > 0.0)) max_m_s = 1.0;
  for (std::size_t k = 0; k < kPlasma.size(); ++k) {
    const double f = static_cast<double>(k) / (kPlasma.size() - 1);
    function->AddRGBPoint(f * max_m_s, kPlasma[k][0], kPlasma[k][1], kPlasma[k][2]);
  }
  function->ClampingOn();  // faster than vmax reads as the top colour, not as missing
  return function;
}

vtkSmartPointer<vtkScalarBarActor> makeSpeedScalarBar(vtkScalarsToColors* colours) {
  auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
  bar->SetLookupTable(colours);
  bar->SetTitle("speed (m/s)");
  bar->SetNumberOfLabels(5);
  bar->SetLabelFormat("%.2g");
  bar->SetOrientationToHorizontal();
  bar->SetPosition(0.3, 0.02);
  bar->SetWidth(0.4);
  bar->SetHeight(0.08);
  for (vtkTextProperty* text : {bar->GetTitleTextProperty(), bar->GetLabelTextProperty()}) {
    text->SetColor(0.1, 0.1, 0.1);
    text->ShadowOff();
    text->ItalicOff();
  }
  return bar;
}

float qcCategory(std::uint32_t flags) {
  const auto family = glyphFamily(flags);
  if (!family || *family == FlagFamily::Invalid) return 0.0f;
  const auto& styles = flagFamilyStyles();
  for (std::size_t k = 0; k < styles.size(); ++k) {
    if (styles[k].family == *family) return static_cast<float>(k + 1);
  }
  return 0.0f;
}

vtkSmartPointer<vtkLookupTable> makeQcLookupTable() {
  const auto& styles = flagFamilyStyles();
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  const auto n = static_cast<int>(styles.size() + 1);
  table->SetNumberOfTableValues(n);
  // Centred on the integers, so category c maps to entry c exactly.
  table->SetTableRange(-0.5, n - 0.5);
  const auto plain = unitRgba(kQcPathColour);
  table->SetTableValue(0, plain.data());
  for (int k = 1; k < n; ++k) table->SetTableValue(k, unitRgba(styles[k - 1].colour).data());
  return table;
}

PathColourMaps::PathColourMaps() {
  build(1.0, 1.0, KnotsHorizon{});
}

void PathColourMaps::build(double duration_s, double speed_max_m_s, const KnotsHorizon& horizon) {
  horizon_ = horizon;
  knots_ = makeKnotsLookupTable(horizon);
  setKnotsWindow(knots_, marker_now_, horizon_);
  qc_ = makeQcLookupTable();
  time_ = makeTimeColourFunction(0.0, duration_s);
  speed_ = makeSpeedColourFunction(speed_max_m_s);
}

void PathColourMaps::setMarker(double marker_now) {
  marker_now_ = marker_now;
  setKnotsWindow(knots_, marker_now, horizon_);
}

PathPaint PathColourMaps::paintFor(PathColouring colouring, float marker_min,
                                   float marker_max) const {
  if (colouring != PathColouring::Knots) return PathPaint::Mapped;
  if (marker_max < marker_now_) return PathPaint::Passed;
  if (marker_min > marker_now_ + horizon_.black_knots) return PathPaint::Far;
  return PathPaint::Mapped;
}

void PathColourMaps::apply(PathColouring colouring, PathPaint paint, vtkMapper* mapper,
                           vtkProperty* property) const {
  if (paint != PathPaint::Mapped) {
    mapper->ScalarVisibilityOff();
    // A flat piece holds a table that never changes: a mapper's time includes its table's, so
    // holding the moving Knots table would rebuild every piece's buffers every frame.
    mapper->SetLookupTable(qc_);
    const auto rgb = toUnitRgb(paint == PathPaint::Passed ? kPassedColour : kFarColour);
    property->SetColor(rgb[0], rgb[1], rgb[2]);
    return;
  }
  struct Choice {
    vtkScalarsToColors* colours;
    const char* array;
  };
  const Choice choice = colouring == PathColouring::Knots   ? Choice{knots_, kMarkerArray}
                        : colouring == PathColouring::Time  ? Choice{time_, kPathTimeArray}
                        : colouring == PathColouring::Speed ? Choice{speed_, kPathSpeedArray}
                                                            : Choice{qc_, kQcArray};
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SetColorModeToMapScalars();
  mapper->UseLookupTableScalarRangeOn();
  mapper->SetLookupTable(choice.colours);
  mapper->SelectColorArray(choice.array);
  mapper->ScalarVisibilityOn();
}

vtkScalarsToColors* PathColourMaps::speedColours() const {
  return speed_;
}

}  // namespace sharksim::render
