// The clock-driven pipeline (SPEC 4): one individual's QC table becomes a path, a tail-beat
// phase table, a keyframe queue and a skinned shark, and `frameAt(t)` answers everything a
// front end draws at clock time t. Render, app and CLI all step this one object, so what the
// window shows, what a screenshot shows and what a test asserts are the same numbers.
#pragma once

#include <glm/mat4x4.hpp>

#include <memory>
#include <vector>

#include "core/path/Path.h"
#include "core/path/PathAnalysis.h"
#include "core/shark/KeyframeQueue.h"
#include "core/shark/Locomotion.h"
#include "core/shark/SharkMesh.h"
#include "core/shark/Skeleton.h"
#include "core/shark/SkinWeights.h"
#include "core/sim/BeatDisplay.h"

namespace sharksim {

// When the display lifts knots by 0.3 sin(index) (SPEC 10): Auto lifts data without depth,
// which is recognised by every used fix sharing one z.
enum class DisplayLift { Auto, On, Off };

struct SimulationOptions {
  SpaceCurveOptions spline;  // centripetal Catmull-Rom by default
  PathTiming timing = PathTiming::Distance;
  double body_length_m = 1.0;
  HarmonicMode harmonics = HarmonicMode::B;
  double key_interval_s = 1.0 / 60.0;
  std::size_t mesh_vertices = 12000;
  DisplayLift lift = DisplayLift::Auto;
};

// What is drawn at one clock time. The skinned vertices are in model space (x nose -> tail,
// y up, z left); `model_to_world` places them, lift included.
struct SimFrame {
  double t_s = 0.0;
  PathState state;  // root, heading, speed, climb, vertical, illegal
  SharkPose pose;
  double tail_beat_hz = 0.0;  // the true one, whatever the drawn beat (BeatDisplay.h)
  // The drawn tail-beat phase over the true one: 1 at real speed, below 1 when the playback
  // rate would beat the tail faster than the screen can show.
  double shown_phase_scale = 1.0;
  double display_lift_m = 0.0;  // added to z of everything drawn at this marker
  glm::dmat4 model_to_world{1.0};
  const SkinnedVertices* skinned = nullptr;  // owned by the Simulation, valid until next frame
};

class Simulation {
 public:
  // Keeps a copy of nothing but what it builds; `table` may be discarded afterwards except
  // that knot rows index into it. Throws std::invalid_argument when no fix is used.
  Simulation(const QcTable& table, const SimulationOptions& options = {});
  // The same with a model brought from a file (a rigged glTF shark): its skeleton must have
  // the generated rig's 25 bones and the mesh a skin bound to it; options.mesh_vertices and
  // the body length of the generated model are then unused.
  Simulation(const QcTable& table, const SimulationOptions& options, Skeleton skeleton,
             SharkMesh mesh);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  double startTime_s() const { return path_.startTime_s(); }
  double endTime_s() const { return path_.endTime_s(); }

  // Stateless in t except for the keyframe queue, which makes playing forward cheap and
  // gives exactly the same frame as a seek (KeyframeQueue). At a playback rate that would beat
  // the tail faster than kShownTailBeatCap_hz on screen, the pose is posed directly at t with
  // the phase scaled by shownPhaseScale (no keyframes: frames are seconds of clock apart):
  // still a function of t and the rate alone, so seek equals play at the same rate.
  const SimFrame& frameAt(double t_s, const FrameDisplay& display = {});
  // Path state only (no pose, no skinning): for plots and read-outs at arbitrary times.
  PathState stateAt(double t_s) const;

  const Path& path() const { return path_; }
  const Skeleton& skeleton() const { return skeleton_; }
  const SharkMesh& mesh() const { return mesh_; }
  const PhaseTable& phases() const { return phases_; }
  const Locomotion& locomotion() const { return locomotion_; }
  const PathAnalysisOptions& analysisOptions() const { return analysis_; }
  const SimulationOptions& options() const { return options_; }
  bool liftsDisplay() const { return lift_; }
  // The lift at a location marker, 0 when the display is not lifted.
  double displayLiftAt_m(double marker) const;

 private:
  SimulationOptions options_;
  Path path_;
  PathAnalysisOptions analysis_;
  Locomotion locomotion_;
  PhaseTable phases_;
  Skeleton skeleton_;
  SharkMesh mesh_;
  std::unique_ptr<KeyframeQueue> queue_;
  bool lift_ = false;
  TimeCurve::Cursor cursor_;
  std::vector<glm::dquat> deltas_;
  std::vector<glm::mat4> bone_matrices_;
  SkinnedVertices skinned_;
  SimFrame frame_;
};

// True when every used fix of `table` has the same z: 2D data that the display lifts.
bool tableIsFlat(const QcTable& table);

}  // namespace sharksim
