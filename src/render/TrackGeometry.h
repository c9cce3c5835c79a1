// The QC table turned into VTK poly data, one data set per way a part of the track is drawn.
// Pure geometry: no actors, no colours other than the per-fix flag colours.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include <vtkSmartPointer.h>

#include "core/track/PositionBox.h"
#include "core/track/QcTable.h"

class vtkPolyData;

namespace sharksim::render {

// Name of the point array holding time since the first fix, in the scene's time unit.
inline constexpr const char* kTimeArray = "time";
// Name of the RGB point array of glyph colours (unsigned char).
inline constexpr const char* kColourArray = "colour";

// The fixes as glyphs: plain used fixes (kTimeArray), flagged used fixes and excluded ones
// (kColourArray each).
struct FixGlyphSets {
  vtkSmartPointer<vtkPolyData> plain, flagged_used, excluded;
};

// Every point of the geometry is relative to `origin` (drawn by an actor standing there): float
// rounding then grows with the distance from the origin, not from the track's first fix.
struct TrackGeometry {
  vtkSmartPointer<vtkPolyData> path;  // polylines through used fixes, broken at gaps; kTimeArray
  vtkSmartPointer<vtkPolyData> gaps;  // dashes along each segment into a gap_before fix
  vtkSmartPointer<vtkPolyData> raw;   // one polyline through every fix with a position
  vtkSmartPointer<vtkPolyData> plain_fixes;   // used fixes without flags; kTimeArray
  vtkSmartPointer<vtkPolyData> flagged_used;  // used fixes with flags (gaps, time reversals)
  vtkSmartPointer<vtkPolyData> excluded;      // fixes the path does not use; kColourArray
  glm::dvec3 origin{0.0};
  double bounds[6] = {0, 0, 0, 0, 0, 0};  // of every fix with a position, world metres
  bool has_bounds = false;
};

// `seconds_per_unit` scales t_s into kTimeArray; `dash_length_m` is the length of one dash
// (and of one space) of a gap. `plain_stride` > 1 keeps every n-th plain fix only (flagged and
// excluded fixes are always kept): a million sub-pixel beads cost more than they show.
TrackGeometry buildTrackGeometry(const QcTable& table, double seconds_per_unit,
                                 double dash_length_m, std::size_t plain_stride = 1,
                                 const glm::dvec3& origin = glm::dvec3(0.0));

// The glyphs of the fixes `only` lists (indices into the table; all fixes when null), relative
// to `origin`, every plain_stride-th plain one.
FixGlyphSets buildFixGlyphSets(const QcTable& table, double seconds_per_unit,
                               const glm::dvec3& origin, std::size_t plain_stride = 1,
                               const std::vector<std::size_t>* only = nullptr);

}  // namespace sharksim::render
