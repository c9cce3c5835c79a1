#include "core/path/PathAnalysis.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace sharksim {
namespace {

constexpr double kDegPerRad = 57.29577951308232;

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
  // The cursor serves both curves: they share their knots. Copied so that the marker and the
  // distance each walk from the previous frame's segment.
  TimeCurve::Cursor distance_cursor = cursor ? *cursor : TimeCurve::Cursor{};
  state.marker = path.marker(t_s, cursor);
  state.distance_m = path.distanceAt_m(t_s, cursor ? &distance_cursor : nullptr);
  state.root = path.positionAtDistance(state.distance_m);

  const double nose_m = options.root_to_nose_fraction * options.body_length_m;
  const double bone_m = options.spine_bone_fraction * options.body_length_m;
  const glm::dvec3 a1 = path.positionAtDistance(state.distance_m + nose_m);
  const glm::dvec3 a2 = path.positionAtDistance(state.distance_m + nose_m + bone_m);
  const glm::dvec3 ahead = a1 - state.root;
  const double horizontal = std::hypot(ahead.x, ahead.y);
  if (horizontal > 0.0)
    state.heading_deg = std::fmod(std::atan2(ahead.x, ahead.y) * kDegPerRad + 360.0, 360.0);
  state.pitch_path_deg = std::atan2(ahead.z, horizontal) * kDegPerRad;
  // Signed horizontal angle from root->a1 to root->a2; clockwise seen from above (a right turn)
  // is positive, as the thesis's rig expects.
  const glm::dvec3 further = a2 - state.root;
  const double cross_z = ahead.x * further.y - ahead.y * further.x;
  const double dot = ahead.x * further.x + ahead.y * further.y;
  if (horizontal > 0.0) state.turn_deg = -std::atan2(cross_z, dot) * kDegPerRad;

  // Speed and climb half a second ahead: the anticipation makes the shark seem to follow the
  // path on purpose (thesis 4.2.4). Past the end of the track the shark has stopped.
  const double t_ahead = std::min(t_s + options.lookahead_s, path.endTime_s());
  state.speed_m_s = path.speedAt_m_s(t_ahead);
  const double dt = 0.05;
  const double t0 = std::max(path.startTime_s(), t_ahead - dt);
  if (t_ahead > t0) {
    const double z1 = path.positionAtDistance(path.distanceAt_m(t_ahead)).z;
    const double z0 = path.positionAtDistance(path.distanceAt_m(t0)).z;
    state.climb_m_s = (z1 - z0) / (t_ahead - t0);
  }
  if (state.climb_m_s > options.vertical_dead_band_m_s) {
    state.vertical = VerticalState::Rising;
  } else if (state.climb_m_s < -options.vertical_dead_band_m_s) {
    state.vertical = VerticalState::Sinking;
  }
  state.illegal = state.speed_m_s > options.vmax_m_s;
  return state;
}

}  // namespace sharksim
