// The QC table turned into VTK poly data, one data set per way a part of the track is drawn.
// Pure geometry: no actors, no colours other than the per-fix flag colours.
#pragma once

#include <vtkSmartPointer.h>

#include "core/track/QcTable.h"

class vtkPolyData;

namespace sharksim::render {

// Name of the point array holding time since the first fix, in the scene's time unit.
inline constexpr const char* kTimeArray = "time";
// Names of the plain fixes' knot index (position among the used fixes, the path's knot) and
// speed arrays, which the playback view colours markers by.
inline constexpr const char* kKnotArray = "knot";
inline constexpr const char* kSpeedArray = "speed";
// Name of the RGB point array of marker colours (unsigned char).
inline constexpr const char* kColourArray = "colour";

struct TrackGeometry {
  vtkSmartPointer<vtkPolyData> path;  // polylines through used fixes, broken at gaps; kTimeArray
  vtkSmartPointer<vtkPolyData> gaps;  // dashes along each segment into a gap_before fix
  vtkSmartPointer<vtkPolyData> raw;   // one polyline through every fix with a position
  vtkSmartPointer<vtkPolyData>
      plain_fixes;  // used fixes without flags; kTimeArray, kKnotArray, kSpeedArray
  vtkSmartPointer<vtkPolyData>
      flagged_used;  // used fixes with flags (gaps, time reversals); kColourArray
  vtkSmartPointer<vtkPolyData> excluded;  // fixes the path does not use; kColourArray
  double bounds[6] = {0, 0, 0, 0, 0, 0};  // of every fix with a position
  bool has_bounds = false;
};

// `seconds_per_unit` scales t_s into kTimeArray; `dash_length_m` is the length of one dash
// (and of one space) of a gap. `plain_stride` > 1 keeps every n-th plain fix only (flagged and
// excluded fixes are always kept): a million sub-pixel beads cost more than they show.
TrackGeometry buildTrackGeometry(const QcTable& table, double seconds_per_unit,
                                 double dash_length_m, std::size_t plain_stride = 1);

// Whether a fix has a position to draw (invalid fixes have NaN or out-of-range coordinates).
bool hasPosition(const Fix& fix);

}  // namespace sharksim::render
