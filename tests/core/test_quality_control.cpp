#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "TestFiles.h"
#include "core/sim/TrackLoader.h"
#include "core/track/CsvReader.h"
#include "core/track/QcCsv.h"
#include "core/track/QcFlags.h"
#include "core/track/QcWarnings.h"
#include "core/track/QualityControl.h"

namespace sharksim {
namespace {

QcOptions noFilters() {
  QcOptions o = qcOptionsForPreset("none", CoordinateKind::LocalMetres);
  return o;
}

QcTable qc(const std::string& csv, const QcOptions& options) {
  const TrackFile file = readCsvText("test.csv", csv, {});
  return runQualityControl(file, 0, options);
}

// Flags of the fix read from `line`.
std::uint32_t flagsOfLine(const QcTable& t, std::uint32_t line) {
  for (const Fix& f : t.fixes) {
    if (f.row == line) return f.flags;
  }
  ADD_FAILURE() << "no fix from line " << line;
  return 0;
}

// A straight track along x at 1 m/s, one fix a second; `extra` rows appended.
std::string straight(int n, const std::string& extra = "") {
  std::ostringstream s;
  s << "t,x,y\n";
  for (int i = 0; i < n; ++i) s << i << "," << i << ",0\n";
  return s.str() + extra;
}

TEST(QualityControl, CleanTrackHasNoFlags) {
  const QcTable t =
      qc(straight(20), qcOptionsForPreset("leopard-shark-auv", CoordinateKind::LocalMetres));
  EXPECT_EQ(t.summary.used, 20u);
  for (const auto& [name, count] : t.summary.flag_counts) EXPECT_EQ(count, 0u) << name;
  EXPECT_DOUBLE_EQ(t.summary.raw_length_m, 19.0);
  EXPECT_DOUBLE_EQ(t.summary.path_length_m, 19.0);
  EXPECT_DOUBLE_EQ(t.summary.median_interval_s, 1.0);
  EXPECT_DOUBLE_EQ(t.summary.duration_s, 19.0);
  EXPECT_TRUE(std::isnan(t.speed_m_s[0]));
  EXPECT_DOUBLE_EQ(t.speed_m_s[5], 1.0);
}

TEST(QualityControl, TimeReversalIsFlaggedAndSortedStably) {
  const QcTable t = qc("t,x,y\n0,0,0\n2,2,0\n1,1,0\n3,3,0\n", noFilters());
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t.fixes[1].row, 4u);  // t = 1 came from line 4
  EXPECT_EQ(t.fixes[2].row, 3u);
  EXPECT_EQ(flagsOfLine(t, 4), kTimeReversal);
  EXPECT_EQ(flagsOfLine(t, 3), 0u);
  EXPECT_EQ(t.summary.used, 4u);  // a reversal only informs: sorted, the fix is fine
}

TEST(QualityControl, DuplicatesKeepTheFirstInFileOrder) {
  const QcTable t = qc("t,x,y\n0,0,0\n1,1,0\n1,1,0\n1,5,5\n2,2,0\n", noFilters());
  EXPECT_EQ(flagsOfLine(t, 3), 0u);
  EXPECT_EQ(flagsOfLine(t, 4), kExactDuplicate);
  EXPECT_EQ(flagsOfLine(t, 5), kDuplicateTime);
  EXPECT_EQ(t.summary.used, 3u);
  EXPECT_EQ(t.summary.flag_counts.at("exact_duplicate"), 1u);
  EXPECT_EQ(t.summary.flag_counts.at("duplicate_time"), 1u);
}

TEST(QualityControl, InvalidValuesNeverUsed) {
  const TrackFile file = readCsvText("g.csv",
                                     "timestamp,lat,lon\n"
                                     "2020-01-01T00:00:00Z,50,10\n"
                                     "2020-01-01T00:01:00Z,95,10\n"
                                     "2020-01-01T00:02:00Z,50,400\n"
                                     "2020-01-01T00:03:00Z,NaN,10\n"
                                     "2020-01-01T00:04:00Z,50,350\n",
                                     {});
  const QcTable t =
      runQualityControl(file, 0, qcOptionsForPreset("none", CoordinateKind::Geographic));
  EXPECT_EQ(flagsOfLine(t, 3), kInvalid);
  EXPECT_EQ(flagsOfLine(t, 4), kInvalid);
  EXPECT_EQ(flagsOfLine(t, 5), kInvalid);
  EXPECT_EQ(flagsOfLine(t, 6), 0u);  // 0..360 longitudes are valid
  EXPECT_EQ(t.summary.used, 2u);
}

TEST(QualityControl, GapThresholdFromMedianOrUser) {
  const std::string csv = "t,x,y\n0,0,0\n1,1,0\n2,2,0\n3,3,0\n100,4,0\n101,5,0\n";
  const QcTable t = qc(csv, noFilters());
  EXPECT_DOUBLE_EQ(t.summary.gap_threshold_s, 10.0);  // 10 x the 1 s median
  EXPECT_EQ(flagsOfLine(t, 6), kGapBefore);
  EXPECT_EQ(t.summary.used, 6u);  // a gap only informs
  QcOptions wide = noFilters();
  wide.gap_threshold_s = 200.0;
  EXPECT_EQ(flagsOfLine(qc(csv, wide), 6), 0u);
}

TEST(QualityControl, SpeedFilterRemovesOutlierNotItsNeighbours) {
  // Fix at t = 10 jumps 30 m sideways and back: 30 m/s against a 2 m/s limit.
  std::string csv = "t,x,y\n";
  for (int i = 0; i < 21; ++i)
    csv += std::to_string(i) + "," + std::to_string(i) + "," + (i == 10 ? "30" : "0") + "\n";
  QcOptions o = noFilters();
  o.vmax_m_s = 2.0;
  const QcTable t = qc(csv, o);
  EXPECT_EQ(flagsOfLine(t, 12), kSpeed);
  EXPECT_EQ(t.summary.flag_counts.at("speed"), 1u);
  EXPECT_EQ(t.summary.used, 20u);
  // The speed column of the next fix is from the last used fix (t = 9), 2 m in 2 s.
  EXPECT_DOUBLE_EQ(t.speed_m_s[11], 1.0);
  o.vmax_m_s = 100.0;
  EXPECT_EQ(qc(csv, o).summary.flag_counts.at("speed"), 0u);
}

// Past 100,000 fixes the interval median runs on a second thread beside the speed filter:
// the numbers must be those of the one-thread order, checked against hand-computed values.
TEST(QualityControl, ALargeTrackGetsTheHandComputedMedianFlagsAndLengths) {
  constexpr int n = 150000, outlier_every = 10000;
  std::ostringstream csv;
  csv << "t,x,y\n";
  const int intervals[] = {1, 2, 4};  // a third each: the median is 2 s
  long long t = 0;
  int outliers = 0;
  for (int i = 0; i < n; ++i) {
    const bool outlier = i % outlier_every == 5000;
    outliers += outlier;
    csv << t << "," << i << "," << (outlier ? 1000 : 0) << "\n";
    t += intervals[i % 3];
  }
  QcOptions o = noFilters();
  o.vmax_m_s = 2.0;
  const QcTable table = qc(csv.str(), o);
  EXPECT_DOUBLE_EQ(table.summary.median_interval_s, 2.0);
  EXPECT_DOUBLE_EQ(table.summary.median_step_m, 1.0);
  EXPECT_EQ(table.summary.flag_counts.at("speed"), static_cast<std::size_t>(outliers));
  EXPECT_EQ(table.summary.used, static_cast<std::size_t>(n - outliers));
  for (int i = 5000; i < n; i += outlier_every) {
    EXPECT_EQ(flagsOfLine(table, static_cast<std::uint32_t>(i + 2)), kSpeed) << "fix " << i;
  }
  // The used path is the straight line; every detour adds two hypotenuses less the 2 m skipped.
  EXPECT_NEAR(table.summary.path_length_m, n - 1.0, 1e-6);
  EXPECT_NEAR(table.summary.raw_length_m,
              n - 1.0 + outliers * (2.0 * std::hypot(1.0, 1000.0) - 2.0), 1e-6);
}

TEST(QualityControl, SpeedFilterIteratesOverConsecutiveOutliers) {
  // Two outliers side by side: after the worst goes, the other still exceeds vmax.
  std::string csv = "t,x,y\n";
  for (int i = 0; i < 21; ++i) {
    const char* y = i == 10 ? "40" : (i == 11 ? "25" : "0");
    csv += std::to_string(i) + "," + std::to_string(i) + "," + y + "\n";
  }
  QcOptions o = noFilters();
  o.vmax_m_s = 2.0;
  const QcTable t = qc(csv, o);
  EXPECT_EQ(flagsOfLine(t, 12), kSpeed);
  EXPECT_EQ(flagsOfLine(t, 13), kSpeed);
  EXPECT_EQ(t.summary.flag_counts.at("speed"), 2u);
}

TEST(QualityControl, SpikeNeedsSharpAngleAndLongSteps) {
  // Steps of 1 m; a fix 8 m out and back (angle about 7 deg) with a speed filter off.
  std::string csv = "t,x,y\n";
  for (int i = 0; i < 21; ++i)
    csv += std::to_string(i) + "," + std::to_string(i) + "," + (i == 10 ? "8" : "0") + "\n";
  QcOptions o = qcOptionsForPreset("leopard-shark-auv", CoordinateKind::LocalMetres);
  o.vmax_m_s = 1e9;
  const QcTable t = qc(csv, o);
  EXPECT_EQ(flagsOfLine(t, 12), kSpike);
  EXPECT_EQ(t.summary.flag_counts.at("spike"), 1u);
  // A hairpin: the angle is sharp but the steps are ordinary, so it is no spike.
  const QcTable hairpin = qc("t,x,y\n0,0,0\n1,1,0\n2,2,0\n3,3,0\n4,2,0.3\n5,1,0.3\n6,0,0.3\n", o);
  EXPECT_EQ(hairpin.summary.flag_counts.at("spike"), 0u);
}

TEST(QualityControl, ArgosSpikeLimitsAreKilometres) {
  // Fixes 1 km apart along a meridian, one 10 km off to the east and back.
  std::string csv = "timestamp,lat,lon\n";
  for (int i = 0; i < 11; ++i) {
    const double lat = 60.0 + i * 0.009;
    const double lon = i == 5 ? 10.18 : 10.0;
    csv += "2020-01-01T" + std::string(i < 10 ? "0" : "") + std::to_string(i) + ":00:00Z," +
           std::to_string(lat) + "," + std::to_string(lon) + "\n";
  }
  const TrackFile file = readCsvText("argos.csv", csv, {});
  QcOptions o = qcOptionsForPreset("argos-marine-mammal", CoordinateKind::Geographic);
  o.vmax_m_s = 1e9;
  const QcTable t = runQualityControl(file, 0, o);
  EXPECT_EQ(flagsOfLine(t, 7), kSpike);
  EXPECT_EQ(t.summary.flag_counts.at("spike"), 1u);
}

TEST(QualityControl, MovebankMarksExcludeButKeepTheRow) {
  const TrackFile file = readCsvText("mb.csv",
                                     "timestamp,location-long,location-lat,visible\n"
                                     "2020-01-01 00:00:00,10,50,true\n"
                                     "2020-01-01 00:01:00,10,50.001,false\n"
                                     "2020-01-01 00:02:00,10,50.002,true\n",
                                     {});
  const QcTable t =
      runQualityControl(file, 0, qcOptionsForPreset("none", CoordinateKind::Geographic));
  EXPECT_EQ(t.size(), 3u);
  EXPECT_EQ(t.summary.used, 2u);
  EXPECT_EQ(flagsOfLine(t, 3), kNotVisible);
}

TEST(QualityControl, OverrideChangesUseNotFlags) {
  QcTable t = qc("t,x,y\n0,0,0\n1,1,0\n1,1,0\n2,2,0\n", noFilters());
  EXPECT_EQ(t.summary.used, 3u);
  t.setOverride(2, UseOverride::ForceUse);
  EXPECT_TRUE(t.used[2]);
  EXPECT_EQ(t.fixes[2].flags, kExactDuplicate);
  EXPECT_EQ(t.summary.used, 4u);
  t.setOverride(0, UseOverride::ForceExclude);
  EXPECT_EQ(t.usedRows(), (std::vector<std::size_t>{1, 2, 3}));
  t.setOverride(2, UseOverride::Automatic);
  EXPECT_FALSE(t.used[2]);
  EXPECT_EQ(t.summary.used, 2u);
}

TEST(QualityControl, PresetsScaleWithBodyLength) {
  EXPECT_DOUBLE_EQ(
      qcOptionsForPreset("leopard-shark-auv", CoordinateKind::LocalMetres, 1.5).vmax_m_s, 3.0);
  EXPECT_EQ(qcOptionsForPreset("auto", CoordinateKind::Geographic).preset, "argos-marine-mammal");
  EXPECT_EQ(qcOptionsForPreset("auto", CoordinateKind::LocalMetres).preset, "leopard-shark-auv");
  EXPECT_DOUBLE_EQ(
      *qcOptionsForPreset("argos-marine-mammal", CoordinateKind::Geographic).spike.distance1_m,
      2500.0);
  EXPECT_THROW(qcOptionsForPreset("seagull", CoordinateKind::Geographic), std::invalid_argument);
}

TEST(QualityControl, CsvOutputColumns) {
  const QcTable t = qc("t,x,y\n10,0,0\n11,1,0\n11,1,0\n", noFilters());
  std::ostringstream out;
  writeQcCsvHeader(out);
  writeQcCsvRows(out, t);
  EXPECT_EQ(out.str(),
            "individual,row,timestamp,t_s,x_m,y_m,z_m,lon,lat,speed_m_s,flags,used,station\n"
            ",2,10.000,0.000,0.000,0.000,0.000,,,,,1,\n"
            ",3,11.000,1.000,1.000,0.000,0.000,,,1.0000,,1,\n"
            ",4,11.000,1.000,1.000,0.000,0.000,,,,exact_duplicate,0,\n");
}

TEST(QualityControl, FlagNamesRoundTrip) {
  EXPECT_EQ(qcFlagList(kSpeed | kGapBefore), "gap_before;speed");
  EXPECT_EQ(qcFlagList(0), "");
  EXPECT_EQ(allQcFlags().size(), static_cast<std::size_t>(kQcFlagCount));
  for (QcFlag f : allQcFlags()) EXPECT_FALSE(qcFlagDescription(f).empty());
}

}  // namespace
}  // namespace sharksim

