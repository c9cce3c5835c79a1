#include "core/path/Path.h"

#include "core/path/GroundMetrics.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace sharksim {
namespace {

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

PathTiming pathTimingFromName(const std::string& name) {
  if (name == "distance") return PathTiming::Distance;
  if (name == "marker") return PathTiming::Marker;
  throw std::invalid_argument("unknown timing '" + name + "'; expected distance or marker");
}

Path::Path(const QcTable& table, const SpaceCurveOptions& spline, PathTimings* timings,
           PathTiming timing)
    : timing_(timing) {
  if (table.summary.used == 0)
    throw std::invalid_argument("no used fixes: nothing to build a path from");
  if (table.size() > UINT32_MAX) throw std::length_error("more than 2^32 fixes in one track");
  auto start = std::chrono::steady_clock::now();
  BigVector<double> times;
  times.reserve(table.summary.used);
  knot_rows_.reserve(table.summary.used);
  for (std::size_t row = 0; row < table.size(); ++row) {
    if (!table.used[row]) continue;
    // Used fixes have distinct times (duplicates are excluded), but a user override can bring a
    // same-time fix back: keep the first, as QC does.
    if (!times.empty() && !(table.t_s(row) > times.back())) continue;
    times.push_back(table.t_s(row));
    knot_rows_.push_back(static_cast<std::uint32_t>(row));
  }
  time_ = TimeCurve(std::move(times));
  if (timings) timings->time_curve_ms = msSince(start);

  start = std::chrono::steady_clock::now();
  BigVector<glm::dvec3> knots;
  knots.reserve(knot_rows_.size());
  for (std::uint32_t row : knot_rows_) {
    const Fix& f = table.fixes[row];
    knots.emplace_back(f.x_m, f.y_m, f.z_m);
  }
  space_ = SpaceCurve(std::move(knots), spline);
  if (timings) timings->space_curve_ms = msSince(start);

  start = std::chrono::steady_clock::now();
  if (table.coordinates == CoordinateKind::Geographic) geo_ = table.geo_frame;
  arc_ = geo_ ? ArcLengthTable(space_, groundMetrics(space_, *geo_)) : ArcLengthTable(space_);
  if (timing_ == PathTiming::Distance) distance_ = DistanceCurve(distanceKnots());
  if (timings) timings->arc_length_ms = msSince(start);
}

double Path::marker(double t_s, TimeCurve::Cursor* cursor) const {
  return cursor ? time_.marker(t_s, *cursor) : time_.marker(t_s);
}

double Path::distanceAtMarker_m(double marker) const {
  if (space_.segmentCount() == 0) return 0.0;
  const double clamped = std::clamp(marker, 0.0, static_cast<double>(space_.segmentCount()));
  std::size_t segment = static_cast<std::size_t>(clamped);
  if (segment >= space_.segmentCount()) segment = space_.segmentCount() - 1;
  const double progress = clamped - static_cast<double>(segment);
  return arc_.segmentStart_m(segment) + progress * arc_.segmentLength_m(segment);
}

double Path::markerAtDistance(double s_m, std::size_t* segment_hint) const {
  if (space_.segmentCount() == 0 || s_m <= 0.0) return 0.0;
  if (s_m >= arc_.totalLength_m()) return static_cast<double>(space_.segmentCount());
  const std::size_t segment =
      segment_hint ? arc_.segmentAt(s_m, *segment_hint) : arc_.segmentAt(s_m);
  const double length_m = arc_.segmentLength_m(segment);
  const double fraction =
      length_m > 0.0 ? std::clamp((s_m - arc_.segmentStart_m(segment)) / length_m, 0.0, 1.0) : 0.0;
  return static_cast<double>(segment) + fraction;
}

double Path::distanceAt_m(double t_s, TimeCurve::Cursor* cursor) const {
  if (timing_ == PathTiming::Distance)
    return distance_.distance_m(distanceKnots(), t_s, cursor ? &cursor->segment : nullptr);
  return distanceAtMarker_m(marker(t_s, cursor));
}

double Path::speedAt_m_s(double t_s, TimeCurve::Cursor* cursor) const {
  if (space_.segmentCount() == 0 || t_s < startTime_s() || t_s > endTime_s()) return 0.0;
  if (timing_ == PathTiming::Distance)
    return distance_.speed_m_s(distanceKnots(), t_s, cursor ? &cursor->segment : nullptr);
  const double m = marker(t_s, cursor);
  std::size_t segment = static_cast<std::size_t>(m);
  if (segment >= space_.segmentCount()) segment = space_.segmentCount() - 1;
  return arc_.segmentLength_m(segment) * time_.markerRate_per_s(t_s);
}

Path::Point Path::locate(double s_m, std::size_t* segment_hint) const {
  const std::size_t segments = space_.segmentCount();
  if (segments == 0) return {knotCount() ? space_.knot(0) : glm::dvec3(0.0), glm::dvec3(0.0)};
  const double total = arc_.totalLength_m();
  auto straightOn = [](const glm::dvec3& from, const glm::dvec3& tangent, double distance) {
    const double length = glm::length(tangent);
    if (!(length > 0.0)) return Point{from, glm::dvec3(0.0)};
    const glm::dvec3 direction = tangent / length;
    return Point{from + direction * distance, direction};
  };
  if (s_m <= 0.0) return straightOn(space_.knot(0), space_.tangentOut(0), s_m);
  if (s_m >= total)
    return straightOn(space_.knot(segments), space_.tangentIn(segments), s_m - total);
  const std::size_t segment =
      segment_hint ? arc_.segmentAt(s_m, *segment_hint) : arc_.segmentAt(s_m);
  if (segment_hint) *segment_hint = segment;
  const HermiteSegment h = space_.segment(segment);
  const double u = arc_.parameterAt(h, segment, s_m - arc_.segmentStart_m(segment));
  const glm::dvec3 d = h.derivative(u);
  const double speed = glm::length(d);
  return {h.position(u), speed > 0.0 ? d / speed : glm::dvec3(0.0)};
}

GroundMap Path::groundMapAt(const glm::dvec3& position) const {
  return geo_ ? sharksim::groundMapAt(*geo_, position.x, position.y) : GroundMap{};
}

std::size_t Path::memoryBytes() const {
  return time_.memoryBytes() + distance_.memoryBytes() + space_.memoryBytes() + arc_.memoryBytes() +
         knot_rows_.capacity() * sizeof(std::uint32_t);
}

}  // namespace sharksim
