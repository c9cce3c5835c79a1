// The reconstructed path of one individual: time curve, space curve and arc length together,
// built from the used fixes of a QC table. Answers "where is the shark at clock time t".
#pragma once

#include <glm/vec3.hpp>

#include <optional>
#include <vector>

#include <cstdint>
#include <string>

#include "core/path/ArcLengthTable.h"
#include "core/path/DistanceCurve.h"
#include "core/path/SpaceCurve.h"
#include "core/path/TimeCurve.h"
#include "core/track/GroundMap.h"
#include "core/track/QcTable.h"

namespace sharksim {

// How clock time becomes distance along the path.
enum class PathTiming {
  // PCHIP of distance against time through the knots (default): the speed is continuous and a
  // steady swimmer between irregular fixes stays steady.
  Distance,
  // The thesis's pipeline: the time curve's marker, progress mapped to segment length (SPEC 7);
  // the speed steps at knots where neighbouring segments differ in length.
  Marker,
};
PathTiming pathTimingFromName(const std::string& name);  // "distance", "marker"

struct PathTimings {
  double time_curve_ms = 0.0;
  double space_curve_ms = 0.0;
  double arc_length_ms = 0.0;
};

class Path {
 public:
  Path() = default;
  // Knots are the used fixes (QcTable::usedRows) at their t_s; throws std::invalid_argument when
  // fewer than one fix is used.
  Path(const QcTable& table, const SpaceCurveOptions& spline, PathTimings* timings = nullptr,
       PathTiming timing = PathTiming::Distance);

  std::size_t knotCount() const { return space_.knotCount(); }
  double startTime_s() const { return time_.startTime_s(); }
  double endTime_s() const { return time_.endTime_s(); }
  double totalLength_m() const { return arc_.totalLength_m(); }
  // Row of the QC table each knot came from.
  const BigVector<std::uint32_t>& knotRows() const { return knot_rows_; }

  // Location marker at clock time t (knot index + progress), and the distance along the path it
  // stands for: progress maps to a fraction of its segment's length (SPEC 7), so constant
  // progress is constant speed within a segment instead of pulsing with |dP/du|.
  double marker(double t_s, TimeCurve::Cursor* cursor = nullptr) const;
  double distanceAtMarker_m(double marker) const;
  // Its inverse: the knot index plus the fraction of that segment's length at distance s, the
  // marker the drawn path's colours count in. Equal to marker(t) under the marker timing; under
  // the distance timing the two differ by up to a segment's fraction, kilometres on Argos tracks.
  double markerAtDistance(double s_m, std::size_t* segment_hint = nullptr) const;
  // Distance along the path at clock time t, by the path's timing.
  double distanceAt_m(double t_s, TimeCurve::Cursor* cursor = nullptr) const;
  // d(distance)/dt at time t (exact, not a finite difference).
  double speedAt_m_s(double t_s, TimeCurve::Cursor* cursor = nullptr) const;
  PathTiming timing() const { return timing_; }

  // A point at a distance along the path: position and unit direction of travel (zero where the
  // path stands still). Beyond either end the path continues straight along its end tangent, so
  // look-ahead points near the end still give a heading. `segment_hint`, when given, is the
  // segment of a nearby distance and is updated: playback then needs no binary search.
  struct Point {
    glm::dvec3 position{0.0};
    glm::dvec3 direction{0.0};
  };
  Point locate(double s_m, std::size_t* segment_hint = nullptr) const;
  glm::dvec3 positionAtDistance(double s_m) const { return locate(s_m).position; }

  // Lon/lat input: the plane is the table's projection (QcTable::geo_frame), lengths along the
  // path are measured on the ellipsoid (each segment in its projection's metric), and
  // groundMapAt gives true bearings. Local metres: the plane is the ground.
  bool geographic() const { return geo_.has_value(); }
  GroundMap groundMapAt(const glm::dvec3& position) const;

  const TimeCurve& timeCurve() const { return time_; }
  const SpaceCurve& spaceCurve() const { return space_; }
  const ArcLengthTable& arcLength() const { return arc_; }
  std::size_t memoryBytes() const;

 private:
  // The distance curve's knots: the time curve's times and the arc lengths at the knots.
  DistanceKnots distanceKnots() const { return {time_.knotTimes_s(), arc_.cumulative_m()}; }

  PathTiming timing_ = PathTiming::Distance;
  TimeCurve time_;
  DistanceCurve distance_;
  SpaceCurve space_;
  ArcLengthTable arc_;
  BigVector<std::uint32_t> knot_rows_;  // 4 bytes: QC tables index fixes with 32-bit rows too
  std::optional<GeoFrame> geo_;
};

}  // namespace sharksim