namespace sharksim {
namespace {

// The used track's length, the slow way: straight steps between consecutive used fixes.
double usedLength(const QcTable& t) {
  double total = 0.0;
  const Fix* previous = nullptr;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!t.used[i]) continue;
    if (previous)
      total += std::hypot(t.fixes[i].x_m - previous->x_m, t.fixes[i].y_m - previous->y_m);
    previous = &t.fixes[i];
  }
  return total;
}

TEST(QualityControl, PathLengthIsTheUsedTracksAndRawLengthEveryValidFix) {
  // A straight 1 m/s track with one fix 500 m off to the side: raw length counts the excursion
  // (about 1,000 m), the path length does not (the speed filter excludes the fix).
  std::string csv = "t,x,y\n";
  for (int i = 0; i < 20; ++i)
    csv += std::to_string(i) + "," + std::to_string(i) + "," + (i == 10 ? "500" : "0") + "\n";
  QcTable t = qc(csv, qcOptionsForPreset("leopard-shark-auv", CoordinateKind::LocalMetres));
  ASSERT_EQ(t.summary.used, 19u);
  EXPECT_DOUBLE_EQ(t.summary.path_length_m, 19.0);
  EXPECT_NEAR(t.summary.raw_length_m, 17.0 + 2.0 * std::hypot(1.0, 500.0), 1e-9);
  // Forcing the outlier on adds its detour; taking a fix off removes one; both as recomputed.
  std::size_t outlier = 0;
  while (t.fixes[outlier].y_m == 0.0) ++outlier;
  t.setOverride(outlier, UseOverride::ForceUse);
  EXPECT_NEAR(t.summary.path_length_m, usedLength(t), 1e-9);
  EXPECT_NEAR(t.summary.path_length_m, 17.0 + 2.0 * std::hypot(1.0, 500.0), 1e-9);
  t.setOverride(3, UseOverride::ForceExclude);
  t.setOverride(0, UseOverride::ForceExclude);   // the first: no fix before it
  t.setOverride(19, UseOverride::ForceExclude);  // the last: no fix after it
  EXPECT_NEAR(t.summary.path_length_m, usedLength(t), 1e-9);
  t.setOverride(outlier, UseOverride::Automatic);
  EXPECT_NEAR(t.summary.path_length_m, usedLength(t), 1e-9);
  EXPECT_NEAR(t.summary.path_length_m, 17.0, 1e-9);
}

}  // namespace
}  // namespace sharksim

