// What the path says about the shark at a clock time (thesis 4.2.4, SPEC 7): where its root is,
// where it heads, how sharply it turns, how fast it swims and whether it climbs.
#pragma once

#include <glm/vec3.hpp>

#include <string>

#include "core/path/Path.h"

namespace sharksim {

enum class VerticalState { Rising, Holding, Sinking };
std::string verticalStateName(VerticalState state);  // "rising", "holding", "sinking"

struct PathAnalysisOptions {
  double body_length_m = 1.0;
  // Root to nose: the root sits between the pectoral and first dorsal fins (SPEC 8), about a
  // third of the body behind the nose in the generated model.
  double root_to_nose_fraction = 0.3;
  double spine_bone_fraction = 0.1;      // a2 lies one spine bone (1/10 body) beyond a1
  double lookahead_s = 0.5;              // speed and climb measured half a second ahead
  double vertical_dead_band_m_s = 0.02;  // |climb rate| below this is "holding"
  double vmax_m_s = 2.0;                 // path speeds above this are "illegal"
};

struct PathState {
  double t_s = 0.0;
  double marker = 0.0;
  double distance_m = 0.0;  // along the path
  // Path::markerAtDistance(distance_m): where the animal is in the drawn path's marker, which
  // its colours split at (swum behind, next fixes ahead).
  double path_marker = 0.0;
  glm::dvec3 root{0.0};
  // True bearing: clockwise from north on the ground (for lon/lat input, on the ellipsoid, not
  // the display plane's grid).
  double heading_deg = 0.0;
  // The same direction in the display plane: 0 along +y, 90 along +x. What drawing uses (the
  // model's yaw, the chase camera); equal to heading_deg for local metres.
  double grid_heading_deg = 0.0;
  double pitch_path_deg = 0.0;  // climb angle of the root-to-nose direction, up positive
  // Signed turning angle at the root, from true bearings: negative left, positive right.
  double turn_deg = 0.0;
  double speed_m_s = 0.0;  // path speed at the look-ahead point
  double climb_m_s = 0.0;  // vertical speed at the look-ahead point
  VerticalState vertical = VerticalState::Holding;
  bool illegal = false;  // speed above vmax
};

// Stateless: the same time always gives the same state, so seeking equals playing. A cursor
// makes consecutive evaluations O(1) while playing.
PathState analysePath(const Path& path, double t_s, const PathAnalysisOptions& options,
                      TimeCurve::Cursor* cursor = nullptr);

}  // namespace sharksim
