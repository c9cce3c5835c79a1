#include "core/path/PathAnalysis.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace sharksim {
namespace {

constexpr double kDegPerRad = 57.29577951308232;

// The plane's signed angle from `a` to `b`, anticlockwise positive.
double gridTurn_deg(const glm::dvec3& a, const glm::dvec3& b) {
  const double cross_z = a.x * b.y - a.y * b.x;
  const double dot = a.x * b.x + a.y * b.y;
  return std::atan2(cross_z, dot) * kDegPerRad;
}

}  // namespace

std::string verticalStateName(VerticalState state) {
  switch (state) {
    case VerticalState::Rising:
      return "rising";
    case VerticalState::Holding:
      return "holding";
    case VerticalState::Sinking:
      return "sinking";
  }
  return "holding";
}

PathState analysePath(const Path& path, double t_s, const PathAnalysisOptions& options,
                      TimeCurve::Cursor* cursor) {
  PathState state;
  state.t_s = t_s;
  // The time and distance curves share their knots, so one cursor serves both; copies keep
  // each walking from the previous frame's segment.
  TimeCurve::Cursor distance_cursor = cursor ? *cursor : TimeCurve::Cursor{};
  TimeCurve::Cursor ahead_cursor = distance_cursor;
  state.marker = path.marker(t_s, cursor);
  state.distance_m = path.distanceAt_m(t_s, cursor ? &distance_cursor : nullptr);
  // Root, nose and one bone further lie within a body length: the root's segment is the hint.
  std::size_t segment = distance_cursor.segment;
  std::size_t* hint = cursor ? &segment : nullptr;
  state.root = path.locate(state.distance_m, hint).position;
  state.path_marker = path.markerAtDistance(state.distance_m, hint);

  const double nose_m = options.root_to_nose_fraction * options.body_length_m;
  const double bone_m = options.spine_bone_fraction * options.body_length_m;
  const glm::dvec3 a1 = path.locate(state.distance_m + nose_m, hint).position;
  const glm::dvec3 a2 = path.locate(state.distance_m + nose_m + bone_m, hint).position;
  const glm::dvec3 ahead = a1 - state.root;
  const double grid_horizontal = std::hypot(ahead.x, ahead.y);
  if (grid_horizontal > 0.0) {
    state.grid_heading_deg = std::fmod(std::atan2(ahead.x, ahead.y) * kDegPerRad + 360.0, 360.0);
  }
  // Bearings and the horizontal length on the ground (the plane's own for local metres).
  const GroundMap ground = path.groundMapAt(state.root);
  const glm::dvec3 further = a2 - state.root;
  const double horizontal = ground.length_m(ahead.x, ahead.y);
  state.heading_deg =
      path.geographic() ? ground.azimuth_deg(ahead.x, ahead.y) : state.grid_heading_deg;
  state.pitch_path_deg = std::atan2(ahead.z, horizontal) * kDegPerRad;
  // Signed horizontal angle from root->a1 to root->a2; clockwise seen from above (a right turn)
  // is positive, as the thesis's rig expects.
  if (horizontal > 0.0 && ground.length_m(further.x, further.y) > 0.0) {
    const double turn = ground.azimuth_deg(further.x, further.y) - state.heading_deg;
    state.turn_deg =
        std::remainder(path.geographic() ? turn : -gridTurn_deg(ahead, further), 360.0);
  }

  // Speed and climb half a second ahead: the anticipation makes the shark seem to follow the
  // path on purpose (thesis 4.2.4). Past the end of the track the shark has stopped. The climb
  // is the speed times the vertical part of the direction of travel there: exact, no finite
  // difference.
  const double t_ahead = std::min(t_s + options.lookahead_s, path.endTime_s());
  TimeCurve::Cursor* lookahead = cursor ? &ahead_cursor : nullptr;
  state.speed_m_s = path.speedAt_m_s(t_ahead, lookahead);
  const Path::Point at = path.locate(path.distanceAt_m(t_ahead, lookahead), hint);
  state.climb_m_s = state.speed_m_s * at.direction.z;
  if (state.climb_m_s > options.vertical_dead_band_m_s) {
    state.vertical = VerticalState::Rising;
  } else if (state.climb_m_s < -options.vertical_dead_band_m_s) {
    state.vertical = VerticalState::Sinking;
  }
  state.illegal = state.speed_m_s > options.vmax_m_s;
  return state;
}

}  // namespace sharksim