namespace sharksim {
namespace {

// A bird flying 12 m/s between fixes an hour apart, read with the seal preset (vmax 2 m/s).
std::string fastFlyer() {
  std::string csv = "t,x,y\n";
  for (int i = 0; i < 60; ++i) {
    csv += std::to_string(i * 600) + "," + std::to_string(i * 600 * 12) + ",0\n";
  }
  return csv;
}

TEST(QcWarnings, APresetFlaggingMostFixesAsTooFastSaysSoWithTheSpeedsTheDataShow) {
  QcOptions seal = qcOptionsForPreset("argos-marine-mammal", CoordinateKind::Geographic);
  seal.spike.enabled = false;
  const QcTable t = qc(fastFlyer(), seal);
  ASSERT_GT(t.summary.flag_counts.at("speed"), 15u);  // over a quarter of 60
  EXPECT_NEAR(sustainedSpeedP95_m_s(t), 12.0, 1e-9);
  const auto warnings = qcWarnings(t);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].code, "speed_flags_implausible");
  EXPECT_NE(warnings[0].message.find("argos-marine-mammal"), std::string::npos);
  EXPECT_NE(warnings[0].message.find("12 m/s"), std::string::npos) << warnings[0].message;
  EXPECT_NE(warnings[0].message.find("--vmax 20"), std::string::npos) << warnings[0].message;
  EXPECT_NE(warnings[0].message.find("--preset gps"), std::string::npos);
  // With a vmax that fits, nothing to say.
  seal.vmax_m_s = 20.0;
  EXPECT_TRUE(qcWarnings(qc(fastFlyer(), seal)).empty());
}

