// Kinematics of lon/lat tracks against GeographicLib's own numbers (issue 12): the path's lengths
// and speeds are ground lengths on WGS84, its headings true bearings and its turns differences
// of true bearings, however far the track reaches from the projection's centre.
#include <gtest/gtest.h>

#include <GeographicLib/Geodesic.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include "TestFiles.h"
#include "core/path/PathAnalysis.h"
#include "core/sim/TrackLoader.h"
#include "core/track/QualityControl.h"

namespace sharksim {
namespace {

using GeographicLib::Geodesic;

struct LonLatFix {
  double t_s, lon_deg, lat_deg;
};

// QC without filters: every fix is a knot.
QcTable geographicTable(const std::vector<LonLatFix>& fixes) {
  Track track;
  std::uint32_t row = 2;
  for (const LonLatFix& f : fixes) {
    Fix fix;
    fix.time_s = f.t_s;
    fix.lon_deg = f.lon_deg;
    fix.lat_deg = f.lat_deg;
    fix.row = row++;
    track.fixes.push_back(fix);
  }
  return runQualityControl(std::move(track), CoordinateKind::Geographic, TimeKind::UtcDateTime,
                           qcOptionsForPreset("none", CoordinateKind::Geographic));
}

// Fixes every `step_m` along the geodesic from (lat, lon) at bearing azi, `speed_m_s` apart in
// time.
std::vector<LonLatFix> alongGeodesic(double lat_deg, double lon_deg, double azi_deg,
                                     double length_m, double step_m, double speed_m_s) {
  const Geodesic& g = Geodesic::WGS84();
  std::vector<LonLatFix> fixes;
  for (double s = 0.0; s <= length_m + 1e-6; s += step_m) {
    double lat, lon;
    g.Direct(lat_deg, lon_deg, azi_deg, s, lat, lon);
    fixes.push_back({s / speed_m_s, lon, lat});
  }
  return fixes;
}

// The ground length of one path segment the slow, independent way: 256 points of the plane
// spline, each taken back to lon/lat, and the geodesic distances between them summed.
double geodesicSegmentLength_m(const Path& path, const GeoFrame& frame, std::size_t segment) {
  const HermiteSegment h = path.spaceCurve().segment(segment);
  const Geodesic& g = Geodesic::WGS84();
  double total = 0.0;
  LonLat previous = lonLatOf(frame, h.p0.x, h.p0.y);
  for (int k = 1; k <= 256; ++k) {
    const glm::dvec3 p = h.position(k / 256.0);
    const LonLat here = lonLatOf(frame, p.x, p.y);
    double s12;
    g.Inverse(previous.lat_deg, previous.lon_deg, here.lat_deg, here.lon_deg, s12);
    total += s12;
    previous = here;
  }
  return total;
}

double worstSegmentLengthError(const Path& path, const GeoFrame& frame) {
  double worst = 0.0;
  for (std::size_t k = 0; k + 1 < path.knotCount(); ++k) {
    const double reference = geodesicSegmentLength_m(path, frame, k);
    worst = std::max(worst, std::fabs(path.arcLength().segmentLength_m(k) / reference - 1.0));
  }
  return worst;
}

// The bearing from the root to the point the heading is taken at (PathAnalysis: 0.3 body length
// ahead), by Geodesic::Inverse.
double inverseAzimuth_deg(const Path& path, const GeoFrame& frame, const PathState& state,
                          const PathAnalysisOptions& options) {
  const glm::dvec3 a1 = path.positionAtDistance(state.distance_m + options.root_to_nose_fraction *
                                                                       options.body_length_m);
  const LonLat from = lonLatOf(frame, state.root.x, state.root.y);
  const LonLat to = lonLatOf(frame, a1.x, a1.y);
  double azi1, azi2;
  Geodesic::WGS84().Inverse(from.lat_deg, from.lon_deg, to.lat_deg, to.lon_deg, azi1, azi2);
  return azi1;
}

double bearingDifference_deg(double a, double b) {
  return std::fabs(std::remainder(a - b, 360.0));
}

// Times between the first and last knots, 1,000 of them, avoiding the knots themselves.
std::vector<double> sampleTimes(const Path& path) {
  std::vector<double> times;
  const double t0 = path.startTime_s(), t1 = path.endTime_s();
  for (int k = 0; k < 1000; ++k) times.push_back(t0 + (k + 0.37) / 1000.0 * (t1 - t0));
  return times;
}

TEST(GeodesicKinematics, AnEightThousandKilometreGeodesicAtConstantSpeedStaysAtThatSpeed) {
  // From the Caribbean north-east across the Atlantic: 8,000 km, where the azimuthal
  // equidistant scale across the radius reaches 1.1 at both ends (the centre is the middle).
  const double speed_m_s = 1.5;
  const QcTable table =
      geographicTable(alongGeodesic(12.0, -70.0, 50.0, 8.0e6, 40000.0, speed_m_s));
  ASSERT_EQ(table.geo_frame.projection, GeoProjection::AzimuthalEquidistant);
  const Path path(table, SpaceCurveOptions{});
  EXPECT_NEAR(path.totalLength_m() / 8.0e6, 1.0, 1e-4);
  PathAnalysisOptions options;
  options.body_length_m = 2.0;
  options.vmax_m_s = 1e9;
  double worst_speed = 0.0, worst_heading = 0.0;
  for (const double t : sampleTimes(path)) {
    // The speed is read half a second ahead: far inside one 7-hour step.
    const PathState state = analysePath(path, t, options);
    worst_speed = std::max(worst_speed, std::fabs(state.speed_m_s / speed_m_s - 1.0));
    // The geodesic's own azimuth where the animal is (the along-track distance is the time).
    double lat, lon, azi;
    Geodesic::WGS84().Direct(12.0, -70.0, 50.0, t * speed_m_s, lat, lon, azi);
    worst_heading = std::max(worst_heading, bearingDifference_deg(state.heading_deg, azi));
  }
  std::cout << "8,000 km geodesic: worst speed error " << worst_speed << ", heading "
            << worst_heading << " deg\n";
  EXPECT_LT(worst_speed, 0.005);
  EXPECT_LT(worst_heading, 0.5);
  // In fact far better: the spline through fixes 40 km apart follows the geodesic closely.
  EXPECT_LT(worst_speed, 2e-4);
  EXPECT_LT(worst_heading, 0.05);
  EXPECT_LT(worstSegmentLengthError(path, table.geo_frame), 1e-5);
}

TEST(GeodesicKinematics, DueEastAlongSixtyNorthReadsNinetyDegreesAllTheWay) {
  // 60 degrees of longitude along 60 N (3,340 km): the grid bearing of the projection turns from
  // 105 to 75 degrees along it; the true bearing of a parallel is 90 everywhere.
  std::vector<LonLatFix> fixes;
  for (int k = 0; k <= 120; ++k) fixes.push_back({k * 3600.0, -30.0 + 0.5 * k, 60.0});
  const QcTable table = geographicTable(fixes);
  ASSERT_EQ(table.geo_frame.projection, GeoProjection::AzimuthalEquidistant);
  const Path path(table, SpaceCurveOptions{});
  PathAnalysisOptions options;
  options.vmax_m_s = 1e9;
  double worst_heading = 0.0, worst_turn = 0.0, widest_grid_error = 0.0;
  for (const double t : sampleTimes(path)) {
    const PathState state = analysePath(path, t, options);
    worst_heading = std::max(worst_heading, bearingDifference_deg(state.heading_deg, 90.0));
    EXPECT_LT(bearingDifference_deg(state.heading_deg,
                                    inverseAzimuth_deg(path, table.geo_frame, state, options)),
              0.01)
        << t;
    worst_turn = std::max(worst_turn, std::fabs(state.turn_deg));
    widest_grid_error =
        std::max(widest_grid_error, bearingDifference_deg(state.grid_heading_deg, 90.0));
  }
  std::cout << "60 N: worst heading error " << worst_heading << " deg (grid " << widest_grid_error
            << " deg)\n";
  EXPECT_LT(worst_heading, 0.5);
  // The parallel turns left (it is not a geodesic) by its geodesic curvature tan(lat) / N:
  // 0.2 L ahead that is about 5e-5 degrees for a 1 m animal.
  EXPECT_LT(worst_turn, 1e-3);
  EXPECT_GT(widest_grid_error, 10.0);  // the plane alone would have been 15 degrees out
  // A parallel's speed: the fixes are 27.9 km apart on it, an hour apart.
  const double step_m = 0.5 / 360.0 * 2.0 * 3.14159265358979 *
                        Geodesic::WGS84().EquatorialRadius() * std::cos(60.0 * 3.14159265 / 180.0) /
                        std::sqrt(1.0 - 0.00669438 * 0.75);
  const PathState mid = analysePath(path, 60.5 * 3600.0, options);
  EXPECT_NEAR(mid.speed_m_s / (step_m / 3600.0), 1.0, 0.005);
  EXPECT_LT(worstSegmentLengthError(path, table.geo_frame), 1e-5);
}

TEST(GeodesicKinematics, AMeridianReadsNorthAndItsLength) {
  // From 40 S to 40 N along 10 E: 8,850 km, heading 0 all the way.
  std::vector<LonLatFix> fixes;
  for (int k = 0; k <= 80; ++k) fixes.push_back({k * 7200.0, 10.0, -40.0 + k});
  const QcTable table = geographicTable(fixes);
  const Path path(table, SpaceCurveOptions{});
  double meridian_m;
  Geodesic::WGS84().Inverse(-40.0, 10.0, 40.0, 10.0, meridian_m);
  EXPECT_NEAR(path.totalLength_m() / meridian_m, 1.0, 1e-4);
  PathAnalysisOptions options;
  options.vmax_m_s = 1e9;
  for (const double t : sampleTimes(path)) {
    const PathState state = analysePath(path, t, options);
    EXPECT_LT(bearingDifference_deg(state.heading_deg, 0.0), 0.05) << t;
  }
  EXPECT_LT(worstSegmentLengthError(path, table.geo_frame), 1e-5);
}

TEST(GeodesicKinematics, CrossingTheAntimeridianKeepsSpeedAndBearing) {
  // East along a geodesic from 170 E across 180 to 170 W, longitudes as signed degrees.
  const double speed_m_s = 0.8;
  const std::vector<LonLatFix> fixes = alongGeodesic(-20.0, 170.0, 80.0, 2.5e6, 25000.0, speed_m_s);
  ASSERT_LT(fixes.back().lon_deg, -160.0);  // it crossed
  const QcTable table = geographicTable(fixes);
  const Path path(table, SpaceCurveOptions{});
  EXPECT_NEAR(path.totalLength_m() / 2.5e6, 1.0, 1e-4);
  PathAnalysisOptions options;
  options.vmax_m_s = 1e9;
  for (const double t : sampleTimes(path)) {
    const PathState state = analysePath(path, t, options);
    EXPECT_NEAR(state.speed_m_s / speed_m_s, 1.0, 0.005) << t;
    double lat, lon, azi;
    Geodesic::WGS84().Direct(-20.0, 170.0, 80.0, t * speed_m_s, lat, lon, azi);
    EXPECT_LT(bearingDifference_deg(state.heading_deg, azi), 0.05) << t;
  }
}

TEST(GeodesicKinematics, OverThePoleTheBearingFlipsFromNorthToSouth) {
  // Up the 0 E meridian, over the North Pole and down 180 E: 2,200 km. Past the pole "north"
  // points back: the true bearing is 180 there, whatever the plane's axes say.
  const double speed_m_s = 1.0;
  const std::vector<LonLatFix> fixes = alongGeodesic(80.0, 0.0, 0.0, 2.2e6, 20000.0, speed_m_s);
  const QcTable table = geographicTable(fixes);
  const Path path(table, SpaceCurveOptions{});
  double to_pole_m;
  Geodesic::WGS84().Inverse(80.0, 0.0, 90.0, 0.0, to_pole_m);
  PathAnalysisOptions options;
  options.vmax_m_s = 1e9;
  int before = 0, after = 0;
  for (const double t : sampleTimes(path)) {
    const PathState state = analysePath(path, t, options);
    EXPECT_NEAR(state.speed_m_s / speed_m_s, 1.0, 0.005) << t;
    const double s_m = t * speed_m_s;
    if (std::fabs(s_m - to_pole_m) < 5000.0) continue;  // within 5 km of the pole
    const double expected = s_m < to_pole_m ? 0.0 : 180.0;
    EXPECT_LT(bearingDifference_deg(state.heading_deg,
                                    inverseAzimuth_deg(path, table.geo_frame, state, options)),
              0.05)
        << t;
    EXPECT_LT(bearingDifference_deg(state.heading_deg, expected), 0.5) << t;
    (s_m < to_pole_m ? before : after)++;
  }
  EXPECT_GT(before, 300);
  EXPECT_GT(after, 300);
}

TEST(GeodesicKinematics, TurnsAreDifferencesOfTrueBearings) {
  // A right-angled corner at 70 N, 1,500 km from the start of a 3,000 km track.
  std::vector<LonLatFix> fixes = alongGeodesic(70.0, -40.0, 90.0, 1.5e6, 30000.0, 1.0);
  double lat, lon, azi;
  Geodesic::WGS84().Direct(70.0, -40.0, 90.0, 1.5e6, lat, lon, azi);
  const double t_corner = fixes.back().t_s;
  for (double s = 30000.0; s <= 1.5e6 + 1e-6; s += 30000.0) {
    double la, lo;
    Geodesic::WGS84().Direct(lat, lon, azi + 90.0, s, la, lo);  // a right turn
    fixes.push_back({t_corner + s, lo, la});
  }
  const QcTable table = geographicTable(fixes);
  const Path path(table, SpaceCurveOptions{});
  PathAnalysisOptions options;
  options.vmax_m_s = 1e9;
  options.body_length_m = 1000.0;  // a body long enough for the corner's curve to show a turn
  // Across the corner, on the straight stretches either side, the heading changes by the
  // change of the two geodesics' own azimuths: 90 degrees plus what each turned on its way.
  const PathState in = analysePath(path, t_corner - 45000.0, options);
  const PathState out = analysePath(path, t_corner + 45000.0, options);
  double la, lo, azi_in, azi_out;
  Geodesic::WGS84().Direct(70.0, -40.0, 90.0, 1.5e6 - 45000.0, la, lo, azi_in);
  Geodesic::WGS84().Direct(lat, lon, azi + 90.0, 45000.0, la, lo, azi_out);
  EXPECT_LT(bearingDifference_deg(in.heading_deg, azi_in), 0.05);
  EXPECT_LT(bearingDifference_deg(out.heading_deg, azi_out), 0.05);
  // Round the corner the turn is the difference of the true bearings to the two points ahead
  // (Geodesic::Inverse), and it is a right turn.
  const double nose_m = options.root_to_nose_fraction * options.body_length_m;
  const double bone_m = options.spine_bone_fraction * options.body_length_m;
  double worst_deg = 0.0, sharpest_deg = 0.0;
  for (double t = t_corner - 30000.0; t <= t_corner + 30000.0; t += 1000.0) {
    const PathState state = analysePath(path, t, options);
    const LonLat root = lonLatOf(table.geo_frame, state.root.x, state.root.y);
    const glm::dvec3 a1 = path.positionAtDistance(state.distance_m + nose_m);
    const glm::dvec3 a2 = path.positionAtDistance(state.distance_m + nose_m + bone_m);
    const LonLat l1 = lonLatOf(table.geo_frame, a1.x, a1.y);
    const LonLat l2 = lonLatOf(table.geo_frame, a2.x, a2.y);
    double b1, b2, unused;
    Geodesic::WGS84().Inverse(root.lat_deg, root.lon_deg, l1.lat_deg, l1.lon_deg, b1, unused);
    Geodesic::WGS84().Inverse(root.lat_deg, root.lon_deg, l2.lat_deg, l2.lon_deg, b2, unused);
    worst_deg = std::max(worst_deg, std::fabs(state.turn_deg - std::remainder(b2 - b1, 360.0)));
    sharpest_deg = std::max(sharpest_deg, state.turn_deg);
  }
  EXPECT_LT(worst_deg, 1e-3);
  EXPECT_GT(sharpest_deg, 0.05);  // the corner did turn the body, to the right
}

TEST(GeodesicKinematics, ASmallHighArcticTrackReadsTrueBearingsToo) {
  // 19 km due east along 80 N: the tangent plane (no projection scale to speak of), whose grid
  // north is 1 degree off true north at the far end by meridian convergence.
  std::vector<LonLatFix> fixes;
  for (int k = 0; k <= 20; ++k) fixes.push_back({k * 600.0, 5.0 + 0.05 * k, 80.0});
  const QcTable table = geographicTable(fixes);
  ASSERT_EQ(table.geo_frame.projection, GeoProjection::LocalCartesian);
  const Path path(table, SpaceCurveOptions{});
  PathAnalysisOptions options;
  options.vmax_m_s = 1e9;
  const PathState end = analysePath(path, path.endTime_s() - 300.0, options);
  EXPECT_LT(bearingDifference_deg(end.heading_deg, 90.0), 0.05);
  EXPECT_GT(bearingDifference_deg(end.grid_heading_deg, 90.0), 0.8);
}

// Real tracks: the bundled bearded seals (Argos, 1,500 km) and the ten longest-lived Atlantic
// storms (HURDAT2, up to 8,000 km). Every speed is a ground speed and every heading a true
// bearing; the plane's own lengths and bearings are measured too, to show what was corrected.
struct RealTrackErrors {
  double length = 0.0, plane_length = 0.0;           // worst relative segment-length error
  double heading_deg = 0.0, grid_heading_deg = 0.0;  // worst bearing error
};

RealTrackErrors measureRealTrack(const QcTable& table) {
  RealTrackErrors e;
  const Path path(table, SpaceCurveOptions{});
  const ArcLengthTable plane(path.spaceCurve());
  const std::size_t segments = path.knotCount() - 1;
  const std::size_t stride = std::max<std::size_t>(1, segments / 300);
  for (std::size_t k = 0; k < segments; k += stride) {
    const double reference = geodesicSegmentLength_m(path, table.geo_frame, k);
    if (!(reference > 1.0)) continue;  // a resting animal: no length to be wrong about
    e.length = std::max(e.length, std::fabs(path.arcLength().segmentLength_m(k) / reference - 1));
    e.plane_length = std::max(e.plane_length, std::fabs(plane.segmentLength_m(k) / reference - 1));
  }
  PathAnalysisOptions options;
  options.vmax_m_s = 1e9;
  for (const double t : sampleTimes(path)) {
    const PathState state = analysePath(path, t, options);
    if (state.speed_m_s < 1e-3) continue;  // standing still: no bearing
    const double reference = inverseAzimuth_deg(path, table.geo_frame, state, options);
    e.heading_deg = std::max(e.heading_deg, bearingDifference_deg(state.heading_deg, reference));
    e.grid_heading_deg =
        std::max(e.grid_heading_deg, bearingDifference_deg(state.grid_heading_deg, reference));
  }
  return e;
}

TEST(GeodesicKinematics, RealSealAndStormTracksAreMeasuredOnTheEllipsoid) {
  AnalysisOptions analysis;
  analysis.preset = "none";
  RealTrackErrors worst;
  std::size_t tracks = 0;
  auto fold = [&](const RealTrackErrors& e) {
    worst.length = std::max(worst.length, e.length);
    worst.plane_length = std::max(worst.plane_length, e.plane_length);
    worst.heading_deg = std::max(worst.heading_deg, e.heading_deg);
    worst.grid_heading_deg = std::max(worst.grid_heading_deg, e.grid_heading_deg);
    ++tracks;
  };
  const TrackFile seals =
      loadTrackFile(testing::dataFile("bearded_seal_argos_alaska.csv"), analysis);
  for (std::size_t i = 0; i < seals.individuals.size(); ++i) {
    fold(measureRealTrack(analyseIndividual(seals, i, analysis)));
  }
  const TrackFile storms =
      loadTrackFile(testing::dataFile("atlantic_storm_tracks_hurdat2.csv"), analysis);
  std::vector<std::size_t> order(storms.individuals.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return storms.individuals[a].fixes.size() > storms.individuals[b].fixes.size();
  });
  for (std::size_t i = 0; i < 10; ++i)
    fold(measureRealTrack(analyseIndividual(storms, order[i], analysis)));
  ASSERT_EQ(tracks, 13u);
  std::cout << "worst segment length error " << worst.length << " (plane " << worst.plane_length
            << "), heading " << worst.heading_deg << " deg (grid " << worst.grid_heading_deg
            << " deg)\n";
  RecordProperty("worst_length_error", std::to_string(worst.length));
  RecordProperty("worst_heading_error_deg", std::to_string(worst.heading_deg));
  EXPECT_LT(worst.length, 1e-4);
  EXPECT_LT(worst.heading_deg, 0.05);
  // What the plane alone gave: the storms reach where its scale is several per cent out.
  EXPECT_GT(worst.plane_length, 0.01);
  EXPECT_GT(worst.grid_heading_deg, 5.0);
}

}  // namespace
}  // namespace sharksim
