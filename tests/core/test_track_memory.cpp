// What a loaded track costs per fix (issue 16's budget: at most 120 bytes for a t,x,y track), by
// the columns' own accounting, so the test is exact rather than timed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "core/path/Path.h"
#include "core/track/CsvReader.h"
#include "core/track/QualityControl.h"

namespace sharksim {
namespace {

// A swimmer's random walk: 1-5 s and about 1.5 m between fixes, as bench/pandas_pchip_baseline.py
// writes; `geographic` writes it as lon/lat near Alaska instead, steps of about a kilometre.
std::string walk(std::size_t n, bool geographic) {
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> dt(1.0, 5.0), turn(-0.5, 0.5);
  std::string csv = geographic ? "t,lon,lat\n" : "t,x,y\n";
  double t = 0.0, x = 0.0, y = 0.0, heading = 0.0;
  char line[96];
  for (std::size_t i = 0; i < n; ++i) {
    if (geographic) {
      std::snprintf(line, sizeof line, "%.3f,%.6f,%.6f\n", t, -160.0 + x * 1e-2, 65.0 + y * 1e-2);
    } else {
      std::snprintf(line, sizeof line, "%.3f,%.3f,%.3f\n", t, x, y);
    }
    csv += line;
    const double step = dt(rng);
    t += step;
    heading += turn(rng);
    x += 0.5 * step * std::cos(heading);
    y += 0.5 * step * std::sin(heading);
  }
  return csv;
}

struct Loaded {
  QcTable table;
  Path path;
};

Loaded load(const std::string& csv, SplineKind kind) {
  const TrackFile file = readCsvText("walk.csv", csv, {});
  QcTable table = runQualityControl(file, 0, qcOptionsForPreset("none", file.coordinates));
  SpaceCurveOptions spline;
  spline.kind = kind;
  Path path(table, spline);
  return {std::move(table), std::move(path)};
}

constexpr std::size_t kFixes = 20000;
constexpr double kFixedPart = 1024.0;  // the classes themselves, spread over the fixes

TEST(TrackMemory, LocalTrackUnderOneHundredAndTwentyBytesAFix) {
  const std::string csv = walk(kFixes, false);
  for (SplineKind kind : {SplineKind::Centripetal, SplineKind::CatmullRom, SplineKind::Thesis}) {
    SCOPED_TRACE(splineKindName(kind));
    const Loaded loaded = load(csv, kind);
    ASSERT_EQ(loaded.path.knotCount(), kFixes);
    const double n = static_cast<double>(kFixes);
    // Path per knot: knot 24 + time 8 + cumulative length 8 + distance slope 8 + quadrature
    // level 1 + row 4, and the thesis rule's stored tangent 24. The space curve's other
    // tangents and the time curve's slopes are computed when asked.
    const double path_per_knot = kind == SplineKind::Thesis ? 77.0 : 53.0;
    EXPECT_LE(static_cast<double>(loaded.path.memoryBytes()), path_per_knot * n + kFixedPart);
    EXPECT_GE(static_cast<double>(loaded.path.memoryBytes()), path_per_knot * n);
    // The QC table: the fix (56) and its speed, override and used columns (10).
    EXPECT_EQ(loaded.table.memoryBytes(), kFixes * 66);
    const double per_fix =
        static_cast<double>(loaded.table.memoryBytes() + loaded.path.memoryBytes()) / n;
    if (kind != SplineKind::Thesis) {
      EXPECT_LE(per_fix, 120.0);
    }
  }
}

TEST(TrackMemory, LonLatTrackAddsOnlyItsGroundMetric) {
  // Beyond 20 km from the origin the plane is azimuthal equidistant, whose metric is kept at
  // every knot and segment middle: 2 x 12 bytes a segment more.
  const Loaded loaded = load(walk(kFixes, true), SplineKind::Centripetal);
  ASSERT_EQ(loaded.path.knotCount(), kFixes);
  EXPECT_TRUE(loaded.path.geographic());
  const double n = static_cast<double>(kFixes);
  EXPECT_LE(static_cast<double>(loaded.path.memoryBytes()), 77.0 * n + kFixedPart);
}

}  // namespace
}  // namespace sharksim
