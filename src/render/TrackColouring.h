// The colour maps of the playback path (SPEC 10): knots passed and ahead of the shark, time,
// speed and QC flag family. Kept apart from the path's geometry so the legend, a colour bar and
// tests can ask "what colour is this" without building any VTK geometry.
#pragma once

#include <cstdint>
#include <string>

#include <vtkSmartPointer.h>

#include "core/track/QcTable.h"
#include "render/FlagStyle.h"

class vtkColorTransferFunction;
class vtkLookupTable;
class vtkMapper;
class vtkProperty;
class vtkScalarBarActor;
class vtkScalarsToColors;

namespace sharksim::render {

enum class PathColouring {
  Knots,  // the thesis's: passed red, ahead white -> yellow -> green -> black (playback default)
  Time,   // viridis over the track's duration, as the static scene
  Speed,  // a perceptual ramp over [0, speedColourMax_m_s]
  Qc,     // neutral, with the segment into a flagged knot in its flag family's colour
};

// How far ahead of the shark the Knots colours reach, in knots (not metres or seconds: the
// thesis counts knots, and a knot count reads the same on an AUV track and an Argos one).
// White at the shark, yellow at +yellow_knots, green at +green_knots, fading to black at
// +black_knots and black beyond.
// "knots", "time", "speed", "qc": the names of --colour and of the settings file.
const char* pathColouringName(PathColouring colouring);
// The colouring of a name; Knots for anything else (callers validate names they take in).
PathColouring pathColouringFromName(const std::string& name);

struct KnotsHorizon {
  double yellow_knots = 8.0;
  double green_knots = 24.0;
  double black_knots = 48.0;
};

constexpr Rgb8 kPassedColour{220, 20, 20};
constexpr Rgb8 kSharkColour{255, 255, 255};
constexpr Rgb8 kNearColour{255, 215, 0};  // yellow
constexpr Rgb8 kMidColour{0, 180, 60};    // green
constexpr Rgb8 kFarColour{0, 0, 0};
// Qc mode's path: grey-blue, far from every flag family's colour and from the background.
constexpr Rgb8 kQcPathColour{96, 112, 140};

// The Knots colour `knots_ahead` knots ahead of the shark (negative: already passed).
Rgb8 knotsColour(double knots_ahead, const KnotsHorizon& horizon = {});

// A lookup table over the marker scalar for the knots in [marker, marker + black_knots];
// below that range red, above black. `setKnotsWindow` moves it each frame for a few writes.
vtkSmartPointer<vtkLookupTable> makeKnotsLookupTable(const KnotsHorizon& horizon);
void setKnotsWindow(vtkLookupTable* table, double marker_now, const KnotsHorizon& horizon);

// Top of the speed ramp: the 99th percentile of the used fixes' speeds (one fast outlier must
// not wash the ramp out), capped at the QC speed filter's vmax; 1 m/s without any speed.
double speedColourMax_m_s(const QcTable& table);
vtkSmartPointer<vtkColorTransferFunction> makeSpeedColourFunction(double max_m_s);
// A colour bar for `colours`, titled "speed (m/s)".
vtkSmartPointer<vtkScalarBarActor> makeSpeedScalarBar(vtkScalarsToColors* colours);

// Qc mode's categories: 0 for a plain knot, 1 + index into flagFamilyStyles() for a flagged one.
float qcCategory(std::uint32_t flags);
vtkSmartPointer<vtkLookupTable> makeQcLookupTable();

// Point arrays of the path's polydata that the colourings map.
constexpr const char* kMarkerArray = "marker";    // knot index + progress
constexpr const char* kPathTimeArray = "time_s";  // since the first fix
constexpr const char* kPathSpeedArray = "speed_m_s";
constexpr const char* kQcArray = "qc";  // qcCategory of the knot a segment leads into

// How one piece of path is painted this frame. Only Mapped goes through a lookup table; the
// Knots mode paints pieces wholly behind or wholly beyond the horizon flat, so moving the
// horizon re-maps only the piece or two it lies in.
enum class PathPaint { Unset, Mapped, Passed, Far };

// The colour maps of one track, shared by all pieces of its path.
class PathColourMaps {
 public:
  PathColourMaps();
  void build(double duration_s, double speed_max_m_s, const KnotsHorizon& horizon);
  void setMarker(double marker_now);
  PathPaint paintFor(PathColouring colouring, float marker_min, float marker_max) const;
  // Points `mapper` at the table and array of `colouring`, or paints `property` flat.
  void apply(PathColouring colouring, PathPaint paint, vtkMapper* mapper,
             vtkProperty* property) const;
  vtkScalarsToColors* speedColours() const;

 private:
  KnotsHorizon horizon_;
  double marker_now_ = 0.0;
  vtkSmartPointer<vtkLookupTable> knots_, qc_;
  vtkSmartPointer<vtkColorTransferFunction> time_, speed_;
};

}  // namespace sharksim::render
