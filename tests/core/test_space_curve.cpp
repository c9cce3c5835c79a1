#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <random>

#include "core/path/ArcLengthTable.h"
#include "core/path/SpaceCurve.h"

namespace sharksim {
namespace {

using Knots = BigVector<glm::dvec3>;

SpaceCurveOptions kind(SplineKind k) {
  SpaceCurveOptions o;
  o.kind = k;
  return o;
}

const SplineKind kAllKinds[] = {SplineKind::Thesis, SplineKind::CatmullRom,
                                SplineKind::Centripetal};

Knots randomWalk(unsigned seed, int n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> step(0.2, 3.0), turn(-2.5, 2.5);
  Knots k;
  glm::dvec3 p(0.0);
  double heading = 0;
  for (int i = 0; i < n; ++i) {
    k.push_back(p);
    heading += turn(rng);
    const double s = step(rng);
    p += glm::dvec3(s * std::cos(heading), s * std::sin(heading), 0.0);
  }
  return k;
}

// Length by a dense chord sum: the independent reference for the quadrature.
double denseLength(const HermiteSegment& s, int samples = 200000) {
  double total = 0.0;
  glm::dvec3 previous = s.position(0.0);
  for (int k = 1; k <= samples; ++k) {
    const glm::dvec3 p = s.position(static_cast<double>(k) / samples);
    total += glm::length(p - previous);
    previous = p;
  }
  return total;
}

TEST(SpaceCurve, PassesThroughEveryKnotWithContinuousDirection) {
  const Knots knots = randomWalk(7, 60);
  for (SplineKind k : kAllKinds) {
    const SpaceCurve curve(knots, kind(k));
    ASSERT_EQ(curve.segmentCount(), 59u);
    for (std::size_t i = 0; i < curve.segmentCount(); ++i) {
      const HermiteSegment s = curve.segment(i);
      EXPECT_LT(glm::length(s.position(0.0) - knots[i]), 1e-12);
      EXPECT_LT(glm::length(s.position(1.0) - knots[i + 1]), 1e-12);
    }
    for (std::size_t i = 1; i + 1 < knots.size(); ++i) {
      const glm::dvec3 in = curve.tangentIn(i), out = curve.tangentOut(i);
      if (glm::length(in) == 0.0 || glm::length(out) == 0.0) continue;
      // G1 at knots (C1 once parametrised by arc length): the same direction on both sides.
      EXPECT_NEAR(glm::dot(glm::normalize(in), glm::normalize(out)), 1.0, 1e-12)
          << splineKindName(k) << " knot " << i;
    }
  }
}

TEST(SpaceCurve, StraightLineStaysStraight) {
  Knots knots;
  double x = 0.0;
  for (int i = 0; i < 10; ++i) {
    knots.emplace_back(x, 0.0, 0.0);
    x += 1.0 + 0.5 * (i % 3);  // uneven spacing
  }
  for (SplineKind k : kAllKinds) {
    const SpaceCurve curve(knots, kind(k));
    for (std::size_t i = 0; i < curve.segmentCount(); ++i) {
      for (double u : {0.1, 0.5, 0.9}) {
        const glm::dvec3 p = curve.segment(i).position(u);
        EXPECT_NEAR(p.y, 0.0, 1e-12);
        EXPECT_GE(p.x, knots[i].x - 1e-12) << splineKindName(k);  // no backtracking
        EXPECT_LE(p.x, knots[i + 1].x + 1e-12) << splineKindName(k);
      }
    }
  }
}

TEST(SpaceCurve, TwoKnotsIsTheChord) {
  const Knots knots{glm::dvec3(0, 0, 0), glm::dvec3(3, 4, 0)};
  for (SplineKind k : kAllKinds) {
    const SpaceCurve curve(knots, kind(k));
    const ArcLengthTable arc(curve);
    EXPECT_NEAR(arc.totalLength_m(), 5.0, 1e-9) << splineKindName(k);
  }
}

// segment(i) computes both ends' tangents together, sharing the chord; they must still be, bit
// for bit, what tangentOut and tangentIn give, through resting knots and at the track's ends.
TEST(SpaceCurve, EachSegmentHasItsKnotsAndTangentsBitForBit) {
  Knots knots = randomWalk(11, 400);
  for (std::size_t i : {3u, 4u, 5u, 200u, 398u}) knots[i + 1] = knots[i];  // resting
  knots[0] = knots[1];                                                     // a resting start
  for (SplineKind k : kAllKinds) {
    const SpaceCurve curve(knots, kind(k));
    for (std::size_t i = 0; i < curve.segmentCount(); ++i) {
      const HermiteSegment h = curve.segment(i);
      ASSERT_EQ(h.p0, curve.knot(i));
      ASSERT_EQ(h.p1, curve.knot(i + 1));
      ASSERT_EQ(h.t0, curve.tangentOut(i)) << splineKindName(k) << " segment " << i;
      ASSERT_EQ(h.t1, curve.tangentIn(i + 1)) << splineKindName(k) << " segment " << i;
    }
  }
}

TEST(SpaceCurve, CoincidentKnotsGiveAZeroLengthSegmentAndNoLoop) {
  const Knots knots{glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(1, 0, 0),
                    glm::dvec3(1, 0, 0), glm::dvec3(2, 1, 0)};
  for (SplineKind k : kAllKinds) {
    const SpaceCurve curve(knots, kind(k));
    const ArcLengthTable arc(curve);
    EXPECT_EQ(arc.segmentLength_m(1), 0.0) << splineKindName(k);
    EXPECT_EQ(arc.segmentLength_m(2), 0.0) << splineKindName(k);
    EXPECT_TRUE(std::isfinite(arc.totalLength_m()));
    const glm::dvec3 mid = curve.segment(1).position(0.5);
    EXPECT_LT(glm::length(mid - knots[1]), 1e-12) << splineKindName(k);
  }
}

TEST(SpaceCurve, ThesisRuleOnAnExactReversalTurnsTowardTheNextKnotOffTheLine) {
  // 0 -> 2 -> back to 1 (exact reversal at knot 1), then off to +y.
  const Knots knots{glm::dvec3(0, 0, 0), glm::dvec3(2, 0, 0), glm::dvec3(1, 0, 0),
                    glm::dvec3(1, 2, 0)};
  const SpaceCurve curve(knots, kind(SplineKind::Thesis));
  const glm::dvec3 t = curve.tangentOut(1);
  EXPECT_NEAR(t.x, 0.0, 1e-12);  // perpendicular to the incoming direction
  EXPECT_GT(t.y, 0.0);           // toward the side the track goes on to
}

TEST(SpaceCurve, ThesisHighTurnTangentIsPerpendicularToIncoming) {
  const Knots knots{glm::dvec3(0, 0, 0), glm::dvec3(2, 0, 0), glm::dvec3(1, 1, 0)};
  const SpaceCurve curve(knots, kind(SplineKind::Thesis));
  const glm::dvec3 t = curve.tangentOut(1);
  EXPECT_NEAR(t.x, 0.0, 1e-12);
  EXPECT_GT(t.y, 0.0);
  // Magnitude: phi = 135 deg, s = 0.4 c + 0.1 c (3/4)^2 with c = sqrt(2), times 3.
  const double c = std::sqrt(2.0);
  EXPECT_NEAR(glm::length(t), 3.0 * (0.4 * c + 0.1 * c * 0.5625), 1e-12);
}

TEST(ArcLengthTable, MatchesDenseIntegrationAndInverts) {
  for (SplineKind k : kAllKinds) {
    const SpaceCurve curve(randomWalk(11, 40), kind(k));
    const ArcLengthTable arc(curve);
    for (std::size_t i = 0; i < curve.segmentCount(); ++i) {
      const double reference = denseLength(curve.segment(i));
      // 0.1 mm: ten times inside the 1 mm the issue asks for, on a walk that turns up to 143 deg.
      EXPECT_NEAR(arc.segmentLength_m(i), reference, 1e-4) << splineKindName(k) << " segment " << i;
      for (double f : {0.0, 0.13, 0.5, 0.77, 1.0}) {
        const double target = f * arc.segmentLength_m(i);
        const double u = arc.parameterAt(curve, i, target);
        EXPECT_NEAR(arc.lengthTo_m(curve, i, u), target, 1e-6);
      }
    }
  }
}

TEST(ArcLengthTable, LongGapSegmentStaysAccurate) {
  // A 5 km gap between 1 m steps, with a turn at each end.
  const Knots knots{glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(1, 5000, 0),
                    glm::dvec3(2, 5000, 0)};
  for (SplineKind k : kAllKinds) {
    const SpaceCurve curve(knots, kind(k));
    const ArcLengthTable arc(curve);
    EXPECT_NEAR(arc.segmentLength_m(1), denseLength(curve.segment(1), 2000000), 1e-3);
  }
}

TEST(ArcLengthTable, SegmentAtFindsTheSegment) {
  const SpaceCurve curve(randomWalk(3, 20), kind(SplineKind::Centripetal));
  const ArcLengthTable arc(curve);
  for (std::size_t i = 0; i < curve.segmentCount(); ++i) {
    if (arc.segmentLength_m(i) == 0.0) continue;
    EXPECT_EQ(arc.segmentAt(arc.segmentStart_m(i) + 0.5 * arc.segmentLength_m(i)), i);
  }
  EXPECT_EQ(arc.segmentAt(-5.0), 0u);
  EXPECT_EQ(arc.segmentAt(1e9), curve.segmentCount() - 1);
}

}  // namespace
}  // namespace sharksim
