#include "core/path/GroundMetrics.h"

#include <cmath>
#include <vector>
#include "core/util/ParallelHalves.h"

#include "core/track/GroundMap.h"

namespace sharksim {
namespace {

// Exact evaluations are at most this far apart along the track (by its chords). The azimuthal
// equidistant metric departs from 1 as (d / R)^2 / 3 at a distance d from the centre, so it
// changes by at most 2 d / (3 R^2) per metre: 1.3e-4 over a kilometre 8,000 km out, which bounds
// what interpolating across that kilometre can miss. Tracks of 100 m steps then need one exact
// evaluation (a geodesic problem, about 0.6 us) per ten fixes instead of two per fix.
constexpr double kExactSpacing_m = 1000.0;

SegmentMetric metricAt(const GeoFrame& frame, const glm::dvec3& p) {
  const GroundMap m = groundMapAt(frame, p.x, p.y);
  return {static_cast<float>(m.ex * m.ex + m.nx * m.nx),
          static_cast<float>(m.ex * m.ey + m.nx * m.ny),
          static_cast<float>(m.ey * m.ey + m.ny * m.ny)};
}

SegmentMetric mix(const SegmentMetric& a, const SegmentMetric& b, double f) {
  SegmentMetric m;
  for (int c = 0; c < 3; ++c) m[c] = static_cast<float>(a[c] + f * (b[c] - a[c]));
  return m;
}

}  // namespace

BigVector<SegmentMetric> groundMetrics(const SpaceCurve& space, const GeoFrame& frame) {
  BigVector<SegmentMetric> metrics;
  if (frame.projection != GeoProjection::AzimuthalEquidistant) return metrics;
  const std::size_t segments = space.segmentCount();
  if (segments == 0) return metrics;
  metrics.resize(2 * segments + 1);

  // Which knots are evaluated exactly: the first, the last, and the first after every
  // kExactSpacing_m of track; the middles of segments longer than that too (a long segment's
  // metric is quadratic through its ends and middle).
  std::vector<std::size_t> exact{0};
  std::vector<double> chord_m(segments + 1, 0.0);  // along the knots, cumulative
  for (std::size_t k = 0; k < segments; ++k) {
    const glm::dvec3 d = space.knot(k + 1) - space.knot(k);
    chord_m[k + 1] = chord_m[k] + std::hypot(d.x, d.y);
    if (chord_m[k + 1] - chord_m[exact.back()] >= kExactSpacing_m || k + 1 == segments) {
      exact.push_back(k + 1);
    }
  }
  forRangeInTwoHalves(exact.size(), 50000, [&](std::size_t begin, std::size_t end) {
    for (std::size_t e = begin; e < end; ++e) {
      metrics[2 * exact[e]] = metricAt(frame, space.knot(exact[e]));
    }
  });
  // Knots between two exact ones: linear along the track's chords.
  for (std::size_t e = 0; e + 1 < exact.size(); ++e) {
    const std::size_t a = exact[e], b = exact[e + 1];
    const double span = chord_m[b] - chord_m[a];
    for (std::size_t k = a + 1; k < b; ++k) {
      const double f = span > 0.0 ? (chord_m[k] - chord_m[a]) / span : 0.0;
      metrics[2 * k] = mix(metrics[2 * a], metrics[2 * b], f);
    }
  }
  forRangeInTwoHalves(segments, 50000, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      metrics[2 * k + 1] = chord_m[k + 1] - chord_m[k] >= kExactSpacing_m
                               ? metricAt(frame, space.segment(k).position(0.5))
                               : mix(metrics[2 * k], metrics[2 * k + 2], 0.5);
    }
  });
  return metrics;
}

}  // namespace sharksim
