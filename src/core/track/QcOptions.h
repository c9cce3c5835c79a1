// Thresholds of the quality-control flags, and the presets that choose them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/track/Track.h"

namespace sharksim {

// Which speed filter removes too-fast fixes (docs/quality-control.md "Speed filters").
enum class SpeedFilterKind {
  McConnell,  // SharkSim's: one fix per pass, ends tested, never fewer than 2 fixes (default)
  Vmask,      // argosfilter::vmask, reproduced
  Trip,       // trip::speedfilter, reproduced
};

// "mcconnell", "vmask", "trip".
const char* speedFilterName(SpeedFilterKind kind);
// Throws std::invalid_argument naming the accepted values.
SpeedFilterKind speedFilterFromName(const std::string& name);

// Spike test (Freitas et al. 2008): a fix is a spike when both angles to its neighbours are below
// angle and both step lengths above distance, for either (angle, distance) pair.
struct SpikeTestOptions {
  bool enabled = true;
  double angle1_deg = 15.0;
  double angle2_deg = 25.0;
  // Distance limits: absolute metres, or (when unset) multiples of the median step length, so
  // the test scales from Argos kilometres to AUV metres.
  std::optional<double> distance1_m = 2500.0;
  std::optional<double> distance2_m = 5000.0;
  double distance1_steps = 5.0;
  double distance2_steps = 10.0;
  // A spike's two steps must also be faster than this (Bjørneraas et al. 2010 test speeds, not
  // distances); 0: no speed condition.
  double min_speed_m_s = 0.0;
};

struct QcOptions {
  std::string preset = "auto";  // name of the preset these values came from
  std::string preset_reason;    // why auto chose it ("sensor-type gps, taxon Larus: a bird")
  double vmax_m_s = 2.0;        // speed filter threshold
  SpeedFilterKind speed_filter = SpeedFilterKind::McConnell;
  // Acoustic-array detections are receiver positions and the animal may be anywhere within the
  // detection range of each, so the speed filter measures every distance less twice this range
  // (floored at 0): the shortest swim between the two detections.
  double detection_range_m = 0.0;
  // False-detection test of acoustic arrays (files with a station column): a detection with no
  // other detection of the tag on the same receiver within this many seconds before or after is
  // flagged isolated_detection. Unset: no test.
  std::optional<double> false_detection_window_s;
  // Gap threshold: explicit seconds, or gap_factor x median interval when unset.
  std::optional<double> gap_threshold_s;
  double gap_factor = 10.0;
  SpikeTestOptions spike;
};

struct QcPreset {
  std::string name;
  std::string description;  // the values and their published source
};

// Every preset by name, in the order menus list them ("auto" is not one: see autoPreset).
const std::vector<QcPreset>& qcPresets();

// "auto" followed by every preset's name, for option checks and menus.
std::vector<std::string> qcPresetNames();

// What a file says about one track, for "auto".
struct TrackHints {
  std::string taxon;
  std::string sensor_type;
  bool has_stations = false;
};
TrackHints trackHintsOf(const Track& track);

// Options for a named preset. "auto" picks from the hints, then the coordinate kind (AutoPreset.h).
// body_length_m feeds the vmax of the presets in body lengths per second. Throws
// std::invalid_argument for an unknown name.
QcOptions qcOptionsForPreset(const std::string& name, CoordinateKind coordinates,
                             double body_length_m = 1.0, const TrackHints& hints = {});

}  // namespace sharksim
