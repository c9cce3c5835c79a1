#include "ModuleOptions.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/track/QcOptions.h"

namespace py = pybind11;

namespace sharksim::python {
namespace {

constexpr const char* kKeys[] = {"individual",   "skip_bad_rows",   "up_axis",
                                 "origin",       "preset",          "vmax",
                                 "speed_filter", "detection_range", "false_detection_window",
                                 "gap",          "body_length"};
constexpr const char* kKinematicsKeys[] = {"spline", "handle_scale", "min_fraction",
                                           "timing", "harmonics",    "dt",
                                           "from_",  "to",           "at_fixes"};

std::string knownKeys(OptionSet set) {
  std::string out;
  for (const char* key : kKeys) out += (out.empty() ? "" : ", ") + std::string(key);
  if (set == OptionSet::Batch) out = out.substr(std::string("individual, ").size());
  if (set != OptionSet::Track) {
    for (const char* key : kKinematicsKeys) out += ", " + std::string(key);
  }
  if (set == OptionSet::Batch) out += ", kinematics";
  return out;
}

bool isKinematicsKey(const std::string& key) {
  return std::find_if(std::begin(kKinematicsKeys), std::end(kKinematicsKeys),
                      [&](const char* k) { return key == k; }) != std::end(kKinematicsKeys);
}

// A number that must be > 0 (or >= 0 when `zero_ok`), as the command line's checks.
double number(const py::handle& value, const std::string& key, bool zero_ok = false) {
  const double v = value.cast<double>();
  if (!std::isfinite(v) || v < 0.0 || (!zero_ok && v == 0.0)) {
    throw py::value_error(key + ": expected a " + (zero_ok ? "non-negative" : "positive") +
                          " number, found " + std::string(py::str(value)));
  }
  return v;
}

std::string text(const py::handle& value, const std::string& key,
                 const std::vector<std::string>& allowed) {
  std::string v = value.cast<std::string>();
  if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    throw py::value_error(key + ": expected one of " + list + ", found '" + v + "'");
  }
  return v;
}

// The model's and the sampling's keys, as `sharksim-cli kinematics` takes them.
void kinematicsOption(ModuleOptions& out, const std::string& key, const py::handle& value) {
  SimulationOptions& m = out.model;
  KinematicsRequest& k = out.sampling;
  if (key == "spline") {
    m.spline.kind = splineKindFromName(text(value, key, {"thesis", "catmull-rom", "centripetal"}));
  } else if (key == "handle_scale") {
    m.spline.handle_scale = number(value, key);
  } else if (key == "min_fraction") {
    const double v = number(value, key, true);
    if (v > 0.5) throw py::value_error("min_fraction: expected a number from 0 to 0.5");
    m.spline.min_fraction = v;
  } else if (key == "timing") {
    m.timing = pathTimingFromName(text(value, key, {"distance", "marker"}));
  } else if (key == "harmonics") {
    m.harmonics = harmonicModeFromName(text(value, key, {"A", "B", "C", "D"}));
  } else if (key == "dt") {
    if (!value.is_none()) k.dt_s = number(value, key);
  } else if (key == "from_" || key == "to") {
    if (value.is_none()) return;
    const double v = value.cast<double>();
    if (!std::isfinite(v)) throw py::value_error(key + ": expected a finite number of seconds");
    (key == "to" ? k.to_s : k.from_s) = v;
  } else if (key == "at_fixes") {
    k.at_fixes = value.cast<bool>();
  }
}

}  // namespace

ModuleOptions moduleOptions(const py::dict& keywords, OptionSet set) {
  ModuleOptions out;
  AnalysisOptions& a = out.analysis;
  for (const auto& [key_handle, value] : keywords) {
    const std::string key = key_handle.cast<std::string>();
    if (set == OptionSet::Batch && key == "kinematics") {
      out.kinematics = value.cast<bool>();
    } else if (set == OptionSet::Batch && key == "individual") {
      throw py::type_error("unexpected option 'individual': batch runs every individual");
    } else if (key == "individual") {
      out.individual = value.is_none() ? "" : py::str(value).cast<std::string>();
    } else if (key == "skip_bad_rows") {
      a.read.skip_bad_rows = value.cast<bool>();
    } else if (key == "up_axis") {
      const std::string axis = text(value, key, {"auto", "z", "y"});
      a.read.up_axis = axis == "y" ? UpAxis::Y : (axis == "z" ? UpAxis::Z : UpAxis::Auto);
    } else if (key == "origin") {
      // (lat, lon) in degrees, as --origin LAT,LON.
      const auto pair = value.cast<std::vector<double>>();
      if (pair.size() != 2 || !(pair[0] >= -90 && pair[0] <= 90) ||
          !(pair[1] >= -180 && pair[1] <= 360)) {
        throw py::value_error("origin: expected (lat, lon) in degrees, e.g. (66.7, -163.0)");
      }
      a.geo.origin = GeoOrigin{pair[0], pair[1]};
    } else if (key == "preset") {
      a.preset = text(value, key, qcPresetNames());
    } else if (key == "vmax") {
      a.vmax_m_s = number(value, key);
    } else if (key == "speed_filter") {
      a.speed_filter = speedFilterFromName(text(value, key, {"mcconnell", "vmask", "trip"}));
    } else if (key == "detection_range") {
      a.detection_range_m = number(value, key, true);
    } else if (key == "false_detection_window") {
      a.false_detection_window_s = number(value, key);
    } else if (key == "gap") {
      a.gap_threshold_s = number(value, key);
    } else if (key == "body_length") {
      a.body_length_m = number(value, key);
    } else if (set != OptionSet::Track && isKinematicsKey(key)) {
      kinematicsOption(out, key, value);
    } else {
      throw py::type_error("unexpected option '" + key + "'" +
                           (isKinematicsKey(key) ? " (it is kinematics()'s)" : "") +
                           "; the options are " + knownKeys(set));
    }
  }
  out.model.body_length_m = a.body_length_m;
  return out;
}

}  // namespace sharksim::python
