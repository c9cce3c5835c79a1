// Measures every spline kind on the thesis's five points, a hairpin, a zig-zag and the noisy
// AUV sample (SPEC 6). The printed table is the one in docs/algorithms.md.
#include <gtest/gtest.h>

#include <cstdio>

#include "TestFiles.h"
#include "core/path/SplineMetrics.h"
#include "core/track/QualityControl.h"
#include "core/track/TrackReader.h"

namespace sharksim {
namespace {

using Knots = BigVector<glm::dvec3>;

Knots usedKnots(const std::string& file, const std::string& preset) {
  const TrackFile track = readTrackFile(testing::dataFile(file));
  const QcTable t = runQualityControl(track, 0, qcOptionsForPreset(preset, track.coordinates));
  Knots knots;
  for (std::size_t row : t.usedRows())
    knots.emplace_back(t.fixes[row].x_m, t.fixes[row].y_m, t.fixes[row].z_m);
  return knots;
}

Knots hairpin() {
  Knots k;
  for (int i = 0; i < 6; ++i) k.emplace_back(i * 1.5, 0.0, 0.0);
  k.emplace_back(8.0, 0.8, 0.0);  // the turn, 0.8 m wide
  for (int i = 5; i >= 0; --i) k.emplace_back(i * 1.5, 1.6, 0.0);
  return k;
}

Knots zigZag() {
  Knots k;
  for (int i = 0; i < 12; ++i) k.emplace_back(i * 1.5, (i % 2) * 1.2, 0.0);
  return k;
}

TEST(SplineMetrics, NoSplineMakesLoopsOrCuspsTheFixesDoNot) {
  const std::vector<std::pair<std::string, Knots>> tracks{
      {"thesis five points", usedKnots("thesis_appendix_a.csv", "none")},
      {"hairpin", hairpin()},
      {"zig-zag", zigZag()},
      {"AUV sample (noisy, dense)", usedKnots("sample_leopard_shark_auv.csv", "auto")},
  };
  std::printf(
      "| track | spline | max curvature (1/m) | p99 curvature (1/m) | max overshoot / chord | "
      "loops | cusps |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const auto& [name, knots] : tracks) {
    for (SplineKind kind : {SplineKind::Thesis, SplineKind::CatmullRom, SplineKind::Centripetal}) {
      SpaceCurveOptions options;
      options.kind = kind;
      const SplineMetrics m = measureSpline(SpaceCurve(knots, options));
      std::printf("| %s | %s | %.2f | %.2f | %.3f | %zu | %zu |\n", name.c_str(),
                  splineKindName(kind).c_str(), m.max_curvature_1_m, m.p99_curvature_1_m,
                  m.max_overshoot_ratio, m.loops, m.cusps);
      EXPECT_EQ(m.loops, 0u) << name << " " << splineKindName(kind);
      EXPECT_EQ(m.cusps, 0u) << name << " " << splineKindName(kind);
      EXPECT_GT(m.max_curvature_1_m, 0.0);
    }
  }
}

TEST(SplineMetrics, DetectsLoopsAndCuspsWhenTheyAreThere) {
  // Hand-made segments no SpaceCurve would make: the metric itself must be able to fail.
  const glm::dvec3 a(0, 0, 0), b(1, 0, 0);
  EXPECT_EQ(measureSegments({{a, b, b - a, b - a}}).loops, 0u);
  // Tangents (6, 6) and (6, -6) on a chord of 1: the segment swings out and crosses itself.
  EXPECT_EQ(measureSegments({{a, b, glm::dvec3(6, 6, 0), glm::dvec3(6, -6, 0)}}).loops, 1u);
  // Tangents pointing backwards: the direction of travel reverses inside the segment.
  EXPECT_EQ(measureSegments({{a, b, glm::dvec3(-3, 0, 0), glm::dvec3(-3, 0, 0)}}).cusps, 1u);
  // Overshoot: a bulge 0.5 m off a 1 m chord with straight neighbours.
  const SplineMetrics bulge = measureSegments({{a, b, glm::dvec3(0, 2, 0), glm::dvec3(0, -2, 0)}});
  EXPECT_NEAR(bulge.max_overshoot_ratio, 0.5, 0.01);
}

}  // namespace
}  // namespace sharksim
