// Arc length along the space curve, and its inverse (thesis 4.2.3, SPEC 7).
//
// The thesis samples every segment 100 times into a table of chord lengths (1.6 kB per fix).
// Here each segment stores its cumulative start length (8 bytes) and the subdivision its
// Gauss-Legendre quadrature needed (1 byte); lengths inside a segment are integrated on demand
// and inverted by safeguarded Newton steps, to far better than 1 mm.
#pragma once

#include <array>
#include <cstdint>

#include "core/path/SpaceCurve.h"

namespace sharksim {

// The horizontal metric at a point of the plane: a displacement (dx, dy, dz) there is
// sqrt(xx dx^2 + 2 xy dx dy + yy dy^2 + dz^2) long on the ground. A lon/lat track's plane is a
// projection: its metric is the projection's (GroundMap), which the path measures lengths in.
using SegmentMetric = std::array<float, 3>;  // xx, xy, yy

class ArcLengthTable {
 public:
  ArcLengthTable() = default;
  explicit ArcLengthTable(const SpaceCurve& curve);
  // Lengths in a metric that varies along the curve: 2 n + 1 values for n segments, at every
  // knot (even indices) and every segment's middle (odd), interpolated quadratically along each
  // segment; empty means the plane's own.
  ArcLengthTable(const SpaceCurve& curve, BigVector<SegmentMetric> metrics);

  double totalLength_m() const { return cumulative_m_.empty() ? 0.0 : cumulative_m_.back(); }
  double segmentStart_m(std::size_t segment) const { return cumulative_m_[segment]; }
  // Every segment's start, and the total last: one entry a knot.
  const BigVector<double>& cumulative_m() const { return cumulative_m_; }
  double segmentLength_m(std::size_t segment) const {
    return cumulative_m_[segment + 1] - cumulative_m_[segment];
  }
  // Segment holding distance s (clamped to the path), by binary search; with a hint (the
  // segment of a nearby distance), by walking a few segments from it first.
  std::size_t segmentAt(double s_m) const;
  std::size_t segmentAt(double s_m, std::size_t hint) const;

  // Length of segment `segment` from u = 0 to u.
  double lengthTo_m(const SpaceCurve& curve, std::size_t segment, double u) const;
  // The parameter u at distance `s_in_segment_m` from the segment's start.
  double parameterAt(const SpaceCurve& curve, std::size_t segment, double s_in_segment_m) const;
  // The same, for a caller that has the segment's Hermite data already (curve.segment(segment)):
  // the curve computes its tangents when asked, so asking twice costs twice.
  double parameterAt(const HermiteSegment& hermite, std::size_t segment,
                     double s_in_segment_m) const;

  std::size_t memoryBytes() const;

 private:
  BigVector<double> cumulative_m_;    // knot count entries: where each segment starts; last = total
  BigVector<std::uint8_t> levels_;    // 2^level Gauss-Legendre panels per segment
  BigVector<SegmentMetric> metrics_;  // empty: plane lengths; else knots and middles
  const SegmentMetric* metricOf(std::size_t segment) const {
    return metrics_.empty() ? nullptr : &metrics_[2 * segment];
  }
};

}  // namespace sharksim
