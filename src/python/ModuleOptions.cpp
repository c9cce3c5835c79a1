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

std::string knownKeys() {
  std::string out;
  for (const char* key : kKeys) out += (out.empty() ? "" : ", ") + std::string(key);
  return out;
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

}  // namespace

ModuleOptions moduleOptions(const py::dict& keywords) {
  ModuleOptions out;
  AnalysisOptions& a = out.analysis;
  for (const auto& [key_handle, value] : keywords) {
    const std::string key = key_handle.cast<std::string>();
    if (key == "individual") {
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
    } else {
      throw py::type_error("unexpected option '" + key + "'; the options are " + knownKeys());
    }
  }
  return out;
}

}  // namespace sharksim::python