TEST(QcWarnings, TheBundledSampleAndSealsFitTheirPresets) {
  for (const char* file : {"sample_leopard_shark_auv.csv", "bearded_seal_argos_alaska.csv"}) {
    const AnalysisOptions options;
    const TrackFile f = loadTrackFile(testing::dataFile(file), options);
    for (std::size_t i = 0; i < f.individuals.size(); ++i) {
      EXPECT_TRUE(qcWarnings(analyseIndividual(f, i, options)).empty()) << file << " " << i;
    }
  }
}

TEST(QcSummary, CountsOfFlaggedValidAndTooFastMatchTheFixes) {
  // The window's counts and warnings read these instead of passing over every fix; the storm
  // file's auto preset flags most of its fixes for speed, the seals' a few, the sample's none.
  for (const char* file : {"sample_leopard_shark_auv.csv", "bearded_seal_argos_alaska.csv",
                           "atlantic_storm_tracks_hurdat2.csv"}) {
    const AnalysisOptions options;
    const TrackFile f = loadTrackFile(testing::dataFile(file), options);
    for (std::size_t i = 0; i < f.individuals.size(); ++i) {
      const QcTable t = analyseIndividual(f, i, options);
      std::size_t flagged = 0, valid = 0, too_fast = 0;
      for (const Fix& fix : t.fixes) {
        flagged += fix.flags != 0;
        if (fix.flags & kInvalid) continue;
        ++valid;
        too_fast += (fix.flags & kSpeed) != 0;
      }
      EXPECT_EQ(t.summary.flagged, flagged) << file << " " << i;
      EXPECT_EQ(t.summary.valid, valid) << file << " " << i;
      EXPECT_EQ(t.summary.valid_too_fast, too_fast) << file << " " << i;
      EXPECT_GT(t.summary.valid, 0u);
    }
  }
}

}  // namespace
}  // namespace sharksim
