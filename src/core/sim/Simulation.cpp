#include "core/sim/Simulation.h"

#include <cmath>
#include <stdexcept>

#include "core/path/DisplayOffset.h"
#include "core/shark/SharkRig.h"

namespace sharksim {
namespace {

PathAnalysisOptions analysisFor(const QcTable& table, const SimulationOptions& options) {
  PathAnalysisOptions analysis;
  analysis.body_length_m = options.body_length_m;
  analysis.vmax_m_s = table.options.vmax_m_s;
  return analysis;
}

LocomotionOptions locomotionFor(const SimulationOptions& options) {
  LocomotionOptions locomotion;
  locomotion.body_length_m = options.body_length_m;
  locomotion.harmonics = options.harmonics;
  return locomotion;
}

}  // namespace

bool tableIsFlat(const QcTable& table) {
  bool seen = false;
  double z0 = 0.0;
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (!table.used[i]) continue;
    const double z = table.fixes[i].z_m;
    if (!std::isfinite(z)) continue;
    if (!seen) {
      z0 = z;
      seen = true;
    } else if (std::fabs(z - z0) > 1e-9) {
      return false;
    }
  }
  return true;
}

Simulation::Simulation(const QcTable& table, const SimulationOptions& options)
    : Simulation(table, options, Skeleton(options.body_length_m), SharkMesh{}) {}

Simulation::Simulation(const QcTable& table, const SimulationOptions& options, Skeleton skeleton,
                       SharkMesh mesh)
    : options_(options),
      path_(table, options.spline, nullptr, options.timing),
      analysis_(analysisFor(table, options)),
      locomotion_(locomotionFor(options)),
      phases_(path_, locomotion_.options()),
      skeleton_(std::move(skeleton)),
      mesh_(std::move(mesh)) {
  if (mesh_.vertexCount() == 0) mesh_ = buildSkinnedSharkMesh(skeleton_, options.mesh_vertices);
  if (mesh_.skin.inverse_bind_matrices.size() != static_cast<std::size_t>(skeleton_.boneCount()))
    throw std::invalid_argument("the shark model's skin does not match its skeleton");
  queue_ = std::make_unique<KeyframeQueue>(locomotion_, path_, phases_, analysis_,
                                           options.key_interval_s);
  lift_ =
      options.lift == DisplayLift::On || (options.lift == DisplayLift::Auto && tableIsFlat(table));
}

Simulation::~Simulation() = default;

double Simulation::displayLiftAt_m(double marker) const {
  return lift_ ? displayLift_m(marker) : 0.0;
}

PathState Simulation::stateAt(double t_s) const {
  TimeCurve::Cursor cursor;
  return analysePath(path_, t_s, analysis_, &cursor);
}

const SimFrame& Simulation::frameAt(double t_s, const FrameDisplay& display) {
  frame_.t_s = t_s;
  frame_.state = analysePath(path_, t_s, analysis_, &cursor_);
  const double f_max_hz = tailBeatRange(locomotion_.sizeClass()).f_max_hz;
  frame_.shown_phase_scale = shownPhaseScale(display.playback_rate, f_max_hz);
  if (frame_.shown_phase_scale < 1.0 && std::isfinite(t_s)) {
    // Amplitude, pitch, fins and turn stay the true ones at t; only the beat's phase slows.
    const SmoothedInputs inputs = smoothedInputs(path_, t_s, locomotion_.options(), cursor_);
    frame_.pose =
        locomotion_.poseAt(frame_.state, frame_.shown_phase_scale * phases_.phase_rad(t_s), inputs);
  } else {
    frame_.pose = queue_->poseAt(t_s);
  }
  frame_.tail_beat_hz = phases_.frequency_hz(t_s);
  frame_.display_lift_m = displayLiftAt_m(frame_.state.marker);
  glm::dmat4 model_to_world = sharkModelToWorld(skeleton_, frame_.state);
  model_to_world[3][2] += frame_.display_lift_m;
  frame_.model_to_world = model_to_world;
  poseDeltas(skeleton_, frame_.pose, deltas_);
  skeleton_.poseModelMatrices(deltas_, bone_matrices_);
  skinMesh(mesh_, bone_matrices_, skinned_);
  frame_.skinned = &skinned_;
  return frame_;
}

}  // namespace sharksim
