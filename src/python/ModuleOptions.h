// The Python module's keyword options, named as the command line's (docs/python.md): from a
// dict of keywords to the AnalysisOptions every front end loads a track with. Internal.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "core/sim/TrackLoader.h"

namespace sharksim::python {

struct ModuleOptions {
  AnalysisOptions analysis;
  std::string individual;  // "" = every individual
};

// Keys: individual, skip_bad_rows, up_axis, origin, preset, vmax, speed_filter,
// detection_range, false_detection_window, gap, body_length. Raises TypeError for an unknown
// key and ValueError for a value out of range, as the command line refuses them.
ModuleOptions moduleOptions(const pybind11::dict& keywords);

}  // namespace sharksim::python
