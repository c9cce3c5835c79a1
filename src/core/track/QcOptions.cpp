#include "core/track/QcOptions.h"

#include "core/track/AutoPreset.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace sharksim {

const char* speedFilterName(SpeedFilterKind kind) {
  switch (kind) {
    case SpeedFilterKind::Vmask:
      return "vmask";
    case SpeedFilterKind::Trip:
      return "trip";
    case SpeedFilterKind::McConnell:
      break;
  }
  return "mcconnell";
}

SpeedFilterKind speedFilterFromName(const std::string& name) {
  for (auto kind : {SpeedFilterKind::McConnell, SpeedFilterKind::Vmask, SpeedFilterKind::Trip}) {
    if (name == speedFilterName(kind)) return kind;
  }
  throw std::invalid_argument("unknown speed filter '" + name +
                              "'; expected mcconnell, vmask or trip");
}

const std::vector<QcPreset>& qcPresets() {
  static const std::vector<QcPreset> presets{
      {"leopard-shark-auv",
       "AUV-followed acoustic tag on a leopard shark, local metres: vmax = 2 body lengths/s "
       "(top of the 0.5-2.0 L/s flume range, Graham et al. 1990); spike limits 3x and 6x the "
       "median step"},
      {"argos-marine-mammal",
       "Argos fixes of a seal, whale or penguin, lon/lat: vmax = 2 m/s and spike limits 15/25 "
       "deg, 2500/5000 m, the argosfilter::sdafilter defaults (Freitas et al. 2008)"},
      {"seabird-argos",
       "Argos fixes of a flying seabird: vmax = 100 km/h (27.8 m/s; TOPP albatrosses, Shaffer "
       "et al., after BirdLife 2004 Tracking Ocean Wanderers); spikes 15/25 deg beyond 5x/10x "
       "the median step"},
      {"seabird-gps",
       "GPS fixes of a flying seabird: vmax = 100 km/h (27.8 m/s), above the ~20 m/s airspeeds "
       "of GPS-tracked albatrosses plus wind (Richardson et al. 2018); spikes 10x/20x the median "
       "step"},
      {"acoustic-array",
       "Acoustic-array detections (receiver positions): vmax = 10 body lengths/s (burst speed, "
       "Videler & Wardle 1991) over each distance less 2 x 500 m detection range; isolated "
       "detections (none other on that receiver within 3600 s = 30 x a 120 s nominal delay, "
       "Pincock 2012) flagged; no spike test"},
      {"terrestrial-gps",
       "GPS fixes of a land mammal: vmax = 25.9 m/s (fastest collar-recorded run, cheetah, "
       "Wilson et al. 2013); spikes: both steps faster than 1500 m/h and an out-and-back angle "
       "under 14 deg (cos < -0.97), Bjorneraas et al. 2010"},
      {"gps",
       "GPS fixes of a fast swimmer or flyer: vmax = 30 m/s, spikes 10x/20x the median step"},
      {"none", "no speed or spike filter (duplicates, reversals, invalid values and gaps only)"},
  };
  return presets;
}

std::vector<std::string> qcPresetNames() {
  std::vector<std::string> names{"auto"};
  for (const auto& p : qcPresets()) names.push_back(p.name);
  return names;
}

TrackHints trackHintsOf(const Track& track) {
  return {track.taxon, track.sensor_type, track.hasStations()};
}

QcOptions qcOptionsForPreset(const std::string& name, CoordinateKind coordinates,
                             double body_length_m, const TrackHints& hints) {
  if (name == "auto") {
    const AutoChoice choice = autoPreset(hints, coordinates);
    QcOptions options = qcOptionsForPreset(choice.preset, coordinates, body_length_m, hints);
    options.preset_reason = choice.reason;
    return options;
  }
  QcOptions o;
  o.preset = name;
  auto inMedianSteps = [&o](double first, double second) {
    o.spike.distance1_m.reset();
    o.spike.distance2_m.reset();
    o.spike.distance1_steps = first;
    o.spike.distance2_steps = second;
  };
  if (name == "leopard-shark-auv") {
    o.vmax_m_s = 2.0 * body_length_m;
    inMedianSteps(3.0, 6.0);
  } else if (name == "argos-marine-mammal") {
    o.vmax_m_s = 2.0;
    o.spike.distance1_m = 2500.0;
    o.spike.distance2_m = 5000.0;
  } else if (name == "seabird-argos") {
    o.vmax_m_s = 100.0 / 3.6;
    inMedianSteps(5.0, 10.0);
  } else if (name == "seabird-gps") {
    o.vmax_m_s = 100.0 / 3.6;
    inMedianSteps(10.0, 20.0);
  } else if (name == "acoustic-array") {
    o.vmax_m_s = 10.0 * body_length_m;
    o.detection_range_m = 500.0;
    o.false_detection_window_s = 30.0 * 120.0;
    o.spike.enabled = false;
  } else if (name == "terrestrial-gps") {
    o.vmax_m_s = 25.9;
    // cos(angle) < -0.97 between the steps in and out is an angle at the fix below acos(0.97).
    o.spike.angle1_deg = o.spike.angle2_deg = std::acos(0.97) * 180.0 / M_PI;
    o.spike.distance1_m = o.spike.distance2_m = 0.0;
    o.spike.min_speed_m_s = 1500.0 / 3600.0;
  } else if (name == "gps") {
    o.vmax_m_s = 30.0;
    inMedianSteps(10.0, 20.0);
  } else if (name == "none") {
    o.vmax_m_s = std::numeric_limits<double>::infinity();
    o.spike.enabled = false;
  } else {
    std::string known;
    for (const auto& p : qcPresets()) known += (known.empty() ? "" : ", ") + p.name;
    throw std::invalid_argument("unknown preset '" + name + "'; expected auto, " + known);
  }
  return o;
}

}  // namespace sharksim
