// The curve near a point, as close views draw it: every chord within tolerance of the spline,
// nothing near the point left out, and the run index a superset of what lies near.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "core/path/NearbyCurve.h"

namespace sharksim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A circle of 5 km radius through 12 knots, 2.6 km apart: Argos-like spacing, where chords of a
// few samples per segment stand metres off the spline.
SpaceCurve circleCurve(std::size_t knots = 12, double radius_m = 5000.0) {
  BigVector<glm::dvec3> points;
  for (std::size_t i = 0; i <= knots; ++i) {
    const double a = 2.0 * kPi * static_cast<double>(i) / static_cast<double>(knots);
    points.push_back({radius_m * std::cos(a), radius_m * std::sin(a), 0.0});
  }
  return SpaceCurve(std::move(points), SpaceCurveOptions{});
}

double distanceToChord(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double f = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
  return glm::length(p - (a + f * ab));
}

TEST(RunBoxIndex, CandidatesHoldEveryItemNearThePoint) {
  std::mt19937 random(7);
  std::normal_distribution<double> step(0.0, 30.0);
  std::vector<glm::dvec3> walk{{0, 0, 0}};
  for (int i = 1; i < 5000; ++i)
    walk.push_back(walk.back() + glm::dvec3(step(random), step(random), 0));
  const RunBoxIndex index(walk.size(), [&](std::size_t i) {
    Box3 b;
    b.add(walk[i]);
    return b;
  });
  std::vector<std::size_t> found;
  for (int q = 0; q < 50; ++q) {
    const glm::dvec3 centre = walk[static_cast<std::size_t>(q) * 97];
    const double radius = 50.0 + 10.0 * q;
    index.candidates(centre, radius, found);
    EXPECT_EQ(found.size(), index.countCandidates(centre, radius));
    std::size_t near = 0;
    for (std::size_t i = 0; i < walk.size(); ++i) {
      if (glm::length(walk[i] - centre) > radius) continue;
      ++near;
      EXPECT_TRUE(std::binary_search(found.begin(), found.end(), i)) << i;
    }
    EXPECT_GE(found.size(), near);
    EXPECT_LT(found.size(), walk.size());  // the index does prune
  }
}

TEST(NearbyCurve, ChordsStayWithinToleranceOfTheSpline) {
  const SpaceCurve curve = circleCurve();
  const RunBoxIndex index = indexSegments(curve);
  NearbyCurveRequest request;
  request.centre = curve.knot(3);
  request.radius_m = 800.0;
  request.min_tolerance_m = 0.002;
  NearbyCurve near;
  ASSERT_TRUE(sampleNearbyCurve(curve, index, request, near));
  ASSERT_EQ(near.run_ends.size(), 1u);  // one pass through the neighbourhood
  ASSERT_GT(near.points.size(), 10u);
  for (std::size_t i = 0; i < near.points.size(); ++i) {
    const CurvePoint& p = near.points[i];
    // Every sample is a point of the spline itself.
    EXPECT_LT(glm::length(p.position - curve.segment(p.segment).position(p.u)), 1e-6);
    if (i + 1 == near.points.size()) break;
    const CurvePoint& q = near.points[i + 1];
    // Between two samples the spline stays within tolerance of their chord.
    for (int j = 1; j < 10; ++j) {
      const double f = j / 10.0;
      glm::dvec3 on_curve;
      if (p.segment == q.segment) {
        on_curve = curve.segment(p.segment).position(p.u + f * (q.u - p.u));
      } else {
        // Across a knot: the chord starts at the end of one segment, in the next one.
        ASSERT_EQ(q.segment, p.segment + 1);
        ASSERT_DOUBLE_EQ(p.u, 1.0);
        on_curve = curve.segment(q.segment).position(f * q.u);
      }
      EXPECT_LE(distanceToChord(on_curve, p.position, q.position), 0.002 * 1.0001);
    }
  }
}

TEST(NearbyCurve, LeavesNothingNearThePointOut) {
  const SpaceCurve curve = circleCurve();
  const RunBoxIndex index = indexSegments(curve);
  NearbyCurveRequest request;
  request.centre = {3000.0, 3900.0, 0.0};  // between knots, near the circle
  request.radius_m = 1500.0;
  request.min_tolerance_m = 0.01;
  NearbyCurve near;
  ASSERT_TRUE(sampleNearbyCurve(curve, index, request, near));
  // A dense walk along the whole curve: every point within the radius lies within tolerance
  // of some chord of the output.
  std::size_t inside = 0;
  for (std::size_t k = 0; k < curve.segmentCount(); ++k) {
    for (int j = 0; j <= 400; ++j) {
      const glm::dvec3 p = curve.segment(k).position(j / 400.0);
      if (glm::length(p - request.centre) > request.radius_m) continue;
      ++inside;
      double best = 1e300;
      std::size_t begin = 0;
      for (std::size_t end : near.run_ends) {
        for (std::size_t i = begin; i + 1 < end; ++i)
          best = std::min(best,
                          distanceToChord(p, near.points[i].position, near.points[i + 1].position));
        begin = end;
      }
      EXPECT_LE(best, 0.01 * 1.0001) << "segment " << k << " u " << j / 400.0;
    }
  }
  EXPECT_GT(inside, 100u);
  // Far from the point nothing is sampled.
  for (const CurvePoint& p : near.points) {
    EXPECT_LT(glm::length(p.position - request.centre), request.radius_m + 1500.0);
  }
}

TEST(NearbyCurve, AToleranceGrowingWithDistanceTakesFewerPoints) {
  const SpaceCurve curve = circleCurve();
  const RunBoxIndex index = indexSegments(curve);
  NearbyCurveRequest fine;
  fine.centre = curve.knot(0);
  fine.radius_m = 3000.0;
  fine.eye = curve.knot(0) + glm::dvec3(0, 0, 2.0);
  fine.min_tolerance_m = 0.001;
  NearbyCurveRequest perspective = fine;
  perspective.tolerance_per_m = 1e-3;  // about a pixel at every distance
  NearbyCurve a, b;
  ASSERT_TRUE(sampleNearbyCurve(curve, index, fine, a));
  ASSERT_TRUE(sampleNearbyCurve(curve, index, perspective, b));
  EXPECT_LT(b.points.size(), a.points.size() / 2);
  EXPECT_GT(b.points.size(), 10u);
}

TEST(NearbyCurve, SkippedSegmentsCutThePolylineAndTheBudgetIsKept) {
  const SpaceCurve curve = circleCurve();
  const RunBoxIndex index = indexSegments(curve);
  NearbyCurveRequest request;
  request.centre = {0, 0, 0};
  request.radius_m = 6000.0;  // the whole circle
  request.min_tolerance_m = 0.5;
  NearbyCurve near;
  ASSERT_TRUE(sampleNearbyCurve(curve, index, request, near, [](std::size_t k) { return k != 5; }));
  EXPECT_EQ(near.run_ends.size(), 2u);
  for (const CurvePoint& p : near.points) EXPECT_NE(p.segment, 5u);
  request.max_points = 20;
  EXPECT_FALSE(sampleNearbyCurve(curve, index, request, near));
}

}  // namespace
}  // namespace sharksim
