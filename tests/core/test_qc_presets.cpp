// Presets by animal and instrument, how auto reads a file, acoustic arrays (detection range and
// false detections), and times written to the input's precision.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include <GeographicLib/Geodesic.hpp>

#include "core/sim/TrackLoader.h"
#include "core/track/AutoPreset.h"
#include "core/track/CsvReader.h"
#include "core/track/QcCsv.h"
#include "core/track/QcFlags.h"
#include "core/track/QcWarnings.h"
#include "core/track/QualityControl.h"
#include "core/track/TimeParse.h"

namespace sharksim {
namespace {

constexpr auto kGeo = CoordinateKind::Geographic;

TEST(QcPresets, EveryPresetHasItsValuesAndASource) {
  for (const QcPreset& p : qcPresets()) {
    EXPECT_NO_THROW(qcOptionsForPreset(p.name, kGeo)) << p.name;
    EXPECT_GT(p.description.size(), 40u) << p.name;
  }
  EXPECT_EQ(qcPresetNames().front(), "auto");
  EXPECT_EQ(qcPresetNames().size(), qcPresets().size() + 1);
  EXPECT_NEAR(qcOptionsForPreset("seabird-argos", kGeo).vmax_m_s, 27.78, 0.01);  // 100 km/h
  EXPECT_NEAR(qcOptionsForPreset("seabird-gps", kGeo).vmax_m_s, 27.78, 0.01);
  const QcOptions acoustic = qcOptionsForPreset("acoustic-array", kGeo, 1.4);
  EXPECT_DOUBLE_EQ(acoustic.vmax_m_s, 14.0);  // 10 body lengths/s
  EXPECT_DOUBLE_EQ(acoustic.detection_range_m, 500.0);
  EXPECT_EQ(acoustic.false_detection_window_s, 3600.0);
  EXPECT_FALSE(acoustic.spike.enabled);
  const QcOptions land = qcOptionsForPreset("terrestrial-gps", kGeo);
  EXPECT_DOUBLE_EQ(land.vmax_m_s, 25.9);
  EXPECT_NEAR(land.spike.angle1_deg, 14.07, 0.01);  // cos(180 - 14.07 deg) = -0.97
  EXPECT_NEAR(land.spike.min_speed_m_s * 3600.0, 1500.0, 1e-9);
  EXPECT_FALSE(qcOptionsForPreset("argos-marine-mammal", kGeo).false_detection_window_s);
}

struct AutoCase {
  TrackHints hints;
  CoordinateKind coordinates;
  const char* preset;
};

TEST(QcPresets, AutoReadsReceiversThenSensorThenTaxonThenCoordinates) {
  const AutoCase cases[] = {
      {{"", "", true}, kGeo, "acoustic-array"},
      {{"Triakis semifasciata", "acoustic-telemetry", false}, kGeo, "acoustic-array"},
      {{"Thalassarche melanophris", "gps", false}, kGeo, "seabird-gps"},
      {{"Diomedea exulans", "argos-doppler-shift", false}, kGeo, "seabird-argos"},
      {{"Larus fuscus", "", false}, kGeo, "seabird-argos"},
      {{"Alces alces", "gps", false}, kGeo, "terrestrial-gps"},
      {{"Erignathus barbatus", "Argos", false}, kGeo, "argos-marine-mammal"},
      {{"Pygoscelis adeliae", "gps", false}, kGeo, "argos-marine-mammal"},  // penguins swim
      {{"Triakis semifasciata", "", false}, CoordinateKind::LocalMetres, "leopard-shark-auv"},
      {{"Unknownus novus", "GPS", false}, kGeo, "gps"},
      {{"", "Argos", false}, kGeo, "argos-marine-mammal"},
      {{"", "", false}, kGeo, "argos-marine-mammal"},
      {{"", "", false}, CoordinateKind::LocalMetres, "leopard-shark-auv"},
  };
  for (const AutoCase& c : cases) {
    const AutoChoice choice = autoPreset(c.hints, c.coordinates);
    EXPECT_EQ(choice.preset, c.preset) << c.hints.taxon << " / " << c.hints.sensor_type;
    EXPECT_FALSE(choice.reason.empty());
    EXPECT_EQ(qcOptionsForPreset("auto", c.coordinates, 1.0, c.hints).preset, c.preset);
  }
  EXPECT_EQ(taxonGroupOf("  thalassarche   chrysostoma"), TaxonGroup::FlyingBird);
  EXPECT_EQ(taxonGroupOf("Thalassarche_melanophris"), TaxonGroup::FlyingBird);
  EXPECT_EQ(taxonGroupOf(""), TaxonGroup::Unknown);
}

TEST(QcPresets, ReaderKeepsTaxonSensorAndStations) {
  const TrackFile file =
      readCsvText("m.csv",
                  "timestamp,location-long,location-lat,individual-local-identifier,"
                  "individual-taxon-canonical-name,sensor-type,receiver_sn\n"
                  "2020-01-01 00:00:00.000,10,50,a,,gps,R1\n"
                  "2020-01-01 01:00:00.000,10.1,50,a,Larus fuscus,gps,R2\n"
                  "2020-01-01 02:00:00.000,10.2,50,b,Alces alces,,R2\n"
                  "2020-01-01 03:00:00.000,10.3,50,a,Larus fuscus,gps,R1\n",
                  {});
  ASSERT_EQ(file.individuals.size(), 2u);
  const Track& a = file.individuals[0];
  EXPECT_EQ(a.taxon, "Larus fuscus");  // the first non-empty value
  EXPECT_EQ(a.sensor_type, "gps");
  EXPECT_EQ(a.station_names, (std::vector<std::string>{"R1", "R2"}));
  EXPECT_EQ(std::vector<std::uint32_t>(a.station_of_fix.begin(), a.station_of_fix.end()),
            (std::vector<std::uint32_t>{0, 1, 0}));
  EXPECT_EQ(file.individuals[1].station_names, std::vector<std::string>{"R2"});
  EXPECT_EQ(file.time_decimals, 3);
}

// An Argos track of a flying seabird: hourly fixes 36-72 km apart (10-20 m/s, ordinary
// albatross flight) and three Argos outliers 300 km off the line. The seal preset flags most of
// the track and warns; auto, told the taxon, flags just the outliers.
std::string albatrossCsv(bool with_taxon) {
  std::ostringstream csv;
  csv << "timestamp,lon,lat,id"
      << (with_taxon ? ",individual-taxon-canonical-name,sensor-type" : "") << "\n";
  const auto& g = GeographicLib::Geodesic::WGS84();
  double lat = -50.0, lon = 60.0;
  for (int k = 0; k < 60; ++k) {
    double olat = lat, olon = lon;
    if (k == 15 || k == 31 || k == 47) {
      double a2;
      g.Direct(lat, lon, 0.0, 300e3, olat, olon, a2);  // 300 km north of the line
    }
    const long long t = 1580515200LL + 3600LL * k;
    csv << formatUtcDateTime(static_cast<double>(t)) << "," << olon << "," << olat << ",bird";
    if (with_taxon) csv << ",Thalassarche melanophris,argos-doppler-shift";
    csv << "\n";
    const double speed_m_s = 10.0 + 10.0 * (k % 3) / 2.0;  // 10, 15, 20 m/s
    double a2;
    g.Direct(lat, lon, 95.0, speed_m_s * 3600.0, lat, lon, a2);
  }
  return csv.str();
}

std::vector<std::uint32_t> linesWith(const QcTable& t, std::uint32_t flag) {
  std::vector<std::uint32_t> out;
  for (const Fix& f : t.fixes) {
    if (f.flags & flag) out.push_back(f.row);
  }
  return out;
}

TEST(QcPresets, ArgosSeabirdFlagsItsOutliersNotItsFlight) {
  AnalysisOptions options;
  const TrackFile told = readCsvText("bird.csv", albatrossCsv(true), {});
  const QcTable bird = analyseIndividual(told, 0, options);
  EXPECT_EQ(bird.options.preset, "seabird-argos");
  EXPECT_EQ(linesWith(bird, kSpeed), (std::vector<std::uint32_t>{17, 33, 49}));  // k + 2
  EXPECT_TRUE(qcWarnings(bird).empty());
  const TrackFile untold = readCsvText("bird.csv", albatrossCsv(false), {});
  const QcTable as_seal = analyseIndividual(untold, 0, options);
  EXPECT_EQ(as_seal.options.preset, "argos-marine-mammal");
  EXPECT_GT(linesWith(as_seal, kSpeed).size(), 15u);
  ASSERT_EQ(qcWarnings(as_seal).size(), 1u);
  EXPECT_EQ(qcWarnings(as_seal)[0].code, "speed_flags_implausible");
}

// An acoustic array from the public facts of a layout: receivers on a line 800 m apart, a
// 500 m detection range. A fish swims along it at 0.4 m/s and transmits every 120 s (nominal
// delay); receivers within range hear it, so where ranges overlap two receivers 800 m apart hear
// it seconds apart. One false detection: a single one on a receiver 6.4 km down the line.
std::string arrayCsv() {
  std::ostringstream csv;
  csv << "timestamp,lon,lat,transmitter,station\n";
  const auto& g = GeographicLib::Geodesic::WGS84();
  const double lat0 = 36.8, lon0 = -121.9;  // a bay on the Californian coast
  auto receiver = [&](int r, double& lat, double& lon) {
    double a2;
    g.Direct(lat0, lon0, 90.0, 800.0 * r, lat, lon, a2);
  };
  const double t0 = 1577836800.0;  // 2020-01-01; the swim ends 2.83 km along, by R4
  for (int ping = 0; ping < 60; ++ping) {
    const double t = t0 + 120.0 * ping;
    const double along_m = 0.4 * 120.0 * ping;  // 0 .. 2.8 km
    for (int r = 0; r < 5; ++r) {
      if (std::fabs(along_m - 800.0 * r) > 500.0) continue;
      double lat, lon;
      receiver(r, lat, lon);
      csv << formatUtcDateTime(t + 2.0 * r, true) << "," << std::setprecision(10) << lon << ","
          << lat << ",A69-1601-1234,R" << r << "\n";
    }
  }
  double lat, lon;
  receiver(8, lat, lon);
  csv << formatUtcDateTime(t0 + 3000.0, true) << "," << lon << "," << lat << ",A69-1601-1234,R8\n";
  return csv.str();
}

TEST(QcPresets, AcousticArrayAllowsForRangeAndFlagsTheIsolatedDetection) {
  const TrackFile file = readCsvText("array.csv", arrayCsv(), {});
  ASSERT_EQ(file.individuals.size(), 1u);
  AnalysisOptions options;
  const QcTable fish = analyseIndividual(file, 0, options);
  EXPECT_EQ(fish.options.preset, "acoustic-array");
  ASSERT_TRUE(fish.hasStations());
  EXPECT_EQ(fish.station_names.size(), 6u);  // R0-R4 along the swim, and R8
  const std::vector<std::uint32_t> isolated = linesWith(fish, kIsolatedDetection);
  ASSERT_EQ(isolated.size(), 1u);
  const std::size_t at = std::find_if(fish.fixes.begin(), fish.fixes.end(),
                                      [&](const Fix& f) { return f.row == isolated[0]; }) -
                         fish.fixes.begin();
  EXPECT_EQ(fish.stationOf(at), "R8");
  EXPECT_TRUE(linesWith(fish, kSpeed).empty());  // 800 m in 2 s is within twice the range
  // Without the range every hand-over between receivers is a 400 m/s swim.
  options.detection_range_m = 0.0;
  const QcTable raw = analyseIndividual(file, 0, options);
  EXPECT_GT(linesWith(raw, kSpeed).size(), 3u);
}

// glatos::false_detections' rule: the lag to the nearer detection on the same receiver,
// previous or next, at most the window; a receiver's only detection fails.
TEST(QcPresets, IsolatedDetectionWindowIsInclusiveAndPerReceiver) {
  const TrackFile file = readCsvText("w.csv",
                                     "t,x,y,station\n"
                                     "0,0,0,A\n"
                                     "3600,0,0,A\n"       // 3600 s after: both pass
                                     "3700,800,0,B\n"     // B's only detection
                                     "8000,0,0,A\n"       // 4400 s after the last on A
                                     "8000.5,800,0,C\n",  // C's only detection
                                     {});
  QcOptions options = qcOptionsForPreset("acoustic-array", CoordinateKind::LocalMetres);
  const QcTable t = runQualityControl(file, 0, options);
  EXPECT_EQ(linesWith(t, kIsolatedDetection), (std::vector<std::uint32_t>{4, 5, 6}));
  options.false_detection_window_s.reset();
  EXPECT_TRUE(linesWith(runQualityControl(file, 0, options), kIsolatedDetection).empty());
}

// Bjørneraas et al. (2010): a spike needs both steps faster than 1500 m/h, whatever their length.
TEST(QcPresets, TerrestrialSpikeNeedsFastSteps) {
  const QcOptions land = qcOptionsForPreset("terrestrial-gps", CoordinateKind::LocalMetres);
  // 1 h fixes: out 2 km and straight back is a spike; out 1 km and back (1000 m/h) is not.
  for (double out_m : {2000.0, 1000.0}) {
    std::ostringstream csv;
    csv << "t,x,y\n0,0,0\n3600,10,0\n7200," << 20 + out_m << ",0\n10800,30,0\n14400,40,0\n";
    const QcTable t = runQualityControl(readCsvText("l.csv", csv.str(), {}), 0, land);
    EXPECT_EQ(linesWith(t, kSpike).size(), out_m > 1500.0 ? 1u : 0u) << out_m;
  }
}

TEST(QcPresets, TimesKeepTheInputsDecimals) {
  const TrackFile micro = readCsvText("u.csv",
                                      "timestamp,lon,lat\n"
                                      "2020-01-01T00:00:00.000001Z,10,50\n"
                                      "2020-01-01T00:00:00.250002Z,10.00001,50\n",
                                      {});
  EXPECT_EQ(micro.time_decimals, 6);
  const QcTable t = runQualityControl(micro, 0, qcOptionsForPreset("none", kGeo));
  std::ostringstream out;
  writeQcCsvRows(out, t);
  EXPECT_NE(out.str().find(",2020-01-01T00:00:00.000001Z,0.000000,"), std::string::npos)
      << out.str();
  EXPECT_NE(out.str().find(",2020-01-01T00:00:00.250002Z,0.250001,"), std::string::npos)
      << out.str();
  const TrackFile seconds = readCsvText("s.csv", "t,x,y\n0.0000001,0,0\n1.5,1,0\n", {});
  const QcTable s = runQualityControl(seconds, 0, qcOptionsForPreset("none", kGeo));
  std::ostringstream out_s;
  writeQcCsvRows(out_s, s);
  EXPECT_NE(out_s.str().find(",2,0.0000001,0.0000000,"), std::string::npos) << out_s.str();
  EXPECT_NE(out_s.str().find(",3,1.5000000,1.4999999,"), std::string::npos) << out_s.str();
  // Whole-second and millisecond input stays as before.
  EXPECT_EQ(formatTrackTime(1577836800.0, TimeKind::UtcDateTime, 0), "2020-01-01T00:00:00Z");
  EXPECT_EQ(formatTrackTime(1577836800.5, TimeKind::UtcDateTime, 3), "2020-01-01T00:00:00.500Z");
}

}  // namespace
}  // namespace sharksim
