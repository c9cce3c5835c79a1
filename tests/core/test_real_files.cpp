// The bundled real and sample files, against counts made independently (data/README.md).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

#include "TestFiles.h"
#include "core/track/QcFlags.h"
#include "core/track/QualityControl.h"
#include "core/track/TimeParse.h"
#include "core/track/TrackReader.h"

namespace sharksim {
namespace {

using testing::dataFile;

std::size_t count(const QcTable& t, const char* flag) {
  return t.summary.flag_counts.at(flag);
}

TEST(RealFiles, BeardedSealsIndividualsAndDuplicates) {
  const TrackFile file = readTrackFile(dataFile("bearded_seal_argos_alaska.csv"));
  EXPECT_EQ(file.rows_read, 27547);
  EXPECT_EQ(file.coordinates, CoordinateKind::Geographic);
  EXPECT_EQ(file.time_kind, TimeKind::UtcDateTime);
  ASSERT_EQ(file.individuals.size(), 3u);
  const std::vector<std::string> ids{"EB2011_3000", "EB2011_3001", "EB2011_3002"};
  const std::vector<std::size_t> fixes{9701, 7581, 10265};
  const std::vector<std::size_t> same_time{545, 395, 652};  // repeats of (id, timestamp)
  const QcOptions argos = qcOptionsForPreset("argos-marine-mammal", CoordinateKind::Geographic);
  std::size_t exact_total = 0, time_total = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(file.individuals[i].individual, ids[i]);
    const QcTable t = runQualityControl(file, i, argos);
    EXPECT_EQ(t.size(), fixes[i]);
    EXPECT_EQ(count(t, "exact_duplicate") + count(t, "duplicate_time"), same_time[i]) << ids[i];
    EXPECT_EQ(count(t, "exact_duplicate"), 1u) << ids[i];
    EXPECT_EQ(count(t, "time_reversal"), 0u);
    EXPECT_EQ(count(t, "invalid"), 0u);
    exact_total += count(t, "exact_duplicate");
    time_total += count(t, "duplicate_time");
    // Argos outliers exist (632 steps above 100 km/h in the file): the speed filter must act,
    // but keep most of the track.
    EXPECT_GT(count(t, "speed"), 500u);
    EXPECT_GT(t.summary.used, t.size() * 7 / 10);
    // Longest gap 1.3-4.7 days: gaps must be found.
    EXPECT_GT(count(t, "gap_before"), 0u);
  }
  EXPECT_EQ(exact_total, 3u);
  EXPECT_EQ(time_total, 1589u);
  const QcTable first = runQualityControl(file, 0, argos);
  EXPECT_EQ(formatUtcDateTime(first.summary.start_time_s), "2011-06-16T22:55:10Z");
  EXPECT_EQ(formatUtcDateTime(first.summary.end_time_s), "2012-04-02T00:52:07Z");
}

TEST(RealFiles, BeardedSealExactDuplicateLines) {
  const TrackFile file = readTrackFile(dataFile("bearded_seal_argos_alaska.csv"));
  std::vector<std::uint32_t> lines;
  for (std::size_t i = 0; i < 3; ++i) {
    const QcTable t = runQualityControl(file, i, qcOptionsForPreset("none", file.coordinates));
    for (const Fix& f : t.fixes) {
      if (f.flags & kExactDuplicate) lines.push_back(f.row);
    }
  }
  EXPECT_EQ(lines, (std::vector<std::uint32_t>{6395, 10319, 23661}));
}

TEST(RealFiles, StormTracks) {
  const TrackFile file = readTrackFile(dataFile("atlantic_storm_tracks_hurdat2.csv"));
  EXPECT_EQ(file.rows_read, 11859);
  ASSERT_EQ(file.individuals.size(), 511u);
  std::size_t exact = 0, same_time = 0;
  const QcOptions none = qcOptionsForPreset("none", file.coordinates);
  for (std::size_t i = 0; i < file.individuals.size(); ++i) {
    const QcTable t = runQualityControl(file, i, none);
    exact += count(t, "exact_duplicate");
    same_time += count(t, "duplicate_time");
  }
  EXPECT_EQ(exact, 1u);       // line 4354: same position, differs only in empty cells
  EXPECT_EQ(same_time, 18u);  // 19 (id, timestamp) repeats in all
  EXPECT_GE(file.findIndividual("Nadine_2012"), 0);
  EXPECT_EQ(file.individuals[file.findIndividual("Nadine_2012")].fixes.size(), 89u);
}

TEST(RealFiles, ThesisFivePointsYUp) {
  const TrackFile file = readTrackFile(dataFile("thesis_appendix_a.csv"));
  ASSERT_EQ(file.individuals.size(), 1u);
  const auto& fixes = file.individuals[0].fixes;
  ASSERT_EQ(fixes.size(), 5u);
  EXPECT_EQ(fixes[0].row, 3u);
  // Table A.1's z is horizontal (our y); its y (all 0) is up.
  EXPECT_DOUBLE_EQ(fixes[4].x_m, 5.56288);
  EXPECT_DOUBLE_EQ(fixes[4].y_m, 6.65501);
  EXPECT_DOUBLE_EQ(fixes[4].z_m, 0.0);
  EXPECT_DOUBLE_EQ(fixes[4].time_s, 6.254);
}

TEST(RealFiles, SyntheticSampleFlagsMatchItsTruth) {
  std::ifstream truth_file(dataFile("sample_leopard_shark_auv.truth.json"));
  const nlohmann::json truth = nlohmann::json::parse(truth_file);
  const TrackFile file = readTrackFile(dataFile("sample_leopard_shark_auv.csv"));
  EXPECT_EQ(file.rows_read, truth["details"]["fixes"].get<std::int64_t>());
  const QcTable t = runQualityControl(file, 0, qcOptionsForPreset("auto", file.coordinates));
  auto lines_with = [&](std::uint32_t flag) {
    std::vector<std::uint32_t> lines;
    for (const Fix& f : t.fixes) {
      if (f.flags & flag) lines.push_back(f.row);
    }
    return lines;
  };
  using Lines = std::vector<std::uint32_t>;
  EXPECT_EQ(lines_with(kExactDuplicate), truth["exact_duplicate"].get<Lines>());
  EXPECT_EQ(lines_with(kDuplicateTime), truth["duplicate_time"].get<Lines>());
  EXPECT_EQ(lines_with(kGapBefore), truth["gap_before"].get<Lines>());
  // Every injected outlier is caught, by speed or as a spike, and nothing else is.
  Lines outliers = lines_with(kSpeed | kSpike);
  EXPECT_EQ(outliers, truth["outlier"].get<Lines>());
  // The hairpin is a real turn, not an error.
  for (std::uint32_t line : truth["hairpin"].get<Lines>()) {
    for (const Fix& f : t.fixes) {
      if (f.row == line) {
        EXPECT_EQ(f.flags, 0u) << "hairpin line " << line;
      }
    }
  }
  EXPECT_EQ(t.summary.used, t.size() - 9);
}

}  // namespace
}  // namespace sharksim
