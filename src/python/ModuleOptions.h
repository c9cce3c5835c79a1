// The Python module's keyword options, named as the command line's (docs/python.md): from a
// dict of keywords to the AnalysisOptions every front end loads a track with. Internal.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "core/sim/KinematicsTimes.h"
#include "core/sim/Simulation.h"
#include "core/sim/TrackLoader.h"

namespace sharksim::python {

struct ModuleOptions {
  AnalysisOptions analysis;
  std::string individual;  // "" = every individual
  // kinematics() only; its body length is analysis.body_length_m, as on the command line.
  SimulationOptions model;
  KinematicsRequest sampling;
  bool kinematics = true;  // batch only: also the kinematics tables
};

// Which function the keywords are for: the model's and the sampling's keys belong to
// kinematics() alone, as --spline or --dt to `sharksim-cli kinematics`.
// batch() takes kinematics()'s and `kinematics` (bool), but not `individual`: it runs them all.
enum class OptionSet { Track, Kinematics, Batch };

// Keys: individual, skip_bad_rows, up_axis, origin, preset, vmax, speed_filter,
// detection_range, false_detection_window, gap, body_length; for kinematics also spline,
// handle_scale, min_fraction, timing, harmonics, dt, from_, to, at_fixes. Raises TypeError for
// an unknown key and ValueError for a value out of range, as the command line refuses them.
ModuleOptions moduleOptions(const pybind11::dict& keywords, OptionSet set = OptionSet::Track);

}  // namespace sharksim::python
